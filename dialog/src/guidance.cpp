// Guided instruction (thesis p. 135: "the dialog can provide feedback about whether the
// performed actions fit the given construction plan"): the plan of a stored assembly (or one
// made from its structure, Fig. 7.6), step by step, with feedback on every action event the
// owner of the scene reports — events its two-hand model (reasoning/) has applied already.
#include "dialog_internal.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::dialog {

using namespace wording;

Reply Dialog::start_guide(const std::string& name, Reply reply) {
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
  guide_ = guide;
  reply.act = Act::guide;
  reply.text = "Let's build the " + name + " (" + std::to_string(guide_->plan.steps.size()) +
               " steps). " + describe_step(0);
  reply.reason = origin;
  return reply;
}

std::string Dialog::step_text(std::size_t index) const {
  const auto& step = guide_->plan.steps[index];
  auto pattern_words = [](const std::string& argument) {
    auto pattern = assembly::parse_part_pattern(argument);
    if (!pattern) return argument;
    return with_article(part_words(pattern->colour, pattern->type));
  };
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

std::string Dialog::describe_step(std::size_t index) const {
  return "Step " + std::to_string(index + 1) + " of " + std::to_string(guide_->plan.steps.size()) +
         ": " + step_text(index) + ".";
}

std::string Dialog::guide_feedback(const Observed& observed) {
  auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  const std::size_t number = g.step + 1;
  auto observed_words = [&] {
    auto parsed = assembly::parse_assembly(observed.notation);
    if (parsed && parsed->is_part())
      return with_article(part_words(parsed->part().colour, parsed->part().type));
    if (parsed && store_)
      if (auto name = store_->name_of(*parsed)) return "the " + *name;
    return std::string("an assembly");
  };
  static const std::map<assembly::StepKind, ActionKind> kinds{
      {assembly::StepKind::pick, ActionKind::pick},
      {assembly::StepKind::put, ActionKind::put},
      {assembly::StepKind::screw, ActionKind::screw},
      {assembly::StepKind::place, ActionKind::place},
      {assembly::StepKind::new_part, ActionKind::new_part}};
  const ActionKind expected = kinds.at(step.kind);
  auto step_ref = "step " + std::to_string(number);
  if (observed.kind != expected) {
    if (observed.kind == ActionKind::pick && expected != ActionKind::pick)
      return "You picked up " + observed_words() + ", but " + step_ref + " asks you to " +
             step_text(g.step) + ".";
    return "That was " + std::string(reasoning::to_string(observed.kind)) + ", but " + step_ref +
           " asks you to " + step_text(g.step) + ".";
  }
  if (step.kind == assembly::StepKind::pick || step.kind == assembly::StepKind::new_part) {
    bool ok = false;
    if (auto placed = g.placed.find(step.argument); placed != g.placed.end()) {
      ok = placed->second == observed.id;
    } else if (auto pattern = assembly::parse_part_pattern(step.argument)) {
      auto part = assembly::parse_part(observed.notation);
      ok = part && pattern->matches(*part);
    } else if (auto named = stored(step.argument)) {
      auto built = assembly::parse_assembly(observed.notation);
      ok = built && structure_key(*named) == structure_key(*built);
    }
    if (!ok) {
      std::string wanted = step_text(g.step);
      const std::string prefix = step.kind == assembly::StepKind::pick ? "pick up " : "add ";
      if (wanted.rfind(prefix, 0) == 0) wanted = wanted.substr(prefix.size());
      if (step.kind == assembly::StepKind::new_part && wanted.size() > 13)
        wanted = wanted.substr(0, wanted.size() - 13);  // " to the table"
      return "That is " + observed_words() + ", but " + step_ref + " asks for " + wanted + ".";
    }
  }
  if (step.kind == assembly::StepKind::place && !step.argument.empty())
    g.placed[step.argument] = observed.id;
  ++g.step;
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

std::optional<Reply> Dialog::observe(const reasoning::ActionEvent& event,
                                     const reasoning::SceneState& after) {
  Observed observed;
  observed.kind = event.kind;
  observed.id = event.id;
  observed.notation = event.kind == ActionKind::put || event.kind == ActionKind::screw
                          ? event.result
                          : event.subject;
  if (event.kind != ActionKind::pick && event.kind != ActionKind::put &&
      event.kind != ActionKind::screw && event.kind != ActionKind::place &&
      event.kind != ActionKind::new_part)
    return std::nullopt;  // errors, Connect and Fusion are no steps of a plan
  recency_[observed.id] = ++clock_;
  if (observed.kind != ActionKind::new_part) focus_ = {observed.id};
  pending_.reset();  // the scene changed under the question
  if (!guide_) return std::nullopt;
  // A part added to the table is no step of the hands, unless the plan asks for it.
  if (observed.kind == ActionKind::new_part &&
      guide_->plan.steps[guide_->step].kind != assembly::StepKind::new_part)
    return std::nullopt;
  scene_ = &after;
  Reply reply;
  reply.input = reasoning::to_json_line(event);
  reply.act = Act::guide;
  reply.referents = {observed.id};
  reply.text = guide_feedback(observed);
  scene_ = nullptr;
  return reply;
}

}  // namespace werkbank::dialog
