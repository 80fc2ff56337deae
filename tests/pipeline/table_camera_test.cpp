// The table camera inside the Workbench: rendered table images (sim/table_camera.hpp) enter
// at object recognition (TableObjectStage), and the parts recognised become the scene's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "werkbank/perception/object_recogniser.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::pipeline {
namespace {

namespace fs = std::filesystem;

// The scene's table as sorted notations ("blue-cube", …).
std::vector<std::string> table_notations(const reasoning::SceneState& scene) {
  std::vector<std::string> out;
  for (const auto& item : scene.table) out.push_back(item.notation);
  std::sort(out.begin(), out.end());
  return out;
}

// Hard scene 2 of seed 5: (yellow-hexagon-bolt#3 wood-bar7#2 blue-cube#1), the blue cube
// under the bar partly hidden.
constexpr int kHandScene = 2;

sim::TableScene easy_scene() {
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 21;
  return sim::render_table_scene(o, 0);
}

// One table-camera image pushed by hand: with an unfiltered part memory its recognised parts
// are the table at once, in the renderer's types and colours.
TEST(WorkbenchTableCamera, RecognisedPartsBecomeTheTable) {
  WorkbenchOptions options;
  options.memory = reasoning::PartMemoryOptions::unfiltered();
  auto created = Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto workbench = std::move(created).value();
  auto* bench = &workbench;
  const auto scene = easy_scene();
  std::vector<std::string> truth;
  for (const auto& p : scene.parts) truth.push_back(p.colour + "-" + p.type);
  std::sort(truth.begin(), truth.end());
  // Seed 21's first easy scene: six parts lying alone.
  ASSERT_EQ(truth, (std::vector<std::string>{"orange-rhomb-nut", "purple-ring", "red-felly",
                                             "red-socket", "wood-bar3", "wood-bar7"}));
  ASSERT_TRUE(bench->push(Image{2.0, scene.image, Camera::table}));
  EXPECT_EQ(table_notations(bench->scene()), truth);
  EXPECT_EQ(bench->snapshot().observations, 1);
  EXPECT_TRUE(bench->problems().empty());
}

// A folder of table images as a source (`werkbank run --table DIR`): the part memory's default
// filter takes the parts once they were seen in enough frames, and the recording notes the
// camera of each image.
TEST(WorkbenchTableCamera, AFolderOfTableImagesIsASource) {
  const fs::path dir = fs::path(testing::TempDir()) / "werkbank_pipeline_table_camera";
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  const auto scene = easy_scene();
  for (int i = 0; i < 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", i);
    ASSERT_TRUE(cv::imwrite((dir / "frames" / name).string(), scene.image));
  }
  WorkbenchOptions options;
  options.memory = reasoning::PartMemoryOptions{};
  options.record = dir / "recording";
  auto created = Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto workbench = std::move(created).value();
  auto* bench = &workbench;
  auto source = VideoSource::open((dir / "frames").string(), Camera::table);
  ASSERT_TRUE(source) << source.error().message;
  bench->add_source(std::move(source).value());
  ASSERT_TRUE(bench->run());
  EXPECT_EQ(bench->snapshot().observations, 10);
  EXPECT_EQ(table_notations(bench->scene()),
            (std::vector<std::string>{"orange-rhomb-nut", "purple-ring", "red-felly", "red-socket",
                                      "wood-bar3", "wood-bar7"}));
  std::ifstream images(dir / "recording" / "image.jsonl");
  std::string first;
  std::getline(images, first);
  EXPECT_EQ(first, R"({"t":0.000000,"stream":"image","camera":"table","width":640,"height":480})");
  fs::remove_all(dir);
}

// A model file that is not there stops the run at the first table image, naming the file.
TEST(WorkbenchTableCamera, AMissingModelIsAFailure) {
  WorkbenchOptions options;
  options.table_camera.model = "/nonexistent/model.yml.gz";
  auto created = Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto workbench = std::move(created).value();
  auto* bench = &workbench;
  const auto pushed = bench->push(Image{0.0, easy_scene().image, Camera::table});
  ASSERT_FALSE(pushed);
  EXPECT_NE(pushed.error().message.find("table object recognition: "), std::string::npos)
      << pushed.error().message;
  EXPECT_NE(pushed.error().message.find("/nonexistent/model.yml.gz"), std::string::npos)
      << pushed.error().message;
}

// Types of a stage's table observation, sorted ("blue-cube", …).
std::vector<std::string> observed(const std::vector<reasoning::Observation>& out) {
  std::vector<std::string> types;
  for (const auto& o : out)
    for (const auto& object : o.table.objects) types.push_back(object.colour + "-" + object.type);
  std::sort(types.begin(), types.end());
  return types;
}

// §7.3 in the Workbench's table stage: the hands hold an assembly, an image shows several new
// objects at once, and the held parts enter the voting. A hard scene of seed 5 (the placement
// evaluation's) with a blue round bolt beside the assembly's blue cube.
TEST(TableObjectStageHands, HeldPartsAreExpectedWhenSeveralObjectsAppear) {
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::hard;
  o.seed = 5;
  const auto scene = sim::render_table_scene(o, kHandScene);
  ASSERT_EQ(scene.assemblies.size(), 1u);
  const std::string notation = scene.assemblies.front().notation;
  const auto empty_table = sim::render_table_parts(o, {}).image;
  reasoning::HandStates hands;
  hands[0] = {reasoning::HandKind::complete_assembly, "a1", notation};

  auto with = TableObjectStage::create({}).value();
  with.expect_from_hands(hands);
  EXPECT_TRUE(observed(with.process(Image{0.0, empty_table, Camera::table}, 0.0)).empty());
  const auto held = observed(with.process(Image{0.04, scene.image, Camera::table}, 0.04));
  EXPECT_EQ(with.images_with_hand_expectations(), 1);
  // The same image again shows nothing new: no expectations.
  EXPECT_EQ(observed(with.process(Image{0.08, scene.image, Camera::table}, 0.08)).size(),
            held.size());
  EXPECT_EQ(with.images_with_hand_expectations(), 1);

  auto without = TableObjectStage::create({}).value();
  without.process(Image{0.0, empty_table, Camera::table}, 0.0);
  const auto plain = observed(without.process(Image{0.04, scene.image, Camera::table}, 0.04));
  EXPECT_EQ(without.images_with_hand_expectations(), 0);
  EXPECT_EQ(notation, "(yellow-hexagon-bolt#3 wood-bar7#2 blue-cube#1)");
  // The expected blue cube's vote reaches the blue areas. The model without the part detector
  // turned the scene's fully visible blue round bolt into a cube this way (a wrong turn); with
  // the part detector's bolt votes in that area (p. 37) it stays a bolt. The cube under the
  // bar (17 % visible) is found by neither. The thesis's bolt-to-cube turn (Fig. 7.8) is
  // ObjectExpectations.ThesisExampleTurnsTheBoltVoteIntoCube.
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "blue-round-bolt"), 1);
  EXPECT_EQ(std::count(held.begin(), held.end(), "blue-round-bolt"), 1);
  EXPECT_EQ(std::count(held.begin(), held.end(), "blue-cube"), 1);
  EXPECT_EQ(plain.size(), held.size());
}

}  // namespace
}  // namespace werkbank::pipeline
