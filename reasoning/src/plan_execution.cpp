// Plans on the two-hand model (plan_execution.hpp).
#include "werkbank/reasoning/plan_execution.hpp"

#include <map>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::reasoning {

namespace {

// An assembly the plan placed under a name: on the table until a `pick NAME` takes it.
struct Placed {
  assembly::Assembly structure;
  std::string id;
  int placed_at = 0;  // line or step number
  int picked_at = 0;  // 0 while it is on the table
};

}  // namespace

PlanRun run_plan(const assembly::Plan& plan, const assembly::AssemblyStore* store,
                 const PickHandChoice& choose) {
  PlanRun run;
  std::map<std::string, Placed> named;
  int next_id = 1;
  auto fresh_id = [&next_id](char prefix) {
    std::string id(1, prefix);
    id.append(std::to_string(next_id++));
    return id;
  };
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    const int number = step.line_number > 0 ? step.line_number : static_cast<int>(i) + 1;
    const std::string unit = step.line_number > 0 ? "line " : "step ";
    auto fail = [&](const std::string& why) {
      run.failed_step = static_cast<int>(i);
      run.failure = unit + std::to_string(number) + ": " +
                    std::string(assembly::to_string(step.kind)) +
                    (step.argument.empty() ? "" : " " + step.argument) + ": " + why;
    };
    ActionEvent e;
    e.t = static_cast<double>(i);
    switch (step.kind) {
      case assembly::StepKind::pick: {
        const std::optional<Hand> chosen = choose ? choose(i, run.hands) : std::nullopt;
        auto hand = run.hands.picking_hand(chosen);
        if (!hand) {
          fail(hand.error().message);
          break;
        }
        std::optional<assembly::Assembly> taken;
        std::string id;
        if (auto it = named.find(step.argument); it != named.end()) {
          // Fig. 2.12 Pick: "X on table" before, in the hand after.
          if (it->second.picked_at > 0) {
            fail("the " + step.argument + " placed at " + unit +
                 std::to_string(it->second.placed_at) + " was picked up at " + unit +
                 std::to_string(it->second.picked_at) + " and is no longer on the table");
            break;
          }
          it->second.picked_at = number;
          taken = it->second.structure;
          id = it->second.id;
        } else if (auto pattern = assembly::parse_part_pattern(step.argument)) {
          assembly::Part part{pattern->colour, pattern->type, pattern->id};
          auto a = assembly::Assembly::of(part);
          if (!a) {
            fail(a.error().message);
            break;
          }
          taken = a.value();
        } else if (store) {
          taken = store->find(step.argument);
        }
        if (!taken) {
          fail("\"" + step.argument + "\" is neither a part nor a known assembly name");
          break;
        }
        if (id.empty()) id = fresh_id(taken->is_part() ? 'p' : 'a');
        run.hands.take(*hand, Held::of(*taken, id));
        e.kind = ActionKind::pick;
        e.hand = *hand;
        e.subject = assembly::print_notation(*taken);
        e.id = id;
        e.reason = "the " + std::string(to_string(*hand)) +
                   (chosen ? " hand was chosen" : " hand was empty");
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
        std::string id = run.hands.result_id(*c, "");
        if (id.empty()) id = fresh_id('a');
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
        auto hand = run.hands.placing_hand();
        if (!hand) {
          fail(hand.error().message);
          break;
        }
        Held placed = run.hands.release(*hand);
        e.kind = ActionKind::place;
        e.hand = *hand;
        e.id = placed.id;
        e.subject = placed.label;
        e.reason = "the " + std::string(to_string(*hand)) + " hand placed it";
        run.placed.push_back(*placed.structure);
        run.result = *placed.structure;
        if (!step.argument.empty())
          named.insert_or_assign(step.argument, Placed{*placed.structure, placed.id, number, 0});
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
