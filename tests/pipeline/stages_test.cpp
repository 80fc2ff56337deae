// The Workbench's streams, stages and sources one by one: JSON Lines forms, contracts, the
// person camera's tracking on sim/'s rendered regions, a regions stream entering at its
// boundary (generated sessions as a source: tests/scenarios).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::pipeline {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the test temp dir, removed at the end.
class TempDirectory {
 public:
  explicit TempDirectory(const std::string& name)
      : path_(fs::path(testing::TempDir()) / ("werkbank_pipeline_stages_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDirectory() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// One region of the regions stream (perception::TrackerRegion), without pixels or contour.
perception::TrackerRegion region(double cx, double cy, double area, int x, int y, int width,
                                 int height, bool face = false) {
  perception::TrackerRegion r;
  r.cx = cx;
  r.cy = cy;
  r.area = area;
  r.x = x;
  r.y = y;
  r.width = width;
  r.height = height;
  r.is_face = face;
  return r;
}

RegionsFrame regions_at(double t, std::vector<perception::TrackerRegion> regions) {
  RegionsFrame frame;
  frame.t = t;
  frame.regions = std::move(regions);
  return frame;
}

// The position of `hand` in a hands packet, or nullopt when the tracker has not selected it.
std::optional<reasoning::TablePosition> position_of(const ImageHands& hands, reasoning::Hand hand) {
  for (const auto& h : hands.hands)
    if (h.hand == hand) return h.position;
  return std::nullopt;
}

TEST(Streams, RegionsAndHandsAreRecordedInPerceptionsAndReasoningsLines) {
  // One format per stream: the Workbench records the regions line `werkbank skin run --jsonl`
  // writes (perception/regions_io.hpp) and the hands line `werkbank track` writes
  // (reasoning::to_json_line(t, hands)).
  TempDirectory tmp("formats");
  WorkbenchOptions options;
  options.record = tmp.path();
  auto workbench = Workbench::create(options).value();
  const auto frame = regions_at(
      0.04, {region(64.9, 62.1, 240, 56, 54, 17, 17), region(120, 30, 400, 110, 20, 20, 22, true)});
  ASSERT_TRUE(workbench.push(frame).ok());
  const auto regions = lines_of(tmp.path() / "regions.jsonl");
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0],
            R"({"regions":[{"area":240,"bbox":[56,54,17,17],"cx":64.9,"cy":62.1,"face":false},)"
            R"({"area":400,"bbox":[110,20,20,22],"cx":120.0,"cy":30.0,"face":true}],)"
            R"("stream":"regions","t":0.04})");
  EXPECT_EQ(regions[0], perception::to_json_line(frame));
  // One region that is not a face: a track, not yet a hand (two are needed to tell left from
  // right), so the hands line is empty.
  EXPECT_EQ(lines_of(tmp.path() / "hands.jsonl"),
            std::vector<std::string>{R"({"hands":[],"stream":"hands","t":0.04})"});

  // A hands stream is read with reasoning's reader: what its writer wrote comes back.
  const fs::path file = tmp.path() / "hands-in.jsonl";
  {
    std::ofstream out(file);
    out << reasoning::to_json_line(0.04, {{reasoning::Hand::left, {64.9, 62.1}}}) << "\n"
        << R"({"t":0.06,"stream":"text","text":"x"})"
        << "\n"
        << reasoning::to_json_line(
               0.08, {{reasoning::Hand::left, {65, 62}}, {reasoning::Hand::right, {130.5, 70}}})
        << "\n";
  }
  auto source = JsonLinesSource::open(file.string(), StreamType::hands).value();
  std::vector<ImageHands> read;
  while (auto packet = source->next()) read.push_back(std::get<ImageHands>(*packet));
  ASSERT_EQ(read.size(), 2u);
  EXPECT_DOUBLE_EQ(read[0].t, 0.04);
  ASSERT_EQ(read[0].hands.size(), 1u);
  EXPECT_DOUBLE_EQ(position_of(read[0], reasoning::Hand::left)->x, 64.9);
  EXPECT_FALSE(position_of(read[0], reasoning::Hand::right));
  EXPECT_DOUBLE_EQ(position_of(read[1], reasoning::Hand::right)->x, 130.5);
  EXPECT_DOUBLE_EQ(position_of(read[1], reasoning::Hand::right)->y, 70);
  EXPECT_EQ(source->take_problems(),
            std::vector<std::string>{file.string() +
                                     ":2: not a hands line (expected \"stream\":\"hands\") - "
                                     "skipped"});
  EXPECT_EQ(stream_type_from_string("regions"), StreamType::regions);
  EXPECT_EQ(to_string(StreamType::observations), "observations");
  EXPECT_FALSE(stream_type_from_string("pixels").has_value());
}

TEST(Streams, WorkbenchEventLines) {
  WorkbenchEvent stored;
  stored.kind = WorkbenchEvent::Kind::stored;
  stored.t = 9.4;
  stored.stored.scene_id = "a1";
  stored.stored.database_id = 3;
  stored.stored.inserted = true;
  stored.stored.notation = "(red-round-bolt#1 yellow-cube#2)";
  stored.stored.liaison_lines = {"red-round-bolt#1 - yellow-cube#2"};
  stored.stored.canonical_key = "red-round-bolt - yellow-cube";
  EXPECT_EQ(to_json_line(stored),
            R"({"canonical_key":"red-round-bolt - yellow-cube","db_id":3,"event":"stored",)"
            R"("id":"a1","inserted":true,"liaison":["red-round-bolt#1 - yellow-cube#2"],)"
            R"j("notation":"(red-round-bolt#1 yellow-cube#2)","t":9.4})j");
  WorkbenchEvent reply;
  reply.kind = WorkbenchEvent::Kind::reply;
  reply.t = 2;
  reply.text = "hello";
  reply.reply = "hi";
  EXPECT_EQ(to_json_line(reply), R"({"event":"reply","reply":"hi","t":2.0,"text":"hello"})");
}

TEST(Stages, DeclareTheirStreams) {
  TrackingStage tracking;
  EXPECT_EQ(tracking.contract().name, "hand tracking");
  EXPECT_EQ(tracking.contract().input, StreamType::regions);
  EXPECT_EQ(tracking.contract().output, StreamType::hands);
  SymbolicStage symbolic;
  EXPECT_EQ(symbolic.contract().input, StreamType::observations);
  EXPECT_EQ(symbolic.contract().output, StreamType::events);
  auto skin = SkinStage::create({});
  ASSERT_TRUE(skin.ok()) << skin.error().message;
  EXPECT_EQ(skin.value().contract().input, StreamType::image);
  EXPECT_EQ(skin.value().contract().output, StreamType::regions);
}

TEST(Stages, TrackingFindsBothHandsOfARenderedPerson) {
  const auto person = sim::SimPerson::random(3, 1);
  const auto sequence = sim::generate_construction_sequence(person, 1);
  const auto rendered = sim::render_regions(sequence, {}, 3);
  TrackingStage tracking;
  ImageHands last;
  int both = 0;
  for (int f = 0; f < sequence.frames(); ++f) {
    RegionsFrame frame;
    frame.t = f / sequence.frame_rate;
    for (const auto& r : rendered[static_cast<size_t>(f)])
      frame.regions.push_back(region(r.cx, r.cy, static_cast<double>(r.pixels.size()), r.x, r.y,
                                     r.width, r.height, r.is_face && r.sources == 4));
    auto out = tracking.process(frame, frame.t);
    ASSERT_EQ(out.size(), 1u);
    last = out[0];
    both += last.hands.size() == 2 ? 1 : 0;
  }
  EXPECT_GT(both, sequence.frames() / 2);
  // Left first, as perception::hand_observations gives them.
  ASSERT_EQ(last.hands.size(), 2u);
  EXPECT_EQ(last.hands[0].hand, reasoning::Hand::left);
  // Image x grows to the right: the left hand is the one at smaller x when first selected.
  const auto& truth = sequence.left.back();
  EXPECT_NEAR(last.hands[0].position.x, truth[0], 15.0);
  EXPECT_NEAR(last.hands[0].position.y, truth[1], 15.0);
}

TEST(Stages, ActivityRecognitionNeedsTrainedModels) {
  auto created = ActivityStage::create({});
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.error().message.find("construction.json is not trained: train it first"),
            std::string::npos)
      << created.error().message;
  // Without models the person camera's configuration ends at the hands stream: they are
  // recorded, and nothing is a problem (it was "activity recognition is off" once per run
  // until the Workbench built its stages in create(); stage_contract_test.cpp has the
  // configuration that asks for activities and is refused).
  TempDirectory tmp("activity_off");
  WorkbenchOptions options;
  options.record = tmp.path();
  auto workbench = Workbench::create(options).value();
  for (int f = 0; f < 3; ++f)
    ASSERT_TRUE(workbench.push(ImageHands{f * 0.04, {{reasoning::Hand::left, {1, 2}}}}).ok());
  EXPECT_TRUE(workbench.problems().empty());
  EXPECT_EQ(lines_of(tmp.path() / "hands.jsonl").size(), 3u);
}

TEST(Stages, ThePersonCameraChainFromImagesIsRecordedStreamByStream) {
  // Two skin-coloured discs on a dark background: regions, then hands.
  TempDirectory tmp("images");
  WorkbenchOptions options;
  options.record = tmp.path();
  auto workbench = Workbench::create(options).value();
  for (int f = 0; f < 5; ++f) {
    Image image;
    image.t = f * 0.04;
    image.bgr = cv::Mat(144, 192, CV_8UC3, cv::Scalar(40, 40, 40));
    for (int cx : {50 + f, 140 - f})
      for (int y = 60; y < 80; ++y)
        for (int x = cx - 9; x <= cx + 9; ++x) image.bgr.at<cv::Vec3b>(y, x) = {120, 150, 210};
    ASSERT_TRUE(workbench.push(image).ok());
  }
  const auto images = lines_of(tmp.path() / "image.jsonl");
  ASSERT_EQ(images.size(), 5u);
  EXPECT_EQ(images[0], R"({"t":0.000000,"stream":"image","width":192,"height":144})");
  const auto regions = lines_of(tmp.path() / "regions.jsonl");
  ASSERT_EQ(regions.size(), 5u);
  auto last = perception::parse_regions_line(regions.back());
  ASSERT_TRUE(last.ok()) << last.error().message;
  ASSERT_TRUE(last->has_value()) << regions.back();
  EXPECT_DOUBLE_EQ((*last)->t, 0.16);
  EXPECT_EQ((*last)->regions.size(), 2u) << regions.back();
  EXPECT_FALSE((*last)->regions[0].polygon.empty()) << regions.back();  // the tracker splits by it
  const auto hands = lines_of(tmp.path() / "hands.jsonl");
  EXPECT_EQ(hands.size(), 5u);

  // The recorded regions replay from their boundary (tracking) to the same hands.
  TempDirectory again("images_again");
  WorkbenchOptions replay_options;
  replay_options.record = again.path();
  auto replay = Workbench::create(replay_options).value();
  replay.add_source(
      JsonLinesSource::open((tmp.path() / "regions.jsonl").string(), StreamType::regions).value());
  ASSERT_TRUE(replay.run().ok());
  EXPECT_EQ(lines_of(again.path() / "hands.jsonl"), hands);
  EXPECT_EQ(lines_of(again.path() / "regions.jsonl"), regions);
  EXPECT_FALSE(fs::exists(again.path() / "image.jsonl"));
}

TEST(Sources, ARecordedRegionsStreamEntersAtTheTrackingStage) {
  const auto file = testing::TempDir() + "werkbank_pipeline_regions.jsonl";
  {
    std::ofstream out(file);
    out << perception::to_json_line(regions_at(0.0, {region(50, 60, 200, 40, 50, 20, 20)})) << "\n"
        << "{\"t\":0.04,\"regions\":[{\"cx\":\"x\"}]}\n"
        << "{\"t\":0.06,\"stream\":\"hands\",\"hands\":[]}\n"  // another stream: passed over
        << perception::to_json_line(regions_at(0.08, {region(51, 61, 200, 41, 51, 20, 20)}))
        << "\n";
  }
  auto source = JsonLinesSource::open(file, StreamType::regions);
  ASSERT_TRUE(source.ok());
  EXPECT_EQ(source.value()->stream(), StreamType::regions);
  std::vector<double> times;
  while (auto packet = source.value()->next()) {
    EXPECT_EQ(stream_of(*packet), StreamType::regions);
    times.push_back(time_of(*packet));
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.08}));
  EXPECT_EQ(
      source.value()->take_problems(),
      std::vector<std::string>{file + ":2: region 1 has no numeric \"cx\" and \"cy\" - skipped"});
  EXPECT_TRUE(source.value()->take_problems().empty());
  EXPECT_FALSE(JsonLinesSource::open(file, StreamType::image).ok());
}

