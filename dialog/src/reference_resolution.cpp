// Reference resolution: what a noun phrase refers to among the table items and the hand
// contents (thesis p. 42, 135: "the red bolt" may be on the table or already in a hand),
// and the replies when it refers to nothing or to several things (a clarification question
// that asks by the shortest distinguishing description).
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "dialog_internal.hpp"
#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::dialog {

using namespace wording;

namespace {

// The candidates that lie on the table (not in a hand).
std::vector<Thing> lying_on_table(const std::vector<Thing>& candidates) {
  std::vector<Thing> out;
  for (const auto& t : candidates)
    if (!t.hand) out.push_back(t);
  return out;
}

// Smaller is further towards `side` (left, right, near, far); left for any other value.
double extreme_key(const Thing& t, Extreme side) {
  switch (side) {
    case Extreme::rightmost:
      return -t.x;
    case Extreme::nearest:
      return t.y;
    case Extreme::farthest:
      return -t.y;
    default:
      return t.x;
  }
}

// Keeps the candidates for which `predicate` holds.
template <typename Predicate>
void keep_if(std::vector<Thing>& c, Predicate predicate) {
  c.erase(std::remove_if(c.begin(), c.end(), [&](const Thing& t) { return !predicate(t); }),
          c.end());
}

const Thing* by_id(const std::vector<Thing>& all, const std::string& id) {
  for (const auto& t : all)
    if (t.id == id) return &t;
  return nullptr;
}

const Thing* only_assembly(const std::vector<Thing>& all) {
  const Thing* only = nullptr;
  int count = 0;
  for (const auto& a : all)
    if (a.is_assembly()) {
      only = &a;
      ++count;
    }
  return count == 1 ? only : nullptr;
}

// Whether the part has the description's part attributes (type, colour, holes, head).
bool part_matches(const NounPhrase& description, const assembly::Part& p) {
  if (!description.types.empty()) {
    const bool any_bolt =
        p.type == "bolt" &&
        std::any_of(description.types.begin(), description.types.end(),
                    [](const std::string& t) { return t.find("bolt") != std::string::npos; });
    if (!any_bolt && std::find(description.types.begin(), description.types.end(), p.type) ==
                         description.types.end())
      return false;
  }
  if (!description.colour.empty() && p.colour != description.colour) return false;
  const auto* type = assembly::type_of(p);
  if (description.holes > 0 && (!type || type->holes != description.holes)) return false;
  if (!description.head.empty() && (!type || type->head != description.head)) return false;
  return true;
}

// A part attribute: the part itself, or (when no single part matches) the bolt of a
// partial assembly that can still take parts ("the red bolt" after a ring went on it).
// Without part attributes a catalogue noun keeps the parts.
void keep_by_part(const NounPhrase& np, const NounPhrase& description, std::vector<Thing>& c) {
  const bool part_attributes = !description.types.empty() || !description.colour.empty() ||
                               description.holes > 0 || !description.head.empty();
  if (!part_attributes) {
    if (description.part_only && np.name.empty())
      keep_if(c, [](const Thing& t) { return t.part() != nullptr; });
    return;
  }
  auto direct = c;
  keep_if(direct, [&](const Thing& t) { return t.part() && part_matches(description, *t.part()); });
  if (!direct.empty()) {
    c = std::move(direct);
    return;
  }
  keep_if(c, [&](const Thing& t) {
    return t.is_assembly() && t.structure->free_ports().can_be_bolt() &&
           !t.structure->parts().empty() &&
           assembly::function_of(t.structure->parts().front()) == assembly::PartFunction::bolt &&
           part_matches(description, t.structure->parts().front()) &&
           std::all_of(
               description.types.begin(), description.types.end(),
               [](const std::string& type) { return type.find("bolt") != std::string::npos; });
  });
}

// Whether `t` stands in the relation (left of, behind, next to, between …) to the landmarks;
// nearest / farthest hold for every candidate (chosen by distance afterwards).
bool related(const NounPhrase& np, const Thing& t, const std::vector<Thing>& landmarks,
             const std::vector<Thing>& second, double near) {
  if (np.relation == Relation::nearest_to || np.relation == Relation::farthest_from) return true;
  if (np.relation == Relation::between) {
    for (const auto& a : landmarks)
      for (const auto& b : second) {
        const double dx = b.x - a.x, dy = b.y - a.y, length2 = dx * dx + dy * dy;
        if (length2 <= 0) continue;
        const double s = ((t.x - a.x) * dx + (t.y - a.y) * dy) / length2;
        const double off = std::abs((t.x - a.x) * dy - (t.y - a.y) * dx) / std::sqrt(length2);
        if (s > 0 && s < 1 && off <= near) return true;
      }
    return false;
  }
  for (const auto& l : landmarks) {
    switch (np.relation) {
      case Relation::left_of:
        if (t.x < l.x) return true;
        break;
      case Relation::right_of:
        if (t.x > l.x) return true;
        break;
      case Relation::in_front_of:
        if (t.y < l.y) return true;
        break;
      case Relation::behind:
        if (t.y > l.y) return true;
        break;
      case Relation::next_to:
        if (std::hypot(t.x - l.x, t.y - l.y) <= near) return true;
        break;
      default:
        break;
    }
  }
  return false;
}

// "the longest bar", "the smallest part": sizes from the catalogue; things without that
// size (an assembly has no length) drop out when others have one. Equal sizes keep every
// candidate (a question follows).
void keep_by_size(const NounPhrase& np, std::vector<Thing>& c,
                  std::optional<double> (*size_of)(const Thing&, bool)) {
  if (np.size == Size::none || c.size() <= 1) return;
  const bool length = np.size == Size::longest || np.size == Size::shortest;
  const bool most = np.size == Size::longest || np.size == Size::biggest;
  std::optional<double> best;
  for (const auto& t : c)
    if (auto v = size_of(t, length))
      best = !best ? *v : most ? std::max(*best, *v) : std::min(*best, *v);
  if (best) keep_if(c, [&](const Thing& t) { return size_of(t, length) == best; });
}

// "the second bolt from the left": count the candidates on the table from that side.
Resolution by_ordinal(const NounPhrase& np, const std::vector<Thing>& c) {
  Resolution r;
  std::vector<Thing> on_table = lying_on_table(c);
  const Extreme side = np.extreme == Extreme::none ? Extreme::leftmost : np.extreme;
  std::stable_sort(on_table.begin(), on_table.end(), [&](const Thing& a, const Thing& b) {
    return extreme_key(a, side) < extreme_key(b, side);
  });
  const auto n = static_cast<std::size_t>(np.ordinal);
  if (on_table.size() < n) {
    r.problem = on_table.empty() ? "There is no " + np_words(np) + "."
                                 : "There " + std::string(on_table.size() == 1 ? "is" : "are") +
                                       " only " + number_word(on_table.size()) + " on the table.";
    return r;
  }
  r.matches = {on_table[n - 1]};
  return r;
}

// Superlatives ("the leftmost", "the middle one") are about table positions; hands count
// only when nothing is on the table.
void keep_extreme(const NounPhrase& np, std::vector<Thing>& c) {
  if (np.extreme == Extreme::none || c.size() <= 1) return;
  if (auto on_table = lying_on_table(c); !on_table.empty()) c = std::move(on_table);
  auto key = [&](const Thing& t) { return extreme_key(t, np.extreme); };
  if (np.extreme == Extreme::middle) {
    std::sort(c.begin(), c.end(), [&](const Thing& a, const Thing& b) { return a.x < b.x; });
    if (c.size() % 2 == 1)
      c = {c[c.size() / 2]};
    else
      c = {c[c.size() / 2 - 1], c[c.size() / 2]};
    return;
  }
  double best = key(c.front());
  for (const auto& t : c) best = std::min(best, key(t));
  keep_if(c, [&](const Thing& t) { return key(t) <= best; });
}

}  // namespace

