// The Workbench's stage contract: the stages a configuration yields (stage_list), every one
// built by create() so a stage that cannot start refuses the Workbench with the stage's name,
// packets walking the stages by the streams they read, and timings under the contracts' names.
#include <gtest/gtest.h>

#include <fstream>

#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {
namespace {

std::vector<std::string> names(const std::vector<StageContract>& stages) {
  std::vector<std::string> out;
  for (const auto& s : stages) out.push_back(s.name);
  return out;
}

std::vector<std::string> list_of(const WorkbenchOptions& options) {
  auto list = stage_list(options);
  EXPECT_TRUE(list.ok()) << list.error().message;
  return list ? names(*list) : std::vector<std::string>{};
}

WorkbenchOptions person_camera(StreamType from, StreamType until) {
  WorkbenchOptions o;
  o.stages.person_from = from;
  o.stages.person_until = until;
  o.stages.symbolic = false;
  return o;
}

TEST(StageContract, EachConfigurationYieldsItsStagesInDataFlowOrder) {
  // The default: the person camera until the hands (no gesture models given), the symbolic
  // layer and fusion.
  EXPECT_EQ(list_of({}), (std::vector<std::string>{"skin segmentation", "hand tracking",
                                                   "symbolic layer", "assembly fusion"}));
  WorkbenchOptions with_models;
  with_models.person_camera.gesture_models = "models.json";
  EXPECT_EQ(list_of(with_models),
            (std::vector<std::string>{"skin segmentation", "hand tracking", "activity recognition",
                                      "symbolic layer", "assembly fusion"}));
  // `werkbank skin run`, `track`, `gestures recognise`.
  EXPECT_EQ(list_of(person_camera(StreamType::image, StreamType::regions)),
            std::vector<std::string>{"skin segmentation"});
  EXPECT_EQ(list_of(person_camera(StreamType::regions, StreamType::hands)),
            std::vector<std::string>{"hand tracking"});
  EXPECT_EQ(list_of(person_camera(StreamType::hands, StreamType::observations)),
            std::vector<std::string>{"activity recognition"});
  // Only the table camera: no person-camera stage.
  WorkbenchOptions table;
  table.stages.person_from.reset();
  table.stages.table_camera = true;
  EXPECT_EQ(list_of(table), (std::vector<std::string>{"table object recognition", "symbolic layer",
                                                      "assembly fusion"}));
  // Action recognition reads the hands beside activity recognition.
  WorkbenchOptions actions = person_camera(StreamType::hands, StreamType::hands);
  actions.stages.person_from.reset();
  actions.actions.models = "hands.json";
  EXPECT_EQ(list_of(actions), std::vector<std::string>{"action recognition with object context"});
}

TEST(StageContract, TheListedContractsAreTheStagesOwn) {
  auto list = stage_list(person_camera(StreamType::image, StreamType::hands)).value();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0], SkinStage::create({}).value().contract());
  EXPECT_EQ(list[1], TrackingStage().contract());
  EXPECT_EQ(list[0].output, list[1].input);  // the walk: regions from one to the other
}

TEST(StageContract, AConfigurationThatDoesNotHoldTogetherIsRefused) {
  auto backwards = stage_list(person_camera(StreamType::hands, StreamType::regions));
  ASSERT_FALSE(backwards.ok());
  EXPECT_EQ(backwards.error().message,
            "stages.person_until must be a stream after hands (regions, hands or observations), "
            "got regions");
  auto from_events = stage_list(person_camera(StreamType::events, StreamType::events));
  ASSERT_FALSE(from_events.ok());
  EXPECT_EQ(from_events.error().message,
            "stages.person_from must be image, regions or hands, got events");
}

// The gesture models of an activity stage: missing, not a model file, not trained. Each
// refuses the Workbench in create(), with the stage's name first and the file named, before
// any packet (they once switched activity recognition off for the run, at the first hands).
TEST(StageContract, AnActivityStageThatCannotStartRefusesTheWorkbench) {
  const std::string broken = testing::TempDir() + "werkbank_stage_contract_broken.json";
  std::ofstream(broken) << "{ not a model set\n";
  for (const std::string& models : {std::string("/nonexistent/models.json"), broken}) {
    auto options = person_camera(StreamType::hands, StreamType::observations);
    options.person_camera.gesture_models = models;
    auto created = Workbench::create(options);
    ASSERT_FALSE(created.ok()) << models;
    EXPECT_EQ(created.error().message.rfind("activity recognition: ", 0), 0u)
        << created.error().message;
    EXPECT_NE(created.error().message.find(models), std::string::npos) << created.error().message;
  }
  // The domain's own models file, untrained as bundled, when activities are asked for.
  auto untrained = Workbench::create(person_camera(StreamType::hands, StreamType::observations));
  ASSERT_FALSE(untrained.ok());
  EXPECT_EQ(untrained.error().message.rfind("activity recognition: ", 0), 0u);
  EXPECT_NE(untrained.error().message.find("is not trained: train it first"), std::string::npos)
      << untrained.error().message;
  // A skin model that is not there refuses the Workbench the same way.
  WorkbenchOptions skin;
  skin.person_camera.skin_model = "/nonexistent/skin.json";
  auto no_skin = Workbench::create(skin);
  ASSERT_FALSE(no_skin.ok());
  EXPECT_EQ(no_skin.error().message,
            "skin segmentation: cannot open skin model /nonexistent/skin.json");
}

