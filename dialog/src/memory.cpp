// Questions about the past (dialog.hpp, memory.hpp): what the person did, when, what the
// hands held before, how an assembly was built (its plan, recovered from the events), how
// many parts were used and why a thing is where it is — answered from the session's action
// events, with times relative to now.
#include "werkbank/dialog/memory.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <set>

#include "dialog_internal.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::dialog {

using namespace wording;

std::optional<double> seconds_since(const std::string& iso_utc) {
  std::tm tm{};
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  char zone = 0;
  if (std::sscanf(iso_utc.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &year, &month, &day, &hour, &minute,
                  &second, &zone) != 7 ||
      zone != 'Z')
    return std::nullopt;
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  const std::time_t then = timegm(&tm);
  if (then == static_cast<std::time_t>(-1)) return std::nullopt;
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  return std::difftime(now, then);
}

Result<RecalledSession> recall_session(db::Database& database, db::SessionId session,
                                       std::optional<double> now) {
  auto sessions = database.list_sessions();
  if (!sessions) return sessions.error();
  RecalledSession recalled;
  bool found = false;
  for (const auto& s : *sessions)
    if (s.id == session) {
      recalled.title = s.title;
      recalled.started_at = s.started_at;
      found = true;
    }
  if (!found)
    return Result<RecalledSession>::failure("no session " + std::to_string(session) +
                                            " in the database");
  auto events = database.session_events(session);
  if (!events) return events.error();
  for (const auto& e : *events) {
    auto parsed = reasoning::parse_action_event(e.json);
    if (!parsed) {
      // Replies, stored assemblies and activities are logged too; they are no actions.
      if (parsed.error().message.rfind("unknown event", 0) != 0)
        recalled.problems.push_back("session " + std::to_string(session) + ", event " +
                                    std::to_string(e.sequence) + ": " + parsed.error().message +
                                    " - skipped");
      continue;
    }
    recalled.memory.events.push_back(std::move(parsed).value());
  }
  if (now) {
    recalled.memory.now = *now;
  } else {
    recalled.memory.now = seconds_since(recalled.started_at).value_or(0);
    if (!recalled.memory.events.empty())
      recalled.memory.now = std::max(recalled.memory.now, recalled.memory.events.back().t);
  }
  return recalled;
}

namespace {

using reasoning::ActionEvent;

bool is_person_action(ActionKind k) {
  return k == ActionKind::pick || k == ActionKind::put || k == ActionKind::screw ||
         k == ActionKind::place || k == ActionKind::connect || k == ActionKind::unscrew;
}

// Whether an event is an action the person's verb names (take = Pick, connect = Put or Screw).
bool verb_names(const std::string& verb, ActionKind k) {
  if (verb == "take") return k == ActionKind::pick;
  if (verb == "put") return k == ActionKind::put;
  if (verb == "screw") return k == ActionKind::screw;
  if (verb == "place") return k == ActionKind::place;
  if (verb == "unscrew") return k == ActionKind::unscrew;
  if (verb == "connect")
    return k == ActionKind::put || k == ActionKind::screw || k == ActionKind::connect;
  return false;
}

}  // namespace

std::string Dialog::Impl::said_in_past(const ActionEvent& e) const {
  auto words_of = [&](const std::string& notation) { return describe(thing_of(notation)); };
  const std::string hand = e.hand ? hand_text(*e.hand) : std::string("a hand");
  switch (e.kind) {
    case ActionKind::pick:
      return "you took " + words_of(e.subject) + " with " + hand;
    case ActionKind::put:
      return "you put " + words_of(e.object) + " on " + words_of(e.subject);
    case ActionKind::screw:
      return "you screwed " + words_of(e.object) + " onto " + words_of(e.subject);
    case ActionKind::place:
      return "you placed " + words_of(e.subject) + " on the table";
    case ActionKind::connect:
      return "you tightened " + words_of(e.subject);
    case ActionKind::unscrew:
      return "you took " + words_of(e.object) + " off " + words_of(e.subject);
    case ActionKind::new_part:
      return words_of(e.subject) + " appeared on the table";
    default:
      return "something happened that I could not explain";
  }
}

std::string Dialog::Impl::ago_of(const ActionEvent& e) const { return ago(now() - e.t); }

