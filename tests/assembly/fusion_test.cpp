// Fusion of process and visual structures (thesis §7.2): the worked example of Fig. 7.4.
#include "werkbank/assembly/fusion.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "werkbank/core/data_files.hpp"

namespace werkbank::assembly {
namespace {

const char* kVisual =
    "bolt#a - bar5#x - cube#a\n"
    "bolt#b - bar5#x - cube#b\n"
    "bolt#c - cube#b\n";

TEST(Fusion, Fig74GivesA2StarFromTheProcessText) {
  auto visual = LiaisonGraph::parse(kVisual);
  ASSERT_TRUE(visual.ok()) << visual.error().message;
  auto process = parse_process(
      "ASSEMBLY 4: ASSEMBLY 1 - ASSEMBLY 2 - ASSEMBLY 3\n"
      "ASSEMBLY 1: bolt#1 - rhomb-nut\n"
      "ASSEMBLY 2: bolt#2 - bar5 - cube#1\n"
      "ASSEMBLY 3: bolt#3 - cube#2\n");
  ASSERT_TRUE(process.ok()) << process.error().message;
  auto fused = fuse(*visual, *process);
  ASSERT_TRUE(fused.ok()) << fused.error().message;
  // (A1) bolt a - 5 h bar - cube a, (A2*) bolt b - rhomb nut - 5 h bar - cube b,
  // (A3) bolt c - cube b
  EXPECT_EQ(fused->fused.print("\n"),
            "bolt#a - bar5#x - cube#a\n"
            "bolt#b - rhomb-nut - bar5#x - cube#b\n"
            "bolt#c - cube#b");
  for (const auto& r : fused->report) std::cout << "  " << r << "\n";
  // The thesis's order of reasoning: A3 = ASSEMBLY 3 first, then A1 = ASSEMBLY 2.
  ASSERT_GE(fused->report.size(), 3u);
  EXPECT_EQ(fused->report[1],
            "step 2: A3 is ASSEMBLY 3 (bolt#3 - cube#2): bolt#c = bolt#3, cube#b = cube#2");
  EXPECT_EQ(fused->report[2],
            "step 2: A1 is ASSEMBLY 2 (bolt#2 - bar5 - cube#1): bolt#a = bolt#2, cube#a = cube#1");
}

TEST(Fusion, Fig74WithSubassembliesFromTheStore) {
  InMemoryAssemblyStore store;
  store.add("ASSEMBLY 1", *LiaisonGraph::parse("bolt#1 - rhomb-nut"));
  store.add("ASSEMBLY 2", *LiaisonGraph::parse("bolt#2 - bar5 - cube#1"));
  store.add("ASSEMBLY 3", *LiaisonGraph::parse("bolt#3 - cube#2"));
  auto process = parse_process("ASSEMBLY 4: ASSEMBLY 1 - ASSEMBLY 2 - ASSEMBLY 3\n");
  ASSERT_TRUE(process.ok());
  auto fused = fuse(*LiaisonGraph::parse(kVisual), *process, &store);
  ASSERT_TRUE(fused.ok()) << fused.error().message;
  EXPECT_EQ(fused->fused.print("; "),
            "bolt#a - bar5#x - cube#a; bolt#b - rhomb-nut - bar5#x - cube#b; bolt#c - cube#b");
}

TEST(Fusion, ExampleFilesGiveA2Star) {
  auto read = [](const char* name) {
    std::ifstream in(data_file(std::string("examples/") + name));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  auto visual = LiaisonGraph::parse(read("fig74_visual.txt"), "fig74_visual.txt");
  ASSERT_TRUE(visual.ok()) << visual.error().message;
  auto process = parse_process(read("fig74_process.txt"), "fig74_process.txt");
  ASSERT_TRUE(process.ok()) << process.error().message;
  auto fused = fuse(*visual, *process);
  ASSERT_TRUE(fused.ok());
  EXPECT_EQ(fused->fused.line_texts()[1], "bolt#b - rhomb-nut - bar5#x - cube#b");
}

TEST(Fusion, NothingMissingChangesNothing) {
  auto visual = LiaisonGraph::parse("bolt#1 - bar3 - cube#1");
  auto process = parse_process("A: bolt#7 - bar3 - cube#7");
  auto fused = fuse(*visual, *process);
  ASSERT_TRUE(fused.ok());
  EXPECT_EQ(fused->fused.print(), "bolt#1 - bar3 - cube#1");
}

TEST(Fusion, LargePartsAreNotInserted) {
  // A missing bar is not small: the visual line stays as seen.
  auto visual = LiaisonGraph::parse("bolt#1 - cube#1");
  auto process = parse_process("A: bolt#7 - bar3 - cube#7");
  auto fused = fuse(*visual, *process);
  ASSERT_TRUE(fused.ok());
  EXPECT_EQ(fused->fused.print(), "bolt#1 - cube#1");
}

struct ProcessError {
  const char* text;
  const char* message;
};

class ProcessErrors : public testing::TestWithParam<ProcessError> {};

TEST_P(ProcessErrors, NameFileLineAndReason) {
  auto p = parse_process(GetParam().text, "p.txt");
  std::string message;
  if (!p) {
    message = p.error().message;
  } else {
    auto f = fuse(*LiaisonGraph::parse("bolt - cube"), *p);
    ASSERT_FALSE(f.ok());
    message = f.error().message;
  }
  EXPECT_EQ(message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ProcessErrors,
    testing::Values(
        ProcessError{"# nothing\n", "p.txt: no process lines (write NAME: element - element …)"},
        ProcessError{"A bolt - cube\n", "p.txt:1: expected NAME: element - element …"},
        ProcessError{"A: bolt -  - cube\n", "p.txt:1: an element is missing between ' - '"},
        ProcessError{"A: bolt - wood-cube\n",
                     "p.txt:1: a cube does not come in wood (its colours: red, yellow, blue, "
                     "green)"},
        ProcessError{"A: B - cube\n",
                     "p.txt:1: \"B\" is neither a part nor an assembly named in the process"},
        ProcessError{"A: B - cube\nB: A - cube\n", "p.txt:2: \"A\" contains itself"},
        ProcessError{"A: bolt - B\nB: bolt - rhomb-nut\n",
                     "p.txt:1: \"B\" has no free thread to act in position 2"}));

}  // namespace
}  // namespace werkbank::assembly
