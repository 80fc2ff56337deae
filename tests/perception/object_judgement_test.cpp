// The judgement of competing interpretations with assemblage knowledge (thesis p. 38;
// object_judgement.hpp), on hand-built hypotheses.
#include "werkbank/perception/objects/object_judgement.hpp"

#include <gtest/gtest.h>

#include "object_hypotheses.hpp"
#include "werkbank/assembly/catalogue.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

// A hypothesis lying in independent area `independent`.
ObjectHypothesis part(std::string colour, cv::Point2d centre, double half, int independent,
                      std::vector<std::pair<std::string, double>> evidences) {
  return object_test::area(std::move(colour), centre, half, std::move(evidences), independent);
}

const assembly::Catalogue& catalogue() { return assembly::Catalogue::standard(); }

int fit(std::initializer_list<const char*> names) {
  std::vector<const assembly::PartType*> types;
  for (const char* n : names) types.push_back(catalogue().find_type(n));
  return assemblage_fit(types);
}

// A red bolt and a wood bar lying together (one independent area), and a blue part next to
// them whose votes tie between round bolt and cube (the tie goes to the bolt, the first).
std::vector<ObjectHypothesis> bolt_bar_and_tie() {
  return {
      part("red", {100, 100}, 10, 1, {{"round-bolt", 0.9}, {"cube", 0.05}, {"", 0.05}}),
      part("wood", {130, 100}, 20, 1, {{"bar3", 0.9}, {"bar5", 0.1}}),
      part("blue", {160, 100}, 8, 1, {{"round-bolt", 0.45}, {"cube", 0.45}, {"", 0.1}}),
  };
}

}  // namespace

TEST(AssemblageFit, CountsTheElementsThatFitAnAssemblyOfTheOthers) {
  EXPECT_EQ(fit({"round-bolt", "bar3", "cube"}), 3);
  EXPECT_EQ(fit({"round-bolt", "bar3", "round-bolt"}), 1);         // the bar on a bolt; no nut
  EXPECT_EQ(fit({"round-bolt", "hexagon-bolt"}), 0);               // two bolts and no nut
  EXPECT_EQ(fit({"cube", "round-bolt", "hexagon-bolt"}), 3);       // a cube takes several bolts
  EXPECT_EQ(fit({"rhomb-nut", "round-bolt", "hexagon-bolt"}), 2);  // a rhomb nut only one
  EXPECT_EQ(fit({"round-bolt", "rhomb-nut", "rhomb-nut"}), 2);     // one nut is left over
  EXPECT_EQ(fit({"bar3", "bar5", "ring"}), 0);                     // no bolt at all
  // Thread: 6 units; bars take 2 each, a rhomb nut 1, a cube none (it takes what is left).
  EXPECT_EQ(fit({"round-bolt", "bar3", "bar3", "bar3", "cube"}), 5);
  EXPECT_EQ(fit({"round-bolt", "bar3", "bar3", "bar3", "rhomb-nut"}), 4);
  EXPECT_EQ(fit({"round-bolt", "2x4"}), 0);  // a type the catalogue does not know counts nothing
}

TEST(CloseGroups, TheSameIndependentAreaOrTouchingBoxes) {
  std::vector<ObjectHypothesis> hs = {
      part("red", {100, 100}, 10, 1, {{"round-bolt", 1}}),
      part("blue", {300, 300}, 10, 1, {{"cube", 1}}),         // far, but the same independent area
      part("green", {121, 100}, 10, 2, {{"cube", 1}}),        // touches the first's box (gap 1)
      part("yellow", {500, 50}, 10, 3, {{"round-bolt", 1}}),  // alone
  };
  const auto groups = close_groups(hs);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(groups[1], (std::vector<int>{3}));
}

// The bolt/cube tie of the blue part is judged with the assembly it would make: as a bolt it
// leaves both bolts without a nut (1 of 3 elements fit), as a cube everything fits (3 of 3).
TEST(ObjectJudgement, ATieNextToABoltAndABarBecomesTheCubeTheyNeed) {
  auto hs = bolt_bar_and_tie();
  ASSERT_EQ(hs[2].type, "round-bolt");
  const auto j = judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[0].type, "round-bolt");
  EXPECT_EQ(hs[1].type, "bar3");
  EXPECT_EQ(hs[2].type, "cube");
  EXPECT_NEAR(hs[2].confidence, 0.45, 1e-9);
  EXPECT_EQ(j.changed, 1);
  ASSERT_EQ(j.groups.size(), 1u);
  EXPECT_EQ(j.groups[0].before, (std::vector<std::string>{"round-bolt", "bar3", "round-bolt"}));
  EXPECT_EQ(j.groups[0].after, (std::vector<std::string>{"round-bolt", "bar3", "cube"}));
  // 2 x 2 x 2 candidates (red: bolt, cube; wood: bar3, bar5; blue: bolt, cube; not the none
  // class).
  EXPECT_EQ(j.groups[0].interpretations, 8);
  EXPECT_NEAR(j.groups[0].chosen - j.groups[0].current, 2.0, 1e-9);  // 3 fit against 1
}

TEST(ObjectJudgement, WithoutTheAssemblageTermTheVotesDecide) {
  auto hs = bolt_bar_and_tie();
  const auto j = judge_interpretations(hs, catalogue(), {0.0});
  EXPECT_EQ(hs[2].type, "round-bolt");  // the tie stays with the first evidence
  EXPECT_EQ(j.changed, 0);
}

