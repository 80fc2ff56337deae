// Voting, the geometry rules of thesis p. 38 and the expectations of §7.3 (object_rules.hpp).
#include <gtest/gtest.h>

#include "object_hypotheses.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/perception/objects/object_rules.hpp"

using namespace werkbank::perception;

using werkbank::perception::object_test::area;

TEST(ObjectVoting, TheMostVotesWinAndATieGoesToTheEarlierEvidence) {
  auto h = area("red", {50, 50}, 10, {{"cube", 0.3}, {"round-bolt", 0.5}, {"cube", 0.3}});
  EXPECT_EQ(h.type, "cube");
  EXPECT_NEAR(h.confidence, 0.6 / 1.1, 1e-12);
  auto tie = area("blue", {50, 50}, 10, {{"round-bolt", 1.0}, {"cube", 1.0}});
  EXPECT_EQ(tie.type, "round-bolt");
  // A forbidden type cannot win: the next one does.
  ASSERT_TRUE(vote(tie, {"round-bolt"}));
  EXPECT_EQ(tie.type, "cube");
  EXPECT_FALSE(vote(tie, {"round-bolt", "cube"}));
}

// Thesis §7.3, Fig. 7.6-7.8: the blue area has an evidence "bolt" from the hybrid recogniser and
// one "cube" from a classified focus point; voting says bolt. The hand state of the assembly
// just placed (ASSEMBLY 3 of Fig. 7.6) expects a blue cube among its parts: the expectation
// adds an evidence cube for the blue area, and voting now says cube.
TEST(ObjectExpectations, ThesisExampleTurnsTheBoltVoteIntoCube) {
  auto expected = expectations_from_assembly(
      "(yellow-round-bolt#1 misc:(red-round-bolt#2 wood-bar3#1 "
      "nut:(yellow-round-bolt#3 green-cube#2)) blue-cube#1)");
  ASSERT_TRUE(expected) << expected.error().message;
  ASSERT_EQ(expected->size(), 6u);
  auto blue = area("blue", {100, 80}, 12, {{"round-bolt", 1.0}, {"cube", 1.0}});
  EXPECT_EQ(blue.type, "round-bolt");  // without process knowledge
  add_expectations(blue, *expected, 1.0);
  ASSERT_TRUE(vote(blue));
  EXPECT_EQ(blue.type, "cube");
  EXPECT_NEAR(blue.confidence, 2.0 / 3.0, 1e-12);
  // The yellow bolt is expected too, but as a bolt: its vote stays.
  auto yellow = area("yellow", {30, 30}, 8, {{"round-bolt", 1.0}, {"cube", 0.4}});
  add_expectations(yellow, *expected, 1.0);
  ASSERT_TRUE(vote(yellow));
  EXPECT_EQ(yellow.type, "round-bolt");
  // An area whose colour nothing expected has gets no evidence.
  auto purple = area("purple", {10, 10}, 5, {{"ring", 1.0}});
  add_expectations(purple, *expected, 1.0);
  EXPECT_EQ(purple.evidences.size(), 1u);
}

TEST(ObjectExpectations, ABrokenNotationIsAnError) {
  auto e = expectations_from_assembly("(red-round-bolt blue-cube");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("column"), std::string::npos);
}

// p. 38: "a bolt cannot contain another element".
TEST(GeometryRules, ABoltContainsNoOtherElement) {
  std::vector<ObjectHypothesis> hs = {
      area("red", {100, 100}, 30, {{"round-bolt", 0.6}, {"cube", 0.4}}),  // a big red area
      area("wood", {110, 105}, 6, {{"ring", 0.9}}),                       // lies inside it
      area("blue", {300, 300}, 10, {{"round-bolt", 0.9}}),                // a bolt elsewhere
  };
  EXPECT_TRUE(bolt_contains_element(hs[0], hs[1]));
  EXPECT_FALSE(bolt_contains_element(hs[2], hs[1]));
  EXPECT_EQ(apply_geometry_rules(hs), 1);
  ASSERT_EQ(hs.size(), 3u);
  EXPECT_EQ(hs[0].type, "cube");  // the bolt interpretation was pruned; the next vote holds
  EXPECT_EQ(hs[2].type, "round-bolt");
  // Without another vote the area goes.
  std::vector<ObjectHypothesis> only = {area("red", {100, 100}, 30, {{"hexagon-bolt", 1.0}}),
                                        area("wood", {110, 105}, 6, {{"ring", 0.9}})};
  apply_geometry_rules(only);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_EQ(only[0].type, "ring");
}

// p. 38: "a hole of a bar cannot contain more than one bolt".
TEST(GeometryRules, OneHoleOfABarHoldsAtMostOneBolt) {
  auto bar = area("wood", {200, 100}, 40, {{"bar3", 0.9}});
  bar.hull = {{160, 90}, {240, 90}, {240, 110}, {160, 110}};
  bar.holes = {{170, 100}, {200, 100}, {230, 100}};
  bar.hole_radius = 5;
  std::vector<ObjectHypothesis> hs = {
      bar, area("red", {196, 100}, 3, {{"round-bolt", 0.9}, {"ring", 0.1}}),
      area("yellow", {204, 100}, 3, {{"hexagon-bolt", 0.6}, {"rhomb-nut", 0.4}}),
      area("blue", {230, 100}, 3, {{"round-bolt", 0.8}}),  // another hole: allowed
  };
  const auto in_holes = bolts_in_holes(hs[0], hs);
  ASSERT_EQ(in_holes.size(), 3u);
  EXPECT_TRUE(in_holes[0].empty());
  EXPECT_EQ(in_holes[1], (std::vector<int>{1, 2}));
  EXPECT_EQ(in_holes[2], (std::vector<int>{3}));
  EXPECT_EQ(apply_geometry_rules(hs), 1);
  ASSERT_EQ(hs.size(), 4u);
  EXPECT_EQ(hs[1].type, "round-bolt");  // the more confident bolt keeps the hole
  EXPECT_EQ(hs[2].type, "rhomb-nut");   // the other one is not a bolt
  EXPECT_EQ(hs[3].type, "round-bolt");
}

TEST(GeometryRules, TypeFamilies) {
  EXPECT_TRUE(is_bolt_type("round-bolt"));
  EXPECT_TRUE(is_bolt_type("hexagon-bolt"));
  EXPECT_FALSE(is_bolt_type("cube"));
  EXPECT_TRUE(is_bar_type("bar7"));
  EXPECT_FALSE(is_bar_type("2x4"));
}
