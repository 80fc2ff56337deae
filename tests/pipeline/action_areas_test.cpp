// The Workbench's action stage publishes the unified context areas of its samples (thesis
// p. 117): one `areas` line per hands frame in the recording (areas.jsonl) and the last frame's
// areas in the snapshot, for a task-based object recogniser. The domain is the made-up kitchen
// of tests/data/domains/kitchen/ (right hand only, hand-written trajectory models): the right
// hand reaches the kettle, lifts it, sets it down and withdraws; no left hand is ever seen.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "werkbank/pipeline/workbench.hpp"

using namespace werkbank;
using nlohmann::json;

namespace {

const std::filesystem::path kKitchen =
    std::filesystem::path(WERKBANK_TEST_DATA_DIR) / "domains" / "kitchen";

reasoning::SceneObject object(const char* id, const char* type, double x, double y) {
  reasoning::SceneObject o;
  o.id = id;
  o.type = type;
  o.position = {x, y};
  return o;
}

// The right hand's frames (25 Hz): 12 still at (40, 40), a reach of 15 frames at (3, 2) px per
// frame that ends at the kettle (85, 70), a lift (0, -3), 8 still, a set down (0, 3), a
// withdrawal (-3, -2), 12 still: 92 frames. A small alternating wobble stands in for jitter.
// The kettle is hidden while held (frames 28-80); the mug stays at (150, 30).
struct Kitchen {
  std::vector<pipeline::Packet> hands, objects;
  std::vector<std::array<double, 2>> at;  // the hand per frame
};
Kitchen kitchen() {
  Kitchen k;
  std::array<double, 2> at{40, 40};
  auto go = [&](int n, double vx, double vy) {
    for (int i = 0; i < n; ++i) {
      at = {at[0] + vx, at[1] + vy};
      const double wobble = k.at.size() % 2 ? 0.2 : -0.2;
      k.at.push_back({at[0] + wobble, at[1] - wobble});
    }
  };
  go(12, 0, 0);
  go(15, 3, 2);
  go(15, 0, -3);
  go(8, 0, 0);
  go(15, 0, 3);
  go(15, -3, -2);
  go(12, 0, 0);
  for (size_t f = 0; f < k.at.size(); ++f) {
    const double t = static_cast<double>(f) / 25.0;
    reasoning::Observation o;
    o.t = t;
    o.stream = reasoning::StreamKind::objects;
    o.objects = {object("m1", "mug", 150, 30)};
    if (f < 28 || f > 80) o.objects.push_back(object("k1", "kettle", 85, 71));
    k.objects.push_back(std::move(o));
    k.hands.push_back(
        pipeline::ImageHands{t, {{reasoning::Hand::right, {k.at[f][0], k.at[f][1]}}}});
  }
  return k;
}

}  // namespace