// The steps: a pronoun, else the candidates narrowed by "other", name, part attributes,
// kind, hand or table, a spatial relation, size, then an ordinal or a superlative.
Resolution Dialog::Impl::resolve(const NounPhrase& np, const std::vector<Thing>& all,
                                 bool for_naming, int depth) const {
  if (np.pronoun == Pronoun::it || np.pronoun == Pronoun::this_one)
    return resolve_pronoun(np, all, for_naming);
  if (np.pronoun == Pronoun::both) return resolve_both(np, all);
  std::vector<Thing> c = all;
  const NounPhrase description = np.pronoun == Pronoun::other ? keep_other(np, c) : np;
  if (!np.name.empty()) keep_named(np.name, c);
  keep_by_part(np, description, c);
  if (description.assembly_only) keep_if(c, [](const Thing& t) { return t.is_assembly(); });
  if (np.hand) keep_if(c, [&](const Thing& t) { return t.hand == np.hand; });
  if (np.held) keep_if(c, [](const Thing& t) { return t.hand.has_value(); });
  if (np.on_table) keep_if(c, [](const Thing& t) { return !t.hand.has_value(); });
  Resolution r;
  if (np.relation != Relation::none && np.landmark && !keep_related(np, all, depth, c, r.problem))
    return r;
  keep_by_size(np, c, &Impl::size_of);
  if (np.ordinal > 0) return by_ordinal(np, c);
  keep_extreme(np, c);
  r.matches = std::move(c);
  return r;
}

