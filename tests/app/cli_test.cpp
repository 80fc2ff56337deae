// The werkbank command line: help, version, unknown subcommands and flags, the demo.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_werkbank.hpp"

namespace {

using werkbank::testing_support::CommandRun;
using werkbank::testing_support::listed_subcommands;
using werkbank::testing_support::werkbank;

TEST(Cli, HelpListsSubcommands) {
  const CommandRun r = werkbank("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("demo"), std::string::npos);
  EXPECT_NE(r.out.find("catalogue"), std::string::npos);
}

TEST(Cli, VersionPrintsTheVersion) {
  const CommandRun r = werkbank("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("werkbank 0.", 0), 0u) << r.out;
}

TEST(Cli, UnknownSubcommandIsNamedAndExitsWith2) {
  const CommandRun r = werkbank("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST(Cli, UnknownFlagIsNamedAndExitsWith2) {
  const CommandRun r = werkbank("catalogue --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

TEST(Cli, EverySubcommandHasHelp) {
  // Walks the whole command tree from `werkbank --help`, groups included.
  std::vector<std::string> todo = {""};
  int checked = 0;
  while (!todo.empty()) {
    const std::string path = todo.back();
    todo.pop_back();
    const CommandRun r = werkbank(path + " --help");
    EXPECT_EQ(r.exit_code, 0) << path;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << path << ": " << r.out;
    for (const auto& sub : listed_subcommands(r.out)) todo.push_back(path + " " + sub);
    ++checked;
  }
  EXPECT_GE(checked, 10) << "the command tree lost its subcommands";
}

TEST(Cli, CatalogueListsEveryTypeOfTheThesis) {
  const CommandRun r = werkbank("catalogue");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* type : {"round-bolt", "hexagon-bolt", "bar3", "bar5", "bar7", "felly", "socket",
                           "ring", "cube", "rhomb-nut"}) {
    EXPECT_NE(r.out.find(type), std::string::npos) << type;
  }
}

TEST(Cli, BrokenCatalogueFileNamesEntryAndField) {
  const std::string path = testing::TempDir() + "broken_parts.json";
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs(R"({"types":[{"type":"bar3","function":"misc","holes":-1,"threads":0,)"
             R"("thickness":2,"colours":["wood"]}]})",
             f);
  std::fclose(f);
  const CommandRun r = werkbank("catalogue --file " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("types[0] (bar3): holes must be an integer in [0,100], got -1"),
            std::string::npos)
      << r.err;
}

TEST(Cli, DemoRuns) {
  const std::string db = testing::TempDir() + "werkbank_demo_test.db";
  std::remove(db.c_str());
  const CommandRun r = werkbank("demo --db " + db);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("The part catalogue"), std::string::npos);
}

}  // namespace

// `gestures eval --json`: one object with the Condensation recogniser and both baselines on
// four strokes of two subjects (lines to the right and upward, ten points each).
TEST(GesturesCli, EvalJsonHasTheThreeRecognisers) {
  const std::string file = ::testing::TempDir() + "werkbank_gestures_eval.jsonl";
  {
    std::ofstream out(file);
    for (const std::string subject : {"a", "b"}) {
      for (const std::string label : {"right", "up"}) {
        std::string points, times;
        for (int i = 0; i < 10; ++i) {
          const int along = 10 * i + (subject == "b" ? i % 2 : 0);
          points += std::string(i ? "," : "") + "[" + std::to_string(label == "right" ? along : 0) +
                    "," + std::to_string(label == "up" ? along : 0) + "]";
          times += std::string(i ? "," : "") + std::to_string(i * 0.04);
        }
        out << R"({"hands":{"right":[)" << points << R"(]},"label":")" << label
            << R"(","subject":")" << subject << R"(","t":[)" << times << "]}\n";
      }
    }
  }
  const auto r = werkbank::testing_support::werkbank("gestures eval --json --samples 500 --train " +
                                                     file + " --train-subjects a --test " + file +
                                                     " --test-subjects b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(R"("train":2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("test":2)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("nearest_neighbour":{"accuracy":1.0,"correct":2,"total":2})"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(R"("condensation":{)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("dollar1":{)"), std::string::npos) << r.out;
}
