// Part memory (thesis p. 42-44): N_rec, T_skip, label stabilisation, clusters.
#include "werkbank/reasoning/part_memory.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "werkbank/core/data_files.hpp"

namespace werkbank::reasoning {
namespace {

TableObject part(const std::string& colour, const std::string& type, double x, double y) {
  TableObject o;
  o.colour = colour;
  o.type = type;
  o.position = {x, y};
  return o;
}

TableFrame frame(double t, std::vector<TableObject> objects) { return {t, std::move(objects)}; }

PartMemoryOptions options() {
  PartMemoryOptions o;
  o.n_rec = 3;
  o.t_skip = 0.5;
  o.candidate_timeout = 0.3;
  return o;
}

TEST(PartMemory, ReportsANewPartAfterNrecRecognitions) {
  PartMemory memory(options());
  EXPECT_TRUE(memory.process(frame(0.0, {part("red", "round-bolt", 100, 100)})).empty());
  EXPECT_TRUE(memory.process(frame(0.1, {part("red", "round-bolt", 101, 100)})).empty());
  const auto& changes = memory.process(frame(0.2, {part("red", "round-bolt", 102, 100)}));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, SceneChangeKind::appeared);
  EXPECT_EQ(changes[0].objects[0].object.label(), "red-round-bolt");
  EXPECT_DOUBLE_EQ(changes[0].t, 0.2);
  EXPECT_NE(changes[0].reason.find("N_rec 3"), std::string::npos) << changes[0].reason;
}

TEST(PartMemory, TakesTheDominantLabelOfTheFirstNrecRecognitions) {
  PartMemory memory(options());
  memory.process(frame(0.0, {part("wood", "bar5", 50, 50)}));
  memory.process(frame(0.1, {part("wood", "bar3", 50, 50)}));
  const auto& changes = memory.process(frame(0.2, {part("wood", "bar3", 50, 50)}));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].objects[0].object.label(), "wood-bar3");
  EXPECT_NE(changes[0].reason.find("wood-bar5 x1"), std::string::npos) << changes[0].reason;
}

TEST(PartMemory, ReplacesALaterDifferingLabelWithTheStoredOne) {
  PartMemory memory(options());
  for (double t : {0.0, 0.1, 0.2}) memory.process(frame(t, {part("wood", "bar3", 50, 50)}));
  EXPECT_TRUE(memory.process(frame(0.3, {part("wood", "bar7", 52, 50)})).empty());
  EXPECT_EQ(memory.statistics().replaced_labels, 1);
  ASSERT_EQ(memory.stable_objects().size(), 1u);
  EXPECT_EQ(memory.stable_objects()[0].object.label(), "wood-bar3");
}

TEST(PartMemory, BridgesOcclusionsUpToTskipAndReportsLongerOnes) {
  PartMemory memory(options());
  for (double t : {0.0, 0.1, 0.2}) memory.process(frame(t, {part("red", "cube", 10, 10)}));
  // Missing 0.3 .. 0.6: last seen 0.2, so 0.4 s <= T_skip 0.5 — bridged.
  for (double t : {0.3, 0.4, 0.5, 0.6}) EXPECT_TRUE(memory.process(frame(t, {})).empty());
  EXPECT_TRUE(memory.process(frame(0.7, {part("red", "cube", 10, 10)})).empty());
  EXPECT_EQ(memory.statistics().bridged_gaps, 1);
  // Now missing from 0.8: at 1.2 it is 0.5 s (not more), at 1.3 it is 0.6 s > T_skip.
  for (double t : {0.8, 0.9, 1.0, 1.1, 1.2}) EXPECT_TRUE(memory.process(frame(t, {})).empty());
  const auto& changes = memory.process(frame(1.3, {}));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, SceneChangeKind::disappeared);
  EXPECT_EQ(changes[0].objects[0].object.label(), "red-cube");
  EXPECT_NE(changes[0].reason.find("T_skip 0.5"), std::string::npos) << changes[0].reason;
}

TEST(PartMemory, ForgetsBriefSpuriousDetections) {
  PartMemory memory(options());
  memory.process(frame(0.0, {part("blue", "cube", 300, 300)}));
  memory.process(frame(0.1, {part("blue", "cube", 300, 300)}));
  for (double t : {0.2, 0.3, 0.4, 0.5}) EXPECT_TRUE(memory.process(frame(t, {})).empty());
  EXPECT_EQ(memory.statistics().dropped_candidates, 1);
  EXPECT_TRUE(memory.stable_objects().empty());
}

TEST(PartMemory, ReportsSeveralNewPartsAtOnceAsOneCluster) {
  PartMemory memory(options());
  std::vector<TableObject> placed{part("red", "round-bolt", 200, 200),
                                  part("wood", "bar3", 230, 200), part("yellow", "cube", 260, 200)};
  memory.process(frame(0.0, placed));
  // The cube is occluded in one image: the cluster waits for it instead of splitting.
  memory.process(frame(0.1, {placed[0], placed[1]}));
  memory.process(frame(0.2, placed));
  const auto& changes = memory.process(frame(0.3, placed));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, SceneChangeKind::cluster_appeared);
  ASSERT_EQ(changes[0].objects.size(), 3u);
  EXPECT_EQ(changes[0].objects[2].object.label(), "yellow-cube");
}

