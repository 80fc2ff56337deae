// The text dialog: acts, reference resolution, clarification, naming, guidance (dialog.hpp).
#include "werkbank/dialog/dialog.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/verification.hpp"

namespace werkbank::dialog {

using assembly::Assembly;
using reasoning::ActionKind;

std::string_view to_string(Act act) {
  switch (act) {
    case Act::instruction:
      return "instruction";
    case Act::answer:
      return "answer";
    case Act::naming:
      return "naming";
    case Act::clarify:
      return "clarify";
    case Act::reject:
      return "reject";
    case Act::unknown:
      return "unknown";
    case Act::guide:
      return "guide";
  }
  return "?";
}

std::string to_json(const Reply& reply) {
  nlohmann::ordered_json j;  // keys in the documented order
  // Input may hold any bytes; invalid UTF-8 is replaced when dumped.
  j["input"] = reply.input;
  j["reply"] = reply.text;
  j["act"] = std::string(to_string(reply.act));
  j["referents"] = reply.referents;
  if (reply.action)
    j["action"] = {
        {"verb", reply.action->verb},
        {"object", reply.action->object},
        {"target", reply.action->target.empty() ? nlohmann::ordered_json(nullptr)
                                                : nlohmann::ordered_json(reply.action->target)}};
  else
    j["action"] = nullptr;
  if (reply.act == Act::clarify) j["candidates"] = reply.candidates;
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

// One thing the person can refer to: a table item or a hand content.
struct Dialog::Thing {
  std::string id, notation;
  std::optional<Hand> hand;  // empty: on the table
  double x = 0, y = 0;
  std::optional<Assembly> structure;
  bool is_assembly() const { return structure && !structure->is_part(); }
  const assembly::Part* part() const {
    return structure && structure->is_part() ? &structure->part() : nullptr;
  }
};

struct Dialog::Pending {
  Utterance utterance;
  bool object_slot = true;  // which slot the question is about
  std::optional<std::string> bound_object;
  std::vector<std::string> candidates;
  NounPhrase np;
  std::string question;
};

struct Dialog::Guide {
  std::string name;
  assembly::Plan plan;
  std::size_t step = 0;
  std::map<std::string, std::string> placed;  // name given by a place step -> scene id
};

struct Dialog::Resolution {
  std::vector<Thing> matches;
  std::string problem;  // a reply when resolution failed for another reason than no match
};

namespace {

std::string type_words(const std::string& type) {
  static const std::map<std::string, std::string> words{{"round-bolt", "round bolt"},
                                                        {"hexagon-bolt", "hexagon bolt"},
                                                        {"bar3", "three-hole bar"},
                                                        {"bar5", "five-hole bar"},
                                                        {"bar7", "seven-hole bar"},
                                                        {"rhomb-nut", "rhomb nut"},
                                                        {"bolt", "bolt"}};
  auto it = words.find(type);
  return it == words.end() ? type : it->second;
}

// "red round bolt", "three-hole bar" (a colour that every part of the type has is left out).
std::string part_words(const std::string& colour, const std::string& type) {
  const auto* t = assembly::Catalogue::standard().find_type(type);
  const bool one_colour = t && t->colours.size() == 1;
  std::string words = type_words(type);
  if (!colour.empty() && !one_colour) words = colour + " " + words;
  return words;
}

std::string with_article(const std::string& words) {
  if (words.empty()) return words;
  const char c = words.front();
  const bool vowel = c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u';
  return (vowel ? "an " : "a ") + words;
}

std::string join(const std::vector<std::string>& items, const std::string& last) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " " + last + " " : ", ";
    out += items[i];
  }
  return out;
}

std::string number_word(std::size_t n) {
  static const char* words[] = {"no",  "one",   "two",   "three", "four", "five",
                                "six", "seven", "eight", "nine",  "ten"};
  return n <= 10 ? words[n] : std::to_string(n);
}

std::string plural_of(const std::string& noun) {
  if (noun.empty()) return "things";
  if (noun.size() > 1 && noun.back() == 'y') return noun.substr(0, noun.size() - 1) + "ies";
  if (noun.back() == 's') return noun;
  return noun + "s";
}

std::string capitalise(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string coordinates(double x, double y) {
  std::ostringstream out;
  out << "(" << std::lround(x) << ", " << std::lround(y) << ")";
  return out.str();
}

// The description of a noun phrase for "There is no …": the typed words without article.
std::string np_words(const NounPhrase& np) {
  std::string text = np.text;
  for (const char* article : {"the ", "a ", "an ", "The ", "A ", "An "})
    if (text.rfind(article, 0) == 0) text = text.substr(std::string(article).size());
  return text.empty() ? "such thing" : text;
}

bool folded_equal(const std::string& a, const std::string& b) {
  return db::fold_name(a) == db::fold_name(b);
}

}  // namespace

Dialog::Dialog(reasoning::SceneState scene, AssemblyNames* names, const Lexicon* lexicon)
    : scene_(std::move(scene)), names_(names), lexicon_(lexicon ? *lexicon : Lexicon::standard()) {}

std::vector<Dialog::Thing> Dialog::things() const {
  std::vector<Thing> all;
  auto make = [](const std::string& id, const std::string& notation) {
    Thing t;
    t.id = id;
    t.notation = notation;
    auto parsed = assembly::parse_assembly(notation);
    if (parsed) t.structure = std::move(parsed).value();
    return t;
  };
  for (const auto& item : scene_.table) {
    Thing t = make(item.id, item.notation);
    t.x = item.position.x;
    t.y = item.position.y;
    all.push_back(std::move(t));
  }
  for (Hand h : {Hand::left, Hand::right}) {
    const auto& held = scene_.hand(h);
    if (held.empty()) continue;
    Thing t = make(held.id, held.notation);
    t.hand = h;
    all.push_back(std::move(t));
  }
  return all;
}

std::optional<std::string> Dialog::name_of(const Thing& t) const {
  if (!names_ || !t.is_assembly()) return std::nullopt;
  return names_->name_of(t.notation);
}

std::string Dialog::describe(const Thing& t, bool with_place) const {
  std::string words;
  if (const auto* p = t.part()) {
    words = "the " + part_words(p->colour, p->type);
  } else if (auto name = name_of(t)) {
    words = "the " + *name;
  } else if (t.structure) {
    words = std::string(t.structure->is_complete() ? "the assembly " : "the partial assembly ") +
            t.structure->notation();
  } else {
    words = "the " + t.notation;
  }
  if (with_place) {
    if (t.hand)
      words += " in your " + std::string(to_string(*t.hand)) + " hand";
    else
      words += " on the table at " + coordinates(t.x, t.y);
  }
  return words;
}

void Dialog::mention(const std::vector<std::string>& ids) {
  if (ids.empty()) return;
  focus_ = ids;
  for (const auto& id : ids) recency_[id] = ++clock_;
}

// --- reference resolution ----------------------------------------------------------------

Dialog::Resolution Dialog::resolve(const NounPhrase& np, const std::vector<Thing>& all,
                                   bool for_naming, int depth) const {
  Resolution r;
  auto by_id = [&](const std::string& id) -> const Thing* {
    for (const auto& t : all)
      if (t.id == id) return &t;
    return nullptr;
  };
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
  if (np.pronoun == Pronoun::it || np.pronoun == Pronoun::this_one) {
    const Thing* t = nullptr;
    if (for_naming) t = most_recent(true);
    if (!t && for_naming) {
      // Nothing was placed, taken or mentioned yet: the only assembly there is.
      const Thing* only = nullptr;
      int count = 0;
      for (const auto& a : all)
        if (a.is_assembly()) {
          only = &a;
          ++count;
        }
      if (count == 1) t = only;
    }
    if (!t && !focus_.empty()) t = by_id(focus_.front());
    if (!t) t = most_recent(false);
    if (!t && np.pronoun == Pronoun::this_one) {
      // Nothing was placed, taken or mentioned yet: "this" is the only assembly there is.
      const Thing* only = nullptr;
      int count = 0;
      for (const auto& a : all)
        if (a.is_assembly()) {
          only = &a;
          ++count;
        }
      if (count == 1) t = only;
    }
    if (!t) {
      r.problem = "I don't know yet what '" + np.text + "' refers to.";
      return r;
    }
    r.matches.push_back(*t);
    return r;
  }
  std::vector<Thing> c = all;
  auto keep = [&](auto predicate) {
    c.erase(std::remove_if(c.begin(), c.end(), [&](const Thing& t) { return !predicate(t); }),
            c.end());
  };
  NounPhrase description = np;
  if (np.pronoun == Pronoun::other) {
    keep([&](const Thing& t) {
      return std::find(focus_.begin(), focus_.end(), t.id) == focus_.end();
    });
    if (last_np_ && np.types.empty() && np.colour.empty() && np.holes == 0 && np.head.empty() &&
        !np.assembly_only) {
      // "the other one" after "the yellow cube": another cube, whatever its colour.
      description.types = last_np_->types;
      description.assembly_only = last_np_->assembly_only;
      description.part_only = last_np_->part_only;
    }
  }
  if (!np.name.empty()) {
    // By structure: the canonical key of the stored assembly (any of its names).
    std::string key;
    if (names_)
      if (auto stored = names_->notation_of(np.name)) key = structure_key(*stored);
    keep([&](const Thing& t) {
      if (!t.is_assembly()) return false;
      if (!key.empty()) return structure_key(t.notation) == key;
      auto name = name_of(t);
      return name && folded_equal(*name, np.name);
    });
  }
  // A part attribute: the part itself, or (when no single part matches) the bolt of a
  // partial assembly that can still take parts ("the red bolt" after a ring went on it).
  auto part_matches = [&](const assembly::Part& p) {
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
  };
  const bool part_attributes = !description.types.empty() || !description.colour.empty() ||
                               description.holes > 0 || !description.head.empty();
  if (part_attributes) {
    auto direct = c;
    direct.erase(
        std::remove_if(direct.begin(), direct.end(),
                       [&](const Thing& t) { return !t.part() || !part_matches(*t.part()); }),
        direct.end());
    if (direct.empty()) {
      keep([&](const Thing& t) {
        return t.is_assembly() && t.structure->free_ports().can_be_bolt() &&
               !t.structure->parts().empty() &&
               assembly::function_of(t.structure->parts().front()) ==
                   assembly::PartFunction::bolt &&
               part_matches(t.structure->parts().front()) &&
               std::all_of(
                   description.types.begin(), description.types.end(),
                   [](const std::string& type) { return type.find("bolt") != std::string::npos; });
      });
    } else {
      c = std::move(direct);
    }
  } else if (description.part_only && np.name.empty()) {
    keep([](const Thing& t) { return t.part() != nullptr; });
  }
  if (description.assembly_only) keep([](const Thing& t) { return t.is_assembly(); });
  if (np.hand) keep([&](const Thing& t) { return t.hand == np.hand; });
  if (np.held) keep([](const Thing& t) { return t.hand.has_value(); });
  if (np.on_table) keep([](const Thing& t) { return !t.hand.has_value(); });
  if (np.relation != Relation::none && np.landmark) {
    if (depth > 4) {
      r.problem = "That description is nested too deeply for me.";
      return r;
    }
    auto landmark = resolve(*np.landmark, all, false, depth + 1);
    if (!landmark.problem.empty()) return landmark;
    if (landmark.matches.empty()) {
      r.problem = "There is no " + np_words(*np.landmark) + " on the table or in your hands.";
      return r;
    }
    const double near = lexicon_.options().near_distance;
    keep([&](const Thing& t) {
      if (t.hand) return false;
      for (const auto& l : landmark.matches) {
        if (l.hand || l.id == t.id) continue;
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
          case Relation::none:
            break;
        }
      }
      return false;
    });
  }
  if (np.extreme != Extreme::none && c.size() > 1) {
    // Superlatives are about table positions; hands count only when nothing is on the table.
    std::vector<Thing> on_table;
    for (const auto& t : c)
      if (!t.hand) on_table.push_back(t);
    if (!on_table.empty()) c = on_table;
    auto key = [&](const Thing& t) {
      switch (np.extreme) {
        case Extreme::leftmost:
          return t.x;
        case Extreme::rightmost:
          return -t.x;
        case Extreme::nearest:
          return t.y;
        case Extreme::farthest:
          return -t.y;
        default:
          return t.x;
      }
    };
    if (np.extreme == Extreme::middle) {
      std::sort(c.begin(), c.end(), [&](const Thing& a, const Thing& b) { return a.x < b.x; });
      if (c.size() % 2 == 1)
        c = {c[c.size() / 2]};
      else
        c = {c[c.size() / 2 - 1], c[c.size() / 2]};
    } else {
      double best = key(c.front());
      for (const auto& t : c) best = std::min(best, key(t));
      keep([&](const Thing& t) { return key(t) <= best; });
    }
  }
  r.matches = std::move(c);
  return r;
}