TEST(ActionStageAreas, TheWorkbenchRecordsAndSnapshotsTheUnifiedAreasOfItsSamples) {
  const auto record = std::filesystem::path(testing::TempDir()) / "werkbank_action_areas";
  std::filesystem::remove_all(record);
  pipeline::WorkbenchOptions options;
  options.memory = reasoning::PartMemoryOptions::unfiltered();
  options.actions.domain = (kKitchen / "actions.json").string();
  options.actions.models = kKitchen / "kitchen_hands.json";
  options.record = record;
  auto created = pipeline::Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto bench = std::make_unique<pipeline::Workbench>(std::move(created).value());
  const auto k = kitchen();
  // The objects first: a frame's hands are seen in that frame's scene.
  bench->add_source(
      pipeline::GeneratorSource::of("objects", pipeline::StreamType::observations, k.objects));
  bench->add_source(pipeline::GeneratorSource::of("hands", pipeline::StreamType::hands, k.hands));
  std::vector<reasoning::ActionEvent> events;
  bench->subscribe([&](const pipeline::WorkbenchEvent& e) {
    if (e.kind == pipeline::WorkbenchEvent::Kind::action) events.push_back(e.action);
  });
  ASSERT_TRUE(bench->run());

  // The one-handed domain needs no left hand: take kettle, put kettle down.
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, reasoning::ActionKind::pick);
  EXPECT_EQ(events[0].hand, reasoning::Hand::right);
  EXPECT_EQ(events[0].subject, "kettle");
  EXPECT_EQ(events[1].kind, reasoning::ActionKind::place);

  // One areas line per hands frame, in order.
  std::ifstream in(record / "areas.jsonl");
  ASSERT_TRUE(in) << (record / "areas.jsonl");
  std::vector<json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 92u);
  EXPECT_EQ(lines[0]["stream"], "areas");
  EXPECT_DOUBLE_EQ(lines[26]["t"].get<double>(), 1.04);

  // Every kettle piece is the domain's circle of 40 px around the hand of its frame. Before
  // the hand moves (frame 5) the kettle lies 54.6 px away, outside; at the last frame of the
  // reach (26) it lies inside, and most of the weight expects it.
  auto kettle_area = [&](size_t f) {
    const json& line = lines[f];
    EXPECT_EQ(line["objects"].size(), 1u) << line.dump();
    const json& kettle = line["objects"][0];
    EXPECT_EQ(kettle["type"], "kettle");
    EXPECT_FALSE(kettle["pieces"].empty());
    bool inside = false;
    for (const auto& piece : kettle["pieces"]) {
      EXPECT_NEAR(piece["x"].get<double>(), k.at[f][0], 1e-3);
      EXPECT_NEAR(piece["y"].get<double>(), k.at[f][1], 1e-3);
      EXPECT_EQ(piece["radius"].get<double>(), 40.0);
      inside =
          inside || std::hypot(85 - piece["x"].get<double>(), 71 - piece["y"].get<double>()) < 40.0;
    }
    return std::pair{kettle["weight"].get<double>(), inside};
  };
  EXPECT_FALSE(kettle_area(5).second);
  const auto [weight, inside] = kettle_area(26);
  EXPECT_TRUE(inside);
  EXPECT_GT(weight, 0.5);
  const json& reached = lines[26];
  const json& kettle = reached["objects"][0];
  ASSERT_EQ(reached["classifiers"].size(), 1u);
  EXPECT_EQ(reached["classifiers"][0]["name"], "kitchenware");
  EXPECT_EQ(reached["classifiers"][0]["pieces"], kettle["pieces"]);

  // The snapshot holds the last frame's areas (t = 91 / 25 s): the hand rests after the
  // withdrawal, whose model has no context.
  const auto snapshot = bench->snapshot();
  ASSERT_TRUE(snapshot.areas);
  EXPECT_DOUBLE_EQ(snapshot.areas->t, 91 / 25.0);
  EXPECT_EQ(json::parse(perception::to_json_line(snapshot.areas->t, snapshot.areas->areas)),
            lines.back());
  EXPECT_FALSE(snapshot.areas->areas.contains("kettle", {85, 71}));
}

// Without action recognition there are no areas: nothing recorded, none in the snapshot.
TEST(ActionStageAreas, NoActionRecognitionNoAreas) {
  const auto record = std::filesystem::path(testing::TempDir()) / "werkbank_no_action_areas";
  std::filesystem::remove_all(record);
  pipeline::WorkbenchOptions options;
  options.memory = reasoning::PartMemoryOptions::unfiltered();
  options.record = record;
  auto created = pipeline::Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto bench = std::move(created).value();
  const auto k = kitchen();
  for (const auto& o : k.objects) ASSERT_TRUE(bench.push(o));
  for (const auto& h : k.hands) ASSERT_TRUE(bench.push(h));
  EXPECT_FALSE(bench.snapshot().areas);
  EXPECT_FALSE(std::filesystem::exists(record / "areas.jsonl"));
}
