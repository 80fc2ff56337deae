// Part memory (thesis p. 42-44): N_rec, T_skip, label stabilisation, clusters.
#include "werkbank/reasoning/part_memory.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace werkbank::reasoning
