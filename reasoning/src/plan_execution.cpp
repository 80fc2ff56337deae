// Plans on the two-hand model (plan_execution.hpp).
#include "werkbank/reasoning/plan_execution.hpp"

#include <map>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::reasoning {

namespace {

std::string describe_hands(const TwoHandModel& hands) { return describe(hands.states()); }

}  // namespace

PlanRun run_plan(const assembly::Plan& plan, const assembly::AssemblyResolver& resolve) {
  PlanRun run;
  std::map<std::string, assembly::Assembly> named;
  int next_id = 1;
  auto fresh_id = [&next_id](char prefix) {
    std::string id(1, prefix);
    id.append(std::to_string(next_id++));
    return id;
  };
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    const std::string where = step.line_number > 0 ? "line " + std::to_string(step.line_number)
                                                   : "step " + std::to_string(i + 1);
    auto fail = [&](const std::string& why) {
      run.failed_step = static_cast<int>(i);
      run.failure = where + ": " + std::string(assembly::to_string(step.kind)) +
                    (step.argument.empty() ? "" : " " + step.argument) + ": " + why;
    };
    ActionEvent e;
    e.t = static_cast<double>(i);
    switch (step.kind) {
      case assembly::StepKind::pick: {
        auto hand = run.hands.first_empty();
        if (!hand) {
          fail("both hands are full (" + describe_hands(run.hands) + ")");
          break;
        }
        std::optional<assembly::Assembly> taken;
        if (auto it = named.find(step.argument); it != named.end()) {
          taken = it->second;
        } else if (auto pattern = assembly::parse_part_pattern(step.argument)) {
          assembly::Part part{pattern->colour, pattern->type, pattern->id};
          auto a = assembly::Assembly::of(part);
          if (!a) {
            fail(a.error().message);
            break;
          }
          taken = a.value();
        } else if (resolve) {
          taken = resolve(step.argument);
        }
        if (!taken) {
          fail("\"" + step.argument + "\" is neither a part nor a known assembly name");
          break;
        }
        const char prefix = taken->is_part() ? 'p' : 'a';
        run.hands.take(*hand, Held::of(*taken, fresh_id(prefix)));
        e.kind = ActionKind::pick;
        e.hand = *hand;
        e.subject = assembly::print_notation(*taken);
        e.id = run.hands.hand(*hand)->id;
        e.reason = "the " + std::string(to_string(*hand)) + " hand was empty";
        break;
      }
      case assembly::StepKind::put:
      case assembly::StepKind::screw: {
        const bool put = step.kind == assembly::StepKind::put;
        auto c = run.hands.connect(put ? ConnectMode::put_only : ConnectMode::screw_only);
        if (!c) {
          fail(c.error().message);
          break;
        }
        const auto& bolt = run.hands.hand(c->bolt_hand);
        std::string id = bolt->id.front() == 'a' ? bolt->id : fresh_id('a');
        e.kind = c->kind;
        e.hand = c->bolt_hand;
        e.subject = c->bolt_label;
        e.object = c->other_label;
        e.result = assembly::print_notation(c->result);
        e.reason = c->other_label + (put ? " put onto " : " screwed onto ") + c->bolt_label;
        run.hands.apply(c.value(), id);
        e.id = id;
        break;
      }
      case assembly::StepKind::place: {
        std::optional<Hand> hand;
        for (Hand h : {Hand::left, Hand::right}) {
          const auto& held = run.hands.hand(h);
          if (held && held->structure && held->structure->is_complete()) {
            hand = h;
            break;
          }
        }
        if (!hand) {
          fail("no hand holds a complete assembly (" + describe_hands(run.hands) + ")");
          break;
        }
        Held placed = run.hands.release(*hand);
        e.kind = ActionKind::place;
        e.hand = *hand;
        e.id = placed.id;
        e.subject = placed.label;
        e.reason = "the " + std::string(to_string(*hand)) + " hand held a complete assembly";
        run.placed.push_back(*placed.structure);
        run.result = *placed.structure;
        if (!step.argument.empty()) named.insert_or_assign(step.argument, *placed.structure);
        break;
      }
      case assembly::StepKind::new_part: {
        auto pattern = assembly::parse_part_pattern(step.argument);
        if (!pattern) {
          fail(pattern.error().message);
          break;
        }
        e.kind = ActionKind::new_part;
        e.subject = step.argument;
        e.reason = "a part added to the table";
        break;
      }
    }
    if (!run.ok()) break;
    e.hands = run.hands.states();
    run.steps.push_back(std::move(e));
  }
  return run;
}

}  // namespace werkbank::reasoning
