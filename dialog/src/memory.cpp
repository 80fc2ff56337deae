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
         k == ActionKind::place || k == ActionKind::connect;
}

// Whether an event is an action the person's verb names (take = Pick, connect = Put or Screw).
bool verb_names(const std::string& verb, ActionKind k) {
  if (verb == "take") return k == ActionKind::pick;
  if (verb == "put") return k == ActionKind::put;
  if (verb == "screw") return k == ActionKind::screw;
  if (verb == "place") return k == ActionKind::place;
  if (verb == "connect")
    return k == ActionKind::put || k == ActionKind::screw || k == ActionKind::connect;
  return false;
}

}  // namespace

Reply Dialog::answer_past(const Turn& turn) {
  Reply reply = turn.reply;
  reply.act = Act::answer;
  const auto& events = past();
  const double t_now = now();
  // What a notation is called: "the red round bolt", "the propeller", "the partial assembly …".
  auto words_of = [&](const std::string& notation) {
    Thing t;
    t.notation = notation;
    if (auto parsed = assembly::parse_assembly(notation)) t.structure = std::move(parsed).value();
    return describe(t);
  };
  auto hand_of = [](const ActionEvent& e) {
    return e.hand ? hand_text(*e.hand) : std::string("a hand");
  };
  // The event as the person did it, in the past tense: "you took the red round bolt with
  // your left hand".
  auto sentence = [&](const ActionEvent& e) -> std::string {
    switch (e.kind) {
      case ActionKind::pick:
        return "you took " + words_of(e.subject) + " with " + hand_of(e);
      case ActionKind::put:
        return "you put " + words_of(e.object) + " on " + words_of(e.subject);
      case ActionKind::screw:
        return "you screwed " + words_of(e.object) + " onto " + words_of(e.subject);
      case ActionKind::place:
        return "you placed " + words_of(e.subject) + " on the table";
      case ActionKind::connect:
        return "you tightened " + words_of(e.subject);
      case ActionKind::new_part:
        return words_of(e.subject) + " appeared on the table";
      default:
        return "something happened that I could not explain";
    }
  };
  auto when = [&](const ActionEvent& e) { return ago(t_now - e.t); };
  // The ids of the events that `np` names among those the verb allows: by description of
  // what each event moved (pick, place: X; put, screw: the part given, Y), or — for a
  // pronoun — by the scene id the pronoun means.
  auto matching = [&](const std::optional<NounPhrase>& np, const std::string& verb,
                      const std::optional<NounPhrase>& target) {
    std::vector<std::size_t> out;
    std::vector<Thing> moved, onto;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < events.size(); ++i) {
      const auto& e = events[i];
      if (!is_person_action(e.kind) || (!verb.empty() && !verb_names(verb, e.kind))) continue;
      const bool joined = e.kind == ActionKind::put || e.kind == ActionKind::screw;
      for (auto* into : {&moved, &onto}) {
        Thing t;
        t.id = std::to_string(i);
        t.notation = into == &moved ? (joined ? e.object : e.subject) : e.subject;
        if (auto parsed = assembly::parse_assembly(t.notation)) t.structure = *parsed;
        into->push_back(std::move(t));
      }
      index.push_back(i);
    }
    auto chosen = [&](const std::optional<NounPhrase>& phrase, const std::vector<Thing>& things) {
      std::set<std::size_t> keep;
      if (!phrase) {
        for (std::size_t k = 0; k < index.size(); ++k) keep.insert(k);
        return keep;
      }
      if (phrase->pronoun != Pronoun::none) {
        auto r = resolve(*phrase, turn.all, false);
        for (const auto& m : r.matches)
          for (std::size_t k = 0; k < index.size(); ++k)
            if (events[index[k]].id == m.id) keep.insert(k);
        return keep;
      }
      auto r = resolve(*phrase, things, false);
      for (const auto& m : r.matches) keep.insert(std::stoul(m.id));
      std::set<std::size_t> positions;
      for (std::size_t k = 0; k < index.size(); ++k)
        if (keep.count(index[k])) positions.insert(k);
      return positions;
    };
    const auto a = chosen(np, moved), b = chosen(target, onto);
    for (std::size_t k = 0; k < index.size(); ++k)
      if (a.count(k) && b.count(k)) out.push_back(index[k]);
    return out;
  };
  const auto& u = turn.u;
  std::vector<std::size_t> actions;
  for (std::size_t i = 0; i < events.size(); ++i)
    if (is_person_action(events[i].kind)) actions.push_back(i);

  switch (u.intent) {
    case Intent::ask_last: {
      if (actions.empty()) {
        reply.text = "I have not seen you do anything yet.";
        return reply;
      }
      const auto& e = events[actions.back()];
      reply.text = capitalise(sentence(e)) + " " + when(e) + ".";
      if (!e.id.empty()) reply.referents = {e.id};
      reply.reason = reasoning::describe(e);
      break;
    }
    case Intent::ask_done: {
      if (actions.empty()) {
        reply.text = "I have not seen you do anything yet.";
        return reply;
      }
      std::vector<std::string> items;
      const std::size_t first = actions.size() > 10 ? actions.size() - 10 : 0;
      for (std::size_t k = first; k < actions.size(); ++k)
        items.push_back(sentence(events[actions[k]]) + " (" + when(events[actions[k]]) + ")");
      reply.text = "You did " + number_word(actions.size()) + " thing" +
                   (actions.size() == 1 ? "" : "s") + (first ? ", the last ten of them: " : ": ") +
                   join(items, "and") + ".";
      break;
    }
    case Intent::ask_when: {
      auto found = matching(u.object, u.verb, u.target);
      const std::string what = u.object ? "the " + np_words(*u.object) : "that";
      if (found.empty()) {
        reply.text = "I have not seen you " + u.verb + " " + what + ".";
        reply.reason = "no " + u.verb + " event matches";
        return reply;
      }
      std::vector<std::string> items;
      for (auto i : found) {
        items.push_back(sentence(events[i]) + " " + when(events[i]));
        if (!events[i].id.empty() && std::find(reply.referents.begin(), reply.referents.end(),
                                               events[i].id) == reply.referents.end())
          reply.referents.push_back(events[i].id);
      }
      reply.text = (found.size() == 1 ? "" : capitalise(number_word(found.size())) + " times: ") +
                   join(items, "and") + ".";
      reply.text = capitalise(reply.text);
      break;
    }
    case Intent::ask_held_before: {
      auto found = matching(u.object, u.verb, u.target);
      if (found.empty()) {
        reply.text = "I have not seen you " + u.verb +
                     (u.object ? " the " + np_words(*u.object) : std::string()) + ".";
        return reply;
      }
      const auto& e = events[found.back()];
      // The hands before the event, from the event itself: the acting hand held X (put,
      // screw: the other hand held Y); the other hand is as after it.
      std::array<std::string, 2> before;
      for (Hand h : {Hand::left, Hand::right})
        if (!e.hands[static_cast<int>(h)].empty())
          before[static_cast<int>(h)] = e.hands[static_cast<int>(h)].notation;
      if (e.hand) {
        const int acting = static_cast<int>(*e.hand), other = 1 - acting;
        if (e.kind == ActionKind::pick) before[acting].clear();
        if (e.kind == ActionKind::place || e.kind == ActionKind::connect)
          before[acting] = e.subject;
        if (e.kind == ActionKind::put || e.kind == ActionKind::screw) {
          before[acting] = e.subject;
          before[other] = e.object;
        }
      } else if (found.back() > 0) {
        const auto& previous = events[found.back() - 1].hands;
        for (int h = 0; h < 2; ++h) before[h] = previous[h].empty() ? "" : previous[h].notation;
      }
      std::vector<Hand> asked =
          u.hand ? std::vector<Hand>{*u.hand} : std::vector<Hand>{Hand::left, Hand::right};
      std::vector<std::string> parts;
      for (Hand h : asked) {
        const auto& held = before[static_cast<int>(h)];
        parts.push_back(hand_text(h) + " " +
                        (held.empty() ? "was empty" : "held " + words_of(held)));
      }
      reply.text = "Before " + sentence(e) + " (" + when(e) + "), " + join(parts, "and") + ".";
      if (!e.id.empty()) reply.referents = {e.id};
      reply.reason = reasoning::describe(e);
      break;
    }
    case Intent::ask_how_built:
      return answer_how_built(turn, reply);
    case Intent::ask_used: {
      // The parts taken from the table, each once.
      std::vector<Thing> used;
      std::set<std::string> ids;
      for (auto i : actions) {
        const auto& e = events[i];
        if (e.kind != ActionKind::pick || !ids.insert(e.id).second) continue;
        Thing t;
        t.id = e.id;
        t.notation = e.subject;
        if (auto parsed = assembly::parse_assembly(e.subject)) t.structure = *parsed;
        if (t.part()) used.push_back(std::move(t));
      }
      NounPhrase np = u.object ? *u.object : NounPhrase{};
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
      break;
    }
    case Intent::ask_why: {
      const Thing* x = nullptr;
      if (auto r = resolve_slot(turn, *u.object, turn.bound_object, true, false, x)) return *r;
      reply.referents = {x->id};
      const std::string it = capitalise(describe(*x));
      // The last event that brought it where it is.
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
      reply.text = it + " is " + where + " because " + sentence(e) + " " + when(e);
      // An instruction werkbank gave for it before the event.
      for (auto i = instructed_.rbegin(); i != instructed_.rend(); ++i)
        if (i->t <= e.t && (i->action.object == x->id || i->action.target == x->id) &&
            verb_names(i->action.verb, e.kind)) {
          reply.text += ", as I had asked you to (\"" + i->text + "\")";
          break;
        }
      reply.text += ". The event: " + reasoning::describe(e) + ".";
      break;
    }
    default:
      break;
  }
  mention(reply.referents);
  return reply;
}