// "it", "this", "that (one)": the salience order (dialog.hpp); naming prefers the assembly
// placed, taken or mentioned last.
Resolution Dialog::Impl::resolve_pronoun(const NounPhrase& np, const std::vector<Thing>& all,
                                         bool for_naming) const {
  auto most_recent = [&](bool assemblies_only) -> const Thing* {
    const Thing* best = nullptr;
    long best_time = -1;
    for (const auto& t : all) {
      if (assemblies_only && !t.is_assembly()) continue;
      auto it = recency_.find(t.id);
      const long when = it == recency_.end() ? -1 : it->second;
      if (when > best_time) {
        best_time = when;
        best = &t;
      }
    }
    return best_time >= 0 ? best : nullptr;
  };
  Resolution r;
  const Thing* t = nullptr;
  if (for_naming) t = most_recent(true);
  // Nothing was placed, taken or mentioned yet: the only assembly there is.
  if (!t && for_naming) t = only_assembly(all);
  // The salience order (dialog.hpp): the object of the last instruction or observed action,
  // then the last answer's one referent, then what the person holds.
  if (!t) {
    for (const auto& id : salient(all, 1))
      if ((t = by_id(all, id))) break;
  }
  if (!t) t = most_recent(false);
  // Nothing was placed, taken or mentioned yet: "this" is the only assembly there is.
  if (!t && np.pronoun == Pronoun::this_one) t = only_assembly(all);
  if (!t) {
    r.problem =
        "I don't know yet what '" + core::printable(from_system_side(np.text), 40) + "' refers to.";
    return r;
  }
  r.matches.push_back(*t);
  return r;
}

// "both", "the two": the two salient things.
Resolution Dialog::Impl::resolve_both(const NounPhrase& np, const std::vector<Thing>& all) const {
  Resolution r;
  for (const auto& id : salient(all, 2))
    if (const Thing* t = by_id(all, id)) r.matches.push_back(*t);
  if (r.matches.size() != 2) {
    r.matches.clear();
    r.problem = "I don't know which two things '" + from_system_side(np.text) + "' means.";
  }
  return r;
}

NounPhrase Dialog::Impl::keep_other(const NounPhrase& np, std::vector<Thing>& c) const {
  keep_if(c, [&](const Thing& t) {
    return std::find(focus_.begin(), focus_.end(), t.id) == focus_.end();
  });
  NounPhrase description = np;
  if (last_np_ && np.types.empty() && np.colour.empty() && np.holes == 0 && np.head.empty() &&
      !np.assembly_only) {
    // "the other one" after "the yellow cube": another cube, whatever its colour.
    description.types = last_np_->types;
    description.assembly_only = last_np_->assembly_only;
    description.part_only = last_np_->part_only;
  }
  return description;
}

// By structure: the canonical key of the stored assembly (any of its names); without a
// stored one, by the name the store gives the thing.
void Dialog::Impl::keep_named(const std::string& name, std::vector<Thing>& c) const {
  std::string key;
  if (auto named = stored(name)) key = structure_key(*named);
  keep_if(c, [&](const Thing& t) {
    if (!t.is_assembly()) return false;
    if (!key.empty()) return structure_key(*t.structure) == key;
    auto given = name_of(t);
    return given && folded_equal(*given, name);
  });
}

// A landmark is anything on the table or in the hands, not only the candidates (the answer
// to a clarification question may name a part outside them), and lies on the table.
bool Dialog::Impl::landmark_of(const NounPhrase& l, const std::vector<Thing>& everything, int depth,
                               Resolution& out) const {
  out = resolve(l, everything, false, depth + 1);
  if (!out.problem.empty()) return false;
  if (out.matches.empty()) {
    out.problem = "There is no " + np_words(l) + " on the table or in your hands.";
    return false;
  }
  std::erase_if(out.matches, [](const Thing& t) { return t.hand.has_value(); });
  if (out.matches.empty()) {
    out.problem = "The " + np_words(l) + " is in your hand, not on the table.";
    return false;
  }
  return true;
}

