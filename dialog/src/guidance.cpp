// Guided instruction (thesis p. 135: "the dialog can provide feedback about whether the
// performed actions fit the given construction plan"): the plan of a stored assembly (or one
// made from its structure, Fig. 7.6), step by step, with feedback on every action event the
// owner of the scene reports — events its two-hand model (reasoning/) has applied already.
#include <algorithm>
#include <array>
#include <cctype>

#include "dialog_internal.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::dialog {

using namespace wording;

namespace {

std::optional<assembly::Part> part_of(const std::string& notation) {
  auto p = assembly::parse_part(notation);
  if (!p) return std::nullopt;
  return *p;
}

// "a red round bolt" for a part pattern, else the argument as it is (a name).
std::string pattern_words(const std::string& argument) {
  auto pattern = assembly::parse_part_pattern(argument);
  if (!pattern) return argument;
  return with_article(part_words(pattern->colour, pattern->type));
}

bool is_misc(const std::string& colour, const std::string& type) {
  assembly::Part probe{colour, type, ""};
  return !type.empty() && assembly::function_of(probe) == assembly::PartFunction::misc;
}

}  // namespace

Reply Dialog::Impl::start_guide(const std::string& name, Reply reply) {
  reply.act = Act::reject;
  if (!store_) {
    reply.text = "I have no assembly database, so I know no plans.";
    return reply;
  }
  auto target = store_->assembly_by_name(name);
  if (!target) {
    reply.text = "I don't know an assembly called '" + core::printable(name, 40) + "'.";
    return reply;
  }
  auto guide = std::make_shared<Guide>();
  guide->name = name;
  std::string origin = "the stored plan";
  auto plans = store_->plans_of(name);
  if (plans && !plans->empty()) {
    auto plan = assembly::parse_plan(plans->front(), name);
    if (!plan) {
      reply.text = "The stored plan of the " + name + " is broken: " + plan.error().message;
      return reply;
    }
    guide->plan = std::move(plan).value();
  } else {
    auto plan = assembly::generate_plan(*target);
    if (!plan) {
      reply.text = "I cannot make a plan for the " + name + ": " + plan.error().message;
      return reply;
    }
    guide->plan = std::move(plan).value();
    origin = "a plan made from the stored assembly";
  }
  if (guide->plan.steps.empty()) {
    reply.text = "The plan of the " + name + " has no steps.";
    return reply;
  }
  guide->expected = {scene_ ? scene().hands : reasoning::HandStates{}};
  guide->hands = guide->expected.front();
  guide_ = guide;
  guided_name_ = name;
  ever_guided_ = true;
  reply.act = Act::guide;
  reply.text = "Let's build the " + name + " (" + std::to_string(guide_->plan.steps.size()) +
               " steps). " + describe_step(0);
  reply.reason = origin;
  return reply;
}

Reply Dialog::Impl::stop_guide(Reply reply) {
  if (!guide_) {
    reply.act = Act::answer;
    reply.text = "We are not building anything, so there is nothing to stop.";
    return reply;
  }
  reply.act = Act::guide;
  reply.text = "OK, I stopped guiding you through the " + guide_->name + " at step " +
               std::to_string(guide_->step + 1) + " of " +
               std::to_string(guide_->plan.steps.size()) + ". Say 'restart' or 'let's build the " +
               guide_->name + "' to begin again.";
  guide_.reset();
  return reply;
}

Reply Dialog::Impl::restart_guide(Reply reply) {
  if (guided_name_.empty()) {
    reply.act = Act::answer;
    reply.text = "We have not built anything yet, so there is nothing to restart.";
    return reply;
  }
  reply = start_guide(guided_name_, reply);
  if (!guide_) return reply;
  const auto& hands = scene().hands;
  std::vector<std::string> held;
  for (Hand h : {Hand::left, Hand::right})
    if (!hands[static_cast<int>(h)].empty()) held.push_back(holding(h));
  reply.text = "From the beginning: " + reply.text;
  if (!held.empty()) {
    // The plan starts with empty hands: putting down what is held is no mistake.
    guide_->expected = {reasoning::HandStates{}};
    guide_->off_plan = true;
    guide_->advice = "First put down " + join(held, "and") + ".";
    reply.text += " " + guide_->advice;
  }
  return reply;
}

