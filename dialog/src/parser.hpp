#pragma once
// The utterance parser (utterance.hpp): tokens -> intent + noun phrases, a recursive-descent
// reader of the controlled English. Every phrase it recognises is a list of the lexicon's
// "phrases" (data/dialog/lexicon.json), named by its key ("greeting", "np.determiner", …) and
// tried in the order of the file; the code holds only the grammar: which list may follow
// which, and what it means. Its parts:
//   utterance_parser.cpp  tokens, the token helpers, parse() and the unknown word
//   parser_noun_phrase.cpp  noun phrases: pronouns, determiners, modifiers, the head noun,
//                           post-modifiers and relations to landmarks
//   parser_questions.cpp  questions: social phrases, questions about the past, "what …",
//                         "how many …", "is X …"
//   parser_statements.cpp  naming, instructions, fragments

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {

class UtteranceParser {
 public:
  UtteranceParser(std::string_view text, const Lexicon& lexicon, const KnownNames& names);
  Utterance parse();

 private:
  // What a post-modifier step found: the step matched (read on), did not (try the next
  // step), or ends the noun phrase here.
  enum class Step { matched, no, stop };
  using NameMatch = std::pair<std::size_t, std::string>;  // its tokens, the known name

  // --- tokens (utterance_parser.cpp) ---
  std::size_t end() const { return std::min(limit_, words_.size()); }
  bool at_end() const { return pos_ >= end(); }
  const std::string& peek(std::size_t k = 0) const;
  // Whether a phrase of the lexicon's list `key` starts at token `at` (before end()), or k
  // tokens ahead.
  bool phrase_at(std::size_t at, std::string_view key) const;
  bool is(std::size_t k, std::string_view key) const { return phrase_at(pos_ + k, key); }
  // Takes the first phrase of `key` that starts here.
  bool accept(std::string_view key);
  // Whether any word of the utterance is a phrase of `key`.
  bool contains(std::string_view key) const;
  std::optional<NameMatch> name_at(std::size_t at) const;
  std::string text_of(std::size_t from, std::size_t to) const;
  // The rest of the line as a name: articles dropped, a quoted span taken as typed.
  std::string rest_as_name();
  void skip_trailing_fillers();
  std::optional<Hand> accept_hand_word();
  // "my left hand", "the right hand", "your left", "left hand"
  std::optional<Hand> accept_hand_phrase();
  Utterance fail(std::size_t from) const;
  Utterance finish_or_fail(Utterance u);

  // --- noun phrases (parser_noun_phrase.cpp) ---
  std::optional<NounPhrase> noun_phrase(int depth = 0);
  bool pronoun_phrase(NounPhrase& np);
  void determiner();
  bool modifiers_and_head(NounPhrase& np);
  bool head_noun(NounPhrase& np);
  bool modifier(NounPhrase& np);
  bool extreme_modifier(NounPhrase& np);
  std::optional<Size> size_at(std::size_t k) const;
  bool starts_modifier(std::size_t k) const;
  bool post_modifier(NounPhrase& np, int depth);
  Step counted_from_side(NounPhrase& np, int depth);
  Step with_clause(NounPhrase& np, int depth);
  Step in_hand_or_front(NounPhrase& np, int depth);
  Step on_table(NounPhrase& np, int depth);
  Step nearest_or_farthest(NounPhrase& np, int depth);
  Step landmark(NounPhrase& np, Relation relation, int depth, Step missing);
  Step between(NounPhrase& np, int depth);
  Step held_by_me(NounPhrase& np, int depth);
  Step side_relation(NounPhrase& np, int depth);
  Step behind_or_next_to(NounPhrase& np, int depth);

  // --- questions (parser_questions.cpp) ---
  Utterance classify();
  std::optional<Utterance> social_phrase();
  std::optional<Utterance> past_question(std::size_t start);
  std::optional<Utterance> how_built(std::size_t start);
  std::optional<Utterance> present_question(std::size_t start);
  Utterance how_many(std::size_t start);
  std::optional<Utterance> hand_or_match_question(std::size_t start);
  Utterance what_question();
  std::optional<Utterance> what_about_the_session();
  std::optional<Utterance> what_held_before(std::size_t start);
  // "what did I just pick up?", "which part did I take first?", "what did I do before
  // that?", "what did I do wrong?"
  std::optional<Utterance> what_did_i();
  // "5 seconds ago", "a minute ago", "before that", "first", "last": fills u.when.
  bool time_expression(Utterance& u);
  // "left hand?", "and the right hand?", "what about my left hand?"
  std::optional<Utterance> hand_ellipsis();
  std::optional<Utterance> what_about_the_scene(std::size_t start);
  std::optional<Utterance> what_fits();
  Utterance is_question(std::size_t start);
  // The action of a question about the past: a verb (any tense), its object and target
  // ("take the red bolt", "put the ring on the bolt", "screwed"); the object is optional
  // when `object_optional`.
  bool past_action(Utterance& u, bool object_optional = false);

  // --- statements (parser_statements.cpp) ---
  std::optional<Utterance> naming_statement(std::size_t start);
  bool naming_is_description(const NounPhrase& np);
  std::optional<Utterance> instruction_statement();
  std::optional<Utterance> placed_on_the_table(Utterance u);
  bool instruction_clauses(Utterance& u, bool with_up);
  bool hand_clause(Utterance& u);
  Utterance fragment(std::size_t start);

  const Lexicon& lexicon_;
  std::vector<std::string> words_, originals_;
  std::vector<bool> plural_, hyphen_;
  std::size_t limit_ = std::string::npos;  // tokens from here on are not looked at
  std::vector<std::pair<std::vector<std::string>, std::string>> names_;
  std::vector<bool> in_name_;
  std::size_t pos_ = 0;
};

}  // namespace werkbank::dialog