TEST(Sources, AnImageFolderIsPerceptionsFrameSource) {
  // perception::FrameSource behind the Workbench's source: its order (by name), its 25 Hz
  // times, its messages; an unreadable image is skipped and reported.
  TempDirectory tmp("folder");
  for (int i : {2, 1}) {
    cv::Mat image(12, 16, CV_8UC3, cv::Scalar(10 * i, 20, 30));
    ASSERT_TRUE(cv::imwrite((tmp.path() / ("000" + std::to_string(i) + ".png")).string(), image));
  }
  std::ofstream(tmp.path() / "0003.png") << "not an image";
  auto source = VideoSource::open(tmp.path().string());
  ASSERT_TRUE(source.ok()) << source.error().message;
  EXPECT_EQ(source.value()->name(), tmp.path().string());
  EXPECT_EQ(source.value()->stream(), StreamType::image);
  std::vector<double> times;
  std::vector<int> blue;
  while (auto packet = source.value()->next()) {
    times.push_back(time_of(*packet));
    blue.push_back(std::get<Image>(*packet).bgr.at<cv::Vec3b>(0, 0)[0]);
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.04}));
  EXPECT_EQ(blue, (std::vector<int>{10, 20}));  // 0001.png, then 0002.png
  EXPECT_EQ(source.value()->take_problems(),
            std::vector<std::string>{(tmp.path() / "0003.png").string() +
                                     ": cannot read image - skipped"});
  EXPECT_EQ(VideoSource::open("/nonexistent/clip.avi").error().message,
            "/nonexistent/clip.avi: no such file, folder or camera index");
  EXPECT_EQ(VideoSource::open(tmp.path().string() + "/none").error().message,
            tmp.path().string() + "/none: no such file, folder or camera index");
}

