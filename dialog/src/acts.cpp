// The acts of the person, one function each: instructions (take, put, screw, place,
// connect), questions about the hands, the table, counts, places, parts, completeness, what
// fits, the next step and a match with a stored assembly, naming, bare descriptions.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "dialog_internal.hpp"
#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/dialog/verification.hpp"

namespace werkbank::dialog {

using namespace wording;

std::string Dialog::Impl::holding(Hand h) const {
  const auto& c = scene().hand(h);
  for (const auto& t : things())
    if (t.id == c.id) return describe(t);
  return c.notation;
}

// Greetings, thanks, and what the parser could not read.
Reply Dialog::Impl::small_talk(const Turn& turn) {
  Reply reply = turn.reply;
  switch (turn.u.intent) {
    case Intent::empty:
      reply.act = Act::unknown;
      reply.text = "Say something, for example 'what is on the table?'.";
      break;
    case Intent::greeting:
      reply.act = Act::answer;
      reply.text = "Hello. Tell me what to build, or ask me what is on the table.";
      break;
    case Intent::thanks:
      reply.act = Act::answer;
      reply.text = "You're welcome.";
      break;
    case Intent::unknown_word:
      reply.act = Act::unknown;
      reply.text = "I don't know the word '" + core::printable(turn.u.word, 40) + "'.";
      if (!turn.u.suggestion.empty()) reply.text += " Did you mean '" + turn.u.suggestion + "'?";
      reply.reason = turn.u.suggestion.empty() ? "no known word is close"
                                               : "closest known word: " + turn.u.suggestion;
      break;
    case Intent::not_understood:
      reply.act = Act::unknown;
      reply.text =
          "I did not understand that. You can say, for example, 'take the red bolt', "
          "'what is in my left hand?' or 'this is the airplane'.";
      reply.reason = "could not parse from '" + turn.u.word + "'";
      break;
    default:
      break;
  }
  return reply;
}

// take, put, screw, place, connect: resolve the object (and target), then instruct.
Reply Dialog::Impl::instruct(const Turn& turn) {
  if (turn.u.object->pronoun == Pronoun::both && !turn.u.target) return instruct_both(turn);
  const Thing* x = nullptr;
  const Thing* y = nullptr;
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, false, x)) return *r;
  if (turn.u.target) {
    if (auto r = resolve_slot(turn, *turn.u.target, turn.bound_target, false, false, y)) {
      if (r->act == Act::clarify && pending_) pending_->bound_object = x->id;
      return *r;
    }
  }
  Reply r = instruction(turn.u, *x, y, turn.reply);
  mention(r.referents, r.act == Act::instruction);
  if (r.action) instructed_.push_back({now(), *r.action, r.text});
  return r;
}

// "connect both", "put them together": the two salient things, joined as the grammar
// allows; taking or placing two things is two instructions.
Reply Dialog::Impl::instruct_both(const Turn& turn) {
  Reply reply = turn.reply;
  auto r = resolve(*turn.u.object, turn.all, false);
  reply.act = Act::reject;
  if (!r.problem.empty()) {
    reply.text = r.problem;
    return reply;
  }
  for (const auto& t : r.matches) reply.referents.push_back(t.id);
  if (turn.u.intent == Intent::take || turn.u.intent == Intent::place) {
    const std::string verb = turn.u.intent == Intent::take ? "take " : "place ";
    reply.text = "One thing at a time: say '" + verb + describe(r.matches[0]) + "' or '" + verb +
                 describe(r.matches[1]) + "'.";
    return reply;
  }
  Utterance joined = turn.u;
  joined.intent = Intent::connect;
  Reply done = instruct_join(joined, r.matches[0], &r.matches[1], reply);
  mention(done.referents, done.act == Act::instruction);
  if (done.action) instructed_.push_back({now(), *done.action, done.text});
  return done;
}

