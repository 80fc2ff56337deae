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

// The hand is part of the comparable form (issue 28): a pick into the wrong hand is another
// action; a `new` has no hand.
TEST(SessionGenerator, ComparesTheHandToo) {
  reasoning::ActionEvent left, right;
  left.kind = right.kind = reasoning::ActionKind::pick;
  left.subject = right.subject = "red-round-bolt#3";
  left.hand = reasoning::Hand::left;
  right.hand = reasoning::Hand::right;
  EXPECT_EQ(comparable(left).hand, reasoning::Hand::left);
  EXPECT_FALSE(comparable(left) == comparable(right));
  reasoning::ActionEvent added;
  added.kind = reasoning::ActionKind::new_part;
  added.subject = "red-round-bolt#3";
  added.hand = reasoning::Hand::left;  // ignored: nothing holds a new part
  EXPECT_FALSE(comparable(added).hand.has_value());
}

}  // namespace
}  // namespace werkbank::sim
