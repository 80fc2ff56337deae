#pragma once
// Plan verification (thesis p. 135: "the dialog can provide feedback about whether the
// performed actions fit the given construction plan"): run a construction plan with two
// hands, compare what it builds with a stored assembly by an exact liaison-graph comparison,
// and say `match` or list the differences — missing parts, extra parts, a different order
// on a bolt, or the first step that cannot be done and why.
//
//   auto v = verify_plan(*parse_plan(text), *parse_assembly(stored), &store);
//   v->match;          // false
//   v->differences;    // {"missing: purple-ring", "extra: orange-rhomb-nut"}

#include <string>
#include <vector>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/core/result.hpp"

namespace werkbank::dialog {

struct Verification {
  bool match = false;
  std::string built;                     // notation of what the plan builds ("" if nothing)
  std::vector<std::string> differences;  // empty on a match
  // "match", or the differences, one per line.
  std::string report() const;
};

// The differences between two assemblies (empty when their liaison graphs are isomorphic):
// "missing: yellow-cube" (in `expected`, not in `built`), "extra: blue-cube", "different
// order on red-round-bolt: built red-round-bolt - purple-ring - wood-bar3 - yellow-cube,
// stored red-round-bolt - wood-bar3 - purple-ring - yellow-cube", or "same parts, connected
// differently: …".
std::vector<std::string> compare_assemblies(const assembly::Assembly& built,
                                            const assembly::Assembly& expected);

// Runs `plan` on the two-hand model (reasoning::run_plan, the one interpreter of plans;
// `store`, when given, finds the assemblies a `pick NAME` step names) and compares the last
// placed assembly with `expected`. An impossible step is a mismatch whose difference names
// the step and why.
Verification verify_plan(const assembly::Plan& plan, const assembly::Assembly& expected,
                         const assembly::AssemblyStore* store = nullptr);

// Parses `plan_text` (named `source` in messages), finds the stored assembly called `name`
// and verifies the plan against it; `pick NAME` steps are resolved through `store` too.
// Errors (not mismatches): the plan does not parse, no assembly has that name, it is stored
// without a structural description.
Result<Verification> verify_plan_against(std::string_view plan_text, std::string_view source,
                                         const std::string& name,
                                         const assembly::AssemblyStore& store);

}  // namespace werkbank::dialog