// Take and Place; the joins go to instruct_join.
Reply Dialog::Impl::instruction(const Utterance& u, const Thing& x, const Thing* y, Reply reply) {
  reply.act = Act::reject;
  if (u.intent == Intent::take) return instruct_take(u, x, reply);
  if (u.intent != Intent::place) return instruct_join(u, x, y, reply);
  reply.referents = {x.id};
  if (!x.hand) {
    reply.text = capitalise(describe(x)) + " is already on the table.";
    return reply;
  }
  reply.act = Act::instruction;
  reply.text = "Place " + describe(x) + " on the table.";
  reply.action = Action{"place", x.id, "", std::string(to_string(*x.hand))};
  return reply;
}

// Take: with the hand named, else the first empty one.
Reply Dialog::Impl::instruct_take(const Utterance& u, const Thing& x, Reply reply) {
  reply.referents = {x.id};
  if (x.hand) {
    reply.text = "You are already holding " + describe(x) + " in " + hand_text(*x.hand) + ".";
    return reply;
  }
  std::optional<Hand> hand = u.hand;
  if (hand && !scene().hand(*hand).empty()) {
    reply.text = capitalise(hand_text(*hand)) + " is full: it holds " + holding(*hand) + ".";
    return reply;
  }
  if (!hand) {
    if (scene().hand(Hand::left).empty())
      hand = Hand::left;
    else if (scene().hand(Hand::right).empty())
      hand = Hand::right;
  }
  if (!hand) {
    reply.text = "Both your hands are full: you hold " + holding(Hand::left) + " and " +
                 holding(Hand::right) + ".";
    return reply;
  }
  reply.act = Act::instruction;
  reply.text = "Take " + describe(x) + " with " + hand_text(*hand) + ".";
  reply.action = Action{"take", x.id, "", std::string(to_string(*hand))};
  reply.reason = "on the table; " + hand_text(*hand) + " is empty";
  return reply;
}

namespace {

// "a red round bolt", or "an assembly".
std::string kind_words(const Thing& t) {
  if (const auto* p = t.part()) return with_article(part_words(p->colour, p->type));
  return std::string("an assembly");
}

}  // namespace

// Put X on Y, or why not.
Join Dialog::Impl::join_put(const Thing& x, const Thing& y) const {
  Join join{std::nullopt, "put", &x, &y, "", ""};
  auto made = assembly::put(*y.structure, *x.structure);
  if (made) {
    join.made = std::move(made).value();
    return join;
  }
  const auto xp = x.structure->free_ports(), yp = y.structure->free_ports();
  if (!xp.can_be_misc() && xp.can_be_nut())
    join.refusal = capitalise(kind_words(x)) + " is screwed onto a bolt; it cannot be put on " +
                   kind_words(y) + ".";
  else if (!yp.can_be_bolt())
    join.refusal = capitalise(describe(y)) + " cannot take parts: only a bolt can. Put " +
                   describe(x) + " onto a bolt.";
  else
    join.refusal = "That does not fit: " + made.error().message + ".";
  join.reason = made.error().message;
  return join;
}

// Screw X onto Y (or, "screw X into Y", Y onto X), or why not.
Join Dialog::Impl::join_screw(const Utterance& u, const Thing& x, const Thing& y) const {
  Join join{std::nullopt, "screw", &x, &y, "", ""};
  const Thing& bolt = u.into ? x : y;
  const Thing& nut = u.into ? y : x;
  auto made = assembly::screw(*bolt.structure, *nut.structure);
  if (made) {
    join.made = std::move(made).value();
    return join;
  }
  const auto np = nut.structure->free_ports();
  if (!np.can_be_nut() && np.can_be_misc())
    join.refusal = capitalise(kind_words(nut)) +
                   " has no thread; it is put onto a bolt, not screwed. Say 'put " +
                   (u.into ? np_words(*u.target) : np_words(*u.object)) + " on " + describe(bolt) +
                   "'.";
  else if (!bolt.structure->free_ports().can_be_bolt())
    join.refusal = capitalise(describe(bolt)) + " has no bolt with thread left to screw " +
                   describe(nut) + " onto.";
  else
    join.refusal = "That does not fit: " + made.error().message + ".";
  join.reason = made.error().message;
  return join;
}

