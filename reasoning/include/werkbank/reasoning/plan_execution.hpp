#pragma once
// Running a construction plan (DESIGN.md, "Construction plans") on the two-hand model,
// step by step with the same hand assignment as the action detector (two_hand_model.hpp):
// the result is the assembly the plan builds, or the first step that cannot be done and
// why. The dialog uses it to verify plans against stored assemblies; the session generator
// uses it to make random valid plans and their ground-truth actions.
//
//   auto plan = assembly::parse_plan("pick red-round-bolt\npick bar3\nput\n…", "plan.txt");
//   auto run = run_plan(plan.value());
//   if (!run.ok()) std::cerr << run.failure << "\n";   // "plan.txt line 4: screw: …"
//   else std::cout << assembly::print_notation(*run.result) << "\n";

#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/reasoning/two_hand_model.hpp"

namespace werkbank::reasoning {

struct PlanRun {
  std::vector<ActionEvent> steps;            // one event per step done, hands after it
  std::optional<assembly::Assembly> result;  // the last assembly placed
  std::vector<assembly::Assembly> placed;    // every assembly placed, in order
  int failed_step = -1;                      // index into plan.steps, -1 when all were done
  std::string failure;                       // "line 4: screw: …" for the failed step
  TwoHandModel hands;                        // the hands after the last step done

  bool ok() const { return failed_step < 0; }
};

// `resolve` finds stored assemblies by name for `pick NAME` (names placed earlier in the
// plan with `place NAME` are found first). Parts picked by pattern get the pattern's
// colour, type and identity.
PlanRun run_plan(const assembly::Plan& plan, const assembly::AssemblyResolver& resolve = nullptr);

}  // namespace werkbank::reasoning
