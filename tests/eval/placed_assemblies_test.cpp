// Placed assemblies with and without the expectations of §7.3, CI-sized: three placements of
// the hard level (the README's table runs 100 through `werkbank objects eval --placements`).
#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/placed_assemblies.hpp"

namespace werkbank::eval {
namespace {

TEST(PlacedAssemblies, ExpectationsOfTheRightAssemblyNameItsParts) {
  auto model = perception::ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"));
  ASSERT_TRUE(model) << model.error().message;
  PlacedAssemblyOptions o;
  o.placements = 3;
  o.seed = 5;
  const auto run = evaluate_placed_assemblies(*model, o);
  EXPECT_EQ(run.placements, 3);
  EXPECT_EQ(run.scenes, 7);  // four hard scenes had no assembly with a part partly hidden
  EXPECT_EQ(run.without.parts.objects(), 6);
  // Without expectations 5 of the 6 parts are found (one of them by the part detector around
  // focus points) and all 5 named right: two of the three assemblies are right. With the right
  // expectations only 4 are found (the votes change which areas survive, and a focus point in
  // a surviving area votes there instead of becoming an object), all named right; the previous
  // placement's parts mislead one of the five found parts, so one assembly is right. (The thesis's
  // bolt-to-cube turn is ObjectExpectations.ThesisExampleTurnsTheBoltVoteIntoCube and the README's
  // 100 placements.)
  EXPECT_EQ(run.without.parts.matched(), 5);
  EXPECT_DOUBLE_EQ(run.without.parts.accuracy(), 1.0);
  EXPECT_EQ(run.without.assemblies_right, 2);
  EXPECT_EQ(run.with.parts.matched(), 4);
  EXPECT_DOUBLE_EQ(run.with.parts.accuracy(), 1.0);
  EXPECT_EQ(run.with.assemblies_right, 2);
  EXPECT_DOUBLE_EQ(run.misled.parts.accuracy(), 0.8);
  EXPECT_EQ(run.misled.assemblies_right, 1);
  EXPECT_EQ(run.turned_right, 0);
  EXPECT_EQ(run.turned_wrong, 0);
  const auto text = format_placed_assemblies(run);
  EXPECT_NE(text.find("assemblies right with: "), std::string::npos) << text;
}

// A level whose scenes never hold an assembly ends after max_scenes with no placement.
TEST(PlacedAssemblies, TheEasyLevelHasNoPlacements) {
  auto model = perception::ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"));
  ASSERT_TRUE(model) << model.error().message;
  PlacedAssemblyOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.max_scenes = 4;
  const auto run = evaluate_placed_assemblies(*model, o);
  EXPECT_EQ(run.placements, 0);
  EXPECT_EQ(run.scenes, 4);
}

}  // namespace
}  // namespace werkbank::eval
