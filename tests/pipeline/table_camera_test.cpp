// The table camera inside the Workbench: rendered table images (sim/table_camera.hpp) enter
// at object recognition (TableObjectStage), and the parts recognised become the scene's table.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "werkbank/perception/objects/object_recogniser.hpp"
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
  options.stages.table_camera = true;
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
  options.stages.table_camera = true;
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

// A model file that is not there stops the run before it starts: create() fails naming the
// stage and the file (it failed at the first table image while stages were built lazily).
TEST(WorkbenchTableCamera, AMissingModelIsAFailure) {
  WorkbenchOptions options;
  options.stages.table_camera = true;
  options.table_camera.model = "/nonexistent/model.yml.gz";
  auto created = Workbench::create(options);
  ASSERT_FALSE(created);
  EXPECT_EQ(created.error().message.rfind("table object recognition: ", 0), 0u)
      << created.error().message;
  EXPECT_NE(created.error().message.find("/nonexistent/model.yml.gz"), std::string::npos)
      << created.error().message;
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
// evaluation's): the assembly's blue cube is 17 % visible and found by neither; a loose blue
// round bolt lies against an orange rhomb nut, a loose bar3 and a loose bar7 beside the assembly's
// bar7.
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

  // Parts only: the votes are compared part by part (with the 2.5D mapping the assembly's bolt
  // and bar7 are one table object, VisualFusion.*).
  TableCameraOptions parts_only;
  parts_only.assemblies = false;
  auto with = TableObjectStage::create(parts_only).value();
  with.expect_from_hands(hands);
  EXPECT_TRUE(observed(with.process(Image{0.0, empty_table, Camera::table}, 0.0)).empty());
  const auto held = observed(with.process(Image{0.04, scene.image, Camera::table}, 0.04));
  EXPECT_EQ(with.images_with_hand_expectations(), 1);
  // The same image again shows nothing new: no expectations.
  EXPECT_EQ(observed(with.process(Image{0.08, scene.image, Camera::table}, 0.08)).size(),
            held.size());
  EXPECT_EQ(with.images_with_hand_expectations(), 1);

  auto without = TableObjectStage::create(parts_only).value();
  without.process(Image{0.0, empty_table, Camera::table}, 0.0);
  const auto plain = observed(without.process(Image{0.04, scene.image, Camera::table}, 0.04));
  EXPECT_EQ(without.images_with_hand_expectations(), 0);
  EXPECT_EQ(notation, "(yellow-hexagon-bolt#3 wood-bar7#2 blue-cube#1)");
  // The expected parts enter the voting of every part of their colours: with the hands the
  // loose bar3 is voted a bar7 (the held bar7), and the loose blue bolt a cube (the held blue
  // cube, half its votes). The judgement of p. 38 turns the bolt back (a bolt fits the rhomb
  // nut it lies against, a cube does not); without the judgement it stayed a cube.
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "wood-bar7"), 2);  // the assembly's, a loose one
  EXPECT_EQ(std::count(held.begin(), held.end(), "wood-bar7"), 3);
  EXPECT_EQ(std::count(held.begin(), held.end(), "wood-bar3"), 0);
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "blue-round-bolt"), 1);
  EXPECT_EQ(std::count(held.begin(), held.end(), "blue-round-bolt"), 1);
  EXPECT_EQ(std::count(held.begin(), held.end(), "blue-cube"), 1);
  EXPECT_EQ(plain.size(), held.size());
}

// Task-based recognition (§6.7). Two easy images of the same table: from the first to the
// second the blue cube near the person became an orange rhomb nut (inside the area) and the red
// bolt far left was taken away (outside it).
struct TwoTables {
  cv::Mat before, after;
};
TwoTables two_tables() {
  sim::TableCameraOptions o;
  o.difficulty = sim::TableDifficulty::easy;
  o.seed = 3;
  const sim::TablePartPlacement bolt{"round-bolt", "red", {-150, 250}, 0.3};
  const sim::TablePartPlacement bar{"bar3", "wood", {150, 250}, 1.2};
  const sim::TablePartPlacement cube{"cube", "blue", {0, 100}, 0.0};
  const sim::TablePartPlacement nut{"rhomb-nut", "orange", {0, 100}, 0.5};
  return {sim::render_table_parts(o, {bolt, bar, cube}).image,
          sim::render_table_parts(o, {bar, nut}).image};
}