// Connect: whichever the grammar allows; Put first (p. 44).
Join Dialog::Impl::join_connect(const Thing& x, const Thing& y) const {
  struct Try {
    bool screw;
    const Thing* bolt;
    const Thing* other;
  };
  Join join;
  for (const Try& t :
       {Try{false, &y, &x}, Try{false, &x, &y}, Try{true, &y, &x}, Try{true, &x, &y}}) {
    auto attempt = t.screw ? assembly::screw(*t.bolt->structure, *t.other->structure)
                           : assembly::put(*t.bolt->structure, *t.other->structure);
    if (attempt) {
      join.made = std::move(attempt).value();
      join.verb = t.screw ? "screw" : "put";
      join.moved = t.other;
      join.onto = t.bolt;
      return join;
    }
    join.reason += (join.reason.empty() ? "" : "; ") + attempt.error().message;
  }
  join.refusal = capitalise(describe(x)) + " and " + describe(y) + " cannot be connected.";
  return join;
}

// The hands: both things must end up in the two hands.
std::string Dialog::Impl::hands_refuse_join(const Thing& x, const Thing& y,
                                            const Join& join) const {
  const auto& left = scene().hand(Hand::left);
  const auto& right = scene().hand(Hand::right);
  if (!x.hand && !y.hand) {
    if (!left.empty() && !right.empty())
      return "Both your hands are full: you hold " + holding(Hand::left) + " and " +
             holding(Hand::right) + ".";
    if (!left.empty() || !right.empty()) {
      const Hand full = left.empty() ? Hand::right : Hand::left;
      return capitalise(hand_text(full)) + " is full: it holds " + holding(full) +
             "; you need both hands to " + join.verb + " " + describe(*join.moved) +
             (join.verb == "put" ? " on " : " onto ") + describe(*join.onto) + ".";
    }
  } else if (!x.hand || !y.hand) {
    const Hand free = reasoning::other(x.hand ? *x.hand : *y.hand);
    if (!scene().hand(free).empty())
      return capitalise(hand_text(free)) + " is full: it holds " + holding(free) +
             ". Place it first.";
  }
  return "";
}

// Put, Screw, Connect: whichever the grammar allows (Put first, p. 44), and whether the
// hands are free for it.
Reply Dialog::Impl::instruct_join(const Utterance& u, const Thing& x, const Thing* y, Reply reply) {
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
    reply.text = "I cannot " + std::string(u.intent == Intent::screw ? "screw" : "put") + " " +
                 describe(x) + " on itself.";
    return reply;
  }
  if (!x.structure || !y->structure) {
    reply.text = "I don't know how to connect " + describe(x) + " and " + describe(*y) + ".";
    return reply;
  }
  const Join join = u.intent == Intent::put     ? join_put(x, *y)
                    : u.intent == Intent::screw ? join_screw(u, x, *y)
                                                : join_connect(x, *y);
  if (!join.made) {
    reply.text = join.refusal;
    reply.reason = join.reason;
    return reply;
  }
  if (auto refusal = hands_refuse_join(x, *y, join); !refusal.empty()) {
    reply.text = refusal;
    return reply;
  }
  reply.act = Act::instruction;
  reply.text = capitalise(join.verb) + " " + describe(*join.moved) +
               (join.verb == "put" ? " on " : " onto ") + describe(*join.onto) + ".";
  if (u.intent == Intent::screw && u.into) {
    reply.text = "Screw " + describe(x) + " into " + describe(*y) + ".";
  }
  reply.action = Action{join.verb, join.moved->id, join.onto->id, ""};
  if (u.intent == Intent::screw) reply.action = Action{"screw", x.id, y->id, ""};
  reply.referents = {reply.action->object, reply.action->target};
  reply.reason = "that makes " + join.made->notation();
  return reply;
}

