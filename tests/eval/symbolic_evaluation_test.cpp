// The evaluation of the symbolic action detection on sim/'s generated sessions.
#include "werkbank/eval/symbolic_evaluation.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include "werkbank/core/data_files.hpp"

namespace werkbank::eval {

using reasoning::PartMemoryOptions;
using sim::GeneratorOptions;
namespace {

PartMemoryOptions bundled() {
  auto loaded = PartMemoryOptions::load_file(data_file("reasoning/part-memory.json"));
  EXPECT_TRUE(loaded.ok());
  return loaded.ok() ? loaded.value() : PartMemoryOptions{};
}

TEST(SymbolicDetection, WithoutNoiseEverySessionIsExact) {
  GeneratorOptions g;
  g.noise = g.noise.scaled(0);
  auto rows = evaluate_symbolic({0}, 30, 100, g, bundled());
  EXPECT_EQ(rows[0].filtered.exact, 30);
  EXPECT_EQ(rows[0].unfiltered.exact, 30);
}

TEST(SymbolicDetection, FilteringBeatsNoFilteringUnderDefaultNoise) {
  auto rows = evaluate_symbolic({1}, 40, 500, GeneratorOptions{}, bundled());
  EXPECT_GE(rows[0].filtered.exact, 38);
  EXPECT_LE(rows[0].unfiltered.exact, 4);
  EXPECT_GT(rows[0].filtered.precision(), 0.95);
  EXPECT_LT(rows[0].unfiltered.precision(), 0.5);
}

// The baseline filter: a part seen in more than half of the last 5 images, with its most
// frequent label; a one-image spurious part never passes, a one-image label flip is
// outvoted, a two-image gap is bridged.
TEST(SymbolicDetection, MajorityFilterVotesOverTheLastImages) {
  using reasoning::TableFrame;
  using reasoning::TableObject;
  std::vector<TableFrame> frames;
  for (int k = 0; k < 10; ++k) {
    TableFrame f;
    f.t = 0.1 * k;
    TableObject bolt{"round-bolt", "red", "", {100.0 + 0.5 * k, 50.0}};
    if (k == 4) bolt.type = "hexagon-bolt";                                  // a label flip
    if (k != 6 && k != 7) f.objects.push_back(bolt);                         // a two-image gap
    if (k == 3) f.objects.push_back({"cube", "yellow", "", {300.0, 40.0}});  // spurious
    frames.push_back(f);
  }
  const auto out = majority_filter(frames, 5, 25.0);
  ASSERT_EQ(out.size(), frames.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    ASSERT_EQ(out[k].objects.size(), 1u) << "image " << k;
    EXPECT_EQ(out[k].objects[0].type, "round-bolt") << "image " << k;
    EXPECT_DOUBLE_EQ(out[k].t, frames[k].t);
  }
  // The position is the latest detection's (image 5 for the gap at 6 and 7).
  EXPECT_DOUBLE_EQ(out[7].objects[0].position.x, 102.5);
}

TEST(SymbolicDetection, RunPrintsTheHeaderAndTheTableAndRefusesBadOptions) {
  SymbolicEvaluationOptions options;
  options.sessions = 3;
  options.levels = {0};
  options.memory = bundled();
  std::ostringstream out;
  ASSERT_TRUE(run_symbolic_evaluation(options, out).ok());
  EXPECT_NE(out.str().find("Symbolic action detection on 3 generated sessions per noise level "
                           "(seed 1)"),
            std::string::npos);
  EXPECT_NE(out.str().find("| 0 | 3 | 100.0 % / 1.000 / 1.000 | 100.0 % / 1.000 / 1.000 | "
                           "100.0 % / 1.000 / 1.000 |"),
            std::string::npos)
      << out.str();
  options.sessions = 0;
  auto refused = run_symbolic_evaluation(options, out);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "--sessions must be >= 1, got 0");
}

// The "Done when" of issue 4: under the default noise (session_generator.hpp) the detected
// action sequence equals the plan in >= 99 % of 1000 random sessions with the part memory,
// and not without its filtering. Seeds 1-1000 are validation sessions (they chose N_rec and
// T_skip); docs/results.md's table reports seeds from 1000001.
TEST(SymbolicEvaluation, AtLeast99PercentOf1000SessionsExactUnderDefaultNoise) {
  auto rows = evaluate_symbolic({1}, 1000, 1, GeneratorOptions{}, bundled());
  const auto& r = rows[0];
  EXPECT_GE(r.filtered.exact, 990) << format_evaluation(rows);
  EXPECT_LT(r.unfiltered.exact, 990) << format_evaluation(rows);
  EXPECT_LT(r.unfiltered.exact_share(), 0.5) << format_evaluation(rows);
}

}  // namespace
}  // namespace werkbank::eval
