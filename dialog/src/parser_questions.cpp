// The utterance parser's questions (parser.hpp) and the order in which an utterance is tried:
// social phrases, questions about the past, "what …", other questions, naming, an
// instruction, a fragment.
#include "parser.hpp"

namespace werkbank::dialog {

Utterance UtteranceParser::classify() {
  Utterance u;
  if (words_.empty()) {
    u.intent = Intent::empty;
    return u;
  }
  while (accept("filler.politeness")) {
  }
  if (at_end()) {
    u.intent = Intent::empty;
    return u;
  }
  const std::size_t start = pos_;
  if (auto social = social_phrase()) return *social;
  if (auto ellipsis = hand_ellipsis()) return *ellipsis;
  pos_ = start;
  if (auto past = past_question(start)) return *past;
  if (is(0, "what.opener")) return what_question();
  if (auto question = present_question(start)) return *question;
  if (auto naming = naming_statement(start)) return *naming;
  pos_ = start;
  if (auto instruction = instruction_statement()) return *instruction;
  pos_ = start;
  return fragment(start);
}

// "hello", "thanks", "help".
std::optional<Utterance> UtteranceParser::social_phrase() {
  Utterance u;
  if (accept("greeting")) {
    u.intent = Intent::greeting;
    pos_ = words_.size();
    return u;
  }
  if (accept("thanks")) {
    u.intent = Intent::thanks;
    pos_ = words_.size();
    return u;
  }
  if (accept("help")) {
    accept("help.after");
    u.intent = Intent::help;
    return finish_or_fail(u);
  }
  const std::size_t start = pos_;
  for (auto [key, intent] : {std::pair{"guide.stop", Intent::stop_guide},
                             std::pair{"guide.restart", Intent::restart_guide}}) {
    if (!accept(key)) continue;
    skip_trailing_fillers();
    if (at_end()) {
      u.intent = intent;
      return u;
    }
    pos_ = start;
  }
  return std::nullopt;
}

std::optional<Utterance> UtteranceParser::hand_ellipsis() {
  const std::size_t start = pos_;
  accept("hand_ellipsis.lead");
  accept("hand.in");
  accept("hand.owner");
  std::optional<Hand> hand = accept_hand_word();
  if (!hand || !accept("hand.noun")) {
    pos_ = start;
    return std::nullopt;
  }
  skip_trailing_fillers();
  if (!at_end()) {
    pos_ = start;
    return std::nullopt;
  }
  Utterance u;
  u.intent = Intent::hand_ellipsis;
  u.hand = hand;
  return u;
}

// "when did I take the red bolt?", "why is the bolt in my hand?", "how did I build it?".
std::optional<Utterance> UtteranceParser::past_question(std::size_t start) {
  Utterance u;
  if (accept("when.opener")) {
    u.intent = Intent::ask_when;
    if (!past_action(u)) return fail(start);
    return finish_or_fail(u);
  }
  if (accept("why.opener")) {
    u.intent = Intent::ask_why;
    accept("why.after");
    u.object = noun_phrase();
    if (!u.object) return fail(start);
    return finish_or_fail(u);
  }
  return how_built(start);
}

// "how did I build the propeller", "how was the wing built": a noun phrase or else a name.
std::optional<Utterance> UtteranceParser::how_built(std::size_t start) {
  if (!accept("how_built.opener")) return std::nullopt;
  Utterance u;
  u.intent = Intent::ask_how_built;
  accept("how_built.verb");
  const std::size_t object_start = pos_;
  if (auto np = noun_phrase()) {
    accept("how_built.participle");
    skip_trailing_fillers();
    if (at_end()) {
      u.object = np;
      u.name = np->name;
      return u;
    }
  }
  pos_ = object_start;
  u.name = rest_as_name();
  if (u.name.empty()) return fail(start);
  return u;
}

// "next", "how many …", "let's build …", "where is …", "is my left hand empty", "is X …",
// "does X match …", "am I holding anything".
std::optional<Utterance> UtteranceParser::present_question(std::size_t start) {
  Utterance u;
  if (accept("next.opener")) {
    u.intent = Intent::ask_next;
    return finish_or_fail(u);
  }
  if (accept("how_many.opener")) return how_many(start);
  if (accept("build.opener")) {
    accept("build.after");
    u.intent = Intent::build;
    u.name = rest_as_name();
    if (u.name.empty()) return fail(start);
    return u;
  }
  if (accept("where.opener")) {
    u.intent = Intent::ask_where;
    u.object = noun_phrase();
    if (!u.object) return fail(start);
    return finish_or_fail(u);
  }
  return hand_or_match_question(start);
}

Utterance UtteranceParser::how_many(std::size_t start) {
  Utterance u;
  u.intent = Intent::ask_count;
  u.object = noun_phrase();
  if (!u.object) return fail(start);
  u.object->plural = true;
  while (accept("how_many.after")) {
  }
  if (accept("used.opener")) {
    u.intent = Intent::ask_used;
    accept("used.after");
    return finish_or_fail(u);
  }
  if (accept("how_many.on_table")) u.object->on_table = true;
  if (accept("how_many.held")) u.object->held = true;
  return finish_or_fail(u);
}

std::optional<Utterance> UtteranceParser::hand_or_match_question(std::size_t start) {
  Utterance u;
  if (accept("hand_question.opener")) {
    if (auto h = accept_hand_word(); h && accept("hand.noun")) {
      accept("hand_question.state");
      u.intent = Intent::ask_hand;
      u.hand = h;
      return finish_or_fail(u);
    }
    pos_ = start;
  }
  if (accept("is.opener")) return is_question(start);
  if (accept("match.opener")) {
    if (auto np = noun_phrase()) {
      if (accept("match.verb")) {
        accept("match.verb_after");
        u.intent = Intent::ask_match;
        u.object = np;
        u.name = rest_as_name();
        if (u.name.empty()) return fail(start);
        return u;
      }
    }
    pos_ = start;
  }
  if (accept("holding.opener")) {
    accept("holding.object");
    u.intent = Intent::ask_hand;
    if (accept("hand.in")) u.hand = accept_hand_phrase();
    return finish_or_fail(u);
  }
  return std::nullopt;
}

// "is X complete", "is X the airplane", "is X on the table".
Utterance UtteranceParser::is_question(std::size_t start) {
  Utterance u;
  auto np = noun_phrase();
  if (!np) return fail(start);
  if (accept("complete")) {
    u.intent = Intent::ask_complete;
    u.object = np;
    return finish_or_fail(u);
  }
  accept("match.like");
  if (auto name = (accept("article.the"), name_at(pos_))) {
    pos_ += name->first;
    u.intent = Intent::ask_match;
    u.object = np;
    u.name = name->second;
    return finish_or_fail(u);
  }
  if (accept("where.after_is")) {
    u.intent = Intent::ask_where;
    u.object = np;
    return finish_or_fail(u);
  }
  return fail(start);
}

bool UtteranceParser::past_action(Utterance& u, bool object_optional) {
  auto verb = lexicon_.verb(words_, pos_);
  if (!verb) return false;
  const bool pick = is(0, "past.verb_with_up");
  pos_ += verb->length;
  u.verb = verb->meaning;
  if (pick) accept("verb.up");
  if (at_end()) return object_optional;
  auto object = noun_phrase();
  if (!object) return object_optional;
  u.object = object;
  if (pick) accept("verb.up");
  accept("past.particle");
  if (accept("past.target")) {
    if (accept("past.table")) return true;
    u.target = noun_phrase();
    if (!u.target) return false;
  }
  return true;
}

// --- "what …" ---

Utterance UtteranceParser::what_question() {
  const std::size_t start = pos_;
  ++pos_;  // what / which
  if (auto u = what_about_the_session()) return *u;
  if (auto u = what_held_before(start)) return *u;
  if (auto u = what_about_the_scene(start)) return *u;
  return fail(start);
}

// "what can you do", "what can I build", "what did I do last", "what have I done".
std::optional<Utterance> UtteranceParser::what_about_the_session() {
  Utterance u;
  if (accept("what.help")) {
    u.intent = Intent::help;
    return finish_or_fail(u);
  }
  if (accept("what.buildable")) {
    accept("what.buildable_after");
    u.intent = Intent::ask_buildable;
    return finish_or_fail(u);
  }
  if (auto past = what_did_i()) return past;
  if (accept("what.last")) {
    u.intent = Intent::ask_last;
    return finish_or_fail(u);
  }
  if (accept("what.done")) {
    accept("what.done_after");
    u.intent = Intent::ask_done;
    return finish_or_fail(u);
  }
  return std::nullopt;
}

// "what was in my left hand before I screwed?"
std::optional<Utterance> UtteranceParser::what_held_before(std::size_t start) {
  const std::size_t q = pos_;
  Utterance u;
  bool asked = false;
  if (accept("held_before.in")) {
    asked = true;
    if (auto h = accept_hand_phrase())
      u.hand = h;
    else if (!accept("held_before.hands"))
      asked = false;
  } else if (accept("held_before.holding")) {
    asked = true;
    if (accept("hand.in")) {
      if (auto h = accept_hand_phrase())
        u.hand = h;
      else if (!accept("held_before.holding_hands"))
        asked = false;
    }
  }
  if (asked) {
    Utterance at = u;
    at.intent = Intent::ask_held_at;
    const std::size_t here = pos_;
    if (time_expression(at)) {
      skip_trailing_fillers();
      if (at_end()) return at;
    }
    pos_ = here;
    skip_trailing_fillers();
    if (at_end()) return at;  // "what was in my right hand?": the last thing it held
    pos_ = here;
  }
  if (asked && accept("held_before.before")) {
    accept("held_before.subject");
    u.intent = Intent::ask_held_before;
    if (!past_action(u, true)) return fail(start);
    return finish_or_fail(u);
  }
  pos_ = q;
  return std::nullopt;
}

std::optional<Utterance> UtteranceParser::what_did_i() {
  const std::size_t q = pos_;
  Utterance u;
  auto give_up = [&]() -> std::optional<Utterance> {
    pos_ = q;
    return std::nullopt;
  };
  if (accept("mistakes.question")) {
    u.intent = Intent::ask_mistakes;
    skip_trailing_fillers();
    if (at_end()) return u;
    return give_up();
  }
  std::optional<NounPhrase> kind;  // "which part did I take first?"
  if (!is(0, "past.subject")) {
    kind = noun_phrase();
    if (!kind || !is(0, "past.subject")) return give_up();
  }
  accept("past.subject");
  const bool just = accept("past.just");
  if (accept("past.do")) {
    if (accept("past.wrong")) {
      u.intent = Intent::ask_mistakes;
      skip_trailing_fillers();
      if (at_end()) return u;
      return give_up();
    }
  } else if (auto verb = lexicon_.verb(words_, pos_)) {
    const bool pick = is(0, "past.verb_with_up");
    pos_ += verb->length;
    u.verb = verb->meaning;
    if (pick) accept("verb.up");
    accept("past.particle");
  } else {
    return give_up();
  }
  u.object = kind;
  const bool timed = time_expression(u);
  if (!timed && !just && u.verb.empty()) return give_up();  // "what did I do?": ask_done
  skip_trailing_fillers();
  if (!at_end()) return give_up();
  u.intent = Intent::ask_last;
  return u;
}

bool UtteranceParser::time_expression(Utterance& u) {
  const std::size_t at = pos_;
  if (accept("past.before_that")) {
    u.when = PastTime::before_that;
    return true;
  }
  if (accept("past.first")) {
    u.when = PastTime::first;
    return true;
  }
  if (accept("past.last")) {
    u.when = PastTime::latest;
    return true;
  }
  std::optional<int> n;
  if (accept("time.count")) {
    n = 1;
  } else if (auto v = lexicon_.number(peek()); v && !at_end()) {
    n = *v;
    ++pos_;
  }
  if (n) {
    double unit = 0;
    if (accept("time.second"))
      unit = 1;
    else if (accept("time.minute"))
      unit = 60;
    else if (accept("time.hour"))
      unit = 3600;
    if (unit > 0 && accept("time.ago")) {
      u.when = PastTime::ago;
      u.seconds_ago = *n * unit;
      u.time_words = text_of(at, pos_);
      return true;
    }
  }
  pos_ = at;
  return false;
}

// "what next", "what is X made of", "what fits on X", "what is on the table", "what is in my
// hand", "what is this".
std::optional<Utterance> UtteranceParser::what_about_the_scene(std::size_t start) {
  Utterance u;
  if (contains("what.next_anywhere") || accept("what.next")) {
    u.intent = Intent::ask_next;
    pos_ = words_.size();
    return u;
  }
  if (accept("what.made_of_opener")) {
    if (auto np = noun_phrase(); np && accept("what.made_of")) {
      u.intent = Intent::ask_made_of;
      u.object = np;
      return finish_or_fail(u);
    }
  }
  pos_ = start + 1;
  if (auto fits = what_fits()) return fits;
  pos_ = start + 1;
  if (contains("what.table_word")) {
    u.intent = Intent::ask_table;
    pos_ = words_.size();
    return u;
  }
  if (contains("what.hand_word")) {
    u.intent = Intent::ask_hand;
    for (std::size_t i = 0; i + 1 < words_.size(); ++i) {
      if (!phrase_at(i + 1, "hand.noun")) continue;
      if (phrase_at(i, "hand.left")) u.hand = Hand::left;
      if (phrase_at(i, "hand.right")) u.hand = Hand::right;
    }
    pos_ = words_.size();
    return u;
  }
  // "what is this", "what is the red thing": describe it.
  if (accept("is.opener")) {
    if (auto np = noun_phrase()) {
      u.intent = Intent::ask_made_of;
      u.object = np;
      return finish_or_fail(u);
    }
  }
  return std::nullopt;
}

// "what can I put on X", "what fits on X", "what goes onto X".
std::optional<Utterance> UtteranceParser::what_fits() {
  for (std::size_t i = pos_; i + 1 < words_.size(); ++i) {
    if (!phrase_at(i, "fits.verb")) continue;
    std::size_t j = i + 1;
    while (j < words_.size() && !phrase_at(j, "fits.preposition")) ++j;
    if (j >= words_.size()) break;
    pos_ = j + 1;
    if (auto np = noun_phrase()) {
      Utterance u;
      u.intent = Intent::ask_fits;
      u.object = np;
      return finish_or_fail(u);
    }
    break;
  }
  return std::nullopt;
}

}  // namespace werkbank::dialog