// "What is in my left hand?"
Reply Dialog::Impl::answer_hands(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  auto holds = [&](Hand h) -> std::string {
    const auto& c = scene().hand(h);
    if (c.empty()) return "";
    if (const Thing* t = turn.find(c.id)) return describe(*t);
    return c.notation;
  };
  std::vector<Hand> asked =
      turn.u.hand ? std::vector<Hand>{*turn.u.hand} : std::vector<Hand>{Hand::left, Hand::right};
  std::vector<std::string> parts;
  for (Hand h : asked) {
    const std::string what = holds(h);
    if (!what.empty()) reply.referents.push_back(scene().hand(h).id);
    parts.push_back("your " + std::string(to_string(h)) + " hand " +
                    (what.empty() ? "is empty" : "holds " + what));
  }
  last_hand_question_ = turn.u;
  if (asked.size() == 2 && reply.referents.empty())
    reply.text = "Both your hands are empty.";
  else
    reply.text = capitalise(join(parts, "and")) + ".";
  mention(reply.referents);
  return reply;
}

// "What is on the table?"
Reply Dialog::Impl::answer_table(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  std::vector<std::string> items;
  for (const auto& t : turn.all) {
    if (t.hand) continue;
    std::string words = describe(t);
    if (words.rfind("the ", 0) == 0 && t.part()) words = with_article(words.substr(4));
    items.push_back(words + " at " + coordinates(t.x, t.y));
    reply.referents.push_back(t.id);
  }
  reply.text = items.empty() ? "The table is empty." : "On the table: " + join(items, "and") + ".";
  return reply;
}

// "How many red cubes are there?"
Reply Dialog::Impl::answer_count(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  NounPhrase np = *turn.u.object;
  np.extreme = Extreme::none;  // counting: every match
  auto r = resolve(np, turn.all, false);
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
      reply.text +=
          ": " + number_word(table) + " on the table and " + number_word(hands) + " in your hands";
    else
      reply.text += table ? " on the table" : " in your hands";
    reply.text += ".";
  }
  mention(reply.referents);
  return reply;
}

// The thing a question about one thing (where is it, what is it made of, is it complete,
// what fits on it) asks about, with the reply begun (`reply`); or the whole reply instead —
// a named assembly that is not here is described from the store.
std::optional<Reply> Dialog::Impl::about(const Turn& turn, const Thing*& x, Reply& reply) {
  reply = turn.reply;
  reply.act = Act::answer;
  if (!turn.u.object->name.empty() && store_ && turn.u.intent != Intent::ask_fits) {
    auto r = resolve(*turn.u.object, turn.all, false);
    if (r.matches.empty()) {
      auto named = stored(turn.u.object->name);
      if (!named) return no_match(*turn.u.object, "", reply);
      return answer_about_stored(turn, *named);
    }
  }
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, false, x)) return *r;
  reply.referents = {x->id};
  return std::nullopt;
}

// "What is the propeller made of?"
Reply Dialog::Impl::answer_made_of(const Turn& turn) {
  const Thing* x = nullptr;
  Reply reply;
  if (auto r = about(turn, x, reply)) return *r;
  if (!x->structure) {
    reply.text = "I don't know what " + describe(*x) + " is made of.";
  } else if (const auto* p = x->part()) {
    reply.text = capitalise(describe(*x)) + " is a single part" +
                 (p->colour == "wood" ? ", made of wood" : std::string()) + ".";
  } else {
    std::vector<std::string> parts;
    for (const auto& q : x->structure->parts())
      parts.push_back(with_article(part_words(q.colour, q.type)));
    reply.text = capitalise(describe(*x)) + " is made of " + number_word(parts.size()) +
                 " parts: " + join(parts, "and") + ".";
  }
  mention(reply.referents);
  return reply;
}

