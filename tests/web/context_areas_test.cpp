// The context areas drawn around a hand (web/context_areas.hpp), from the construction
// domain's action models (data/domains/construction/actions.json).
#include "werkbank/web/context_areas.hpp"

#include <gtest/gtest.h>

namespace werkbank::web {
namespace {

using perception::HoldingState;
using reasoning::Hand;

const perception::ActionDomain& construction() {
  static const auto domain = perception::load_action_domain(
      std::string(WERKBANK_SOURCE_DIR) + "/data/domains/construction/actions.json");
  EXPECT_TRUE(domain) << domain.error().message;
  return domain.value();
}

void expect_area(const DrawnContextArea& area, const std::string& model,
                 const std::string& importance, const std::string& type, double from, double to,
                 double radius) {
  SCOPED_TRACE(model + " " + importance);
  EXPECT_EQ(area.model, model);
  EXPECT_EQ(area.importance, importance);
  EXPECT_EQ(area.type, type);
  EXPECT_DOUBLE_EQ(area.from, from);
  EXPECT_DOUBLE_EQ(area.to, to);
  EXPECT_DOUBLE_EQ(area.radius, radius);
}

TEST(ContextAreas, AnEmptyHandMovingDownShowsPickDownsAreas) {
  // Empty: Pick down (necessary, relative -35..35, r 55; necessary, the whole circle, r 8) and
  // Place up (no context).
  const auto areas =
      context_areas_around(construction(), Hand::left, {100, 80}, 90.0, HoldingState::empty);
  ASSERT_EQ(areas.size(), 2u);
  // -35 + 90 .. 35 + 90: turned with the motion; the absolute whole circle is not.
  expect_area(areas[0], "Pick down", "necessary", "X", 55, 125, 55);
  expect_area(areas[1], "Pick down", "necessary", "X", -180, 180, 8);
  EXPECT_EQ(areas[0].centre, (std::array<double, 2>{100, 80}));
}

TEST(ContextAreas, AHoldingHandShowsApproachTowardsTheOtherHand) {
  // Holding: Pick up and Place down have no context; Approach looks for the other hand.
  const auto areas =
      context_areas_around(construction(), Hand::right, {50, 60}, 0.0, HoldingState::holding);
  ASSERT_EQ(areas.size(), 2u);
  expect_area(areas[0], "Approach", "necessary", "other-hand", -35, 35, 90);
  expect_area(areas[1], "Approach", "optional", "other-hand", -180, 180, 30);
  EXPECT_EQ(areas[1].hand, Hand::right);
}

TEST(ContextAreas, UnknownContentsAllowEveryModel) {
  // p. 111: after a Connect every precondition holds: Pick down's two areas, Approach's two,
  // Move away's one (behind the motion: 145..215 turned by 180).
  const auto areas =
      context_areas_around(construction(), Hand::left, {0, 0}, 180.0, HoldingState::unknown);
  ASSERT_EQ(areas.size(), 5u);
  expect_area(areas[4], "Move away", "necessary", "other-hand", 325, 395, 90);
}

TEST(ContextAreas, TheDirectionOfMotionComesFromTheTrack) {
  EXPECT_DOUBLE_EQ(motion_direction({}, 90.0), 90.0);
  EXPECT_DOUBLE_EQ(motion_direction({{10, 10}, {10, 10.5}}, 90.0), 90.0);  // moved < 1 px
  EXPECT_DOUBLE_EQ(motion_direction({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}, 90.0), 0.0);
  EXPECT_NEAR(motion_direction({{10, 10}, {8, 8}, {6, 6}}, 0.0), -135.0, 1e-9);
}

}  // namespace
}  // namespace werkbank::web
