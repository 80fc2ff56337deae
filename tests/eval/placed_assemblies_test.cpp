// Placed assemblies with and without the expectations of §7.3, CI-sized: three placements of
// the hard level (docs/results.md's table runs 100 through `werkbank objects eval --placements`).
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
  o.details = true;
  const auto run = evaluate_placed_assemblies(*model, o);
  EXPECT_EQ(run.placements, 3);
  EXPECT_EQ(run.scenes, 7);  // four hard scenes had no assembly with a part partly hidden
  EXPECT_EQ(run.without.parts.objects(), 6);
  // Without expectations 4 of the 6 parts are found and all 4 named right (the model with the
  // head's dark mark tells the bolts apart): two of the three assemblies are right. The right
  // expectations change nothing here; the previous placement's parts mislead one of the four
  // found parts, so one assembly is right. (The thesis's bolt-to-cube turn is the stage test
  // TableObjectStageHands.* and docs/results.md's 100 placements.)
  EXPECT_EQ(run.without.parts.matched(), 4);
  EXPECT_DOUBLE_EQ(run.without.parts.accuracy(), 1.0);
  EXPECT_EQ(run.without.assemblies_right, 2);
  EXPECT_EQ(run.with.parts.matched(), 4);
  EXPECT_DOUBLE_EQ(run.with.parts.accuracy(), 1.0);
  EXPECT_EQ(run.with.assemblies_right, 2);
  EXPECT_DOUBLE_EQ(run.misled.parts.accuracy(), 0.75);
  EXPECT_EQ(run.misled.assemblies_right, 1);
  EXPECT_EQ(run.turned_right, 0);
  EXPECT_EQ(run.turned_wrong, 0);
  // The liaison graph (2.5D mapping, syntactic recognition, fusion): right exactly where every
  // part is right — a lying bolt with a cube on it twice. Fusion adds nothing (these
  // assemblies have no small part to insert); where the camera saw no assembly (scene 1: a
  // green cube on a green bolt, seen as one cube), the right process stands for it.
  EXPECT_EQ(run.without.graphs_right, 2);
  EXPECT_EQ(run.without.fused_right, 2);
  EXPECT_EQ(run.with.graphs_right, 2);
  EXPECT_EQ(run.with.fused_right, 2);
  EXPECT_EQ(run.with.fused_or_process_right, 3);
  EXPECT_EQ(run.with.graphs_right_when_parts_right, 2);
  EXPECT_EQ(run.misled.graphs_right, 1);
  EXPECT_EQ(run.misled.fused_right, 1);
  EXPECT_EQ(run.misled.fused_or_process_right, 1);
  EXPECT_EQ(run.with.fusion_failures + run.misled.fusion_failures, 0);
  ASSERT_EQ(run.details.size(), 9u);
  EXPECT_EQ(run.details[3],
            "scene 3 (yellow-hexagon-bolt#1 red-cube#2) without (parts right): visual "
            "yellow-hexagon-bolt - red-cube [right]");
  // The previous placement's process cannot make the misnamed bolt right.
  EXPECT_EQ(run.details[8],
            "scene 6 (yellow-round-bolt#1 red-cube#2) wrong (parts wrong): visual "
            "yellow-hexagon-bolt - red-cube [wrong] (region: red-cube, yellow-hexagon-bolt; "
            "object 1 (hexagon-bolt) lies: elongation 1.52593); fused yellow-hexagon-bolt - "
            "red-cube [wrong]");
  const auto text = format_placed_assemblies(run);
  EXPECT_NE(text.find("assemblies right with: "), std::string::npos) << text;
  EXPECT_NE(text.find("fused graphs right with: 0.667"), std::string::npos) << text;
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