std::vector<std::size_t> Dialog::Impl::person_actions() const {
  const auto& events = past();
  std::vector<std::size_t> actions;
  for (std::size_t i = 0; i < events.size(); ++i)
    if (is_person_action(events[i].kind)) actions.push_back(i);
  return actions;
}

// The ids of the events that `np` names among those the verb allows: by description of
// what each event moved (pick, place: X; put, screw: the part given, Y), or — for a
// pronoun — by the scene id the pronoun means.
std::vector<std::size_t> Dialog::Impl::matching(const Turn& turn,
                                                const std::optional<NounPhrase>& np,
                                                const std::string& verb,
                                                const std::optional<NounPhrase>& target) const {
  const auto& events = past();
  std::vector<Thing> moved, onto;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    if (!is_person_action(e.kind) || (!verb.empty() && !verb_names(verb, e.kind))) continue;
    const bool joined =
        e.kind == ActionKind::put || e.kind == ActionKind::screw || e.kind == ActionKind::unscrew;
    moved.push_back(thing_of(joined ? e.object : e.subject));
    onto.push_back(thing_of(e.subject));
    moved.back().id = onto.back().id = std::to_string(i);
    index.push_back(i);
  }
  // The positions in `index` of the events `phrase` names among `candidates`.
  auto chosen = [&](const std::optional<NounPhrase>& phrase, const std::vector<Thing>& candidates) {
    std::set<std::size_t> positions;
    if (!phrase) {
      for (std::size_t k = 0; k < index.size(); ++k) positions.insert(k);
      return positions;
    }
    if (phrase->pronoun != Pronoun::none) {
      auto r = resolve(*phrase, turn.all, false);
      for (const auto& m : r.matches)
        for (std::size_t k = 0; k < index.size(); ++k)
          if (events[index[k]].id == m.id) positions.insert(k);
      return positions;
    }
    std::set<std::size_t> keep;
    for (const auto& m : resolve(*phrase, candidates, false).matches) keep.insert(std::stoul(m.id));
    for (std::size_t k = 0; k < index.size(); ++k)
      if (keep.count(index[k])) positions.insert(k);
    return positions;
  };
  const auto a = chosen(np, moved), b = chosen(target, onto);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < index.size(); ++k)
    if (a.count(k) && b.count(k)) out.push_back(index[k]);
  return out;
}

namespace {

// The verb of a question about the past as the answer says it: "take", "put down".
std::string past_verb_words(const std::string& verb) {
  if (verb == "place") return "put down";
  return verb;
}

// "I have not seen you do anything yet." when the person did nothing.
std::optional<Reply> nothing_seen(Reply reply, const std::vector<std::size_t>& actions) {
  if (!actions.empty()) return std::nullopt;
  reply.text = "I have not seen you do anything yet.";
  return reply;
}

}  // namespace