bool Dialog::Impl::keep_related(const NounPhrase& np, const std::vector<Thing>& all, int depth,
                                std::vector<Thing>& c, std::string& problem) const {
  if (depth > 4) {
    problem = "That description is nested too deeply for me.";
    return false;
  }
  const std::vector<Thing> everything = scene_ ? things() : all;
  Resolution landmark, second;
  if (!landmark_of(*np.landmark, everything, depth, landmark)) {
    problem = landmark.problem;
    return false;
  }
  if (np.landmark2 && !landmark_of(*np.landmark2, everything, depth, second)) {
    problem = second.problem;
    return false;
  }
  auto is_landmark = [&](const Thing& t) {
    for (const auto* set : {&landmark.matches, &second.matches})
      for (const auto& l : *set)
        if (l.id == t.id) return true;
    return false;
  };
  const double near = lexicon_.options().near_distance;
  keep_if(c, [&](const Thing& t) {
    return !t.hand && !is_landmark(t) && related(np, t, landmark.matches, second.matches, near);
  });
  if ((np.relation == Relation::nearest_to || np.relation == Relation::farthest_from) &&
      !c.empty()) {
    auto distance = [&](const Thing& t) {
      double best = 1e300;
      for (const auto& l : landmark.matches)
        best = std::min(best, std::hypot(t.x - l.x, t.y - l.y));
      return best;
    };
    const bool nearest = np.relation == Relation::nearest_to;
    double best = distance(c.front());
    for (const auto& t : c)
      best = nearest ? std::min(best, distance(t)) : std::max(best, distance(t));
    keep_if(c, [&](const Thing& t) { return distance(t) == best; });
  }
  return true;
}

// Resolves one slot of an utterance: a thing (out), or a reply (no match, a problem, or a
// question, which becomes the open question).
std::optional<Reply> Dialog::Impl::resolve_slot(const Turn& turn, const NounPhrase& np,
                                                const std::optional<std::string>& bound,
                                                bool object_slot, bool for_naming,
                                                const Thing*& out) {
  if (bound) {
    out = turn.find(*bound);
    if (out) return std::nullopt;
  }
  auto r = resolve(np, turn.all, for_naming);
  if (!r.problem.empty()) {
    Reply failed = turn.reply;
    failed.act = Act::reject;
    failed.text = r.problem;
    return failed;
  }
  if (r.matches.empty()) return no_match(np, "", turn.reply);
  if (r.matches.size() > 1) {
    Reply question = clarify(np, r.matches, turn.reply);
    auto pending = std::make_shared<Pending>();
    pending->utterance = turn.u;
    pending->object_slot = object_slot;
    pending->bound_object = object_slot ? std::nullopt : turn.bound_object;
    pending->candidates = question.candidates;
    pending->np = np;
    pending->question = question.text;
    pending_ = pending;
    last_np_ = np;
    return question;
  }
  out = turn.find(r.matches.front().id);
  last_np_ = np;
  return std::nullopt;
}

Reply Dialog::Impl::no_match(const NounPhrase& np, const std::string& extra, Reply reply) {
  reply.act = Act::reject;
  std::string where = " on the table or in your hands";
  if (np.hand)
    where = " in your " + std::string(to_string(*np.hand)) + " hand";
  else if (np.held)
    where = " in your hands";
  else if (np.on_table)
    where = " on the table";
  if (!np.name.empty()) {
    const bool known = stored(np.name).has_value();
    reply.text = known ? "The " + np.name + " is not" + where + "."
                       : "I don't know an assembly called '" + core::printable(np.name, 40) + "'.";
  } else if (np.held && np.noun.empty() && np.colour.empty() && np.holes == 0 && np.head.empty()) {
    // "what I am holding" when nothing is held.
    reply.text = np.hand ? capitalise(hand_text(*np.hand)) + " is empty."
                         : std::string("You are not holding anything.");
  } else {
    std::string words = np_words(np);
    // "the one in my left hand": say what was asked for, without repeating the place.
    reply.text = "There is no " + words + (np.hand || np.held || np.on_table ? "" : where) + ".";
    if (np.hand || np.held || np.on_table) reply.text = "There is no " + words + ".";
    if (np.pronoun == Pronoun::other) reply.text = "There is no other one.";
  }
  reply.text += extra;
  reply.reason = "no scene item matches '" + np.text + "'";
  return reply;
}

