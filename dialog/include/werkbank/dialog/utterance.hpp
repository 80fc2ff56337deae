#pragma once
// The semantic form of one utterance and the parser that produces it.
//
// The parser reads a controlled but forgiving English (thesis p. 42, 133-136): any case and
// punctuation, articles or none, the synonyms of the lexicon, colours, hole counts, bolt
// heads, pronouns (it, this, that, the other one), hands ("the one in my left hand", "what I
// am holding"), spatial relations in table coordinates and superlatives. It knows nothing
// about the scene: "take the red bolt" becomes {intent take, object {types round-bolt,
// hexagon-bolt; colour red}}, and the resolver decides which part that is.
//
//   Utterance u = parse_utterance("Put the bar on the red bolt!", Lexicon::standard(), names);
//   u.intent == Intent::put; u.object->types == {"bar3","bar5","bar7"}; u.target->colour == "red"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::dialog {

using reasoning::Hand;  // left / right, as in the two-hand model

// Relations in table coordinates: x to the person's right, y away from the person.
// nearest_to / farthest_from: the candidates closest to (farthest from) the landmark;
// between: on the segment between the landmark and the second landmark.
enum class Relation {
  none,
  left_of,
  right_of,
  in_front_of,
  behind,
  next_to,
  nearest_to,
  farthest_from,
  between
};
enum class Extreme { none, leftmost, rightmost, nearest, farthest, middle };
// Sizes from the catalogue (dialog_internal.hpp size_of): long / short compare lengths (a
// bar's holes, a bolt's thread), big / small the whole part (ports, then thickness).
enum class Size { none, longest, shortest, biggest, smallest };
// it, this / that (one), the other one, both (the two things of the documented salience
// order, Dialog).
enum class Pronoun { none, it, this_one, other, both };

// A description of one thing (or, for "how many", of a kind of thing).
struct NounPhrase {
  std::vector<std::string> types;  // catalogue types allowed; empty: any
  bool assembly_only = false;      // "the assembly"
  bool part_only = false;          // a catalogue noun was used ("bolt"): no assemblies
  std::string colour;              // catalogue colour, or ""
  int holes = 0;                   // "three-hole", "with 5 holes"; 0: not said
  std::string head;                // "round" / "hexagon" for bolts, or ""
  std::optional<Hand> hand;        // "in my left hand"
  bool held = false;               // "what I am holding", "in my hands"
  bool on_table = false;           // "on the table"
  Extreme extreme = Extreme::none;
  int ordinal = 0;  // "the second bolt from the left": 2 (with extreme leftmost); 0: not said
  Size size = Size::none;
  Relation relation = Relation::none;
  std::shared_ptr<NounPhrase> landmark;   // the thing the relation is to
  std::shared_ptr<NounPhrase> landmark2;  // between: the second thing
  Pronoun pronoun = Pronoun::none;
  std::string name;  // a named assembly ("the airplane")
  bool plural = false;
  std::string noun;  // the head noun as typed ("bolt", "slat"), "" when there was none
  std::string text;  // the words as typed, for replies
  // Whether anything but the head noun "one" was said ("the red one": yes).
  bool has_attributes() const;
};

enum class Intent {
  take,
  put,
  screw,
  place,
  connect,  // instructions
  ask_hand,
  ask_table,
  ask_count,
  ask_where,
  ask_made_of,
  ask_complete,  // questions
  ask_fits,
  ask_next,
  ask_match,
  name,      // "this is the airplane", "call X the wing"
  build,     // "let's build the airplane"
  fragment,  // a bare noun phrase: the answer to a clarification question
  greeting,
  thanks,
  help,             // "help", "what can you do?"
  ask_buildable,    // "what can I build?"
  ask_last,         // "what did I do last?"
  ask_done,         // "what have I done so far?"
  ask_when,         // "when did I take the red bolt?"
  ask_held_before,  // "what was in my left hand before I screwed?"
  ask_how_built,    // "how did I build the propeller?"
  ask_used,         // "how many parts have I used?"
  ask_why,          // "why is the bolt in my hand?"
  ask_held_at,      // "what was in my right hand 5 seconds ago / before that?"
  ask_mistakes,     // "what did I do wrong?"
  hand_ellipsis,    // "left hand?", "and the right hand?": the last hand question, that hand
  stop_guide,       // "stop", "cancel", "forget the plan"
  restart_guide,    // "restart", "start again"
  unscrew,          // "unscrew the cube", "take it apart": the undo of put / screw
  empty,            // nothing but spaces or punctuation
  unknown_word,     // a word the lexicon does not know
  not_understood
};
std::string_view to_string(Intent intent);

// The moment a question about the past asks about (Utterance::when): the latest matching
// action ("what did I just take?", "… last?"), the first ("… first?"), the one before the
// action talked about last ("before that"), or `seconds_ago` before now ("5 seconds ago").
enum class PastTime { latest, first, before_that, ago };

struct Utterance {
  Intent intent = Intent::not_understood;
  std::optional<NounPhrase> object;  // take X, put X on …, where is X, name X …
  std::optional<NounPhrase> target;  // … on Y
  std::optional<Hand> hand;  // the hand of "take X with my left hand", "what is in my left hand"
  bool into = false;         // "screw X into Y": Y is the nut part
  std::string name;          // naming, build, match, ask_how_built
  std::string verb;        // ask_when, ask_held_before, ask_last: take, put, screw, place, connect,
                           // unscrew ("" for ask_last: any action)
  std::string word;        // unknown_word: the word; not_understood: what was left
  std::string suggestion;  // unknown_word: the closest known word, or ""
  PastTime when = PastTime::latest;  // ask_last, ask_held_at
  double seconds_ago = 0;            // when == ago
  std::string time_words;            // when == ago: as typed ("5 seconds ago")
};

// Lower case words; punctuation dropped, hyphens split, contractions expanded ("what's" ->
// "what is"); a quoted span ("…" or '…' after call/name/is) stays one token with its
// original spelling, prefixed by '"'. An unbalanced quote runs to the end of the line.
// The words of utterance_tokens(text, TokenStyle::english) (tokeniser.hpp).
std::vector<std::string> tokenize(std::string_view text);

// Names of stored assemblies the parser should recognise in noun phrases ("take the
// airplane"); compared case-insensitively word by word.
using KnownNames = std::vector<std::string>;

Utterance parse_utterance(std::string_view text, const Lexicon& lexicon,
                          const KnownNames& names = {});

}  // namespace werkbank::dialog