// "What did I do last?", "what did I just pick up?", "which part did I take first?", "what
// did I do before that?", "what did I put down 10 seconds ago?"
Reply Dialog::Impl::answer_last(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& u = turn.u;
  const auto actions = person_actions();
  if (auto none = nothing_seen(reply, actions)) return *none;
  const auto& events = past();
  const auto found = matching(turn, u.object, u.verb, std::nullopt);
  const std::string what = u.object ? " " + with_article(np_words(*u.object)) : " anything";
  const std::string done = u.verb.empty() ? "do" : past_verb_words(u.verb);
  if (found.empty()) {
    reply.text = "I have not seen you " + done + (u.verb.empty() ? "" : what) + " yet.";
    reply.reason =
        "no " + (u.verb.empty() ? std::string("action") : u.verb + " event") + " matches";
    return reply;
  }
  std::optional<std::size_t> chosen;
  std::string lead;
  switch (u.when) {
    case PastTime::latest:
      chosen = found.back();
      break;
    case PastTime::first:
      chosen = found.front();
      lead = "First, ";
      break;
    case PastTime::before_that: {
      // Before the event talked about last; without one, before the last action.
      const std::size_t anchor =
          past_focus_ && *past_focus_ < events.size() ? *past_focus_ : actions.back();
      for (auto i : found)
        if (i < anchor) chosen = i;
      lead = "Before that, ";
      if (!chosen) {
        reply.text = "Before that I saw you " + done + " nothing" +
                     (u.verb.empty() ? "" : " of that kind") + ": " + said_in_past(events[anchor]) +
                     " (" + ago_of(events[anchor]) + ") was the first.";
        if (u.verb.empty())
          reply.text = "Nothing before that: " + said_in_past(events[anchor]) + " (" +
                       ago_of(events[anchor]) + ") was the first thing you did.";
        reply.text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(reply.text[0])));
        return reply;
      }
      break;
    }
    case PastTime::ago: {
      const double at = now() - u.seconds_ago;
      for (auto i : found)
        if (events[i].t <= at + 0.5) chosen = i;
      if (!chosen) {
        reply.text = capitalise(u.time_words) + " you had not " + done +
                     (u.verb.empty() ? " anything" : what) +
                     " yet: " + said_in_past(events[found.front()]) + " " +
                     ago_of(events[found.front()]) + ".";
        return reply;
      }
      lead = capitalise(u.time_words) + " (" + ago_of(events[*chosen]) + "), ";
      break;
    }
  }
  const auto& e = events[*chosen];
  reply.text = lead.empty()              ? capitalise(said_in_past(e)) + " " + ago_of(e) + "."
               : u.when == PastTime::ago ? lead + said_in_past(e) + "."
                                         : lead + said_in_past(e) + ", " + ago_of(e) + ".";
  if (!e.id.empty()) reply.referents = {e.id};
  reply.reason = reasoning::describe(e);
  past_focus_ = *chosen;
  mention(reply.referents);
  return reply;
}

// "What have I done so far?": the last ten actions.
Reply Dialog::Impl::answer_done(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto actions = person_actions();
  if (auto none = nothing_seen(reply, actions)) return *none;
  const auto& events = past();
  std::vector<std::string> items;
  const std::size_t first = actions.size() > 10 ? actions.size() - 10 : 0;
  for (std::size_t k = first; k < actions.size(); ++k)
    items.push_back(said_in_past(events[actions[k]]) + " (" + ago_of(events[actions[k]]) + ")");
  reply.text = "You did " + number_word(actions.size()) + " thing" +
               (actions.size() == 1 ? "" : "s") + (first ? ", the last ten of them: " : ": ") +
               join(items, "and") + ".";
  mention(reply.referents);
  return reply;
}

// "When did I take the red bolt?"
Reply Dialog::Impl::answer_when(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& u = turn.u;
  const auto& events = past();
  auto found = matching(turn, u.object, u.verb, u.target);
  const std::string what = u.object ? "the " + np_words(*u.object) : "that";
  if (found.empty()) {
    reply.text = "I have not seen you " + u.verb + " " + what + ".";
    reply.reason = "no " + u.verb + " event matches";
    return reply;
  }
  std::vector<std::string> items;
  for (auto i : found) {
    items.push_back(said_in_past(events[i]) + " " + ago_of(events[i]));
    if (!events[i].id.empty() && std::find(reply.referents.begin(), reply.referents.end(),
                                           events[i].id) == reply.referents.end())
      reply.referents.push_back(events[i].id);
  }
  reply.text = (found.size() == 1 ? "" : capitalise(number_word(found.size())) + " times: ") +
               join(items, "and") + ".";
  past_focus_ = found.back();
  reply.text = capitalise(reply.text);
  mention(reply.referents);
  return reply;
}

namespace {

// The notations the two hands hold ("" for an empty hand).
std::array<std::string, 2> notations_of(const reasoning::HandStates& hands) {
  std::array<std::string, 2> out;
  for (int h = 0; h < 2; ++h) out[h] = hands[h].empty() ? "" : hands[h].notation;
  return out;
}

// The hands before event `i`, from the event itself: the acting hand held X (put, screw: the
// other hand held Y); the other hand is as after it.
std::array<std::string, 2> hands_before(const std::vector<ActionEvent>& events, std::size_t i) {
  const auto& e = events[i];
  std::array<std::string, 2> before = notations_of(e.hands);
  if (e.hand) {
    const int acting = static_cast<int>(*e.hand), other = 1 - acting;
    if (e.kind == ActionKind::pick) before[acting].clear();
    if (e.kind == ActionKind::place || e.kind == ActionKind::connect) before[acting] = e.subject;
    if (e.kind == ActionKind::put || e.kind == ActionKind::screw) {
      before[acting] = e.subject;
      before[other] = e.object;
    }
    if (e.kind == ActionKind::unscrew) {
      before[acting] = e.subject;
      before[other].clear();
    }
  } else if (i > 0) {
    before = notations_of(events[i - 1].hands);
  }
  return before;
}

}  // namespace

