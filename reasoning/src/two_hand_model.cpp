// The two-hand model of thesis p. 42 and the Put/Screw preconditions of Fig. 2.12.
#include "werkbank/reasoning/two_hand_model.hpp"

#include <cassert>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::reasoning {

Held Held::of(assembly::Assembly structure, std::string id) {
  Held h;
  h.label = assembly::print_notation(structure);
  h.structure = std::move(structure);
  h.id = std::move(id);
  return h;
}

Held Held::unknown(std::string label, std::string id) {
  Held h;
  h.label = std::move(label);
  h.id = std::move(id);
  return h;
}

HandKind Held::kind() const {
  if (!structure) return HandKind::unknown;
  if (structure->is_part()) return HandKind::part;
  if (structure->is_partial()) return HandKind::partial_assembly;
  return HandKind::complete_assembly;
}

std::optional<Hand> TwoHandModel::first_empty() const {
  if (!hands_[0]) return Hand::left;
  if (!hands_[1]) return Hand::right;
  return std::nullopt;
}

void TwoHandModel::take(Hand h, Held held) {
  assert(is_empty(h) && "TwoHandModel::take into a full hand");
  hands_[static_cast<int>(h)] = std::move(held);
}

Held TwoHandModel::release(Hand h) {
  assert(!is_empty(h) && "TwoHandModel::release of an empty hand");
  Held held = std::move(*hands_[static_cast<int>(h)]);
  hands_[static_cast<int>(h)].reset();
  return held;
}

Result<Hand> TwoHandModel::picking_hand(std::optional<Hand> named) const {
  if (named) {
    if (const auto& held = hand(*named))
      return Result<Hand>::failure("the " + std::string(to_string(*named)) +
                                   " hand already holds " + held->label);
    return *named;
  }
  if (auto empty = first_empty()) return *empty;
  return Result<Hand>::failure("both hands are full (" + describe(states()) + ")");
}

Result<Hand> TwoHandModel::placing_hand(std::optional<Hand> named) const {
  auto complete = [this](Hand h) {
    const auto& held = hand(h);
    return held && held->structure && held->structure->is_complete();
  };
  std::optional<Hand> chosen = named;
  if (chosen) {
    if (is_empty(*chosen))
      return Result<Hand>::failure("the " + std::string(to_string(*chosen)) + " hand is empty");
  } else if (both_empty()) {
    return Result<Hand>::failure("both hands are empty");
  } else if (!both_full()) {
    chosen = is_empty(Hand::left) ? Hand::right : Hand::left;
  } else if (complete(Hand::left) != complete(Hand::right)) {
    chosen = complete(Hand::left) ? Hand::left : Hand::right;
  } else {
    return Result<Hand>::failure("both hands are full (" + describe(states()) +
                                 "): say which hand places");
  }
  const Held& held = *hand(*chosen);
  // p. 44, footnote 3: what is placed is a part or a complete assembly.
  if (held.structure && held.structure->is_partial())
    return Result<Hand>::failure("the " + std::string(to_string(*chosen)) +
                                 " hand holds the partial assembly " + held.label +
                                 ", which is not tightened with a nut part: only a part or a "
                                 "complete assembly is placed (p. 44, footnote 3)");
  return *chosen;
}

std::string TwoHandModel::result_id(const Connection& connection, std::string fresh) const {
  const auto& bolt = hand(connection.bolt_hand);
  if (bolt && !bolt->id.empty() && bolt->id.front() == 'a') return bolt->id;
  return fresh;
}

