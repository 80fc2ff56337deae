// The evaluation of mistake explanations in guided building (mistake_evaluation.hpp).
#include "werkbank/eval/mistake_evaluation.hpp"

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <set>
#include <sstream>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/plan_execution.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::eval {

Status MistakeEvaluationOptions::validate() const {
  if (sessions < 1)
    return Status::failure("mistakes.sessions must be >= 1, got " + std::to_string(sessions));
  return ok_status();
}

namespace {

using assembly::StepKind;

const std::vector<std::string> kKinds = {"wrong-colour", "wrong-type",   "wrong-order",
                                         "missing-part", "step-skipped", "wrong-target",
                                         "wrong-hand"};

std::string pick_line(const std::string& id) { return R"({"event":"pick","id":")" + id + R"("})"; }

// One generated plan with a scene that has its parts (and look-alikes) on the table.
struct Setup {
  assembly::Plan plan;
  reasoning::SceneState scene;
  std::map<std::size_t, std::string> part_of_step;  // pick step -> the table part it takes
  std::map<std::size_t, std::string> twin_of_step;  // pick step -> same type, other colour
  std::string other_type;                           // a part of a type the plan never uses
  std::string other_assembly = "a90";               // an assembly the plan never picks
  std::map<std::size_t, assembly::PartFunction> function_of_step;
  std::map<std::size_t, std::string> token_of_step;  // "red-round-bolt"
};

std::optional<Setup> make_setup(const assembly::Plan& plan) {
  const auto& catalogue = assembly::Catalogue::standard();
  Setup s;
  s.plan = plan;
  std::set<std::string> used_types;
  int n = 0, x = 100;
  auto add = [&](const std::string& id, const std::string& token, double y) {
    reasoning::TableItem item;
    item.id = id;
    item.notation = token;
    item.position = {static_cast<double>(x), y};
    x += 100;
    s.scene.table.push_back(item);
  };
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    if (step.kind == StepKind::new_part) return std::nullopt;
    if (step.kind != StepKind::pick) continue;
    auto pattern = assembly::parse_part_pattern(step.argument);
    if (!pattern || pattern->type.empty() || pattern->colour.empty()) continue;  // a name
    const std::string token = pattern->colour + "-" + pattern->type;
    const std::string id = "p" + std::to_string(++n);
    add(id, token, 200);
    s.part_of_step[i] = id;
    s.token_of_step[i] = token;
    used_types.insert(pattern->type);
    assembly::Part probe{pattern->colour, pattern->type, ""};
    s.function_of_step[i] = assembly::function_of(probe);
    if (const auto* type = catalogue.find_type(pattern->type))
      for (const auto& colour : type->colours)
        if (colour != pattern->colour) {
          const std::string twin = "t" + std::to_string(i);
          add(twin, colour + "-" + pattern->type, 400);
          s.twin_of_step[i] = twin;
          break;
        }
  }
  for (const auto& type : catalogue.types())
    if (!used_types.count(type.name) && !type.colours.empty()) {
      s.other_type = "x1";
      add("x1", type.colours.front() + "-" + type.name, 500);
      break;
    }
  reasoning::TableItem other;
  other.id = s.other_assembly;
  other.notation = "(green-hexagon-bolt green-cube)";
  other.is_assembly = true;
  other.position = {900, 600};
  s.scene.table.push_back(other);
  return s;
}

// The event line of a step done right, or "" when the step cannot be played.
std::string correct_line(const Setup& s, std::size_t i, const pipeline::Conversation& talk,
                         const std::map<std::string, std::string>& placed) {
  const auto& step = s.plan.steps[i];
  switch (step.kind) {
    case StepKind::pick:
      if (auto it = s.part_of_step.find(i); it != s.part_of_step.end())
        return pick_line(it->second);
      if (auto it = placed.find(step.argument); it != placed.end()) return pick_line(it->second);
      return "";
    case StepKind::put:
      return R"({"event":"put"})";
    case StepKind::screw:
      return R"({"event":"screw"})";
    case StepKind::place:
      return R"({"event":"place","x":)" + std::to_string(100 + 50 * talk.scene().table.size()) +
             R"(,"y":700})";
    default:
      return "";
  }
}

// Whether only picks and puts lie between steps i and j (the same bolt).
bool same_bolt(const assembly::Plan& plan, std::size_t i, std::size_t j) {
  for (std::size_t k = i; k < j; ++k)
    if (plan.steps[k].kind == StepKind::screw || plan.steps[k].kind == StepKind::place)
      return false;
  return true;
}