// "What was in my left hand before I screwed?"
Reply Dialog::Impl::answer_held_before(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& u = turn.u;
  auto found = matching(turn, u.object, u.verb, u.target);
  if (found.empty()) {
    reply.text = "I have not seen you " + u.verb +
                 (u.object ? " the " + np_words(*u.object) : std::string()) + ".";
    return reply;
  }
  const auto& e = past()[found.back()];
  const auto before = hands_before(past(), found.back());
  past_focus_ = found.back();
  last_hand_question_ = u;
  held_moment_.reset();
  std::vector<Hand> asked =
      u.hand ? std::vector<Hand>{*u.hand} : std::vector<Hand>{Hand::left, Hand::right};
  std::vector<std::string> parts;
  for (Hand h : asked) {
    const auto& held = before[static_cast<int>(h)];
    parts.push_back(hand_text(h) + " " +
                    (held.empty() ? "was empty" : "held " + describe(thing_of(held))));
  }
  reply.text = "Before " + said_in_past(e) + " (" + ago_of(e) + "), " + join(parts, "and") + ".";
  if (!e.id.empty()) reply.referents = {e.id};
  reply.reason = reasoning::describe(e);
  mention(reply.referents);
  return reply;
}

// "How many parts have I used?": the parts taken from the table, each once.
Reply Dialog::Impl::answer_used(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& events = past();
  std::vector<Thing> used;
  std::set<std::string> ids;
  for (auto i : person_actions()) {
    const auto& e = events[i];
    if (e.kind != ActionKind::pick || !ids.insert(e.id).second) continue;
    Thing t = thing_of(e.subject);
    t.id = e.id;
    if (t.part()) used.push_back(std::move(t));
  }
  NounPhrase np = turn.u.object ? *turn.u.object : NounPhrase{};
  np.extreme = Extreme::none;
  np.on_table = np.held = false;
  auto r = resolve(np, used, false);
  const std::string noun = np.noun.empty() || np.noun == "thing" ? "part" : np.noun;
  std::string adjectives = np.colour.empty() ? "" : np.colour + " ";
  if (r.matches.empty()) {
    reply.text = "You have not used any " + adjectives + plural_of(noun) + " yet.";
    return reply;
  }
  std::vector<std::string> items;
  for (const auto& t : r.matches) {
    items.push_back(with_article(part_words(t.part()->colour, t.part()->type)));
    reply.referents.push_back(t.id);
  }
  const std::size_t n = r.matches.size();
  reply.text = "You have used " + number_word(n) + " " + adjectives +
               (n == 1 ? noun : plural_of(noun)) + ": " + join(items, "and") + ".";
  mention(reply.referents);
  return reply;
}

// "Why is the bolt in my hand?": the last event that brought it where it is, and the
// instruction werkbank gave for it.
Reply Dialog::Impl::answer_why(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& events = past();
  const Thing* x = nullptr;
  if (auto r = resolve_slot(turn, *turn.u.object, turn.bound_object, true, false, x)) return *r;
  reply.referents = {x->id};
  const std::string it = capitalise(describe(*x));
  std::optional<std::size_t> cause;
  for (std::size_t i = events.size(); i-- > 0;) {
    const auto& e = events[i];
    if (e.id != x->id) continue;
    const bool brings_to_hand = e.kind == ActionKind::pick || e.kind == ActionKind::put ||
                                e.kind == ActionKind::screw || e.kind == ActionKind::connect;
    const bool brings_to_table = e.kind == ActionKind::place || e.kind == ActionKind::new_part;
    if ((x->hand && brings_to_hand) || (!x->hand && brings_to_table)) {
      cause = i;
      break;
    }
  }
  const std::string where = x->hand ? "in " + hand_text(*x->hand) : "on the table";
  if (!cause) {
    reply.text = it + " has been " + where + " since I started watching.";
    return reply;
  }
  const auto& e = events[*cause];
  reply.text = it + " is " + where + " because " + said_in_past(e) + " " + ago_of(e);
  for (auto i = instructed_.rbegin(); i != instructed_.rend(); ++i)
    if (i->t <= e.t && (i->action.object == x->id || i->action.target == x->id) &&
        verb_names(i->action.verb, e.kind)) {
      reply.text += ", as I had asked you to (\"" + i->text + "\")";
      break;
    }
  reply.text += ". The event: " + reasoning::describe(e) + ".";
  mention(reply.referents);
  return reply;
}

