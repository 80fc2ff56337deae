// One table seen by both cameras (sim/two_camera_session.hpp): the person camera's hands,
// mapped to the table by the documented homography, are drawn as arms over the table camera's
// parts during a reach, and hide what lies under them.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::sim {
namespace {

TwoCameraSession propeller_by_301(const TwoCameraSessionOptions& options = {}) {
  auto plan = assembly::parse_plan(
      "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n", "plan");
  EXPECT_TRUE(plan) << plan.error().message;
  auto session = script_two_camera_session(*plan, SimPerson::random(301, 1), 1, options);
  EXPECT_TRUE(session) << session.error().message;
  return std::move(session).value();
}

// At rest the hands are above the table (person-camera y 62 < 70, the table's near edge):
// no arm. During the first reach the right hand goes down over the table.
TEST(TableArms, AHandOverTheTableIsAnArmInTheTableImage) {
  const auto session = propeller_by_301();
  EXPECT_TRUE(session_table_arms(session, 0).empty());
  int reaching = -1;
  for (int f = 0; f < session.frame_count() && reaching < 0; ++f)
    if (!session_table_arms(session, f).empty()) reaching = f;
  ASSERT_GE(reaching, 0);
  const auto arms = session_table_arms(session, reaching);
  ASSERT_EQ(arms.size(), 1u);
  EXPECT_GT(arms[0].hand_xy[1], 0);
  EXPECT_FALSE(same_table_image(session, reaching - 1, reaching));
  EXPECT_TRUE(render_session_table_scene(session, reaching).hand);
  EXPECT_FALSE(render_session_table_scene(session, 0).hand);
}

// Frame 20, in the first reach: an arm lies over the yellow cube, which shows 65 % of its
// pixels; at rest (frame 0) the whole cube shows.
TEST(TableArms, AnArmDuringAReachCoversAPart) {
  const auto session = propeller_by_301();
  const auto cube_visible = [&](int f) {
    for (const auto& p : render_session_table_scene(session, f).parts)
      if (p.type == "cube") return p.visible;
    return -1.0;
  };
  ASSERT_EQ(session_table_arms(session, 20).size(), 1u);
  EXPECT_NEAR(cube_visible(20), 0.65, 0.01);
  EXPECT_DOUBLE_EQ(cube_visible(0), 1.0);
  const auto scene = render_session_table_scene(session, 20);
  EXPECT_GT(cv::countNonZero(scene.labels == 65535), 0);
}

// The switches that tell the stages' losses apart: without arms no frame has one and frame 20
// shows the whole cube; without stacks the placed propeller lies as its three parts in a row,
// 45 mm apart, where with stacks the bolt stands on the bar on the cube.
TEST(TableArms, ArmsAndStacksCanBeSwitchedOff) {
  TwoCameraSessionOptions no_arms;
  no_arms.arms = false;
  const auto plain = propeller_by_301(no_arms);
  for (int f = 0; f < plain.frame_count(); ++f) ASSERT_TRUE(session_table_arms(plain, f).empty());
  for (const auto& p : render_session_table_scene(plain, 20).parts)
    if (p.type == "cube") {
      EXPECT_DOUBLE_EQ(p.visible, 1.0);
    }
  const auto placed_xs = [](const TwoCameraSession& s) {
    std::vector<double> xs;
    for (const auto& p : s.frames.back().table) xs.push_back(p.table_xy[0]);
    std::sort(xs.begin(), xs.end());
    return xs;
  };
  TwoCameraSessionOptions no_stacks;
  no_stacks.assembled = false;
  const auto row = placed_xs(propeller_by_301(no_stacks));
  ASSERT_EQ(row.size(), 3u);
  EXPECT_DOUBLE_EQ(row[1] - row[0], 45.0);
  EXPECT_DOUBLE_EQ(row[2] - row[1], 45.0);
  const auto stack = placed_xs(propeller_by_301());
  ASSERT_EQ(stack.size(), 3u);
  EXPECT_LT(stack[2] - stack[0], 45.0);
}

}  // namespace
}  // namespace werkbank::sim