TEST(PartMemory, KeepsDistantNewPartsApart) {
  PartMemory memory(options());
  std::vector<TableObject> two{part("red", "round-bolt", 0, 0), part("wood", "bar3", 500, 0)};
  for (double t : {0.0, 0.1}) memory.process(frame(t, two));
  const auto& changes = memory.process(frame(0.2, two));
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].kind, SceneChangeKind::appeared);
  EXPECT_EQ(changes[1].kind, SceneChangeKind::appeared);
}

TEST(PartMemory, UnfilteredReportsEveryFlickerAndFlip) {
  PartMemory memory(PartMemoryOptions::unfiltered());
  EXPECT_EQ(memory.process(frame(0.0, {part("wood", "bar3", 50, 50)})).size(), 1u);
  const auto& flip = memory.process(frame(0.1, {part("wood", "bar5", 50, 50)}));
  ASSERT_EQ(flip.size(), 2u);  // bar3 disappeared, bar5 new
  EXPECT_EQ(flip[0].kind, SceneChangeKind::disappeared);
  EXPECT_EQ(flip[1].kind, SceneChangeKind::appeared);
}

TEST(PartMemoryOptions, LoadsTheBundledFileAndNamesViolations) {
  auto loaded = PartMemoryOptions::load_file(data_file("reasoning/part-memory.json"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->n_rec, 6);
  EXPECT_DOUBLE_EQ(loaded->t_skip, 1.2);
  auto bad = PartMemoryOptions::parse(R"({"n_rec":0})", "x.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "x.json: part_memory.n_rec must be >= 1, got 0");
  auto smoothing = PartMemoryOptions::parse(R"({"position_smoothing":1.5})", "x.json");
  ASSERT_FALSE(smoothing.ok());
  EXPECT_EQ(smoothing.error().message,
            "x.json: part_memory.position_smoothing must be in (0,1], got 1.5");
  EXPECT_FALSE(PartMemoryOptions::parse(R"({"t_skip":"soon"})", "x.json").ok());
  EXPECT_FALSE(PartMemoryOptions::parse("[1,2]", "x.json").ok());
}

// Issue 33: one table line of 200 000 objects took replay 41 s (50 000: 2.7 s), the matching
// and the clustering were pairwise. 200 000 parts 60 mm apart, seen three times and moved a
// little: each becomes one stable part, matched to its own earlier position.
TEST(PartMemory, TwoHundredThousandObjectsInAFrameTakeLinearTime) {
  std::vector<TableObject> objects;
  for (int i = 0; i < 200000; ++i)
    objects.push_back(
        part(i % 2 ? "red" : "blue", "round-bolt", (i % 1000) * 60.0, (i / 1000) * 60.0));
  auto o = options();
  o.position_smoothing = 1;
  PartMemory memory(o);
  const auto start = std::chrono::steady_clock::now();
  std::size_t appeared = 0;
  for (int k = 0; k < 3; ++k) {
    for (auto& o : objects) o.position.x += 5;
    for (const auto& change : memory.process(frame(0.1 * k, objects)))
      appeared += change.objects.size();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);  // under a second in a release build; minutes when quadratic
  EXPECT_EQ(appeared, 200000u);
  const auto stable = memory.stable_objects();
  ASSERT_EQ(stable.size(), 200000u);
  EXPECT_EQ(stable[1234].object.position.x, (1234 % 1000) * 60.0 + 15);
  EXPECT_EQ(stable[1234].object.colour, "blue");
  EXPECT_EQ(memory.statistics().dropped_candidates, 0);
}

// The grid that makes a large frame linear chooses the track the plain loop chooses: the
// nearest of the same colour (and label), of equally near ones the last. Three equally near
// tracks around each part, with and without a fourth nearer one; 3 parts take the plain loop,
// 300 the grid.
TEST(PartMemory, ALargeFrameMatchesTheNearestTrackAsASmallOneDoes) {
  auto o = options();
  o.n_rec = 1;
  o.cluster_radius = 0;
  o.position_smoothing = 1;
  for (const bool nearer : {true, false}) {
    for (const int parts : {3, 300}) {
      PartMemory memory(o);
      std::vector<TableObject> first;
      for (int i = 0; i < parts; ++i) {
        const double x = i * 1000.0;
        first.push_back(part("red", "cube", x - 10, 0));
        first.push_back(part("red", "cube", x + 10, 0));
        first.push_back(part("red", "cube", x, 10));
        if (nearer) first.push_back(part("red", "cube", x, 4));
      }
      memory.process(frame(0, first));
      std::vector<TableObject> second;
      for (int i = 0; i < parts; ++i) second.push_back(part("red", "cube", i * 1000.0, 0));
      memory.process(frame(0.1, second));
      const int per_part = nearer ? 4 : 3;
      const auto stable = memory.stable_objects();
      ASSERT_EQ(stable.size(), static_cast<std::size_t>(per_part * parts));
      for (int i = 0; i < parts; ++i) {
        // The nearest moved to (x, 0); without it, the last of the three equally near ones.
        const int moved = per_part * i + (nearer ? 3 : 2);
        EXPECT_EQ(stable[moved].object.position.y, 0.0) << parts << " parts, " << nearer;
        EXPECT_EQ(stable[per_part * i].object.position.x, i * 1000.0 - 10) << parts;
        if (nearer) {
          EXPECT_EQ(stable[per_part * i + 2].object.position.y, 10.0) << parts;
        }
      }
    }
  }
}

}  // namespace
}  // namespace werkbank::reasoning