// The assembly "how did I build …?" asks about: a stored name, or a description of a thing
// here; its structure key and how it is called, or the reply when there is none.
std::optional<Reply> Dialog::Impl::how_built_target(const Turn& turn, Reply& reply,
                                                    std::string& key, std::string& called) {
  const auto& u = turn.u;
  if (!u.name.empty() && stored(u.name)) {
    key = structure_key(*stored(u.name));
    called = "the " + u.name;
    return std::nullopt;
  }
  if (!u.object) {
    reply.act = Act::reject;
    reply.text = "I don't know an assembly called '" + u.name + "'.";
    return reply;
  }
  const Thing* x = nullptr;
  if (auto r = resolve_slot(turn, *u.object, turn.bound_object, true, true, x)) return *r;
  if (!x->is_assembly()) {
    reply.text = capitalise(describe(*x)) + " is a single part: nobody built it.";
    return reply;
  }
  key = structure_key(*x->structure);
  called = describe(*x);
  return std::nullopt;
}

namespace {

// The events that built the structure placed at `placed`: back from that Place through
// every Put, Screw and Pick of the ids that went into it (an assembly keeps its id while
// parts are added; a placed subassembly picked again joins with its own Place), in order.
std::vector<std::size_t> building_steps(const std::vector<ActionEvent>& events,
                                        std::size_t placed) {
  std::set<std::string> ids{events[placed].id};
  std::vector<std::size_t> steps{placed};
  for (std::size_t i = placed; i-- > 0;) {
    const auto& e = events[i];
    if (e.id.empty() || !ids.count(e.id)) continue;
    if (e.kind == ActionKind::put || e.kind == ActionKind::screw || e.kind == ActionKind::connect) {
      steps.push_back(i);
      if (i > 0)
        for (const auto& held : events[i - 1].hands)
          if (!held.empty()) ids.insert(held.id);
    } else if (e.kind == ActionKind::pick || e.kind == ActionKind::place) {
      steps.push_back(i);
    }
  }
  std::reverse(steps.begin(), steps.end());
  return steps;
}

// One building step as a plan step ("pick red-round-bolt", "put", "place a1"; "" for a
// connect). A Place before the last is a subassembly put aside and picked again by its id
// (`named`).
std::string plan_step(const ActionEvent& e, bool last, const std::set<std::string>& named) {
  auto part_kind = [](const std::string& notation) {
    auto part = assembly::parse_part(notation);
    return part ? part->kind() : notation;
  };
  switch (e.kind) {
    case ActionKind::pick:
      return "pick " + (named.count(e.id) ? e.id : part_kind(e.subject));
    case ActionKind::put:
      return "put";
    case ActionKind::screw:
      return "screw";
    case ActionKind::place:
      return last ? "place" : "place " + e.id;
    default:
      return "";
  }
}

// One building step in words ("took the red round bolt with your left hand"), with `what`
// the thing it moved.
std::string step_words(const ActionEvent& e, bool last, const std::string& what) {
  switch (e.kind) {
    case ActionKind::pick:
      return "took " + what + (e.hand ? " with " + hand_text(*e.hand) : "");
    case ActionKind::put:
      return "put " + what + " on the bolt";
    case ActionKind::screw:
      return "screwed " + what + " on";
    case ActionKind::connect:
      return "tightened it";
    case ActionKind::place:
      return last ? "placed it on the table" : "put it aside on the table";
    default:
      return "";
  }
}

}  // namespace

