// One scripted session seen by both cameras (two_camera_session.hpp): the truth per frame is
// consistent with the true events, both cameras have one frame per truth frame, and the files
// are what `werkbank run` and the report read.
#include "werkbank/sim/two_camera_session.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::sim {
namespace {

namespace fs = std::filesystem;

assembly::Plan propeller() {
  return assembly::parse_plan(
             "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n",
             "propeller.plan")
      .value();
}

TwoCameraSession scripted(const assembly::Plan& plan) {
  TwoCameraSessionOptions o;
  o.level = TableDifficulty::easy;
  return script_two_camera_session(plan, SimPerson::random(301, 1), 1, o).value();
}
TwoCameraSession tiny() { return scripted(propeller()); }

TEST(TwoCameraSession, TruthFollowsTheEvents) {
  const auto s = tiny();
  ASSERT_EQ(s.events.size(), 6u);
  const char* kinds[] = {"pick", "pick", "put", "pick", "screw", "place"};
  for (size_t i = 0; i < s.events.size(); ++i) {
    EXPECT_EQ(reasoning::to_string(s.events[i].kind), kinds[i]) << i;
    if (i > 0) {
      EXPECT_GT(s.events[i].t, s.events[i - 1].t) << i;
    }
  }
  ASSERT_EQ(s.frame_count(), s.sequence.frames());
  // Before the first pick: both hands empty, the three parts on the table.
  EXPECT_TRUE(s.frames[0].hands[0].empty() && s.frames[0].hands[1].empty());
  EXPECT_EQ(s.frames[0].table.size(), 3u);
  // In every frame the hands hold what the last event before it left them holding, and the
  // table holds the parts not picked plus the placed assembly's.
  size_t e = 0;
  reasoning::HandStates hands;
  for (int f = 0; f < s.frame_count(); ++f) {
    const auto& truth = s.frames[static_cast<size_t>(f)];
    while (e < s.events.size() && s.events[e].t <= truth.t + 1e-9) hands = s.events[e++].hands;
    ASSERT_EQ(truth.hands, hands) << "frame " << f;
  }
  const auto& last = s.frames.back();
  EXPECT_TRUE(last.hands[0].empty() && last.hands[1].empty());
  ASSERT_EQ(last.table.size(), 3u);  // the propeller's three parts, placed in a row
  EXPECT_EQ(last.table[0].table_xy[1], 75);
  ASSERT_EQ(s.placed.size(), 1u);
  EXPECT_EQ(s.placed[0], "(red-round-bolt wood-bar3 yellow-cube)");
  // The held bolt's colour in the person camera: red beside the right hand (this person
  // took it with the right hand, ThePersonsHandsAreNotTheTwoHandModels) at a frame it holds
  // it (the held part is drawn beside the hand, towards the other hand).
  ASSERT_EQ(s.events[0].hand, reasoning::Hand::right);
  const int holding = static_cast<int>(s.events[0].t * 25) + 5;
  const auto& h = s.frames[static_cast<size_t>(holding)];
  ASSERT_EQ(h.hands[1].notation, "red-round-bolt");
  const cv::Mat img = render_session_person_frame(s, holding);
  ASSERT_EQ(img.cols, 192);
  const cv::Vec3b px =
      img.at<cv::Vec3b>(static_cast<int>(h.right[1] + 2), static_cast<int>(h.right[0] - 9 * 0.6));
  EXPECT_GT(px[2], 120);  // red
  EXPECT_LT(px[0], 90);
}

// The person's rule for the picking hand (issue 28): the part's side of the table, the
// dominant hand near the middle, the other hand when the draw falls below the swap rate.
TEST(TwoCameraSession, PersonPicksWithTheNearerOrTheDominantHandAndSometimesSwaps) {
  SimPerson right_handed, left_handed;
  right_handed.swap_rate = left_handed.swap_rate = 0.1;
  left_handed.left_handed = true;
  using reasoning::Hand;
  for (const SimPerson& p : {right_handed, left_handed}) {
    EXPECT_EQ(person_picking_hand(p, -150, 0.5), Hand::left);
    EXPECT_EQ(person_picking_hand(p, 150, 0.5), Hand::right);
    EXPECT_EQ(person_picking_hand(p, -150, 0.05), Hand::right);  // a swap
  }
  EXPECT_EQ(person_picking_hand(right_handed, 0, 0.5), Hand::right);
  EXPECT_EQ(person_picking_hand(left_handed, 0, 0.5), Hand::left);
  EXPECT_EQ(person_picking_hand(left_handed, 40, 0.5), Hand::left);  // within 50 mm of the middle
  // Of the validation persons 201-206 and the test persons 311-316 (seed 1), 311 and 315 are
  // left-handed.
  std::string lefties;
  for (int id : {201, 202, 203, 204, 205, 206, 311, 312, 313, 314, 315, 316})
    if (SimPerson::random(id, 1).left_handed) lefties += std::to_string(id) + " ";
  EXPECT_EQ(lefties, "311 315 ");
}

// A plan whose simulated hands differ from the two-hand model's rule (issue 28): the model
// puts the first bolt into the left hand; person 301 with seed 1 finds it on the right of the
// table and takes it with the right hand, so the bar goes left, the Put keeps the assembly in
// the right hand, the cube goes left and the right hand places the propeller. The person
// camera's first activity is the right hand's Pick/Place. Seed 2 puts the bolt left.
TEST(TwoCameraSession, ThePersonsHandsAreNotTheTwoHandModels) {
  using reasoning::Hand;
  const auto model = reasoning::run_plan(propeller());
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(model.steps[0].hand, Hand::left);
  const auto s = tiny();  // seed 1
  ASSERT_EQ(s.events.size(), 6u);
  const std::optional<Hand> hands[] = {Hand::right, Hand::left,  Hand::right,
                                       Hand::left,  Hand::right, Hand::right};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(s.events[i].hand, hands[i]) << i;
  EXPECT_GT(s.frames[0].table[0].table_xy[0], 50);  // the bolt lies right of the middle
  EXPECT_EQ(s.sequence.activities[0].parent, kPickPlaceR);
  EXPECT_EQ(s.actions[0].hand, Hand::right);
  EXPECT_EQ(s.frames.back().hands[1].notation, "");
  TwoCameraSessionOptions o;
  o.level = TableDifficulty::easy;
  const auto other = script_two_camera_session(propeller(), SimPerson::random(301, 1), 2, o);
  EXPECT_EQ(other.value().events[0].hand, Hand::left);
}

TEST(TwoCameraSession, WritesBothCamerasAndTheTruth) {
  // Two steps (about 100 frames), so that writing the PNGs stays fast.
  const auto s = scripted(assembly::parse_plan("pick red-round-bolt\nplace\n").value());
  const fs::path dir = fs::path(::testing::TempDir()) / "two-camera-session";
  fs::remove_all(dir);
  const auto w = write_two_camera_session(s, dir).value();
  EXPECT_EQ(w.frames, s.frame_count());
  auto count = [](const fs::path& d) {
    return std::distance(fs::directory_iterator(d), fs::directory_iterator{});
  };
  EXPECT_EQ(count(dir / "person"), s.frame_count());
  EXPECT_EQ(count(dir / "table"), s.frame_count());
  std::ifstream events(dir / "truth-events.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(events, line)) {
    auto e = reasoning::parse_action_event(line);
    ASSERT_TRUE(e.ok()) << line;
    EXPECT_EQ(e->kind, s.events[static_cast<size_t>(n)].kind);
    EXPECT_DOUBLE_EQ(e->t, s.events[static_cast<size_t>(n)].t);
    ++n;
  }
  EXPECT_EQ(n, 2);
  std::ifstream truth(dir / "truth.jsonl");
  int lines = 0;
  while (std::getline(truth, line)) ++lines;
  EXPECT_EQ(lines, s.frame_count());
}

TEST(TwoCameraSession, RefusesAPlanThatCannotBeRun) {
  auto plan = assembly::parse_plan("put\n", "bad.plan").value();
  auto s = script_two_camera_session(plan, SimPerson::random(301, 1), 1, {});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("the plan cannot be run"), std::string::npos)
      << s.error().message;
}

}  // namespace
}  // namespace werkbank::sim