TEST(ObjectJudgement, AConfidentVoteOutweighsASmallWeight) {
  auto hs = bolt_bar_and_tie();
  hs[2] = part("blue", {160, 100}, 8, 1, {{"round-bolt", 0.9}, {"cube", 0.1}});
  // As a cube: log 0.1 - log 0.9 = -2.20 of evidence for 2 more fitting elements.
  judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[2].type, "round-bolt");
  judge_interpretations(hs, catalogue(), {1.2});
  EXPECT_EQ(hs[2].type, "cube");
}

TEST(ObjectJudgement, TheSameTieAloneIsUnchanged) {
  std::vector<ObjectHypothesis> hs = {bolt_bar_and_tie()[2]};
  hs.push_back(part("red", {400, 300}, 10, 2, {{"round-bolt", 0.8}, {"cube", 0.2}}));  // far
  const auto j = judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[0].type, "round-bolt");
  EXPECT_EQ(hs[1].type, "round-bolt");
  EXPECT_TRUE(j.groups.empty());
}

TEST(ObjectJudgement, TypesTheCatalogueDoesNotKnowAreLeftAlone) {
  std::vector<ObjectHypothesis> hs = {
      part("red", {100, 100}, 20, 1, {{"2x4", 0.5}, {"1x2", 0.5}}),
      part("blue", {130, 100}, 20, 1, {{"1x1", 0.5}, {"2x2", 0.5}}),
  };
  const auto j = judge_interpretations(hs, catalogue(), {5.0});
  EXPECT_EQ(hs[0].type, "2x4");
  EXPECT_EQ(hs[1].type, "1x1");
  EXPECT_TRUE(j.groups.empty());
  EXPECT_EQ(j.changed, 0);
}

// An alternative the catalogue does not offer in the part's colour does not compete: the rhomb
// nut comes in orange only.
TEST(ObjectJudgement, OnlyTypesTheColourComesInCompete) {
  std::vector<ObjectHypothesis> hs = {
      part("yellow", {100, 100}, 10, 1, {{"round-bolt", 0.9}, {"cube", 0.1}}),
      part("blue", {115, 100}, 6, 1, {{"round-bolt", 0.5}, {"rhomb-nut", 0.5}}),
  };
  judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[1].type, "round-bolt");
  hs[1] = part("orange", {115, 100}, 6, 1, {{"round-bolt", 0.5}, {"rhomb-nut", 0.5}});
  judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[1].type, "rhomb-nut");
}

// p. 38: a bolt contains no other element. The red area holds the yellow cube's centre, so the
// rules made it a bar although, as a bolt, it would fit the cube: the judgement keeps the rule.
TEST(ObjectJudgement, NoInterpretationBreaksTheGeometryRules) {
  std::vector<ObjectHypothesis> hs = {
      part("red", {100, 100}, 30, 1, {{"round-bolt", 0.5}, {"felly", 0.5}}),
      part("yellow", {115, 100}, 6, 1, {{"cube", 0.9}, {"round-bolt", 0.1}}),
  };
  apply_geometry_rules(hs);
  ASSERT_EQ(hs[0].type, "felly");
  const auto j = judge_interpretations(hs, catalogue(), {1.0});
  EXPECT_EQ(hs[0].type, "felly");
  EXPECT_EQ(hs[1].type, "cube");
  // Of 2 x 2, the two with the red bolt over the yellow part break rule 1 (as a bolt next to
  // the felly the yellow part fits, but log 0.1 - log 0.9 + 1 < 0).
  ASSERT_EQ(j.groups.size(), 1u);
  EXPECT_EQ(j.groups[0].interpretations, 2);
}

// With hidden bolts, a bar and a cube fit together (a bolt may stand hidden under the bar), so
// a cube next to a bar is not turned into the bolt the two seem to lack.
TEST(AssemblageFit, HiddenBoltsLetABarAndACubeFit) {
  const auto& c = catalogue();
  const std::vector<const assembly::PartType*> bar_cube = {c.find_type("bar3"),
                                                           c.find_type("cube")};
  EXPECT_EQ(assemblage_fit(bar_cube, false), 0);
  EXPECT_EQ(assemblage_fit(bar_cube, true), 2);
  const std::vector<const assembly::PartType*> bar_bolt = {c.find_type("bar3"),
                                                           c.find_type("round-bolt")};
  EXPECT_EQ(assemblage_fit(bar_bolt, true), 1);  // the bolt still lacks a nut
  const std::vector<const assembly::PartType*> two_bolts = {c.find_type("round-bolt"),
                                                            c.find_type("hexagon-bolt")};
  EXPECT_EQ(assemblage_fit(two_bolts, true), 0);
  std::vector<ObjectHypothesis> hs = {
      part("wood", {130, 100}, 20, 1, {{"bar3", 0.9}, {"bar5", 0.1}}),
      part("green", {160, 100}, 8, 1, {{"cube", 0.6}, {"hexagon-bolt", 0.4}}),
  };
  JudgementOptions o;
  o.weight = 1.0;
  o.hidden_bolts = false;
  judge_interpretations(hs, c, o);
  EXPECT_EQ(hs[1].type, "hexagon-bolt");  // log 0.4 - log 0.6 + 1 > 0
  hs[1] = part("green", {160, 100}, 8, 1, {{"cube", 0.6}, {"hexagon-bolt", 0.4}});
  o.hidden_bolts = true;
  judge_interpretations(hs, c, o);
  EXPECT_EQ(hs[1].type, "cube");
  // The thesis's case is unchanged: next to a bolt and a bar the tie still becomes the cube.
  auto tie = bolt_bar_and_tie();
  judge_interpretations(tie, c, o);
  EXPECT_EQ(tie[2].type, "cube");
}
