// Cross-validation with a choice made by a nested split of the training folds only
// (object_evaluation.hpp, `werkbank objects eval --cross-validate K --texture choose`),
// CI-sized: eight easy rendered scenes, two outer folds.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::eval {
namespace {

std::vector<perception::LabelledImage> easy_scenes(std::uint64_t seed = 31) {
  const char* base = std::getenv("TEST_TMPDIR");
  const auto dir = std::filesystem::path(base ? base : "/tmp") /
                   ("werkbank-eval-object-cross-validation-" + std::to_string(getpid()) + "-" +
                    std::to_string(seed));
  std::filesystem::remove_all(dir);
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = seed;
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

// No leakage: outer fold k chooses on its training images only. Giving the images it is
// scored on wrong labels (each object the label of its neighbour in the image) leaves its
// inner accuracies and its choice exactly as they were; the other outer fold, which trains and
// chooses on those images, sees the damage.
TEST(ObjectCrossValidation, TheScoredFoldTakesNoPartInItsChoice) {
  const auto images = easy_scenes(33);
  ASSERT_EQ(images.size(), 8u);
  const auto fold = fold_of_images(images, 2);
  auto damaged = images;
  for (std::size_t i = 0; i < damaged.size(); ++i) {
    if (fold[i] != 1) continue;
    auto& objects = damaged[i].objects;
    ASSERT_GE(objects.size(), 2u);
    const auto first = objects.front();
    for (std::size_t j = 0; j + 1 < objects.size(); ++j) {
      objects[j].type = objects[j + 1].type;
      objects[j].colour = objects[j + 1].colour;
    }
    objects.back().type = first.type;
    objects.back().colour = first.colour;
  }
  perception::ObjectRecogniserOptions off, on;
  off.forest_trees = on.forest_trees = 10;
  on.texture_features = true;
  const auto clean = cross_validate_objects(images, 2, {off, on});
  const auto with_damage = cross_validate_objects(damaged, 2, {off, on});
  ASSERT_TRUE(clean && with_damage);
  ASSERT_EQ(clean->inner_accuracy.size(), 2u);
  ASSERT_EQ(with_damage->inner_accuracy.size(), 2u);
  // Outer fold 1 is scored on the damaged images and chose on fold 0's: unchanged.
  EXPECT_EQ(with_damage->inner_accuracy[1], clean->inner_accuracy[1]);
  EXPECT_EQ(with_damage->chosen[1], clean->chosen[1]);
  // Outer fold 0 chose on the damaged images: its inner accuracies fell.
  for (std::size_t c = 0; c < 2; ++c)
    EXPECT_LT(with_damage->inner_accuracy[0][c], clean->inner_accuracy[0][c] - 0.2) << c;
}

TEST(ObjectCrossValidation, NoCandidateIsAnError) {
  const auto r = cross_validate_objects({}, 2, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "cross-validation needs at least one set of options");
}

}  // namespace
}  // namespace werkbank::eval