// "How did I build the propeller?": the plan recovered from the events — back from the
// Place of that structure through every Put, Screw and Pick of the ids that went into it
// (an assembly keeps its id while parts are added; a placed subassembly picked again joins
// with its own Place).
Reply Dialog::answer_how_built(const Turn& turn, Reply reply) {
  const auto& events = past();
  const auto& u = turn.u;
  std::string key, called;
  if (!u.name.empty() && stored(u.name)) {
    key = structure_key(*stored(u.name));
    called = "the " + u.name;
  } else if (u.object) {
    const Thing* x = nullptr;
    if (auto r = resolve_slot(turn, *u.object, turn.bound_object, true, true, x)) return *r;
    if (!x->is_assembly()) {
      reply.text = capitalise(describe(*x)) + " is a single part: nobody built it.";
      return reply;
    }
    key = structure_key(*x->structure);
    called = describe(*x);
  } else {
    reply.act = Act::reject;
    reply.text = "I don't know an assembly called '" + u.name + "'.";
    return reply;
  }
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
  std::set<std::string> ids{events[*placed].id};
  std::vector<std::size_t> steps{*placed};
  for (std::size_t i = *placed; i-- > 0;) {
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
  // A Place before the last is a subassembly put aside and picked again by its id.
  std::set<std::string> named;
  for (auto i : steps)
    if (events[i].kind == ActionKind::place && i != *placed) named.insert(events[i].id);
  std::vector<std::string> words, plan;
  auto part_kind = [](const std::string& notation) {
    auto part = assembly::parse_part(notation);
    return part ? part->kind() : notation;
  };
  for (auto i : steps) {
    const auto& e = events[i];
    switch (e.kind) {
      case ActionKind::pick:
        plan.push_back("pick " + (named.count(e.id) ? e.id : part_kind(e.subject)));
        break;
      case ActionKind::put:
        plan.push_back("put");
        break;
      case ActionKind::screw:
        plan.push_back("screw");
        break;
      case ActionKind::place:
        plan.push_back(i == *placed ? "place" : "place " + e.id);
        break;
      default:
        break;
    }
    Thing t;
    t.notation = e.kind == ActionKind::put || e.kind == ActionKind::screw ? e.object : e.subject;
    if (auto parsed = assembly::parse_assembly(t.notation)) t.structure = *parsed;
    const std::string what = describe(t);
    switch (e.kind) {
      case ActionKind::pick:
        words.push_back("took " + what + (e.hand ? " with " + hand_text(*e.hand) : ""));
        break;
      case ActionKind::put:
        words.push_back("put " + what + " on the bolt");
        break;
      case ActionKind::screw:
        words.push_back("screwed " + what + " on");
        break;
      case ActionKind::connect:
        words.push_back("tightened it");
        break;
      case ActionKind::place:
        words.push_back(i == *placed ? "placed it on the table" : "put it aside on the table");
        break;
      default:
        break;
    }
  }
  std::string plan_text;
  for (const auto& p : plan) plan_text += (plan_text.empty() ? "" : "; ") + p;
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

}  // namespace werkbank::dialog