struct Injection {
  std::size_t step = 0;
  std::string line;      // the wrong event ("{busy}"/"{empty}": the hand that holds / is empty)
  std::string advice;    // a phrase the feedback must contain ("{due}" = the due part's words,
                         // "{free}"/"{full}": the other hand)
  bool refused = false;  // the two-hand model refuses it (the wrong hand): the reject reply
};

// Where and how a mistake of `kind` can be made in this plan (every possibility).
std::vector<Injection> injections(const Setup& s, const std::string& kind) {
  std::vector<Injection> out;
  const auto& steps = s.plan.steps;
  auto is_part_pick = [&](std::size_t i) { return s.part_of_step.count(i) > 0; };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (kind == "wrong-colour" && is_part_pick(i) && s.twin_of_step.count(i))
      out.push_back({i, pick_line(s.twin_of_step.at(i)), "take {due}"});
    if (kind == "wrong-type" && is_part_pick(i) && !s.other_type.empty())
      out.push_back({i, pick_line(s.other_type), "take {due}"});
    if ((kind == "wrong-order" || kind == "missing-part") && is_part_pick(i) &&
        s.function_of_step.at(i) == assembly::PartFunction::misc) {
      for (std::size_t j = i + 1; j < steps.size() && same_bolt(s.plan, i, j); ++j) {
        if (!is_part_pick(j)) continue;
        const auto f = s.function_of_step.at(j);
        // A part of the same kind as the due one is no mistake.
        if (s.token_of_step.at(j) == s.token_of_step.at(i)) continue;
        if ((kind == "wrong-order" && f == assembly::PartFunction::misc) ||
            (kind == "missing-part" && f == assembly::PartFunction::nut)) {
          out.push_back({i, pick_line(s.part_of_step.at(j)), "take {due} first"});
          break;
        }
      }
    }
    if (kind == "step-skipped" && steps[i].kind == StepKind::place && i + 1 < steps.size() &&
        is_part_pick(i + 1))
      out.push_back({i, pick_line(s.part_of_step.at(i + 1)), "place the assembly on the table"});
    if (kind == "wrong-target" && steps[i].kind == StepKind::pick && !is_part_pick(i))
      out.push_back({i, pick_line(s.other_assembly), "take " + steps[i].argument});
    // The due part taken with the hand that already holds something, or the assembly placed
    // with the empty hand (injected only when the other hand is free / holds it).
    if (kind == "wrong-hand" && is_part_pick(i))
      out.push_back({i,
                     R"({"event":"pick","hand":"{busy}","id":")" + s.part_of_step.at(i) + R"("})",
                     "with your {free} hand", true});
    if (kind == "wrong-hand" && steps[i].kind == StepKind::place)
      out.push_back({i, R"({"event":"place","hand":"{empty}","x":950,"y":700})",
                     "with your {full} hand", true});
  }
  return out;
}

}  // namespace