std::string Dialog::Impl::step_text(std::size_t index) const {
  const auto& step = guide_->plan.steps[index];
  switch (step.kind) {
    case assembly::StepKind::pick:
      if (guide_->placed.count(step.argument) || !assembly::parse_part_pattern(step.argument))
        return "pick up " + step.argument;
      return "pick up " + pattern_words(step.argument);
    case assembly::StepKind::put:
      return "put the part in one hand onto the bolt in the other";
    case assembly::StepKind::screw:
      return "screw the nut part onto the bolt";
    case assembly::StepKind::place:
      return step.argument.empty()
                 ? "place the assembly on the table"
                 : "place the assembly on the table (it is " + step.argument + ")";
    case assembly::StepKind::new_part:
      return "add " + pattern_words(step.argument) + " to the table";
  }
  return "?";
}

std::string Dialog::Impl::describe_step(std::size_t index) const {
  return "Step " + std::to_string(index + 1) + " of " + std::to_string(guide_->plan.steps.size()) +
         ": " + step_text(index) + ".";
}

// Whether the observed action is the current step (its kind is).
bool Dialog::Impl::step_done(const Observed& observed) const {
  const auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  if (step.kind != assembly::StepKind::pick && step.kind != assembly::StepKind::new_part)
    return true;
  if (auto placed = g.placed.find(step.argument); placed != g.placed.end())
    return placed->second == observed.id;
  if (auto pattern = assembly::parse_part_pattern(step.argument)) {
    auto part = assembly::parse_part(observed.notation);
    return part && pattern->matches(*part);
  }
  if (auto named = stored(step.argument)) {
    auto built = assembly::parse_assembly(observed.notation);
    return built && structure_key(*named) == structure_key(*built);
  }
  return false;
}

std::string Dialog::Impl::guide_words(const std::string& notation) const {
  if (auto p = part_of(notation)) return "the " + part_words(p->colour, p->type);
  auto parsed = assembly::parse_assembly(notation);
  if (parsed && store_)
    if (auto name = store_->name_of(*parsed)) return "the " + *name;
  return std::string("that assembly");
}

std::optional<std::pair<std::size_t, bool>> Dialog::Impl::later_pick(
    const assembly::Part& part) const {
  const auto& g = *guide_;
  const auto& steps = g.plan.steps;
  bool same_bolt = true;
  for (std::size_t j = g.step + 1; j < steps.size(); ++j) {
    const auto& s = steps[j];
    if (s.kind == assembly::StepKind::screw || s.kind == assembly::StepKind::place)
      same_bolt = false;
    if (s.kind != assembly::StepKind::pick) continue;
    auto pattern = assembly::parse_part_pattern(s.argument);
    if (pattern && !g.placed.count(s.argument) && pattern->matches(part)) return {{j, same_bolt}};
  }
  return std::nullopt;
}

std::vector<std::string> Dialog::Impl::due_misc() const {
  const auto& g = *guide_;
  const auto& steps = g.plan.steps;
  std::vector<std::string> due;
  for (std::size_t j = g.step; j < steps.size(); ++j) {
    const auto& s = steps[j];
    if (s.kind == assembly::StepKind::screw || s.kind == assembly::StepKind::place) break;
    if (s.kind != assembly::StepKind::pick) continue;
    auto pattern = assembly::parse_part_pattern(s.argument);
    if (!pattern || pattern->type.empty()) continue;
    if (is_misc(pattern->colour, pattern->type)) due.push_back(pattern_words(s.argument));
  }
  return due;
}

// A mistake in guided building, by kind (dialog.hpp), with what to do about it. The kinds:
// wrong-colour (the right type), wrong-type, wrong-order (a misc part that goes on this
// bolt later), missing-part (the nut part while a misc part is still due, or a bolt closed
// or placed without it), step-skipped (an action of a later step), wrong-target (another
// assembly than the one the step picks up). "" for anything else. A pick or place with the
// wrong hand is refused by the two-hand model before it is observed: refused() explains it.
std::pair<std::string, std::string> Dialog::Impl::explain_mistake(const Observed& observed) const {
  const auto& step = guide_->plan.steps[guide_->step];
  const bool pick_due = step.kind == assembly::StepKind::pick;
  if (observed.kind == ActionKind::pick) return explain_pick(observed);
  if ((observed.kind == ActionKind::put || observed.kind == ActionKind::screw) && pick_due)
    return explain_join(observed);
  if (observed.kind == ActionKind::place && step.kind != assembly::StepKind::place &&
      !part_of(observed.notation))
    return explain_place(observed);
  return {"", "That was " + std::string(reasoning::to_string(observed.kind)) + ", but step " +
                  std::to_string(guide_->step + 1) + " asks you to " + step_text(guide_->step) +
                  "."};
}

