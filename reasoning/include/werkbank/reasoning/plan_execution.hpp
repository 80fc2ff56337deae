#pragma once
// Running a construction plan (docs/streams.md, "Construction plans") on the two-hand model, step
// by step with the two-hand semantics of two_hand_model.hpp — the one interpreter of pick,
// put, screw and place, so `werkbank db add --plan`, `werkbank plan verify`, the dialog's
// guide and the session generator can never disagree about a plan. The result is the
// assembly the plan builds, or the first step that cannot be done and why.
//
// `pick NAME` takes, in this order: the assembly the plan placed earlier as `place NAME`
// (off the table: a second `pick NAME` without a new `place NAME` is impossible), a part of
// that pattern (its colour, type and identity), the assembly stored under NAME in `store`.
//
//   auto plan = assembly::parse_plan("pick red-round-bolt\npick bar3\nput\n…", "plan.txt");
//   auto run = run_plan(plan.value(), &store);
//   if (!run.ok()) std::cerr << run.failure << "\n";   // "line 4: screw: …"
//   else std::cout << assembly::print_notation(*run.result) << "\n";

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/store.hpp"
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

// Who chooses the hand of a pick: from the step's index and the hands before it, the hand that
// takes the part (it must be empty), or nullopt for the two-hand model's rule (the empty hand,
// left first). A simulated person's own choice comes in here (sim/two_camera_session.hpp):
// the person decides which hand, the plan's semantics what that hand then holds.
using PickHandChoice =
    std::function<std::optional<Hand>(std::size_t step, const TwoHandModel& hands)>;

// `store` (may be null) finds stored assemblies for `pick NAME`; `choose` (may be empty) the
// hands of the picks.
PlanRun run_plan(const assembly::Plan& plan, const assembly::AssemblyStore* store = nullptr,
                 const PickHandChoice& choose = {});

}  // namespace werkbank::reasoning
