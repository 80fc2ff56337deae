#include "werkbank/assembly/plan.hpp"

#include <sstream>

#include "assembly_internal.hpp"
#include "werkbank/core/enum_words.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::assembly {

namespace {
constexpr core::EnumWords<StepKind, 5> kStepWords{{{
    {StepKind::pick, "pick"},
    {StepKind::put, "put"},
    {StepKind::screw, "screw"},
    {StepKind::place, "place"},
    {StepKind::new_part, "new"},
}}};
}  // namespace

std::string_view to_string(StepKind kind) { return kStepWords.word(kind); }

namespace {

std::string where(std::string_view source, int line) {
  return (source.empty() ? "line " + std::to_string(line)
                         : std::string(source) + ":" + std::to_string(line)) +
         ": ";
}

}  // namespace

Result<Plan> parse_plan(std::string_view text, std::string_view source) {
  Plan plan;
  std::istringstream in{std::string(text)};
  int number = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++number;
    const std::string line = internal::trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (plan.steps.empty()) plan.comments.push_back(internal::trim(line.substr(1)));
      continue;
    }
    const auto space = line.find_first_of(" \t");
    const std::string word = line.substr(0, space);
    const std::string argument =
        space == std::string::npos ? "" : internal::trim(line.substr(space));
    PlanStep step;
    step.line_number = number;
    step.argument = argument;
    if (auto kind = kStepWords.parse(word)) {
      step.kind = *kind;
    } else {
      return Result<Plan>::failure(where(source, number) + "unknown step " + core::quote(word) +
                                   " (steps: " + kStepWords.list() + ")");
    }
    if ((step.kind == StepKind::pick || step.kind == StepKind::new_part) && argument.empty()) {
      return Result<Plan>::failure(where(source, number) + word +
                                   " needs a part or the name of an assembly");
    }
    if ((step.kind == StepKind::put || step.kind == StepKind::screw) && !argument.empty()) {
      return Result<Plan>::failure(where(source, number) + word +
                                   " takes no argument (it joins what the hands hold), got " +
                                   core::quote(argument));
    }
    if (step.kind == StepKind::new_part) {
      if (auto p = parse_part_pattern(argument); !p) {
        return Result<Plan>::failure(where(source, number) +
                                     "new needs a part: " + p.error().message);
      }
    }
    plan.steps.push_back(std::move(step));
  }
  if (plan.steps.empty()) {
    return Result<Plan>::failure((source.empty() ? std::string() : std::string(source) + ": ") +
                                 "the plan has no steps");
  }
  return plan;
}

std::string print_plan(const Plan& plan) {
  std::string out;
  for (const auto& c : plan.comments) out += "# " + c + "\n";
  for (const auto& s : plan.steps) {
    out += std::string(to_string(s.kind));
    if (!s.argument.empty()) out += " " + s.argument;
    out += "\n";
  }
  return out;
}

namespace {

// Fig. 7.6: each subassembly is built (bolt part in one hand, the others put or screwed
// on with the other hand) and placed back on the table before the larger one is built.
class PlanWriter {
 public:
  Plan plan;

  std::string build(const Assembly& a) {
    if (a.is_part()) return to_string(a.part());
    std::vector<std::string> refs;
    for (const auto& c : a.components()) {
      if (c.is_part()) {
        refs.push_back(to_string(c.part()));
      } else {
        refs.push_back(build(c));
        const std::string name = "ASSEMBLY " + std::to_string(++count_);
        step(StepKind::place, name);
        plan.comments.push_back(name + " = " + c.notation());
        refs.back() = name;
      }
    }
    step(StepKind::pick, refs[0]);
    for (std::size_t i = 1; i < refs.size(); ++i) {
      step(StepKind::pick, refs[i]);
      step(a.role(i) == Role::nut ? StepKind::screw : StepKind::put, "");
    }
    return {};
  }

  void step(StepKind kind, std::string argument) {
    plan.steps.push_back(PlanStep{kind, std::move(argument), 0});
  }

 private:
  int count_ = 0;
};

}  // namespace

Result<Plan> generate_plan(const Assembly& assembly) {
  PlanWriter w;
  if (assembly.is_part()) {
    w.step(StepKind::pick, to_string(assembly.part()));
    w.step(StepKind::place, "");
    return w.plan;
  }
  w.build(assembly);
  if (assembly.is_complete()) w.step(StepKind::place, "");
  w.plan.comments.insert(w.plan.comments.begin(), "builds " + assembly.notation());
  return w.plan;
}

}  // namespace werkbank::assembly
