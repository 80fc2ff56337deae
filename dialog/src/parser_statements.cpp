// The utterance parser's statements (parser.hpp): naming ("call it the wing", "this is the
// airplane"), instructions ("put the ring on the red bolt") and fragments ("the red one",
// "in my left hand").
#include <algorithm>

#include "parser.hpp"

namespace werkbank::dialog {

std::optional<Utterance> UtteranceParser::naming_statement(std::size_t start) {
  Utterance u;
  u.intent = Intent::name;
  // "call X the wing", "name X wing", "let us call X …"
  accept("naming.lead");
  if (accept("naming.verb")) {
    auto np = noun_phrase();
    if (!np) return std::nullopt;
    accept("naming.as");
    u.object = np;
    u.name = rest_as_name();
    if (u.name.empty()) return std::nullopt;
    return u;
  }
  pos_ = start;
  // "this is the airplane", "the assembly in my right hand is called the wing"
  auto np = noun_phrase();
  if (!np) return std::nullopt;
  if (!accept("naming.called") && naming_is_description(*np)) return std::nullopt;
  u.object = np;
  u.name = rest_as_name();
  if (u.name.empty()) return std::nullopt;
  return u;
}

// Whether "this is …" / "it is …" after `np` (without "is called") describes rather than
// names: "this is complete?" is no naming; neither is "it is the red bolt".
bool UtteranceParser::naming_is_description(const NounPhrase& np) {
  if (np.pronoun != Pronoun::this_one && np.pronoun != Pronoun::it) return true;
  if (!accept("naming.is")) return true;
  if (is(0, "naming.not_a_name")) return true;
  const std::size_t rest = pos_;
  accept("article");
  const bool description = lexicon_.noun(words_, pos_) && !name_at(pos_);
  pos_ = rest;
  return description;
}

std::optional<Utterance> UtteranceParser::instruction_statement() {
  auto verb = lexicon_.verb(words_, pos_);
  if (!verb) return std::nullopt;
  const bool with_up = is(0, "take.verb_with_up");  // "pick … up"
  pos_ += verb->length;
  Utterance u;
  if (verb->meaning == "take")
    u.intent = Intent::take;
  else if (verb->meaning == "put")
    u.intent = Intent::put;
  else if (verb->meaning == "screw")
    u.intent = Intent::screw;
  else if (verb->meaning == "place")
    u.intent = Intent::place;
  else if (verb->meaning == "unscrew")
    u.intent = Intent::unscrew;
  else
    u.intent = Intent::connect;
  if (u.intent == Intent::put || u.intent == Intent::place)
    if (auto placed = placed_on_the_table(u)) return placed;
  if (u.intent == Intent::unscrew) {  // "take apart", "unscrew": what is held
    const std::size_t here = pos_;
    skip_trailing_fillers();
    if (at_end()) return u;
    pos_ = here;
  }
  auto object = noun_phrase();
  if (!object) return std::nullopt;
  u.object = object;
  if (!instruction_clauses(u, with_up)) return std::nullopt;
  skip_trailing_fillers();
  hand_clause(u);
  skip_trailing_fillers();
  if (!at_end()) return std::nullopt;
  return u;
}

// "put the bolt in my left hand on the table": the place at the end of the line is not part
// of the object. Leaves pos_ where it was when the object does not end there.
std::optional<Utterance> UtteranceParser::placed_on_the_table(Utterance u) {
  const std::size_t object_start = pos_;
  std::vector<std::size_t> lengths;
  for (const auto& phrase : lexicon_.phrases("place.on_table_at_end"))
    lengths.push_back(phrase.size());
  std::sort(lengths.rbegin(), lengths.rend());
  lengths.erase(std::unique(lengths.begin(), lengths.end()), lengths.end());
  for (std::size_t n : lengths) {
    if (words_.size() < pos_ + n + 1) continue;
    const std::size_t at = words_.size() - n;
    const auto& places = lexicon_.phrases("place.on_table_at_end");
    const bool place = std::any_of(places.begin(), places.end(), [&](const auto& phrase) {
      return std::equal(phrase.begin(), phrase.end(),
                        words_.begin() + static_cast<std::ptrdiff_t>(at), words_.end());
    });
    if (!place) continue;
    limit_ = at;
    auto object = noun_phrase();
    limit_ = std::string::npos;
    if (object && pos_ == at) {
      u.intent = Intent::place;
      u.object = object;
      pos_ = words_.size();
      return u;
    }
    pos_ = object_start;  // the object does not end there: parse as usual
    break;
  }
  return std::nullopt;
}

// What follows an instruction's object: "up" after "pick" (`with_up`), the hand that takes
// it, the target ("on the red bolt", "into the cube"), the table. False when the instruction
// cannot be read.
bool UtteranceParser::instruction_clauses(Utterance& u, bool with_up) {
  switch (u.intent) {
    case Intent::take:
      if (with_up) accept("verb.up");
      if (accept("unscrew.particle")) {  // "take the cube off", "take it apart"
        u.intent = Intent::unscrew;
        return instruction_clauses(u, false);
      }
      hand_clause(u);
      // "take the bolt in my left hand": the hand that should take it.
      if (!u.hand && u.object->hand && u.object->has_attributes() &&
          (!u.object->types.empty() || !u.object->colour.empty())) {
        u.hand = u.object->hand;
        u.object->hand.reset();
      }
      return true;
    case Intent::put:
    case Intent::screw:
    case Intent::connect:
    case Intent::place:
      if (u.intent == Intent::put && accept("put.place_particle")) u.intent = Intent::place;
      if (accept("place.on_table")) {
        if (u.intent != Intent::put && u.intent != Intent::place) return false;
        u.intent = Intent::place;
        return true;
      }
      if (u.intent == Intent::place) return true;
      if (u.intent == Intent::screw && accept("screw.in")) return true;
      if (accept("instruction.target") || (accept("instruction.into") && (u.into = true))) {
        u.target = noun_phrase();
        if (!u.target) return false;
      }
      return true;
    case Intent::unscrew:
      accept("unscrew.particle");
      if (accept("unscrew.from")) {  // "unscrew the cube from the propeller"
        u.target = noun_phrase();
        if (!u.target) return false;
      }
      return true;
    default:
      return true;
  }
}

// "with my left hand", "in the right one".
bool UtteranceParser::hand_clause(Utterance& u) {
  const std::size_t before = pos_;
  if (accept("instruction.hand_preposition")) {
    if (auto h = accept_hand_phrase()) {
      u.hand = h;
      return true;
    }
  }
  pos_ = before;
  return false;
}

// A bare noun phrase: the answer to a question, or a reference on its own; or a
// post-modifier alone: "in my left hand", "on the left".
Utterance UtteranceParser::fragment(std::size_t start) {
  Utterance u;
  u.intent = Intent::fragment;
  if (auto np = noun_phrase()) {
    u.object = np;
    return finish_or_fail(u);
  }
  NounPhrase np;
  if (accept("np.in_from")) {
    if (auto h = accept_hand_phrase()) {
      np.hand = h;
      np.text = text_of(start, pos_);
      u.object = np;
      return finish_or_fail(u);
    }
  }
  pos_ = start;
  if (accept("fragment.left"))
    np.extreme = Extreme::leftmost;
  else if (accept("fragment.right"))
    np.extreme = Extreme::rightmost;
  else if (accept("fragment.back"))
    np.extreme = Extreme::farthest;
  else if (accept("fragment.front"))
    np.extreme = Extreme::nearest;
  else
    return fail(start);
  np.text = text_of(start, pos_);
  u.object = np;
  return finish_or_fail(u);
}

}  // namespace werkbank::dialog
