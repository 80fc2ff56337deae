#pragma once
// The words of werkbank's controlled but forgiving English (thesis p. 42, 133-136): verb and
// noun synonyms, colours, numbers, ordinals, function words and the parser's phrases
// (question openers, the key phrases of each intent, fillers, prepositions …) from
// data/dialog/lexicon.json, plus the colours and type words of the part catalogue
// (data/parts.json). It also finds the closest known word for a word it does not know
// (Levenshtein distance), so the dialog can say "I don't know the word 'sprocket'. Did you
// mean 'socket'?".
//
//   auto lexicon = Lexicon::load_file(data_file("dialog/lexicon.json"), Catalogue::standard());
//   lexicon->verb({"pick", "up"});       // {"take", 2}: the longest phrase that matches
//   lexicon->closest_word("sprocket");   // "socket"
//   lexicon->phrases("greeting");        // {{"hello"}, {"hi"}, {"hey"}, {"good", "morning"}}

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::dialog {

// The dialog's tunable numbers, from the "options" object of lexicon.json.
struct DialogOptions {
  double near_distance = 150;           // "next to" / "near": at most this far apart (table units)
  int suggestion_distance = 2;          // an unknown word's closest word must be at most this far
  std::size_t max_input_length = 2000;  // longer lines are refused as a whole
  // "dialog.near_distance must be > 0, got -1", or ok.
  Status validate() const;
};

// A phrase that matched at the start of a token sequence: what it means and how many
// tokens it took.
struct PhraseMatch {
  std::string meaning;  // "take", "bar3", "bolt", "red", …
  std::size_t length = 0;
};

// Edit distance between two words (core/text.hpp): what makes a word a typo of another.
using core::edit_distance;

// The frequent words of a language, most frequent first (the lexicon's "frequent_words").
// A frequent word is no typo ("yesterday" gets no suggestion), and of equally close known
// words the more frequent one is suggested ("rigth": "right" before "fifth").
struct FrequentWords {
  std::map<std::string, int, std::less<>> rank;  // word -> 0 for the most frequent
  static FrequentWords of(const std::vector<std::string>& words_by_frequency);
};

// The word of `known` (of three letters or more) nearest to `word` within `max_distance`,
// or "". Ties go to the more frequent word of `frequent`, then to the alphabetically first.
// With `frequent`: "" when `word` is itself a frequent word, or when a frequent word that
// is not known is closer than every known one (the person meant a word the dialog does not
// know, and a known word would mislead).
std::string closest_word(std::string_view word, const std::set<std::string, std::less<>>& known,
                         int max_distance, const FrequentWords* frequent = nullptr);

class Lexicon {
 public:
  static Result<Lexicon> parse(std::string_view json_text, std::string_view source,
                               const assembly::Catalogue& catalogue);
  static Result<Lexicon> load_file(const std::filesystem::path& path,
                                   const assembly::Catalogue& catalogue);
  // data_file("dialog/lexicon.json") with the standard catalogue, loaded once; aborts with
  // the message when the shipped file is broken.
  static const Lexicon& standard();

  // The longest verb / noun / colour phrase at the start of `tokens`, if any.
  std::optional<PhraseMatch> verb(const std::vector<std::string>& tokens, std::size_t at) const;
  std::optional<PhraseMatch> noun(const std::vector<std::string>& tokens, std::size_t at) const;
  std::optional<PhraseMatch> colour(const std::vector<std::string>& tokens, std::size_t at) const;
  // The phrases of a verb meaning in the order of the lexicon file ("take" -> {"take",
  // "pick up", "pick", …}); empty for an unknown meaning.
  std::vector<std::string> verb_phrases(std::string_view meaning) const;
  // "three" -> 3, "3" -> 3; nullopt for anything else.
  std::optional<int> number(std::string_view token) const;
  // "first" -> 1, "2nd" -> 2; 0 for anything else.
  int ordinal(std::string_view token) const;

  // A list of the parser's phrases by its key in "phrases" ("greeting", "np.determiner", …),
  // each phrase as its words, in the order of the file: the parser takes the first that
  // matches. Every key the parser reads is there (the loader refuses a file without one);
  // asking for another key is a bug and aborts.
  using PhraseList = std::vector<std::vector<std::string>>;
  const PhraseList& phrases(std::string_view key) const;

  // Whether the dialog knows this single word (any phrase contains it, or it is a
  // function word, a number or a catalogue word).
  bool knows(std::string_view word) const;
  // The known word nearest to `word` within options().suggestion_distance, or "" when
  // there is none. Ties go to the alphabetically first word.
  std::string closest_word(std::string_view word) const;

  // Catalogue types a noun meaning stands for: "bolt" -> {round-bolt, hexagon-bolt},
  // "bar3" -> {bar3}; empty for "assembly", "part", "one".
  std::vector<std::string> types_of(std::string_view noun_meaning) const;

  const DialogOptions& options() const { return options_; }
  const assembly::Catalogue& catalogue() const { return *catalogue_; }

  // What the lexicon knows, for whoever must know the same language (the speech grammar,
  // speech/grammar.hpp): every phrase as its words with its meaning ({"pick","up"} ->
  // "take"), every number word with its value, and every single known word.
  using PhraseTable = std::map<std::vector<std::string>, std::string>;
  const PhraseTable& verb_phrases() const { return verbs_; }
  const PhraseTable& noun_phrases() const { return nouns_; }
  const PhraseTable& colour_phrases() const { return colours_; }
  const std::map<std::string, int, std::less<>>& number_words() const { return numbers_; }
  const std::set<std::string, std::less<>>& known_words() const { return words_; }

 private:
  struct Reader;  // lexicon.cpp: reads the file's sections
  static std::optional<PhraseMatch> longest(const PhraseTable& table,
                                            const std::vector<std::string>& tokens, std::size_t at);

  const assembly::Catalogue* catalogue_ = nullptr;
  DialogOptions options_;
  PhraseTable verbs_, nouns_, colours_;
  std::map<std::string, int, std::less<>> numbers_, ordinals_;
  std::map<std::string, PhraseList, std::less<>> phrases_;
  std::map<std::string, std::vector<std::string>, std::less<>> verb_phrases_;
  std::set<std::string, std::less<>> words_;
  FrequentWords frequent_;
};

// Splits a phrase into its words the way the tokenizer does ("three-hole bar" ->
// {"three", "hole", "bar"}).
std::vector<std::string> phrase_words(std::string_view phrase);

}  // namespace werkbank::dialog
