// `werkbank sim table` and `werkbank objects detect|eval` as a person runs them.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_werkbank.hpp"

namespace {

using werkbank::testing_support::werkbank;

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("objects-cli-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(ObjectsCli, RenderedScenesDetectedAndEvaluatedEndInTheSummaryLines) {
  const std::string dir = fresh_dir("eval");
  auto sim = werkbank("sim table --out " + dir + " --level easy --count 2 --seed 5");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_NE(sim.out.find("wrote 2 table images (640x480, level easy, seed 5"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/0001.xml"));

  auto detect = werkbank("objects detect " + dir + "/0000.png");
  ASSERT_EQ(detect.exit_code, 0) << detect.err;
  EXPECT_EQ(detect.out.rfind("{", 0), 0u);
  EXPECT_NE(detect.out.find("\"stream\":\"table\""), std::string::npos);
  EXPECT_NE(detect.out.find("\"type\":"), std::string::npos);

  auto ev = werkbank("objects eval --quiet --images " + dir);
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  EXPECT_NE(ev.out.find("baseline: colour classes + connected components"), std::string::npos);
  const auto at = ev.out.find("recogniser:");
  ASSERT_NE(at, std::string::npos);
  const std::string tail = ev.out.substr(at);
  for (const char* line : {"\nprecision: ", "\nrecall: ", "\naccuracy: "})
    EXPECT_NE(tail.find(line), std::string::npos) << line;
}

// The placements evaluation's JSON carries the liaison-graph columns and, asked, the details.
// The first hard placement of seed 5 is a green hexagon bolt lying with a green cube on it:
// the camera sees one green cube at best, so only the right process, standing in for the
// visual structure, gives the right graph.
TEST(ObjectsCli, PlacementsJsonHasTheLiaisonGraphColumns) {
  auto run = werkbank("objects eval --placements 1 --level hard --seed 5 --json --quiet --details");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(R"("with":{"accuracy":0.0,"assemblies_right":0,"found":0,)"
                         R"("fused_or_process_right":1,"fused_right":0,"fusion_failures":0,)"
                         R"("graphs_right":0,"graphs_right_when_parts_right":0,"parts":2,)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find(R"("without":{"accuracy":0.0,"assemblies_right":0,"found":0,)"
                         R"("fused_or_process_right":0,)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("with (parts wrong): visual green-cube [wrong] (region: green-cube); "
                         "fused green-cube [wrong]"),
            std::string::npos)
      << run.out;
}

TEST(ObjectsCli, BadInputIsNamed) {
  auto level = werkbank("sim table --out " + fresh_dir("bad") + " --level brutal");
  EXPECT_EQ(level.exit_code, 2);
  EXPECT_NE(level.err.find("--level must be easy, medium or hard, got 'brutal'"),
            std::string::npos);
  auto model = werkbank("objects eval --images " + fresh_dir("none") + " --model /nonexistent.yml");
  EXPECT_EQ(model.exit_code, 1);
  EXPECT_NE(model.err.find("not a folder of images"), std::string::npos);
  auto expect = werkbank("objects detect x.png --expect '(red-round-bolt'");
  EXPECT_EQ(expect.exit_code, 2);
  EXPECT_NE(expect.err.find("--expect"), std::string::npos);
}

}  // namespace