// "Is it complete?"
Reply Dialog::Impl::answer_complete(const Turn& turn) {
  const Thing* x = nullptr;
  Reply reply;
  if (auto r = about(turn, x, reply)) return *r;
  if (!x->structure || x->part()) {
    reply.text = capitalise(describe(*x)) + " is a single part, not an assembly.";
  } else if (x->structure->is_complete()) {
    reply.text = "Yes, " + describe(*x) + " is complete.";
  } else {
    reply.text = "No, " + describe(*x) +
                 " is not complete yet: it needs a nut part (a cube or a rhomb nut) "
                 "screwed on.";
  }
  mention(reply.referents);
  return reply;
}

// A named assembly that is neither on the table nor in a hand, described from the store.
Reply Dialog::Impl::answer_about_stored(const Turn& turn, const Assembly& stored) {
  Reply reply = turn.reply;
  if (turn.u.intent == Intent::ask_where) {
    reply.text = "The " + turn.u.object->name + " is not on the table or in your hands.";
    return reply;
  }
  const auto& s = stored;
  if (turn.u.intent == Intent::ask_complete) {
    reply.text = std::string(s.is_complete() ? "Yes, the stored " : "No, the stored ") +
                 turn.u.object->name + " is " + (s.is_complete() ? "" : "not ") +
                 "a complete assembly.";
    return reply;
  }
  std::vector<std::string> parts;
  for (const auto& p : s.parts()) parts.push_back(with_article(part_words(p.colour, p.type)));
  reply.text = "The " + turn.u.object->name + " is made of " + number_word(parts.size()) +
               " parts: " + join(parts, "and") + ".";
  return reply;
}

// "Where is the red bolt?": in a hand, or on the table and next to what.
Reply Dialog::Impl::answer_where(const Turn& turn) {
  const Thing* x = nullptr;
  Reply reply;
  if (auto r = about(turn, x, reply)) return *r;
  if (x->hand) {
    reply.text =
        capitalise(describe(*x)) + " is in your " + std::string(to_string(*x->hand)) + " hand.";
  } else {
    reply.text = capitalise(describe(*x)) + " is on the table at " + coordinates(x->x, x->y);
    const Thing* nearest = nullptr;
    double best = 1e300;
    for (const auto& t : turn.all) {
      if (t.hand || t.id == x->id) continue;
      const double d = std::hypot(t.x - x->x, t.y - x->y);
      if (d < best) {
        best = d;
        nearest = &t;
      }
    }
    if (nearest) {
      const double dx = x->x - nearest->x, dy = x->y - nearest->y;
      const char* relation = std::abs(dx) >= std::abs(dy) ? (dx < 0 ? "left of" : "right of")
                                                          : (dy < 0 ? "in front of" : "behind");
      reply.text += ", " + std::string(relation) + " " + describe(*nearest);
    }
    reply.text += ".";
  }
  mention(reply.referents);
  return reply;
}

// "What fits on the bolt?": what can be put or screwed on it.
Reply Dialog::Impl::answer_fits(const Turn& turn) {
  const Thing* x = nullptr;
  Reply reply;
  if (auto r = about(turn, x, reply)) return *r;
  if (!x->structure || !x->structure->free_ports().can_be_bolt()) {
    reply.text = "Nothing: " + describe(*x) +
                 (x->structure && x->structure->free_ports().can_be_misc()
                      ? " takes no parts; it goes onto a bolt."
                      : " has no bolt with thread left.");
    return reply;
  }
  std::vector<std::string> puts, screws;
  for (const auto& t : turn.all) {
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
      reply.text += "screw " + join(screws, "or") + " onto " + (puts.empty() ? describe(*x) : "it");
    reply.text += ".";
  }
  mention({x->id});
  return reply;
}

