#pragma once
// Construction plans (docs/streams.md, "Construction plans"): one step per line,
//
//   pick PART     a part (pattern) or a stored/placed assembly (name) into an empty hand
//   put           the misc part in one hand onto the bolt part in the other
//   screw         the nut part in one hand onto the bolt part in the other
//   place [NAME]  a part or a complete assembly onto the table (optionally naming it, so
//                 a later `pick NAME` takes it up again)
//   new PART      a part added to the table
//
// Lines starting with '#' are comments. generate_plan builds an assembly with two hands:
// every subassembly is built first and put back on the table, as in Fig. 7.6. Running a plan
// is reasoning's (reasoning::run_plan on the two-hand model), the one interpreter of the
// steps, so that every command agrees about what a plan builds.

#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/assembly.hpp"

namespace werkbank::assembly {

enum class StepKind { pick, put, screw, place, new_part };
std::string_view to_string(StepKind kind);

struct PlanStep {
  StepKind kind = StepKind::pick;
  std::string argument;  // PART of pick/new, NAME of place (may be empty)
  int line_number = 0;   // in the source text, 0 when generated
  friend bool operator==(const PlanStep& a, const PlanStep& b) {
    return a.kind == b.kind && a.argument == b.argument;
  }
};

struct Plan {
  std::vector<PlanStep> steps;
  std::vector<std::string> comments;  // leading comment lines (printed first)
};

// Errors name the source, the line and the reason: "plan.txt:3: unknown step \"grab\"
// (steps: pick, put, screw, place, new)", "plan.txt:4: pick needs a part or a name".
Result<Plan> parse_plan(std::string_view text, std::string_view source = "");
std::string print_plan(const Plan& plan);

// A plan that builds `assembly` with two hands: subassemblies first (each placed on the
// table under the name "ASSEMBLY n", n in building order), then the assembly itself.
Result<Plan> generate_plan(const Assembly& assembly);

}  // namespace werkbank::assembly
