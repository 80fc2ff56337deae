// Cross-validation with a choice made by a nested split of the training folds only
// (object_evaluation.hpp, `werkbank objects eval --cross-validate K --texture choose`),
// CI-sized: eight easy rendered scenes, two outer folds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::eval {
namespace {

std::vector<perception::LabelledImage> easy_scenes() {
  const char* base = std::getenv("TEST_TMPDIR");
  const auto dir =
      std::filesystem::path(base ? base : "/tmp") / "werkbank-eval-object-cross-validation";
  std::filesystem::remove_all(dir);
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 31;
  EXPECT_TRUE(sim::write_table_scenes(o, 0, 8, dir));
  auto set = perception::read_labelled_images(dir, dir);
  EXPECT_TRUE(set) << set.error().message;
  return set ? *set : std::vector<perception::LabelledImage>{};
}

TEST(ObjectCrossValidation, EachOuterFoldChoosesOnItsOwnTrainingImages) {
  const auto images = easy_scenes();
  ASSERT_EQ(images.size(), 8u);
  perception::ObjectRecogniserOptions off, on;
  off.forest_trees = on.forest_trees = 10;
  on.texture_features = true;
  const auto one = cross_validate_objects(images, 2, {off});
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_EQ(one->images, 8);
  EXPECT_TRUE(one->chosen.empty());
  const auto nested = cross_validate_objects(images, 2, {off, on});
  ASSERT_TRUE(nested) << nested.error().message;
  EXPECT_EQ(nested->images, 8);
  ASSERT_EQ(nested->chosen.size(), 2u);
  ASSERT_EQ(nested->inner_accuracy.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(nested->inner_accuracy[k].size(), 2u);
    // The candidate chosen is the more accurate on the inner split (a tie to the first).
    const auto& a = nested->inner_accuracy[k];
    EXPECT_EQ(nested->chosen[k], a[1] > a[0] ? 1 : 0);
  }
  EXPECT_EQ(nested->recogniser.objects(), one->recogniser.objects());
}

TEST(ObjectCrossValidation, NoCandidateIsAnError) {
  const auto r = cross_validate_objects({}, 2, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "cross-validation needs at least one set of options");
}

}  // namespace
}  // namespace werkbank::eval