// "Unscrew the cube", "take it apart", "take the ring off the bolt": the assembly whose
// outermost part (its nut part, else its last misc part) comes off into the free hand.
namespace {

// The part that comes off first when `a` is taken apart (its outermost component), at `a`'s
// place and in `a`'s hand.
Thing outermost_part(const Thing& a) {
  Thing o = thing_of(assembly::print_notation(a.structure->components().back()));
  o.id = a.id;
  o.hand = a.hand;
  o.x = a.x;
  o.y = a.y;
  return o;
}

}  // namespace

std::optional<Reply> Dialog::Impl::choose_to_unscrew(const Turn& turn, const Reply& reply,
                                                     const Thing*& chosen) {
  const auto& u = turn.u;
  std::vector<Thing> composites;
  for (const auto& t : turn.all)
    if (t.is_assembly()) composites.push_back(t);
  const std::optional<NounPhrase>& about = u.target ? u.target : u.object;
  if (!about) {  // "take it apart": the assembly held
    std::vector<Thing> held;
    for (const auto& a : composites)
      if (a.hand) held.push_back(a);
    Reply why = reply;
    if (held.empty()) {
      why.text = "You are not holding an assembly: take the one to take apart first.";
      return why;
    }
    if (held.size() == 2) {
      why.text =
          "Both your hands hold an assembly: put one down first, the part that comes off "
          "needs a free hand.";
      return why;
    }
    chosen = turn.find(held.front().id);
    return std::nullopt;
  }
  const bool means_assembly = about->pronoun != Pronoun::none || !about->name.empty() ||
                              about->assembly_only || about->noun == "assembly";
  if (u.target || means_assembly)
    return resolve_slot(turn, *about, turn.bound_object, true, true, chosen);
  // "unscrew the cube": the assembly whose outermost part it is, a held one first.
  std::vector<Thing> outers;
  for (const auto& a : composites) outers.push_back(outermost_part(a));
  auto r = resolve(*about, outers, false);
  std::stable_sort(r.matches.begin(), r.matches.end(), [](const Thing& a, const Thing& b) {
    return a.hand.has_value() > b.hand.has_value();
  });
  if (r.matches.empty()) return resolve_slot(turn, *about, turn.bound_object, true, false, chosen);
  chosen = turn.find(r.matches.front().id);
  return std::nullopt;
}

Reply Dialog::Impl::instruct_unscrew(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::reject;
  const Thing* chosen = nullptr;
  if (auto r = choose_to_unscrew(turn, reply, chosen)) return *r;
  if (!chosen) return reply;
  reply.referents = {chosen->id};
  if (!chosen->is_assembly()) {
    reply.text = capitalise(describe(*chosen)) +
                 (chosen->part() ? " is a single part: there is nothing to unscrew."
                                 : " cannot be taken apart.");
    return reply;
  }
  const Thing removed = outermost_part(*chosen);
  const std::string removed_words = describe(removed);
  const std::string verb = chosen->structure->is_complete() ? "Unscrew " : "Take ";
  const std::string off = chosen->structure->is_complete() ? " from " : " off ";
  if (!chosen->hand) {
    reply.act = Act::instruction;
    reply.text = "Take " + describe(*chosen) + " first; then " +
                 (verb == "Unscrew " ? "unscrew " : "take ") + removed_words + off + "it.";
    auto hand = scene().hand(Hand::left).empty() ? Hand::left : Hand::right;
    reply.action = Action{"take", chosen->id, "", std::string(to_string(hand))};
    mention({chosen->id}, true);
    return reply;
  }
  const Hand free = reasoning::other(*chosen->hand);
  if (!scene().hand(free).empty()) {
    reply.text = capitalise(hand_text(free)) + " is full: it holds " + holding(free) +
                 ". Put it down first; " + removed_words + " needs a free hand.";
    return reply;
  }
  reply.act = Act::instruction;
  reply.text =
      verb + removed_words + off + describe(*chosen) + ": it goes into " + hand_text(free) + ".";
  reply.action = Action{"unscrew", chosen->id, "", std::string(to_string(*chosen->hand))};
  reply.reason = "the outermost part of " + chosen->notation;
  mention({chosen->id}, true);
  return reply;
}