namespace {

// "left", "right" or "middle": where a candidate lies among the candidates on the table
// (`on_table`, sorted from left to right), when that tells it apart; else "".
std::string position_word(const Thing& t, const std::vector<const Thing*>& on_table) {
  if (t.hand || on_table.size() < 2) return "";
  const auto at = std::find(on_table.begin(), on_table.end(), &t) - on_table.begin();
  if (at == 0 && on_table[0]->x < on_table[1]->x) return "left";
  const auto last = static_cast<std::ptrdiff_t>(on_table.size()) - 1;
  if (at == last && on_table[last]->x > on_table[last - 1]->x) return "right";
  if (on_table.size() == 3 && at == 1 && on_table[0]->x < on_table[1]->x &&
      on_table[1]->x < on_table[2]->x)
    return "middle";
  return "";
}

}  // namespace

Reply Dialog::Impl::clarify(const NounPhrase& np, const std::vector<Thing>& candidates,
                            Reply reply) {
  reply.act = Act::clarify;
  for (const auto& t : candidates) reply.candidates.push_back(t.id);
  // For each candidate the shortest description that fits it and no other candidate:
  // colour, type, colour and type, place, colour and place, position on the table.
  auto colour = [](const Thing& t) { return t.part() ? t.part()->colour : std::string(); };
  auto type = [](const Thing& t) { return t.part() ? type_words(t.part()->type) : std::string(); };
  auto place = [](const Thing& t) {
    return t.hand ? "in your " + std::string(to_string(*t.hand)) + " hand"
                  : std::string("on the table");
  };
  std::vector<const Thing*> on_table;
  for (const auto& t : candidates)
    if (!t.hand) on_table.push_back(&t);
  std::sort(on_table.begin(), on_table.end(),
            [](const Thing* a, const Thing* b) { return a->x < b->x; });
  auto position = [&](const Thing& t) { return position_word(t, on_table); };
  using Describe = std::function<std::string(const Thing&)>;
  const std::vector<std::pair<std::string, Describe>> ways{
      {"colour",
       [&](const Thing& t) { return colour(t).empty() ? "" : "the " + colour(t) + " one"; }},
      {"type", [&](const Thing& t) { return type(t).empty() ? "" : "the " + type(t); }},
      {"colour and type",
       [&](const Thing& t) {
         return t.part() ? "the " + part_words(t.part()->colour, t.part()->type) : "";
       }},
      {"place", [&](const Thing& t) { return "the one " + place(t); }},
      {"colour and place",
       [&](const Thing& t) {
         return colour(t).empty() ? "" : "the " + colour(t) + " one " + place(t);
       }},
      {"position",
       [&](const Thing& t) { return position(t).empty() ? "" : "the " + position(t) + " one"; }},
  };
  std::vector<std::string> options;
  std::set<std::string> used_ways;
  for (const auto& t : candidates) {
    std::string chosen;
    for (const auto& way_and_description : ways) {
      // Not a structured binding: the lambda below captures it (clang 14 cannot).
      const std::string& way = way_and_description.first;
      const Describe& describe_by = way_and_description.second;
      const std::string mine = describe_by(t);
      if (mine.empty()) continue;
      const bool unique = std::none_of(candidates.begin(), candidates.end(), [&](const Thing& o) {
        return o.id != t.id && describe_by(o) == mine;
      });
      if (unique) {
        chosen = mine;
        used_ways.insert(way);
        break;
      }
    }
    if (chosen.empty()) {
      chosen = "the one at " + coordinates(t.x, t.y);
      used_ways.insert("coordinates");
    }
    options.push_back(chosen);
  }
  std::string how;
  for (const auto& w : used_ways) how += (how.empty() ? "" : ", ") + w;
  std::string noun = np.noun.empty() || np.noun == "one" ? "one" : np.noun;
  if (!np.name.empty()) noun = np.name;
  reply.text = "Which " + noun + ": " + join(options, "or") + "?";
  reply.reason =
      std::to_string(candidates.size()) + " things match '" + np.text + "'; asking by " + how;
  return reply;
}

}  // namespace werkbank::dialog
