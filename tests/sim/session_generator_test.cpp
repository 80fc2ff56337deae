// The generated symbolic sessions (session_generator.hpp): valid plans whose ground truth
// is their run on the two-hand model, deterministic for a seed.
#include "werkbank/sim/session_generator.hpp"

#include <gtest/gtest.h>

#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::sim {
namespace {

using reasoning::run_plan;
using reasoning::to_json_line;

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

TEST(SessionGenerator, ComparesDetectedEventsByKindAndSubjectKind) {
  reasoning::ActionEvent pick;
  pick.kind = reasoning::ActionKind::pick;
  pick.subject = "red-round-bolt#3";
  EXPECT_EQ(comparable(pick).subject, "red-round-bolt");
  pick.subject = "(red-round-bolt#3 wood-bar3#1 yellow-cube#2)";
  EXPECT_EQ(comparable(pick).subject, "assembly");
  reasoning::ActionEvent put;
  put.kind = reasoning::ActionKind::put;
  put.subject = "red-round-bolt#3";
  EXPECT_EQ(comparable(put).subject, "");
  EXPECT_FALSE(comparable(pick) == comparable(put));
}

}  // namespace
}  // namespace werkbank::sim