Result<MistakeEvaluation> evaluate_mistakes(const MistakeEvaluationOptions& options) {
  if (auto valid = options.validate(); !valid) return valid.error();
  MistakeEvaluation result;
  for (const auto& kind : kKinds) result.rows.push_back({kind});
  auto row = [&](const std::string& kind) -> MistakeRow* {
    for (auto& r : result.rows)
      if (r.kind == kind) return &r;
    return nullptr;
  };
  sim::GeneratorOptions generator;
  generator.new_part_probability = 0;  // every part lies on the table from the start
  generator.noise = generator.noise.scaled(0);
  for (int n = 0; n < options.sessions; ++n) {
    std::mt19937 rng(options.seed + static_cast<unsigned>(n));
    const auto session = sim::generate_session(rng, generator);
    auto setup = make_setup(session.plan);
    if (!setup) continue;
    auto run = reasoning::run_plan(setup->plan);
    if (!run.ok() || !run.result) continue;
    assembly::InMemoryAssemblyStore store;
    store.add("target", *run.result);
    if (!store.add_plan("target", assembly::print_plan(setup->plan))) continue;
    ++result.sessions;
    // Plays the plan up to step `until` (all of it when none), then `wrong`; returns the
    // feedback on the wrong event (or on the last step).
    auto play = [&](std::optional<Injection> wrong) -> std::optional<dialog::Reply> {
      pipeline::Conversation talk(setup->scene, &store);
      talk.respond("let's build the target");
      std::map<std::string, std::string> placed;
      std::optional<dialog::Reply> last;
      const std::size_t until = wrong ? wrong->step : setup->plan.steps.size();
      for (std::size_t i = 0; i < until; ++i) {
        const std::string line = correct_line(*setup, i, talk, placed);
        if (line.empty()) return std::nullopt;
        auto observed = talk.observe(line);
        if (!observed || !observed->has_value()) return std::nullopt;
        ++result.correct_steps;
        if (!(*observed)->mistake.empty()) {
          ++result.false_alarms;
          if (auto* r = row((*observed)->mistake)) ++r->flagged;
        }
        const auto& step = setup->plan.steps[i];
        if (step.kind == StepKind::place && !step.argument.empty())
          placed[step.argument] = talk.scene().history.back().id;
        last = **observed;
      }
      if (!wrong) return last;
      std::string advice = wrong->advice;
      if (auto at = advice.find("{due}"); at != std::string::npos) {
        // The due part in the guide's own words: "Step 3 of 6: pick up a five-hole bar."
        const std::string next = talk.respond("what next?").text;
        const auto from = next.find("pick up ");
        if (from == std::string::npos) return std::nullopt;
        advice.replace(at, 5, next.substr(from + 8, next.size() - from - 9));
      }
      std::string line = wrong->line;
      if (wrong->refused) {
        // Exactly one hand holds something: the wrong hand is that one (a pick) or the other.
        const auto& hands = talk.scene().hands;
        const bool left = !hands[0].empty(), right = !hands[1].empty();
        if (left == right) return std::nullopt;
        const std::string busy = left ? "left" : "right", empty = left ? "right" : "left";
        auto fill = [](std::string& text, const std::string& key, const std::string& value) {
          if (auto at = text.find(key); at != std::string::npos)
            text.replace(at, key.size(), value);
        };
        fill(line, "{busy}", busy);
        fill(line, "{empty}", empty);
        fill(advice, "{free}", empty);
        fill(advice, "{full}", busy);
        auto reply = talk.line(line);
        if (!reply) return std::nullopt;
        reply->reason = advice;
        return reply;
      }
      auto observed = talk.observe(line);
      if (!observed) return std::nullopt;  // the two-hand model refused it: not injected
      dialog::Reply reply = observed->has_value() ? **observed : dialog::Reply{};
      reply.reason = advice;  // what the advice must say, for the caller
      return reply;
    };
    if (auto done = play(std::nullopt);
        done && done->text.find("you have built") != std::string::npos)
      ++result.completed;
    for (const auto& kind : kKinds) {
      auto possible = injections(*setup, kind);
      if (possible.empty()) continue;
      const auto& chosen =
          possible[std::uniform_int_distribution<std::size_t>(0, possible.size() - 1)(rng)];
      auto reply = play(chosen);
      if (!reply) continue;
      auto* r = row(kind);
      ++r->injected;
      if (reply->mistake.empty()) continue;
      ++r->detected;
      if (auto* flagged = row(reply->mistake)) ++flagged->flagged;
      if (reply->mistake != kind) continue;
      ++r->right_kind;
      if (reply->text.find(reply->reason) != std::string::npos) ++r->right_advice;
    }
  }
  return result;
}

std::string format_mistakes(const MistakeEvaluation& e) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << "| mistake | injected | detected | right kind | right advice | precision | recall |\n"
      << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : e.rows)
    out << "| " << r.kind << " | " << r.injected << " | " << r.detected << " | " << r.right_kind
        << " | " << r.right_advice << " | " << r.precision() << " | " << r.recall() << " |\n";
  out << "\n"
      << e.sessions << " generated plans; mistake-free runs completed: " << e.completed
      << "; correct steps: " << e.correct_steps << ", flagged as a mistake: " << e.false_alarms
      << "\n";
  return out.str();
}

Status write_mistake_evaluation(const MistakeEvaluationOptions& options, std::ostream& out) {
  out << "Mistakes explained in guided building: " << options.sessions
      << " generated plans from seed " << options.seed
      << ", one mistake of each kind injected per plan where it can happen.\n\n"
      << std::flush;
  auto evaluation = evaluate_mistakes(options);
  if (!evaluation) return evaluation.error();
  out << format_mistakes(*evaluation);
  return ok_status();
}

}  // namespace werkbank::eval
