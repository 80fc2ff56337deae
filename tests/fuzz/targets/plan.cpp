// Construction plans (assembly/plan.hpp): a parsed plan prints to a plan with the same
// steps, and runs on the two-hand model (reasoning/plan_execution.hpp) to a result or an
// error.
#include "werkbank/assembly/plan.hpp"
#include "../fuzz_target.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

using namespace werkbank;

WERKBANK_FUZZ_TARGET(plan) {
  auto plan = assembly::parse_plan(input, "fuzz");
  if (!plan) return;
  auto again = assembly::parse_plan(assembly::print_plan(*plan));
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->steps == plan->steps);
  assembly::InMemoryAssemblyStore store;
  (void)reasoning::run_plan(*plan, &store);
}