// "How did I build the propeller?": the plan recovered from the events (building_steps).
Reply Dialog::Impl::answer_how_built(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& events = past();
  std::string key, called;
  if (auto r = how_built_target(turn, reply, key, called)) return *r;
  std::optional<std::size_t> placed;
  for (std::size_t i = events.size(); i-- > 0;) {
    const auto& e = events[i];
    if (e.kind != ActionKind::place) continue;
    auto parsed = assembly::parse_assembly(e.subject);
    if (parsed && !parsed->is_part() && structure_key(*parsed) == key) {
      placed = i;
      break;
    }
  }
  if (!placed) {
    reply.text = "I have not seen you build " + called + ".";
    return reply;
  }
  const auto steps = building_steps(events, *placed);
  std::set<std::string> named;
  for (auto i : steps)
    if (events[i].kind == ActionKind::place && i != *placed) named.insert(events[i].id);
  std::vector<std::string> words;
  std::string plan_text;
  for (auto i : steps) {
    const auto& e = events[i];
    const bool joined = e.kind == ActionKind::put || e.kind == ActionKind::screw;
    if (auto step = plan_step(e, i == *placed, named); !step.empty())
      plan_text += (plan_text.empty() ? "" : "; ") + step;
    if (auto said = step_words(e, i == *placed, describe(thing_of(joined ? e.object : e.subject)));
        !said.empty())
      words.push_back(said);
  }
  const std::string from = ago(now() - events[steps.front()].t),
                    to = ago(now() - events[*placed].t);
  reply.text = "You built " + called + " in " + number_word(steps.size()) + " steps" +
               (from == to ? " " + to : ", from " + from + " to " + to) + ": you " +
               join(words, "and") + ". As a plan: " + plan_text + ".";
  reply.referents = {events[*placed].id};
  reply.reason = "recovered from " + std::to_string(steps.size()) + " of " +
                 std::to_string(events.size()) + " events";
  mention(reply.referents);
  return reply;
}

namespace {

// The hands after event k of `events` (k = -1: before the first; with no events, `now`).
std::array<std::string, 2> hands_after(const std::vector<ActionEvent>& events, long k,
                                       const reasoning::HandStates& now) {
  if (k < 0 && !events.empty()) return hands_before(events, 0);
  return notations_of(k < 0 ? now : events[static_cast<std::size_t>(k)].hands);
}

}  // namespace

// "what did my left hand hold?" without a moment: what each hand held last (now, or until
// the event that emptied it).
Reply Dialog::Impl::answer_held_last(Reply reply, const std::vector<Hand>& asked) {
  const auto& events = past();
  const auto& hands_now = memory_ ? reasoning::HandStates{} : scene().hands;
  std::vector<std::string> parts;
  for (Hand h : asked) {
    const int hi = static_cast<int>(h);
    if (!hands_now[hi].empty() && !memory_) {
      parts.push_back(hand_text(h) + " holds " + holding(h) + " now");
      continue;
    }
    std::optional<std::size_t> emptied;
    std::string held;
    for (std::size_t i = events.size(); i-- > 0 && held.empty();) {
      const auto before = hands_before(events, i);
      if (!before[hi].empty() && events[i].hands[hi].empty()) {
        emptied = i;
        held = before[hi];
      }
    }
    if (!emptied) {
      parts.push_back(hand_text(h) + " has held nothing since I began watching");
      continue;
    }
    parts.push_back(hand_text(h) + " last held " + describe(thing_of(held)) + ", until " +
                    said_in_past(events[*emptied]) + " " + ago_of(events[*emptied]));
    past_focus_ = *emptied;
  }
  reply.text = capitalise(join(parts, "and")) + ".";
  held_moment_.reset();
  return reply;
}