Result<Connection> TwoHandModel::connect(ConnectMode mode, std::optional<Hand> bolt_hand) const {
  if (!both_full())
    return Result<Connection>::failure("Put and Screw need a part or assembly in each hand (" +
                                       describe(states()) + ")");
  const Held& l = *hands_[0];
  const Held& r = *hands_[1];
  const std::string holding = "the hands hold " + l.label + " and " + r.label;
  if (!l.structure || !r.structure)
    return Result<Connection>::failure(holding + ", and " + (!l.structure ? l.label : r.label) +
                                       " is not a part the catalogue knows");
  std::string reasons;
  auto attempt = [&](ActionKind kind, Hand bolt) -> std::optional<Connection> {
    if (bolt_hand && bolt != *bolt_hand) return std::nullopt;
    const Held& b = *hands_[static_cast<int>(bolt)];
    const Held& o = *hands_[static_cast<int>(other(bolt))];
    auto made = kind == ActionKind::put ? assembly::put(*b.structure, *o.structure)
                                        : assembly::screw(*b.structure, *o.structure);
    if (made) return Connection{kind, bolt, std::move(made).value(), b.label, o.label};
    reasons += std::string(reasons.empty() ? "" : "; ") + std::string(to_string(kind)) + " " +
               o.label + " onto " + b.label + ": " + made.error().message;
    return std::nullopt;
  };
  // Fig. 2.12: Put needs a BOLT-PART and a MISC-PART, Screw a BOLT-PART and a NUT-PART.
  if (mode != ConnectMode::screw_only) {
    for (Hand bolt : {Hand::left, Hand::right})
      if (auto c = attempt(ActionKind::put, bolt)) return *c;
  }
  if (mode != ConnectMode::put_only) {
    for (Hand bolt : {Hand::left, Hand::right})
      if (auto c = attempt(ActionKind::screw, bolt)) return *c;
  }
  return Result<Connection>::failure(holding + ", which cannot be connected (" + reasons + ")");
}

void TwoHandModel::apply(const Connection& connection, std::string id) {
  hands_[static_cast<int>(other(connection.bolt_hand))].reset();
  hands_[static_cast<int>(connection.bolt_hand)] = Held::of(connection.result, std::move(id));
}

Result<Disconnection> TwoHandModel::disconnect(std::optional<Hand> named) const {
  using R = Result<Disconnection>;
  auto composite = [this](Hand h) {
    const auto& held = hand(h);
    return held && held->structure && !held->structure->is_part();
  };
  std::optional<Hand> chosen = named;
  if (!chosen) {
    if (both_empty()) return R::failure("both hands are empty: there is nothing to unscrew");
    if (both_full())
      return R::failure("both hands are full (" + describe(states()) +
                        "): put one thing down first, the part that comes off needs a hand");
    chosen = is_empty(Hand::left) ? Hand::right : Hand::left;
  }
  const std::string name(to_string(*chosen));
  if (is_empty(*chosen)) return R::failure("the " + name + " hand is empty");
  const Held& held = *hand(*chosen);
  if (!composite(*chosen))
    return R::failure("the " + name + " hand holds " + held.label +
                      (held.structure ? ", a single part: there is nothing to unscrew"
                                      : ", which the catalogue does not know"));
  if (!is_empty(other(*chosen)))
    return R::failure("the " + std::string(to_string(other(*chosen))) + " hand already holds " +
                      hand(other(*chosen))->label +
                      ": the part that comes off needs an empty hand");
  const auto& a = *held.structure;
  // The outermost component: the nut part of a complete assembly, else the last misc part.
  const auto& components = a.components();
  std::vector<assembly::Assembly> kept(components.begin(), components.end() - 1);
  std::vector<int> functions;
  for (std::size_t i = 0; i + 1 < components.size(); ++i)
    functions.push_back(components[i].is_part() ? -1 : a.function_part(i));
  Disconnection d;
  d.assembly_hand = *chosen;
  d.assembly_label = held.label;
  d.was_complete = a.is_complete();
  d.removed = components.back();
  if (kept.size() == 1) {
    d.rest = kept.front();
  } else {
    auto rest = assembly::Assembly::compose(std::move(kept), std::move(functions), false);
    if (!rest)
      return R::failure("the " + name + " hand holds " + held.label +
                        ", which cannot be taken apart: " + rest.error().message);
    d.rest = std::move(rest).value();
  }
  return d;
}

void TwoHandModel::apply(const Disconnection& d, std::string rest_id, std::string removed_id) {
  hands_[static_cast<int>(d.assembly_hand)] = Held::of(d.rest, std::move(rest_id));
  hands_[static_cast<int>(other(d.assembly_hand))] = Held::of(d.removed, std::move(removed_id));
}

HandStates TwoHandModel::states() const {
  HandStates states;
  for (int i = 0; i < 2; ++i) {
    if (!hands_[i]) continue;
    states[i].kind = hands_[i]->kind();
    states[i].id = hands_[i]->id;
    states[i].notation = hands_[i]->label;
  }
  return states;
}

}  // namespace werkbank::reasoning