// "What next?"
Reply Dialog::Impl::answer_next(const Turn& turn) {
  Reply reply = turn.reply;
  if (guide_) {
    reply.act = Act::guide;
    reply.text = describe_step(guide_->step);
    if (guide_->off_plan && !guide_->advice.empty())
      reply.text = "First put the last action right: " + guide_->advice + " Then: " + reply.text;
    return reply;
  }
  reply.act = Act::answer;
  // Only what this database can build: its named assemblies.
  std::vector<std::string> names;
  if (store_)
    if (auto stored_names = store_->names()) names = std::move(stored_names).value();
  if (!store_) {
    reply.text =
        "We are not building anything, and I have no assembly database, so I know no plans.";
  } else if (names.empty()) {
    reply.text =
        "We are not building anything, and the database has no assemblies to build yet: build "
        "one, name it ('this is the tower'), and I can guide you through it.";
  } else {
    reply.text =
        "We are not building anything. Say, for example, 'let's build the " + names.front() + "'.";
    if (names.size() > 1) {
      std::string listed;
      for (const auto& n : names) listed += (listed.empty() ? "" : ", ") + n;
      reply.text += " Assemblies I can guide you through: " + listed + ".";
    }
  }
  return reply;
}

// "Does this match the propeller?"
Reply Dialog::Impl::answer_match(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  if (!store_) {
    reply.act = Act::reject;
    reply.text = "I have no assembly database to compare with.";
    return reply;
  }
  auto want = stored(turn.u.name);
  if (!want) {
    reply.act = Act::reject;
    reply.text = "I don't know an assembly called '" + core::printable(turn.u.name, 40) + "'.";
    return reply;
  }
  const Thing* x = nullptr;
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, true, x)) return *r;
  reply.referents = {x->id};
  if (!x->structure) {
    reply.text = "I cannot compare " + describe(*x) + " with the " + turn.u.name + ".";
    return reply;
  }
  auto differences = compare_assemblies(*x->structure, *want);
  const std::string subject = describe(*x) == "the " + turn.u.name ? "it" : describe(*x);
  reply.text = differences.empty() ? "Yes, " + subject + " matches the " + turn.u.name + "."
                                   : "No, it does not match the " + turn.u.name + ": " +
                                         join(differences, "and") + ".";
  reply.reason = differences.empty() ? "isomorphic liaison graphs" : "liaison graphs differ";
  mention(reply.referents);
  return reply;
}

// "This is the airplane."
Reply Dialog::Impl::name_assembly(const Turn& turn) {
  Reply reply = turn.reply;
  const Thing* x = nullptr;
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, true, x)) return *r;
  reply.referents = {x->id};
  reply.act = Act::reject;
  if (!x->is_assembly()) {
    reply.text = "Only assemblies get names; " + describe(*x) + " is a single part.";
    return reply;
  }
  if (!store_) {
    reply.text = "I have no assembly database to store the name in.";
    return reply;
  }
  const std::string before = describe(*x);
  if (auto stored = store_->give_name(*x->structure, turn.u.name); !stored) {
    reply.text = "I could not store that name: " + stored.error().message + ".";
    return reply;
  }
  reply.act = Act::naming;
  reply.text = "OK: " + before + " is the " + turn.u.name + ".";
  if (before == "the " + turn.u.name) reply.text = "OK: that is the " + turn.u.name + ".";
  reply.reason = "stored with the structure " + x->notation;
  mention(reply.referents);
  return reply;
}