TEST(StageContract, AStreamNoStageReadsIsAnErrorNamingIt) {
  WorkbenchOptions table;
  table.stages.person_from.reset();
  table.stages.table_camera = true;
  auto workbench = Workbench::create(table).value();
  EXPECT_EQ(
      names(workbench.stages()),
      (std::vector<std::string>{"table object recognition", "symbolic layer", "assembly fusion"}));
  Image person;
  person.bgr = cv::Mat(144, 192, CV_8UC3, cv::Scalar(40, 40, 40));
  const auto pushed = workbench.push(person);
  ASSERT_FALSE(pushed.ok());
  EXPECT_EQ(pushed.error().message,
            "no stage of this Workbench reads person-camera images (its stages: table object "
            "recognition, symbolic layer, assembly fusion)");
  const auto regions = workbench.push(RegionsFrame{});
  ASSERT_FALSE(regions.ok());
  EXPECT_NE(regions.error().message.find("reads the regions stream"), std::string::npos);
}

// `werkbank track`'s configuration: regions in, the hands stream out through the tap, nothing
// published, and the tracker's time under its contract's name.
TEST(StageContract, AConfigurationEndsAtItsLastStreamAndTimesByContract) {
  auto workbench = Workbench::create(person_camera(StreamType::regions, StreamType::hands)).value();
  std::vector<StreamType> tapped;
  workbench.tap_streams([&](const Packet& p) { tapped.push_back(stream_of(p)); });
  int events = 0;
  workbench.subscribe([&](const WorkbenchEvent&) { ++events; });
  RegionsFrame frame;
  frame.t = 0.04;
  ASSERT_TRUE(workbench.push(frame).ok());
  EXPECT_EQ(tapped, (std::vector<StreamType>{StreamType::regions, StreamType::hands}));
  EXPECT_EQ(events, 0);
  ASSERT_EQ(workbench.stage_timings().size(), 1u);
  EXPECT_EQ(workbench.stage_timings()[0].stage, TrackingStage::declared().name);
  EXPECT_EQ(workbench.stage_timings()[0].calls, 1);
  // No observation reaches a symbolic layer that is not in the configuration.
  EXPECT_EQ(workbench.snapshot().observations, 0);
}

}  // namespace
}  // namespace werkbank::pipeline

namespace werkbank::pipeline {
namespace {

Image dark_frame(double t, const std::string& name) {
  Image image;
  image.t = t;
  image.name = name;
  image.bgr = cv::Mat(144, 192, CV_8UC3, cv::Scalar(40, 40, 40));
  return image;
}

// `werkbank skin run`'s configuration: the person camera until the regions, started the way
// --init says. A word that is no initialisation stops the run at the first image, naming it;
// waving hands give no regions frame until their frames are in.
TEST(StageContract, SkinRunStartsTheSegmenterAsInitSays) {
  auto options = person_camera(StreamType::image, StreamType::regions);
  options.person_camera.skin_init = "sideways";
  auto bogus = Workbench::create(options).value();
  const auto pushed = bogus.push(dark_frame(0, "0001"));
  ASSERT_FALSE(pushed.ok());
  EXPECT_EQ(pushed.error().message,
            "0001: --init must be face, patch:X,Y,W,H, wave or global, got 'sideways'");

  options.person_camera.skin_init = "wave";
  options.person_camera.skin_wave_frames = 3;
  options.person_camera.skin_frame_names = true;
  auto wave = Workbench::create(options).value();
  std::vector<std::string> frames;
  wave.tap_streams([&](const Packet& p) {
    if (const auto* r = std::get_if<RegionsFrame>(&p)) frames.push_back(r->frame);
  });
  // Dark frames do not move: the wave finds no skin and says so at its last frame.
  ASSERT_TRUE(wave.push(dark_frame(0, "0001")).ok());
  ASSERT_TRUE(wave.push(dark_frame(0.04, "0002")).ok());
  EXPECT_TRUE(frames.empty());
  EXPECT_FALSE(wave.push(dark_frame(0.08, "0003")).ok());
}

}  // namespace
}  // namespace werkbank::pipeline
