#pragma once
// The recogniser's grammar: what werkbank can hear is what its dialog understands. The
// sentence frames (data/speech/sentences.jsgf: instructions, questions, naming, building,
// answers to a clarification) are data; the word classes they use are generated from the
// dialog's lexicon (verbs by meaning, nouns and their plurals, colours, numbers), the
// catalogue's words and the names of the stored assemblies. A new name means a new grammar
// (Grammar::generate again).
//
//   auto grammar = Grammar::generate(Lexicon::standard(), {"propeller", "wing"});
//   grammar->jsgf;   // "#JSGF V1.0; grammar werkbank; public <utterance> = …"
//
// Generated rules the frames may use: <verb_take> <verb_put> <verb_screw> <verb_place>
// <verb_connect>, <noun> (every noun phrase), <nouns> (their plurals), <colour>, <number>,
// <name> (the stored names; a word nobody can pronounce is left out), <any_name> (<name> and
// the words of the lexicon, for naming a new assembly).

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/dialog/lexicon.hpp"

namespace werkbank::speech {

// Whether the recogniser's pronunciation dictionary has a word (Recogniser::knows_word).
using Pronounceable = std::function<bool(std::string_view word)>;

struct Grammar {
  std::string jsgf;                   // the whole grammar, JSGF V1.0
  std::vector<std::string> words;     // every word it can produce, sorted
  std::vector<std::string> left_out;  // words of the lexicon or the names nobody could say

  // The frames of `frames_file` (default data/speech/sentences.jsgf) with the generated word
  // classes. `names` are the stored assemblies' names. Words `pronounceable` rejects are
  // left out (a phrase with one of them is dropped); by default every word is kept.
  static Result<Grammar> generate(const dialog::Lexicon& lexicon,
                                  const std::vector<std::string>& names,
                                  const Pronounceable& pronounceable = {},
                                  const std::filesystem::path& frames_file = {});
};

// The words a person says for a typed utterance, as the recogniser writes them: lower case,
// punctuation dropped, hyphens split, digits as number words ("Take the 3-hole bar!" ->
// "take the three hole bar"). The reference of the word error rate.
std::string spoken_words(std::string_view text, const dialog::Lexicon& lexicon);

// Word error rate's numerator and denominator: the edit distance between the word sequences
// (substitutions, insertions, deletions) and the number of reference words.
struct WordErrors {
  int errors = 0;
  int words = 0;
};
WordErrors word_errors(std::string_view reference, std::string_view hypothesis);

}  // namespace werkbank::speech
