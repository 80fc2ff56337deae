// The session generator and the evaluation of the symbolic action detection.
#include "werkbank/reasoning/evaluation.hpp"

#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::reasoning {
namespace {

PartMemoryOptions bundled() {
  auto loaded = PartMemoryOptions::load_file(data_file("reasoning/part-memory.json"));
  EXPECT_TRUE(loaded.ok());
  return loaded.ok() ? loaded.value() : PartMemoryOptions{};
}

TEST(SessionGenerator, MakesValidPlansWhoseTruthIsTheirRun) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    std::mt19937 rng(seed);
    auto s = generate_session(rng, GeneratorOptions{});
    auto run = run_plan(s.plan);
    ASSERT_TRUE(run.ok()) << run.failure;
    ASSERT_EQ(s.truth.size(), s.plan.steps.size());
    EXPECT_EQ(s.plan.steps.back().kind, assembly::StepKind::place);
    EXPECT_FALSE(s.frames.empty());
  }
}

TEST(SessionGenerator, IsDeterministicForASeed) {
  std::mt19937 a(9), b(9);
  auto x = generate_session(a, GeneratorOptions{});
  auto y = generate_session(b, GeneratorOptions{});
  ASSERT_EQ(x.frames.size(), y.frames.size());
  EXPECT_EQ(to_json_line(x.frames.back()), to_json_line(y.frames.back()));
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

// The "Done when" of issue 4: under the default noise (session_generator.hpp) the detected
// action sequence equals the plan in >= 99 % of 1000 random sessions with the part memory,
// and not without its filtering. Seed 1 is the README's table.
TEST(SymbolicEvaluation, AtLeast99PercentOf1000SessionsExactUnderDefaultNoise) {
  auto rows = evaluate_symbolic({1}, 1000, 1, GeneratorOptions{}, bundled());
  const auto& r = rows[0];
  EXPECT_GE(r.filtered.exact, 990) << format_evaluation(rows);
  EXPECT_LT(r.unfiltered.exact, 990) << format_evaluation(rows);
  EXPECT_LT(r.unfiltered.exact_share(), 0.5) << format_evaluation(rows);
}

}  // namespace
}  // namespace werkbank::reasoning