// One unified area: a full circle of radius 10 person-camera pixels around (96, 89.3), which
// the default person_to_table puts at table (0, 100) mm, the changed part.
std::optional<UnifiedAreasFrame> area_at_the_change(double t) {
  perception::AreaPiece piece;
  piece.centre = {96, 70 + 100 * 74 / 384.0};
  piece.radius = 10;
  piece.weight = 0.8;
  perception::UnifiedArea area;
  area.name = "baufix";
  area.pieces = {piece};
  area.weight = 0.8;
  UnifiedAreasFrame frame;
  frame.t = t;
  frame.areas.classifiers = {area};
  return frame;
}

TEST(TableObjectStageTaskBased, AnAreaOverTheChangeIsRecognisedTheRestIsKept) {
  const auto tables = two_tables();
  TableCameraOptions o;
  o.recognition = TableRecognition::task_based;
  // The area's box in table-image pixels: the piece's box (320 ± 33 px, 355 ± 65 px) and the
  // 40 px margin.
  const auto boxes = TableObjectStage::boxes_of(area_at_the_change(0)->areas, o, 640, 480);
  EXPECT_EQ(boxes, (std::vector<std::array<int, 4>>{{246, 250, 148, 210}}));

  auto stage = TableObjectStage::create(o).value();
  // The first image is recognised whole, whatever the areas.
  stage.look_in(area_at_the_change(0.0));
  const std::vector<std::string> first{"blue-cube", "red-round-bolt", "wood-bar3"};
  EXPECT_EQ(observed(stage.process(Image{0.0, tables.before, Camera::table}, 0.0)), first);
  stage.look_in(area_at_the_change(0.04));
  // Inside the area the nut replaces the cube; outside it the bolt is kept from the previous
  // frame (no action expected a change there) although it is gone.
  EXPECT_EQ(observed(stage.process(Image{0.04, tables.after, Camera::table}, 0.04)),
            (std::vector<std::string>{"orange-rhomb-nut", "red-round-bolt", "wood-bar3"}));
  // Areas without pieces (no action expects an object): nothing is looked at, all is kept.
  stage.look_in(UnifiedAreasFrame{0.08, {}});
  EXPECT_EQ(observed(stage.process(Image{0.08, tables.after, Camera::table}, 0.08)),
            (std::vector<std::string>{"orange-rhomb-nut", "red-round-bolt", "wood-bar3"}));
  EXPECT_EQ(stage.looked().images, 3);
  EXPECT_EQ(stage.looked().whole_images, 1);
  EXPECT_NEAR(stage.looked().pixel_share, 1 + 148.0 * 210 / (640 * 480), 1e-9);
  // Without areas the whole image again: the bolt is gone.
  stage.look_in(std::nullopt);
  EXPECT_EQ(observed(stage.process(Image{0.12, tables.after, Camera::table}, 0.12)),
            (std::vector<std::string>{"orange-rhomb-nut", "wood-bar3"}));
  EXPECT_EQ(stage.looked().whole_images, 2);
}

