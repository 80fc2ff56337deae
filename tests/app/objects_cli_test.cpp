// `werkbank sim table` and `werkbank objects detect|eval` as a person runs them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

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
  // The boxes as a drawing of the image's size without its pixels.
  ASSERT_EQ(werkbank("objects detect " + dir + "/0000.png --svg " + dir + "/svg").exit_code, 0);
  std::ifstream svg(dir + "/svg/0000.svg");
  const std::string drawing((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_EQ(
      drawing.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"480\"", 0),
      0u)
      << drawing;
  EXPECT_NE(drawing.find("fill=\"none\" stroke="), std::string::npos) << drawing;
  EXPECT_EQ(drawing.find("<image"), std::string::npos);

  auto ev = werkbank("objects eval --quiet --images " + dir);
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  EXPECT_NE(ev.out.find("baseline: colour classes + connected components"), std::string::npos);
  const auto at = ev.out.find("recogniser:");
  ASSERT_NE(at, std::string::npos);
  const std::string tail = ev.out.substr(at);
  for (const char* line : {"\nprecision: ", "\nrecall: ", "\naccuracy: "})
    EXPECT_NE(tail.find(line), std::string::npos) << line;
  // The judgement of competing interpretations (p. 38) is on by default, and the report says
  // which one ran.
  EXPECT_NE(ev.out.find(", judgement on, weight 0.5, hidden bolts\n"), std::string::npos) << ev.out;
  auto off = werkbank("objects eval --quiet --json --judgement off --images " + dir);
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_NE(off.out.find("\"judgement\":{\"hidden_bolts\":true,\"on\":false,\"weight\":0.5}"),
            std::string::npos)
      << off.out;
  auto bad = werkbank("objects detect " + dir + "/0000.png --judgement maybe");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--judgement"), std::string::npos) << bad.err;
}

// The choice of feature sets by a nested split of each fold's training images, as a machine
// reads it: one entry per outer fold naming the chosen set and every candidate's inner accuracy.
TEST(ObjectsCli, CrossValidationChoosesTheFeaturesPerFoldInJson) {
  const std::string dir = fresh_dir("choose");
  ASSERT_EQ(werkbank("sim table --out " + dir + " --level easy --count 6 --seed 8").exit_code, 0);
  auto ev = werkbank("objects eval --quiet --json --images " + dir +
                     " --cross-validate 2 --appearance choose");
  ASSERT_EQ(ev.exit_code, 0) << ev.err;
  EXPECT_EQ(ev.out.rfind("{\"baseline\"", 0), 0u) << ev.out;
  const auto folds = ev.out.find("\"features_per_fold\":[{\"chosen\":\"");
  ASSERT_NE(folds, std::string::npos) << ev.out;
  const std::string rest = ev.out.substr(folds);
  EXPECT_NE(rest.find("\"inner_accuracy\":{\"appearance\":"), std::string::npos) << rest;
  EXPECT_NE(rest.find("\"shape\":"), std::string::npos) << rest;
  EXPECT_NE(rest.find("},{\"chosen\":"), std::string::npos) << rest;  // the second fold
  auto bad = werkbank("objects eval --images " + dir + " --cross-validate 2 --appearance maybe");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--appearance"), std::string::npos) << bad.err;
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