TEST(Sources, SeveralSourcesAreReadInTimeOrder) {
  auto at = [](double t, std::string text) {
    reasoning::Observation o;
    o.t = t;
    o.stream = reasoning::StreamKind::text;
    o.text = std::move(text);
    return Packet(o);
  };
  auto workbench = Workbench::create({}).value();
  workbench.add_source(
      GeneratorSource::of("a", StreamType::observations, {at(0, "a0"), at(2, "a2")}));
  workbench.add_source(
      GeneratorSource::of("b", StreamType::observations, {at(1, "b1"), at(2, "b2")}));
  std::vector<std::string> heard;
  workbench.set_text_responder([&](std::string_view text, const reasoning::SceneState&) {
    heard.emplace_back(text);
    return std::string();
  });
  ASSERT_TRUE(workbench.run().ok());
  EXPECT_EQ(heard, (std::vector<std::string>{"a0", "b1", "a2", "b2"}));
}

}  // namespace
}  // namespace werkbank::pipeline

// The table camera's stage: a rendered table image becomes one `table` observation whose
// parts the part memory can read; an expectation of §7.3 holds for the next image only.
TEST(TableObjectStage, ATableImageBecomesATableObservation) {
  auto created = werkbank::pipeline::TableObjectStage::create({});
  ASSERT_TRUE(created) << created.error().message;
  werkbank::pipeline::TableObjectStage* stage = &created.value();
  EXPECT_EQ(stage->contract().input, werkbank::pipeline::StreamType::image);
  EXPECT_EQ(stage->contract().output, werkbank::pipeline::StreamType::observations);
  werkbank::sim::TableCameraOptions o;
  o.difficulty = werkbank::sim::TableDifficulty::easy;
  o.seed = 21;
  const auto scene = werkbank::sim::render_table_scene(o, 0);
  const auto out = stage->process({1.5, scene.image}, 1.5);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].stream, werkbank::reasoning::StreamKind::table);
  EXPECT_DOUBLE_EQ(out[0].table.t, 1.5);
  ASSERT_EQ(out[0].table.objects.size(), scene.parts.size());
  // Positions are table coordinates: each part's truth position has a recognised part of its
  // type and colour within 20 mm (the truth is the part's own origin, e.g. a bolt's head; the
  // recogniser gives the centroid of what it sees).
  for (const auto& p : scene.parts) {
    bool near = false;
    for (const auto& obj : out[0].table.objects)
      near |= obj.type == p.type && obj.colour == p.colour &&
              std::hypot(obj.position.x - p.table_xy[0], obj.position.y - p.table_xy[1]) < 20;
    EXPECT_TRUE(near) << p.colour << " " << p.type;
  }
  EXPECT_FALSE(stage->expect_assembly("(red-round-bolt"));
  EXPECT_TRUE(stage->expect_assembly("(red-round-bolt#1 blue-cube#2)"));
}