// Without areas a task-based stage is the whole-image stage, image by image; and with areas
// it still looks at the whole image every whole_image_every images.
TEST(TableObjectStageTaskBased, WithoutAreasItIsTheWholeImageStage) {
  const auto tables = two_tables();
  TableCameraOptions task;
  task.recognition = TableRecognition::task_based;
  task.whole_image_every = 2;
  auto whole = TableObjectStage::create({}).value();
  auto task_based = TableObjectStage::create(task).value();
  for (int i = 0; i < 3; ++i) {
    const double t = i * 0.04;
    const auto& image = i == 0 ? tables.before : tables.after;
    const auto a = whole.process(Image{t, image, Camera::table}, t);
    task_based.look_in(std::nullopt);
    const auto b = task_based.process(Image{t, image, Camera::table}, t);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(reasoning::to_json_line(a[0]), reasoning::to_json_line(b[0])) << "image " << i;
  }
  EXPECT_EQ(task_based.looked().whole_images, 3);
  // Image 4 with an area is task-based (the bolt is gone already), image 5 whole again.
  task_based.look_in(area_at_the_change(0.12));
  task_based.process(Image{0.12, tables.before, Camera::table}, 0.12);
  EXPECT_EQ(task_based.looked().whole_images, 3);
  task_based.look_in(area_at_the_change(0.16));
  EXPECT_EQ(observed(task_based.process(Image{0.16, tables.before, Camera::table}, 0.16)),
            (std::vector<std::string>{"blue-cube", "red-round-bolt", "wood-bar3"}));
  EXPECT_EQ(task_based.looked().whole_images, 4);
}

TEST(TableObjectStageTaskBased, BadOptionsAreRefusedByName) {
  TableCameraOptions o;
  o.whole_image_every = -1;
  const auto created = TableObjectStage::create(o);
  ASSERT_FALSE(created);
  EXPECT_EQ(created.error().message, "table_camera.whole_image_every must be >= 0, got -1");
  EXPECT_EQ(table_recognition_from_string("task-based"), TableRecognition::task_based);
  EXPECT_EQ(table_recognition_from_string("whole"), TableRecognition::whole);
  EXPECT_FALSE(table_recognition_from_string("tasks"));
}

// Change-based recognition: the same two tables with sensor noise on every image. Noise alone is
// no change, so nothing is recognised and the objects are kept; from `before` to `after` the
// cube became a nut and the bolt was taken: the whole image is recognised again, and both
// changes are seen (unlike task-based, which kept the bolt).
TEST(TableObjectStageChanged, OnlyAChangedImageIsRecognisedAndNoiseIsNoChange) {
  const auto tables = two_tables();
  auto noisy = [](const cv::Mat& image, int seed) {
    cv::Mat noise(image.size(), CV_16SC3), out;
    cv::theRNG().state = static_cast<std::uint64_t>(seed);
    cv::randn(noise, 0, 4);
    image.convertTo(out, CV_16SC3);
    out += noise;
    out.convertTo(out, CV_8UC3);
    return out;
  };
  TableCameraOptions o;
  o.recognition = TableRecognition::changed;
  auto stage = TableObjectStage::create(o).value();
  const std::vector<std::string> first{"blue-cube", "red-round-bolt", "wood-bar3"};
  EXPECT_EQ(observed(stage.process(Image{0.0, noisy(tables.before, 1), Camera::table}, 0.0)),
            first);
  EXPECT_EQ(observed(stage.process(Image{0.04, noisy(tables.before, 2), Camera::table}, 0.04)),
            first);
  EXPECT_EQ(stage.looked().whole_images, 1);
  EXPECT_EQ(observed(stage.process(Image{0.08, noisy(tables.after, 3), Camera::table}, 0.08)),
            (std::vector<std::string>{"orange-rhomb-nut", "wood-bar3"}));
  EXPECT_EQ(stage.looked().whole_images, 2);
  // The reference is the recognised image now: the same table again is no change.
  EXPECT_EQ(observed(stage.process(Image{0.12, noisy(tables.after, 4), Camera::table}, 0.12)),
            (std::vector<std::string>{"orange-rhomb-nut", "wood-bar3"}));
  EXPECT_EQ(stage.looked().images, 4);
  EXPECT_EQ(stage.looked().whole_images, 2);
  EXPECT_DOUBLE_EQ(stage.looked().pixel_share, 2.0);
  EXPECT_EQ(table_recognition_from_string("changed"), TableRecognition::changed);
  o.change_threshold = 0;
  ASSERT_FALSE(TableObjectStage::create(o));
  EXPECT_EQ(TableObjectStage::create(o).error().message,
            "table_camera.change_threshold must be in [1, 255], got 0");
}

}  // namespace
}  // namespace werkbank::pipeline