// "What was in my right hand 5 seconds ago?", "… before that?", "what was in my left hand?"
Reply Dialog::Impl::answer_held_at(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& u = turn.u;
  const auto& events = past();
  const auto& hands_now = memory_ ? reasoning::HandStates{} : scene().hands;
  last_hand_question_ = u;
  const std::vector<Hand> asked =
      u.hand ? std::vector<Hand>{*u.hand} : std::vector<Hand>{Hand::left, Hand::right};
  const std::string whose = u.hand ? hand_text(*u.hand) : std::string("your hands");
  auto held_words = [&](const std::array<std::string, 2>& held, Hand h) {
    const auto& what = held[static_cast<int>(h)];
    return hand_text(h) + " " + (what.empty() ? "was empty" : "held " + describe(thing_of(what)));
  };
  auto say = [&](const std::array<std::string, 2>& held) {
    std::vector<std::string> parts;
    for (Hand h : asked) parts.push_back(held_words(held, h));
    return join(parts, "and");
  };
  long moment = -1;
  std::string lead;
  if (reuse_moment_ && held_moment_) {
    moment = *held_moment_;
    lead = held_moment_words_;
  } else if (u.when == PastTime::ago) {
    const double at = now() - u.seconds_ago;
    if (at < 0) {
      reply.text = capitalise(u.time_words) + " is before I began watching (" + ago(now()) +
                   "), so I cannot say what " + whose + " held then.";
      reply.reason = "the session's clock starts at 0; asked for t = " + std::to_string(at);
      return reply;
    }
    for (std::size_t i = 0; i < events.size(); ++i)
      if (events[i].t <= at) moment = static_cast<long>(i);
    lead = capitalise(u.time_words);
    reply.reason = "the hands after the last event at or before t = " + std::to_string(at);
  } else if (u.when == PastTime::before_that) {
    const auto actions = person_actions();
    if (auto none = nothing_seen(reply, actions)) return *none;
    const std::size_t anchor =
        past_focus_ && *past_focus_ < events.size() ? *past_focus_ : actions.back();
    moment = static_cast<long>(anchor) - 1;
    lead = "Before " + said_in_past(events[anchor]) + " (" + ago_of(events[anchor]) + ")";
    std::optional<std::size_t> previous;
    for (auto i : actions)
      if (i < anchor) previous = i;
    if (previous) past_focus_ = *previous;
    reply.referents = events[anchor].id.empty() ? std::vector<std::string>{}
                                                : std::vector<std::string>{events[anchor].id};
  } else {
    return answer_held_last(reply, asked);
  }
  held_moment_ = moment;
  held_moment_words_ = lead;
  const auto held = hands_after(events, moment, hands_now);
  reply.text = lead + ", " + say(held) + ".";
  // What changed since, for the hand asked about.
  const bool at_a_time = held_moment_words_.rfind("Before ", 0) != 0;
  if (at_a_time && u.hand && moment + 1 < static_cast<long>(events.size())) {
    const int hi = static_cast<int>(*u.hand);
    for (std::size_t i = static_cast<std::size_t>(moment + 1); i < events.size(); ++i) {
      const auto& after = events[i].hands[hi];
      if ((after.empty() ? "" : after.notation) == held[hi]) continue;
      reply.text += " Then " + said_in_past(events[i]) + " (" + ago_of(events[i]) + ").";
      break;
    }
  }
  mention(reply.referents);
  return reply;
}

// "Left hand?": the last question about the hands, about this hand (the same moment).
Reply Dialog::Impl::answer_hand_ellipsis(const Turn& turn) {
  Utterance again;
  again.intent = Intent::ask_hand;
  if (last_hand_question_) again = *last_hand_question_;
  again.hand = turn.u.hand;
  struct Reset {
    bool& flag;
    ~Reset() { flag = false; }
  } reset{reuse_moment_};
  reuse_moment_ = again.intent == Intent::ask_held_at;
  return handle(again, turn.bound_object, turn.bound_target, turn.reply);
}

// "What did I do wrong?": the mistakes the guide saw, the last ones first put right or not.
Reply Dialog::Impl::answer_mistakes(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  if (mistakes_.empty()) {
    reply.text = ever_guided_
                     ? "Nothing: every action I saw fitted the plan."
                     : "I notice mistakes while I guide you along a plan ('let's build …'), and I "
                       "have not guided you yet.";
    return reply;
  }
  const std::size_t n = mistakes_.size(), first = n > 5 ? n - 5 : 0;
  std::vector<std::string> said{"You made " + number_word(n) + (n == 1 ? " mistake" : " mistakes") +
                                (first ? "; the last five." : ".")};
  for (std::size_t i = first; i < n; ++i) {
    const auto& m = mistakes_[i];
    said.push_back(capitalise(ago(now() - m.t)) + ": " + m.text);
    if (m.put_right) said.emplace_back("You put that right.");
  }
  for (const auto& sentence : said) reply.text += (reply.text.empty() ? "" : " ") + sentence;
  return reply;
}

}  // namespace werkbank::dialog