// A pick that is not the step due: the wrong thing, or a part of a later step.
std::pair<std::string, std::string> Dialog::Impl::explain_pick(const Observed& observed) const {
  const auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  const std::string step_ref = "step " + std::to_string(g.step + 1);
  const bool pick_due = step.kind == assembly::StepKind::pick;
  const auto due_pattern = pick_due ? assembly::parse_part_pattern(step.argument)
                                    : Result<assembly::PartPattern>::failure("");
  const bool due_is_part = pick_due && due_pattern && !g.placed.count(step.argument);
  const std::string wanted =
      pick_due ? (due_is_part ? pattern_words(step.argument) : step.argument) : std::string();
  const auto part = part_of(observed.notation);
  const std::string what = guide_words(observed.notation);
  if (pick_due && !due_is_part)
    return {"wrong-target", "That is " + what + ", but " + step_ref + " asks you to pick up " +
                                step.argument + ". Put it back and take " + step.argument + "."};
  if (!part)  // an assembly where a part is due
    return {"wrong-target", "That is " + what + ", but " + step_ref + " asks for " + wanted +
                                ". Put it back and take " + wanted + "."};
  if (auto later = later_pick(*part); later && pick_due) {
    const std::string later_ref = "step " + std::to_string(later->first + 1);
    const auto function = assembly::function_of(*part);
    const bool due_misc_part = due_is_part && is_misc(due_pattern ? due_pattern->colour : "",
                                                      due_pattern ? due_pattern->type : "");
    if (later->second && due_misc_part && function == assembly::PartFunction::misc)
      return {"wrong-order", capitalise(what) + " goes on after " + wanted + " (" + later_ref +
                                 "). Put it back and take " + wanted + " first."};
    if (due_misc_part && function == assembly::PartFunction::nut)
      return {"missing-part", capitalise(what) + " closes the bolt, but " + wanted +
                                  " is not on it yet (" + step_ref + "). Put it back and take " +
                                  wanted + " first."};
    return {"step-skipped", "That is " + later_ref + "; you skipped " + step_ref + " (" +
                                step_text(g.step) + "). Put " + what + " back and take " + wanted +
                                " first."};
  }
  if (!pick_due) {
    if (later_pick(*part))
      return {"step-skipped", "You picked up " + what + " too early: " + step_ref +
                                  " asks you to " + step_text(g.step) + ". Put it back and " +
                                  step_text(g.step) + " first."};
    return {"", "You picked up " + what + ", but " + step_ref + " asks you to " +
                    step_text(g.step) + "."};
  }
  const std::string said = with_article(part_words(part->colour, part->type));
  if (due_pattern && part->type == due_pattern->type)
    return {"wrong-colour", "That is " + said + ": the right part, but " + step_ref + " asks for " +
                                wanted + ". Put it back and take " + wanted + "."};
  return {"wrong-type", "That is " + said + ", but " + step_ref + " asks for " + wanted +
                            ". Put it back and take " + wanted + "."};
}

// A Put or Screw while a pick is due: the bolt closed too early, or a part put on before
// the one due.
std::pair<std::string, std::string> Dialog::Impl::explain_join(const Observed& observed) const {
  const auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  const std::string step_ref = "step " + std::to_string(g.step + 1);
  const bool due_is_part =
      assembly::parse_part_pattern(step.argument) && !g.placed.count(step.argument);
  const std::string wanted = due_is_part ? pattern_words(step.argument) : step.argument;
  const auto due = due_misc();
  if (observed.kind == ActionKind::screw && !due.empty())
    return {"missing-part", "The bolt is closed without " + join(due, "and") +
                                ". Unscrew the nut part, put " + join(due, "and") +
                                " on the bolt, then screw the nut part back on."};
  auto built = assembly::parse_assembly(observed.notation);
  if (observed.kind == ActionKind::put && built && !built->parts().empty()) {
    const auto& last = built->parts().back();
    if (later_pick(last) && due_is_part)
      return {"wrong-order", "The " + part_words(last.colour, last.type) +
                                 " went on too early. Take the " +
                                 part_words(last.colour, last.type) + " off the bolt, then put " +
                                 wanted + " on first."};
  }
  return {"step-skipped", "That was " + std::string(reasoning::to_string(observed.kind)) +
                              ", but " + step_ref + " asks you to " + step_text(g.step) +
                              " first."};
}