// A bare description: "the red bolt".
Reply Dialog::Impl::answer_fragment(const Turn& turn) {
  Reply reply = turn.reply;
  const Thing* x = nullptr;
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, false, x)) {
    pending_.reset();  // a bare description asks nothing to be done
    if (r->act == Act::clarify) {
      r->act = Act::answer;
      r->text = "I see " + number_word(r->candidates.size()) + " of them: " + [&] {
        std::vector<std::string> items;
        for (const auto& id : r->candidates)
          if (const Thing* t = turn.find(id)) items.push_back(describe(*t, true));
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

// "Help", "what can you do?": what werkbank understands, with examples from the lexicon
// (its verbs and their synonyms) on the things that are here.
Reply Dialog::Impl::answer_help(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  // An example part: the first part on the table, else a red bolt.
  std::string part = "red bolt", bolt = "red bolt";
  for (const auto& t : turn.all)
    if (!t.hand && t.part()) {
      part = t.part()->colour == "wood" ? type_words(t.part()->type)
                                        : t.part()->colour + " " + type_words(t.part()->type);
      break;
    }
  for (const auto& t : turn.all)
    if (const auto* p = t.part(); p && assembly::function_of(*p) == assembly::PartFunction::bolt) {
      bolt = p->colour + " bolt";
      break;
    }
  auto synonyms = [&](const std::string& meaning) {
    std::vector<std::string> quoted;
    for (const auto& w : lexicon_.verb_phrases(meaning))
      if (w != meaning && quoted.size() < 3) quoted.push_back("'" + w + "'");
    return join(quoted, "or");
  };
  reply.text =
      "I understand instructions, questions and names. Instructions: 'take the " + part +
      "' (also " + synonyms("take") + "), 'put the ring on the " + bolt +
      "', 'screw the cube onto the " + bolt +
      "', 'place it on the table'. Questions: 'what is in my left hand?', 'what "
      "is on the table?', 'where is the " +
      part + "?', 'how many bolts are there?', 'what can I build?', 'when did I take the " + part +
      "?', 'what did I do last?'. Names: 'this is the airplane'. Building: 'let's "
      "build the propeller', then 'what next?'. Describe parts by colour, type, size "
      "('the long bar'), place ('the cube closest to the " +
      bolt + "', 'the second bolt from the left') or 'it'.";
  reply.reason = "help";
  return reply;
}

// "What can I build?": the stored assemblies whose parts are all here (loose on the table or
// in a hand), and for the others what is missing.
Reply Dialog::Impl::answer_buildable(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  if (!store_) {
    reply.act = Act::reject;
    reply.text = "I have no assembly database, so I know nothing to build.";
    return reply;
  }
  auto names = store_->names();
  if (!names || names->empty()) {
    reply.text =
        "I know no assemblies yet. Build one and tell me its name: 'this is the airplane'.";
    return reply;
  }
  std::map<std::string, int> here;  // loose parts by kind ("red-round-bolt")
  for (const auto& t : turn.all)
    if (const auto* p = t.part()) ++here[p->kind()];
  std::vector<std::string> can, cannot;
  std::set<std::string> seen;  // one structure may have several names
  for (const auto& name : *names) {
    auto a = store_->assembly_by_name(name);
    if (!a) continue;
    if (!seen.insert(structure_key(*a)).second) continue;
    auto left = here;                  // what is still free for this assembly
    std::vector<std::string> missing;  // in the assembly's order: bolt, misc parts, nut
    for (const auto& p : a->parts()) {
      if (left[p.kind()] > 0)
        --left[p.kind()];
      else
        missing.push_back(with_article(part_words(p.colour, p.type)));
    }
    if (missing.empty())
      can.push_back("the " + name);
    else
      cannot.push_back("the " + name + " (it needs " + join(missing, "and") + " more)");
  }
  if (can.empty())
    reply.text =
        "With the parts here you can build none of the assemblies I know: " + join(cannot, "and") +
        ".";
  else
    reply.text = "With the parts here you can build " + join(can, "and") + "." +
                 (cannot.empty() ? "" : " Not " + join(cannot, "or") + ".");
  reply.reason = std::to_string(here.size()) + " kinds of loose parts here";
  return reply;
}

}  // namespace werkbank::dialog