// --- replies ---------------------------------------------------------------------------

Reply Dialog::no_match(const NounPhrase& np, const std::string& extra, Reply reply) {
  reply.act = Act::reject;
  std::string where = " on the table or in your hands";
  if (np.hand)
    where = " in your " + std::string(to_string(*np.hand)) + " hand";
  else if (np.held)
    where = " in your hands";
  else if (np.on_table)
    where = " on the table";
  if (!np.name.empty()) {
    const bool known = names_ && names_->notation_of(np.name).has_value();
    reply.text = known ? "The " + np.name + " is not" + where + "."
                       : "I don't know an assembly called '" + np.name + "'.";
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

Reply Dialog::clarify(const NounPhrase& np, const std::vector<Thing>& candidates, Reply reply) {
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
  auto position = [&](const Thing& t) -> std::string {
    if (t.hand || on_table.size() < 2) return "";
    const auto at = std::find(on_table.begin(), on_table.end(), &t) - on_table.begin();
    if (at == 0 && on_table[0]->x < on_table[1]->x) return "left";
    const auto last = static_cast<std::ptrdiff_t>(on_table.size()) - 1;
    if (at == last && on_table[last]->x > on_table[last - 1]->x) return "right";
    if (on_table.size() == 3 && at == 1 && on_table[0]->x < on_table[1]->x &&
        on_table[1]->x < on_table[2]->x)
      return "middle";
    return "";
  };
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
    for (const auto& [way, describe_by] : ways) {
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

Reply Dialog::instruction(const Utterance& u, const Thing& x, const Thing* y, Reply reply) {
  auto hand_text = [](Hand h) { return "your " + std::string(to_string(h)) + " hand"; };
  const auto& left = scene_.hand(Hand::left);
  const auto& right = scene_.hand(Hand::right);
  auto holds = [&](Hand h) {
    const auto& c = scene_.hand(h);
    for (const auto& t : things())
      if (t.id == c.id) return describe(t);
    return c.notation;
  };
  reply.act = Act::reject;
  switch (u.intent) {
    case Intent::take: {
      reply.referents = {x.id};
      if (x.hand) {
        reply.text = "You are already holding " + describe(x) + " in " + hand_text(*x.hand) + ".";
        return reply;
      }
      std::optional<Hand> hand = u.hand;
      if (hand && !scene_.hand(*hand).empty()) {
        reply.text = capitalise(hand_text(*hand)) + " is full: it holds " + holds(*hand) + ".";
        return reply;
      }
      if (!hand) {
        if (left.empty())
          hand = Hand::left;
        else if (right.empty())
          hand = Hand::right;
      }
      if (!hand) {
        reply.text = "Both your hands are full: you hold " + holds(Hand::left) + " and " +
                     holds(Hand::right) + ".";
        return reply;
      }
      reply.act = Act::instruction;
      reply.text = "Take " + describe(x) + " with " + hand_text(*hand) + ".";
      reply.action = Action{"take", x.id, ""};
      reply.reason = "on the table; " + hand_text(*hand) + " is empty";
      return reply;
    }
    case Intent::place: {
      reply.referents = {x.id};
      if (!x.hand) {
        reply.text = capitalise(describe(x)) + " is already on the table.";
        return reply;
      }
      reply.act = Act::instruction;
      reply.text = "Place " + describe(x) + " on the table.";
      reply.action = Action{"place", x.id, ""};
      return reply;
    }
    default:
      break;
  }
  // put / screw / connect
  const std::string verb = u.intent == Intent::screw ? "screw" : "put";
  if (!y) {
    reply.referents = {x.id};
    reply.text = u.intent == Intent::screw
                     ? "What should I screw " + describe(x) + " onto? Say, for example, 'screw " +
                           np_words(*u.object) + " onto the red bolt'."
                     : "Where should " + describe(x) + " go? Say, for example, 'put " +
                           np_words(*u.object) + " on the red bolt'.";
    return reply;
  }
  reply.referents = {x.id, y->id};
  if (x.id == y->id) {
    reply.text = "I cannot " + verb + " " + describe(x) + " on itself.";
    return reply;
  }
  if (!x.structure || !y->structure) {
    reply.text = "I don't know how to connect " + describe(x) + " and " + describe(*y) + ".";
    return reply;
  }
  const auto xp = x.structure->free_ports(), yp = y->structure->free_ports();
  auto kind_words = [&](const Thing& t) {
    if (const auto* p = t.part()) return with_article(part_words(p->colour, p->type));
    return std::string("an assembly");
  };
  std::string action_verb;
  const Thing* moved = &x;
  const Thing* onto = y;
  Result<Assembly> made = Result<Assembly>::failure("");
  if (u.intent == Intent::put) {
    made = assembly::put(*y->structure, *x.structure);
    action_verb = "put";
    if (!made) {
      if (!xp.can_be_misc() && xp.can_be_nut())
        reply.text = capitalise(kind_words(x)) + " is screwed onto a bolt; it cannot be put on " +
                     kind_words(*y) + ".";
      else if (!yp.can_be_bolt())
        reply.text = capitalise(describe(*y)) + " cannot take parts: only a bolt can. Put " +
                     describe(x) + " onto a bolt.";
      else
        reply.text = "That does not fit: " + made.error().message + ".";
      reply.reason = made.error().message;
      return reply;
    }
  } else if (u.intent == Intent::screw) {
    const Thing& bolt = u.into ? x : *y;
    const Thing& nut = u.into ? *y : x;
    made = assembly::screw(*bolt.structure, *nut.structure);
    action_verb = "screw";
    if (!made) {
      const auto np = nut.structure->free_ports();
      if (!np.can_be_nut() && np.can_be_misc())
        reply.text = capitalise(kind_words(nut)) +
                     " has no thread; it is put onto a bolt, not screwed. Say 'put " +
                     (u.into ? np_words(*u.target) : np_words(*u.object)) + " on " +
                     describe(bolt) + "'.";
      else if (!bolt.structure->free_ports().can_be_bolt())
        reply.text = capitalise(describe(bolt)) + " has no bolt with thread left to screw " +
                     describe(nut) + " onto.";
      else
        reply.text = "That does not fit: " + made.error().message + ".";
      reply.reason = made.error().message;
      return reply;
    }
  } else {  // connect: whichever the grammar allows; Put first (p. 44)
    std::string reasons;
    struct Try {
      bool screw;
      const Thing* bolt;
      const Thing* other;
    };
    for (const Try& t :
         {Try{false, y, &x}, Try{false, &x, y}, Try{true, y, &x}, Try{true, &x, y}}) {
      auto attempt = t.screw ? assembly::screw(*t.bolt->structure, *t.other->structure)
                             : assembly::put(*t.bolt->structure, *t.other->structure);
      if (attempt) {
        made = std::move(attempt);
        action_verb = t.screw ? "screw" : "put";
        moved = t.other;
        onto = t.bolt;
        break;
      }
      reasons += (reasons.empty() ? "" : "; ") + attempt.error().message;
    }
    if (!made) {
      reply.text = capitalise(describe(x)) + " and " + describe(*y) + " cannot be connected.";
      reply.reason = reasons;
      return reply;
    }
  }
  // The hands: both things must end up in the two hands.
  if (!x.hand && !y->hand) {
    if (!left.empty() && !right.empty()) {
      reply.text = "Both your hands are full: you hold " + holds(Hand::left) + " and " +
                   holds(Hand::right) + ".";
      return reply;
    }
    if (!left.empty() || !right.empty()) {
      const Hand full = left.empty() ? Hand::right : Hand::left;
      reply.text = capitalise(hand_text(full)) + " is full: it holds " + holds(full) +
                   "; you need both hands to " + action_verb + " " + describe(*moved) +
                   (action_verb == "put" ? " on " : " onto ") + describe(*onto) + ".";
      return reply;
    }
  } else if (!x.hand || !y->hand) {
    const Hand held = x.hand ? *x.hand : *y->hand;
    const Hand free = reasoning::other(held);
    if (!scene_.hand(free).empty()) {
      reply.text =
          capitalise(hand_text(free)) + " is full: it holds " + holds(free) + ". Place it first.";
      return reply;
    }
  }
  reply.act = Act::instruction;
  reply.text = capitalise(action_verb) + " " + describe(*moved) +
               (action_verb == "put" ? " on " : " onto ") + describe(*onto) + ".";
  if (u.intent == Intent::screw && u.into) {
    reply.text = "Screw " + describe(x) + " into " + describe(*y) + ".";
  }
  reply.action = Action{action_verb, moved->id, onto->id};
  if (u.intent == Intent::screw) reply.action = Action{"screw", x.id, y->id};
  reply.referents = {reply.action->object, reply.action->target};
  reply.reason = "that makes " + made->notation();
  return reply;
}

Reply Dialog::start_guide(const std::string& name, Reply reply) {
  reply.act = Act::reject;
  if (!names_) {
    reply.text = "I have no assembly database, so I know no plans.";
    return reply;
  }
  auto notation = names_->notation_of(name);
  if (!notation) {
    reply.text = "I don't know an assembly called '" + name + "'.";
    return reply;
  }
  auto stored = assembly::parse_assembly(*notation);
  if (!stored) {
    reply.text = "The stored " + name + " does not parse: " + stored.error().message;
    return reply;
  }
  auto guide = std::make_shared<Guide>();
  guide->name = name;
  std::string origin = "the stored plan";
  if (auto text = names_->plan_of(name)) {
    auto plan = assembly::parse_plan(*text, name);
    if (!plan) {
      reply.text = "The stored plan of the " + name + " is broken: " + plan.error().message;
      return reply;
    }
    guide->plan = std::move(plan).value();
  } else {
    auto plan = assembly::generate_plan(*stored);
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

std::string Dialog::guide_feedback(const ObservedAction& observed) {
  auto& g = *guide_;
  const auto& step = g.plan.steps[g.step];
  const std::size_t number = g.step + 1;
  auto observed_words = [&] {
    auto parsed = assembly::parse_assembly(observed.notation);
    if (parsed && parsed->is_part())
      return with_article(part_words(parsed->part().colour, parsed->part().type));
    if (names_)
      if (auto name = names_->name_of(observed.notation)) return "the " + *name;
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
    } else if (names_) {
      if (auto stored = names_->notation_of(step.argument))
        ok = structure_key(*stored) == structure_key(observed.notation);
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
    if (names_)
      if (auto stored = names_->notation_of(g.name)) {
        auto built = assembly::parse_assembly(observed.notation);
        auto want = assembly::parse_assembly(*stored);
        if (built && want) {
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

Result<std::optional<Reply>> Dialog::observe(std::string_view event_line) {
  auto observed = apply_event(scene_, event_line);
  if (!observed) return Result<std::optional<Reply>>::failure(observed.error().message);
  recency_[observed->id] = ++clock_;
  if (observed->kind == ActionKind::put || observed->kind == ActionKind::screw ||
      observed->kind == ActionKind::pick || observed->kind == ActionKind::place)
    focus_ = {observed->id};
  pending_.reset();  // the scene changed under the question
  if (!guide_) return std::optional<Reply>();
  // A part added to the table is no step of the hands, unless the plan asks for it.
  if (observed->kind == ActionKind::new_part &&
      guide_->plan.steps[guide_->step].kind != assembly::StepKind::new_part)
    return std::optional<Reply>();
  Reply reply;
  reply.input = std::string(event_line);
  reply.act = Act::guide;
  reply.referents = {observed->id};
  reply.text = guide_feedback(*observed);
  return std::optional<Reply>(reply);
}

// --- the acts --------------------------------------------------------------------------

Reply Dialog::respond(std::string_view utterance) {
  Reply reply;
  reply.input = std::string(utterance);
  if (utterance.size() > lexicon_.options().max_input_length) {
    reply.act = Act::unknown;
    reply.text = "That is too long for me (" + std::to_string(utterance.size()) +
                 " characters; I read at most " +
                 std::to_string(lexicon_.options().max_input_length) + ").";
    return reply;
  }
  KnownNames known;
  if (names_) known = names_->names();
  const Utterance u = parse_utterance(utterance, lexicon_, known);
  if (pending_) {
    auto pending = pending_;
    pending_.reset();
    if (u.intent == Intent::fragment && u.object) {
      std::vector<Thing> candidates;
      for (auto& t : things())
        if (std::find(pending->candidates.begin(), pending->candidates.end(), t.id) !=
            pending->candidates.end())
          candidates.push_back(t);
      auto r = resolve(*u.object, candidates, false);
      if (r.problem.empty() && r.matches.size() == 1) {
        if (pending->object_slot)
          return handle(pending->utterance, r.matches.front().id, std::nullopt, reply);
        return handle(pending->utterance, pending->bound_object, r.matches.front().id, reply);
      }
      if (r.problem.empty() && r.matches.size() > 1) {
        auto again = clarify(pending->np, r.matches, reply);
        pending->candidates = again.candidates;
        pending_ = pending;
        return again;
      }
      // None of them: ask again.
      reply.act = Act::clarify;
      reply.candidates = pending->candidates;
      reply.text = "None of them is " + u.object->text + ". " + pending->question;
      pending_ = pending;
      return reply;
    }
  }
  return handle(u, std::nullopt, std::nullopt, reply);
}

Reply Dialog::handle(const Utterance& u, const std::optional<std::string>& bound_object,
                     const std::optional<std::string>& bound_target, Reply reply) {
  const auto all = things();
  auto find = [&](const std::string& id) -> const Thing* {
    for (const auto& t : all)
      if (t.id == id) return &t;
    return nullptr;
  };
  // Resolves one slot: a thing, or a reply (no match, a problem, or a question).
  auto slot = [&](const NounPhrase& np, const std::optional<std::string>& bound, bool object_slot,
                  bool for_naming, const Thing*& out) -> std::optional<Reply> {
    if (bound) {
      out = find(*bound);
      if (out) return std::nullopt;
    }
    auto r = resolve(np, all, for_naming);
    if (!r.problem.empty()) {
      Reply failed = reply;
      failed.act = Act::reject;
      failed.text = r.problem;
      return failed;
    }
    if (r.matches.empty()) return no_match(np, "", reply);
    if (r.matches.size() > 1) {
      Reply question = clarify(np, r.matches, reply);
      auto pending = std::make_shared<Pending>();
      pending->utterance = u;
      pending->object_slot = object_slot;
      pending->bound_object = object_slot ? std::nullopt : bound_object;
      pending->candidates = question.candidates;
      pending->np = np;
      pending->question = question.text;
      pending_ = pending;
      last_np_ = np;
      return question;
    }
    for (const auto& t : all)
      if (t.id == r.matches.front().id) out = &t;
    last_np_ = np;
    return std::nullopt;
  };
  switch (u.intent) {
    case Intent::empty:
      reply.act = Act::unknown;
      reply.text = "Say something, for example 'what is on the table?'.";
      return reply;
    case Intent::greeting:
      reply.act = Act::answer;
      reply.text = "Hello. Tell me what to build, or ask me what is on the table.";
      return reply;
    case Intent::thanks:
      reply.act = Act::answer;
      reply.text = "You're welcome.";
      return reply;
    case Intent::unknown_word:
      reply.act = Act::unknown;
      reply.text = "I don't know the word '" + u.word + "'.";
      if (!u.suggestion.empty()) reply.text += " Did you mean '" + u.suggestion + "'?";
      reply.reason =
          u.suggestion.empty() ? "no known word is close" : "closest known word: " + u.suggestion;
      return reply;
    case Intent::not_understood:
      reply.act = Act::unknown;
      reply.text =
          "I did not understand that. You can say, for example, 'take the red bolt', "
          "'what is in my left hand?' or 'this is the airplane'.";
      reply.reason = "could not parse from '" + u.word + "'";
      return reply;
    case Intent::take:
    case Intent::put:
    case Intent::screw:
    case Intent::place:
    case Intent::connect: {
      const Thing* x = nullptr;
      const Thing* y = nullptr;
      if (auto r = slot(*u.object, bound_object, true, false, x)) return *r;
      if (u.target) {
        if (auto r = slot(*u.target, bound_target, false, false, y)) {
          if (r->act == Act::clarify && pending_) pending_->bound_object = x->id;
          return *r;
        }
      }
      Reply r = instruction(u, *x, y, reply);
      mention(r.referents);
      return r;
    }
    case Intent::ask_hand: {
      reply.act = Act::answer;
      auto holds = [&](Hand h) -> std::string {
        const auto& c = scene_.hand(h);
        if (c.empty()) return "";
        if (const Thing* t = find(c.id)) return describe(*t);
        return c.notation;
      };
      std::vector<Hand> asked =
          u.hand ? std::vector<Hand>{*u.hand} : std::vector<Hand>{Hand::left, Hand::right};
      std::vector<std::string> parts;
      for (Hand h : asked) {
        const std::string what = holds(h);
        if (!what.empty()) reply.referents.push_back(scene_.hand(h).id);
        parts.push_back("your " + std::string(to_string(h)) + " hand " +
                        (what.empty() ? "is empty" : "holds " + what));
      }
      if (asked.size() == 2 && reply.referents.empty())
        reply.text = "Both your hands are empty.";
      else
        reply.text = capitalise(join(parts, "and")) + ".";
      mention(reply.referents);
      return reply;
    }
    case Intent::ask_table: {
      reply.act = Act::answer;
      std::vector<std::string> items;
      for (const auto& t : all) {
        if (t.hand) continue;
        std::string words = describe(t);
        if (words.rfind("the ", 0) == 0 && t.part()) words = with_article(words.substr(4));
        items.push_back(words + " at " + coordinates(t.x, t.y));
        reply.referents.push_back(t.id);
      }
      reply.text =
          items.empty() ? "The table is empty." : "On the table: " + join(items, "and") + ".";
      return reply;
    }
    case Intent::ask_count: {
      reply.act = Act::answer;
      NounPhrase np = *u.object;
      np.extreme = Extreme::none;  // counting: every match
      auto r = resolve(np, all, false);
      if (!r.problem.empty()) {
        reply.act = Act::reject;
        reply.text = r.problem;
        return reply;
      }
      std::size_t table = 0, hands = 0;
      for (const auto& t : r.matches) {
        (t.hand ? hands : table)++;
        reply.referents.push_back(t.id);
      }
      std::string words = np_words(np);
      const std::size_t n = r.matches.size();
      // "red cubes on the table" -> say it as asked, in the plural
      std::string noun = !np.noun.empty() ? np.noun : !np.name.empty() ? np.name : "thing";
      std::string adjectives;
      if (!np.colour.empty()) adjectives += np.colour + " ";
      if (np.holes > 0) adjectives += std::to_string(np.holes) + "-hole ";
      if (!np.head.empty()) adjectives += np.head + " ";
      const std::string what = adjectives + (n == 1 ? noun : plural_of(noun));
      if (n == 0) {
        reply.text = "There are no " + adjectives + plural_of(noun) +
                     (np.on_table ? " on the table"
                      : np.held   ? " in your hands"
                                  : "") +
                     ".";
      } else if (n == 1) {
        reply.text = "There is one " + what + (table ? " on the table" : " in your hands") + ".";
      } else {
        reply.text = "There are " + number_word(n) + " " + what;
        if (table && hands)
          reply.text += ": " + number_word(table) + " on the table and " + number_word(hands) +
                        " in your hands";
        else
          reply.text += table ? " on the table" : " in your hands";
        reply.text += ".";
      }
      return reply;
    }
    case Intent::ask_where:
    case Intent::ask_made_of:
    case Intent::ask_complete:
    case Intent::ask_fits: {
      reply.act = Act::answer;
      // A named assembly that is not here can still be described from the database.
      if (!u.object->name.empty() && names_ && u.intent != Intent::ask_fits) {
        auto r = resolve(*u.object, all, false);
        if (r.matches.empty()) {
          auto stored = names_->notation_of(u.object->name);
          if (!stored) return no_match(*u.object, "", reply);
          if (u.intent == Intent::ask_where) {
            reply.text = "The " + u.object->name + " is not on the table or in your hands.";
            return reply;
          }
          Thing t;
          t.id = "";
          t.notation = *stored;
          if (auto parsed = assembly::parse_assembly(*stored)) t.structure = *parsed;
          if (!t.structure) return no_match(*u.object, "", reply);
          const auto& s = *t.structure;
          if (u.intent == Intent::ask_complete) {
            reply.text = std::string(s.is_complete() ? "Yes, the stored " : "No, the stored ") +
                         u.object->name + " is " + (s.is_complete() ? "" : "not ") +
                         "a complete assembly.";
            return reply;
          }
          std::vector<std::string> parts;
          for (const auto& p : s.parts())
            parts.push_back(with_article(part_words(p.colour, p.type)));
          reply.text = "The " + u.object->name + " is made of " + number_word(parts.size()) +
                       " parts: " + join(parts, "and") + ".";
          return reply;
        }
      }
      const Thing* x = nullptr;
      if (auto r = slot(*u.object, bound_object, true, false, x)) return *r;
      reply.referents = {x->id};
      const std::string it = capitalise(describe(*x));
      if (u.intent == Intent::ask_where) {
        if (x->hand) {
          reply.text = it + " is in your " + std::string(to_string(*x->hand)) + " hand.";
        } else {
          reply.text = it + " is on the table at " + coordinates(x->x, x->y);
          const Thing* nearest = nullptr;
          double best = 1e300;
          for (const auto& t : all) {
            if (t.hand || t.id == x->id) continue;
            const double d = std::hypot(t.x - x->x, t.y - x->y);
            if (d < best) {
              best = d;
              nearest = &t;
            }
          }
          if (nearest) {
            const double dx = x->x - nearest->x, dy = x->y - nearest->y;
            const char* relation = std::abs(dx) >= std::abs(dy)
                                       ? (dx < 0 ? "left of" : "right of")
                                       : (dy < 0 ? "in front of" : "behind");
            reply.text += ", " + std::string(relation) + " " + describe(*nearest);
          }
          reply.text += ".";
        }
      } else if (u.intent == Intent::ask_made_of) {
        if (!x->structure) {
          reply.text = "I don't know what " + describe(*x) + " is made of.";
        } else if (const auto* p = x->part()) {
          reply.text = it + " is a single part" +
                       (p->colour == "wood" ? ", made of wood" : std::string()) + ".";
        } else {
          std::vector<std::string> parts;
          for (const auto& p : x->structure->parts())
            parts.push_back(with_article(part_words(p.colour, p.type)));
          reply.text = it + " is made of " + number_word(parts.size()) +
                       " parts: " + join(parts, "and") + ".";
        }
      } else if (u.intent == Intent::ask_complete) {
        if (!x->structure || x->part()) {
          reply.text = it + " is a single part, not an assembly.";
        } else if (x->structure->is_complete()) {
          reply.text = "Yes, " + describe(*x) + " is complete.";
        } else {
          reply.text = "No, " + describe(*x) +
                       " is not complete yet: it needs a nut part (a cube or a rhomb nut) "
                       "screwed on.";
        }
      } else {  // ask_fits
        if (!x->structure || !x->structure->free_ports().can_be_bolt()) {
          reply.text = "Nothing: " + describe(*x) +
                       (x->structure && x->structure->free_ports().can_be_misc()
                            ? " takes no parts; it goes onto a bolt."
                            : " has no bolt with thread left.");
          return reply;
        }
        std::vector<std::string> puts, screws;
        for (const auto& t : all) {
          if (t.id == x->id || !t.structure) continue;
          if (assembly::put(*x->structure, *t.structure)) {
            puts.push_back(describe(t));
            reply.referents.push_back(t.id);
          } else if (assembly::screw(*x->structure, *t.structure)) {
            screws.push_back(describe(t));
            reply.referents.push_back(t.id);
          }
        }
        if (puts.empty() && screws.empty()) {
          reply.text = "Nothing that is here fits on " + describe(*x) + ".";
        } else {
          reply.text = "You can ";
          if (!puts.empty()) reply.text += "put " + join(puts, "or") + " on " + describe(*x);
          if (!puts.empty() && !screws.empty()) reply.text += ", and ";
          if (!screws.empty())
            reply.text +=
                "screw " + join(screws, "or") + " onto " + (puts.empty() ? describe(*x) : "it");
          reply.text += ".";
        }
        mention({x->id});
        return reply;
      }
      mention(reply.referents);
      return reply;
    }
    case Intent::ask_next:
      if (guide_) {
        reply.act = Act::guide;
        reply.text = describe_step(guide_->step);
      } else {
        reply.act = Act::answer;
        reply.text =
            "We are not building anything. Say, for example, 'let's build the "
            "airplane'.";
      }
      return reply;
    case Intent::ask_match: {
      reply.act = Act::answer;
      if (!names_) {
        reply.act = Act::reject;
        reply.text = "I have no assembly database to compare with.";
        return reply;
      }
      auto stored = names_->notation_of(u.name);
      if (!stored) {
        reply.act = Act::reject;
        reply.text = "I don't know an assembly called '" + u.name + "'.";
        return reply;
      }
      const Thing* x = nullptr;
      if (auto r = slot(*u.object, bound_object, true, true, x)) return *r;
      reply.referents = {x->id};
      auto want = assembly::parse_assembly(*stored);
      if (!x->structure || !want) {
        reply.text = "I cannot compare " + describe(*x) + " with the " + u.name + ".";
        return reply;
      }
      auto differences = compare_assemblies(*x->structure, *want);
      const std::string subject = describe(*x) == "the " + u.name ? "it" : describe(*x);
      reply.text = differences.empty() ? "Yes, " + subject + " matches the " + u.name + "."
                                       : "No, it does not match the " + u.name + ": " +
                                             join(differences, "and") + ".";
      reply.reason = differences.empty() ? "isomorphic liaison graphs" : "liaison graphs differ";
      mention(reply.referents);
      return reply;
    }
    case Intent::name: {
      const Thing* x = nullptr;
      if (auto r = slot(*u.object, bound_object, true, true, x)) return *r;
      reply.referents = {x->id};
      reply.act = Act::reject;
      if (!x->is_assembly()) {
        reply.text = "Only assemblies get names; " + describe(*x) + " is a single part.";
        return reply;
      }
      if (!names_) {
        reply.text = "I have no assembly database to store the name in.";
        return reply;
      }
      const std::string before = describe(*x);
      if (auto stored = names_->give_name(x->notation, u.name); !stored) {
        reply.text = "I could not store that name: " + stored.error().message + ".";
        return reply;
      }
      reply.act = Act::naming;
      reply.text = "OK: " + before + " is the " + u.name + ".";
      if (before == "the " + u.name) reply.text = "OK: that is the " + u.name + ".";
      reply.reason = "stored with the structure " + x->notation;
      mention(reply.referents);
      return reply;
    }
    case Intent::build:
      return start_guide(u.name, reply);
    case Intent::fragment: {
      const Thing* x = nullptr;
      if (auto r = slot(*u.object, bound_object, true, false, x)) {
        pending_.reset();  // a bare description asks nothing to be done
        if (r->act == Act::clarify) {
          r->act = Act::answer;
          r->text = "I see " + number_word(r->candidates.size()) + " of them: " + [&] {
            std::vector<std::string> items;
            for (const auto& id : r->candidates)
              if (const Thing* t = find(id)) items.push_back(describe(*t, true));
            return join(items, "and");
          }() + ".";
          r->referents = r->candidates;
          r->candidates.clear();
        }
        return *r;
      }
      reply.act = Act::answer;
      reply.referents = {x->id};
      reply.text = "That is " + describe(*x, true) + ".";
      mention(reply.referents);
      return reply;
    }
  }
  return reply;
}

}  // namespace werkbank::dialog