// An assembly placed before its plan is done.
std::pair<std::string, std::string> Dialog::Impl::explain_place(const Observed&) const {
  const auto& step = guide_->plan.steps[guide_->step];
  const std::string step_ref = "step " + std::to_string(guide_->step + 1);
  const auto due = due_misc();
  if (!due.empty() || step.kind == assembly::StepKind::screw)
    return {"missing-part", "That is not finished yet: " +
                                (due.empty() ? std::string("the nut part is missing")
                                             : join(due, "and") + " still go" +
                                                   (due.size() == 1 ? "es" : "") + " on") +
                                ". Take it again and " + step_text(guide_->step) + "."};
  return {"step-skipped",
          "You placed it too early: " + step_ref + " asks you to " + step_text(guide_->step) + "."};
}

namespace {

// What a hand holds, for comparing hands with the plan's: the part's kind (identities and
// scene ids do not matter) or the structure key of an assembly.
std::string held_key(const reasoning::HandContent& c) {
  if (c.empty()) return "";
  auto parsed = assembly::parse_assembly(c.notation);
  if (!parsed) return c.notation;
  return parsed->is_part() ? parsed->part().kind() : structure_key(*parsed);
}

// Whether both hands hold the same things (in either hand: a plan names no hands).
bool same_hands(const reasoning::HandStates& a, const reasoning::HandStates& b) {
  std::array<std::string, 2> x{held_key(a[0]), held_key(a[1])}, y{held_key(b[0]), held_key(b[1])};
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

}  // namespace

std::optional<std::string> Dialog::Impl::back_on_plan(const Observed& observed) {
  auto& g = *guide_;
  // Only putting down or taking apart undoes done steps; any action may put a mistake right.
  const bool undoes = observed.kind == ActionKind::place || observed.kind == ActionKind::unscrew;
  for (std::size_t k = std::min(g.step + 1, g.expected.size()); k-- > 0;) {
    if (k == g.step && !g.off_plan) continue;  // nothing to put right
    if (k < g.step && !undoes) break;
    if (!same_hands(g.expected[k], scene().hands)) continue;
    const std::size_t undone_from = k, undone_to = g.step;  // steps k+1 … step undone
    g.step = k;
    g.expected.resize(k + 1);
    g.off_plan = false;
    g.advice.clear();
    g.detours.clear();
    for (auto& m : mistakes_) m.put_right = true;
    std::string lead;
    if (undone_to > undone_from)
      lead = "That undoes step" +
             (undone_to - undone_from == 1
                  ? " " + std::to_string(undone_to)
                  : "s " + std::to_string(undone_from + 1) + " to " + std::to_string(undone_to)) +
             ". ";
    else if (observed.kind == ActionKind::place)
      lead = "Good, that is back on the table. ";
    else if (observed.kind == ActionKind::unscrew)
      lead = "Good, that is undone. ";
    else
      lead = "Good, that puts it right. ";
    return lead + describe_step(g.step);
  }
  // The last of several mistakes undone: the advice of the one before is due again.
  if (!g.detours.empty() && same_hands(g.detours.back().hands, scene().hands)) {
    g.advice = g.detours.back().advice;
    g.detours.pop_back();
    if (!mistakes_.empty()) mistakes_.back().put_right = true;
    return "Good, that is undone. " + g.advice;
  }
  return std::nullopt;
}

std::string Dialog::Impl::guide_feedback(const Observed& observed) {
  auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  static const std::map<assembly::StepKind, ActionKind> kinds{
      {assembly::StepKind::pick, ActionKind::pick},
      {assembly::StepKind::put, ActionKind::put},
      {assembly::StepKind::screw, ActionKind::screw},
      {assembly::StepKind::place, ActionKind::place},
      {assembly::StepKind::new_part, ActionKind::new_part}};
  const ActionKind expected = kinds.at(step.kind);
  guide_->mistake.clear();
  if (observed.kind != expected || !step_done(observed) || g.off_plan) {
    if (auto back = back_on_plan(observed)) return *back;
  }
  if (observed.kind != expected || !step_done(observed)) {
    auto m =
        observed.kind == ActionKind::unscrew
            ? std::pair<std::string, std::string>{"", "You took " + guide_words(observed.removed) +
                                                          " off, but step " +
                                                          std::to_string(g.step + 1) +
                                                          " asks you to " + step_text(g.step) + "."}
            : explain_mistake(observed);
    guide_->mistake = m.first;
    if (g.off_plan) g.detours.push_back({g.hands, g.advice});
    g.off_plan = true;
    g.advice = m.second;
    return m.second;
  }
  if (step.kind == assembly::StepKind::place && !step.argument.empty())
    g.placed[step.argument] = observed.id;
  ++g.step;
  g.expected.resize(g.step);
  g.expected.push_back(scene().hands);
  if (g.step >= g.plan.steps.size()) {
    std::string text = "Good. That was the last step: you have built the " + g.name + ".";
    if (auto want = stored(g.name)) {
      auto built = assembly::parse_assembly(observed.notation);
      if (built) {
        auto differences = compare_assemblies(*built, *want);
        if (!differences.empty())
          text = "That was the last step, but the result is not the " + g.name + ": " +
                 join(differences, "and") + ".";
      }
    }
    guide_.reset();
    return text;
  }
  return "Good. " + describe_step(g.step);
}

std::optional<Reply> Dialog::Impl::observe(const reasoning::ActionEvent& event,
                                           const reasoning::SceneState& after) {
  Observed observed;
  observed.kind = event.kind;
  observed.id = event.id;
  observed.notation = event.kind == ActionKind::put || event.kind == ActionKind::screw ||
                              event.kind == ActionKind::unscrew
                          ? event.result
                          : event.subject;
  if (event.kind == ActionKind::unscrew) observed.removed = event.object;
  if (event.kind != ActionKind::pick && event.kind != ActionKind::put &&
      event.kind != ActionKind::screw && event.kind != ActionKind::place &&
      event.kind != ActionKind::new_part && event.kind != ActionKind::unscrew)
    return std::nullopt;  // errors, Connect and Fusion are no steps of a plan
  recency_[observed.id] = ++clock_;
  if (observed.kind != ActionKind::new_part) {
    focus_ = {observed.id};
    action_focus_ = {observed.id};  // salience (dialog.hpp): the thing of the last action
    action_when_ = clock_;
  }
  pending_.reset();  // the scene changed under the question
  if (!guide_) return std::nullopt;
  // A part added to the table is no step of the hands, unless the plan asks for it.
  if (observed.kind == ActionKind::new_part &&
      guide_->plan.steps[guide_->step].kind != assembly::StepKind::new_part)
    return std::nullopt;
  scene_ = &after;
  struct Remember {
    std::shared_ptr<Guide> guide;
    const reasoning::HandStates& hands;
    ~Remember() {
      if (guide) guide->hands = hands;
    }
  } remember{guide_, after.hands};
  Reply reply;
  reply.input = reasoning::to_json_line(event);
  reply.act = Act::guide;
  reply.referents = {observed.id};
  reply.text = guide_feedback(observed);
  const bool mistaken = guide_ && guide_->off_plan && guide_->advice == reply.text;
  if (language_ == Language::de) reply.text = German::standard().reply(reply.text);
  if (guide_) reply.mistake = guide_->mistake;
  if (!reply.mistake.empty()) reply.reason = "mistake: " + reply.mistake;
  if (mistaken) mistakes_.push_back({event.t, reply.mistake, reply.text, false});
  scene_ = nullptr;
  return reply;
}

namespace {

// The two-hand model's refusal `reason` without the parts' internal identities ("bolt#2" ->
// "bolt"); nothing when it has none.
std::optional<Reply> plain_refusal(std::string_view reason) {
  std::string text;
  const std::string why(reason);
  for (std::size_t i = 0; i < why.size(); ++i) {
    if (why[i] == '#' && i > 0 && std::isalnum(static_cast<unsigned char>(why[i - 1])) &&
        i + 1 < why.size() && std::isalnum(static_cast<unsigned char>(why[i + 1]))) {
      while (i + 1 < why.size() && std::isalnum(static_cast<unsigned char>(why[i + 1]))) ++i;
      continue;
    }
    text += why[i];
  }
  if (text == why) return std::nullopt;
  Reply reply;
  reply.act = Act::reject;
  reply.text = text;
  reply.reason = why;
  return reply;
}

}  // namespace

std::optional<Reply> Dialog::Impl::refused(const reasoning::ObservedAction& action,
                                           std::string_view reason,
                                           const reasoning::SceneState& scene) {
  // A plan that itself places a partial assembly keeps the two-hand model's reason: the
  // plan cannot be done (plan verify says the same).
  const bool plan_places =
      guide_ && guide_->plan.steps[guide_->step].kind == assembly::StepKind::place;
  if (action.kind == ActionKind::place && !plan_places) {
    // "not tightened with a nut part … (p. 44, footnote 3)" in plain words.
    std::optional<Hand> partial;
    for (Hand h : {Hand::left, Hand::right}) {
      const auto& c = scene.hands[static_cast<int>(h)];
      if (c.kind == reasoning::HandKind::partial_assembly && (!action.hand || *action.hand == h))
        partial = h;
    }
    if (partial && std::string(reason).find("partial assembly") != std::string::npos) {
      scene_ = &scene;
      const auto& c = scene.hands[static_cast<int>(*partial)];
      std::string text = capitalise(describe(thing_of(c.notation))) +
                         " is not finished: it falls apart without a nut part. Screw a cube or a "
                         "rhomb nut onto it";
      if (guide_) {
        const auto due = due_misc();
        text = capitalise(describe(thing_of(c.notation))) + " is not finished yet" +
               (due.empty() ? ""
                            : ": " + join(due, "and") + " still go" +
                                  (due.size() == 1 ? "es" : "") + " on") +
               ". Keep it in " + hand_text(*partial) + " and " + step_text(guide_->step);
      }
      text += ".";
      scene_ = nullptr;
      Reply reply;
      reply.act = Act::reject;
      reply.text = language_ == Language::de ? German::standard().reply(text) : text;
      reply.reason = std::string(reason);
      return reply;
    }
  }
  // Otherwise the two-hand model's reason, without the parts' internal identities.
  if (!guide_ || !action.hand) return plain_refusal(reason);
  const Hand named = *action.hand;
  const Hand other = named == Hand::left ? Hand::right : Hand::left;
  const auto& named_holds = scene.hands[static_cast<int>(named)];
  const auto& other_holds = scene.hands[static_cast<int>(other)];
  scene_ = &scene;
  auto words = [&](const std::string& id) {
    for (const auto& t : things())
      if (t.id == id) return describe(t);
    return std::string("it");
  };
  std::string text;
  if (action.kind == ActionKind::pick && !named_holds.empty() && other_holds.empty())
    text = capitalise(hand_text(named)) + " already holds " + words(named_holds.id) + ": take " +
           words(action.id) + " with " + hand_text(other) + ".";
  else if (action.kind == ActionKind::place && named_holds.empty() && !other_holds.empty())
    text = capitalise(hand_text(named)) + " is empty: place " + words(other_holds.id) + " with " +
           hand_text(other) + ".";
  scene_ = nullptr;
  if (text.empty()) return plain_refusal(reason);
  guide_->mistake = "wrong-hand";
  mistakes_.push_back({action.t > 0 ? action.t : scene.t, "wrong-hand", text, false});
  Reply reply;
  reply.act = Act::reject;
  reply.text = language_ == Language::de ? German::standard().reply(text) : text;
  reply.mistake = guide_->mistake;
  reply.reason = "mistake: wrong-hand (" + std::string(reason) + ")";
  return reply;
}

std::optional<GuideState> Dialog::Impl::guide_state() const {
  if (!guide_) return std::nullopt;
  GuideState state{guide_->name, guide_->plan.steps, {}, guide_->step, guide_->mistake};
  for (std::size_t i = 0; i < state.steps.size(); ++i) state.said.push_back(step_text(i));
  return state;
}

}  // namespace werkbank::dialog
