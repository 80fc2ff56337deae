#pragma once
// werkbank's German (data/dialog/lexicon-de.json). There is one parser: a German utterance is
// rewritten into the controlled English of lexicon.json — word by word and phrase by phrase
// (the longest phrase wins), adjectives by stem and ending (rot, rote, roten …), nouns with
// their plurals, the case of a preposition where it changes the meaning ("in den Würfel" is
// a direction: "into the cube"; "in der Hand" a place), a clause-final participle or
// infinitive moved behind its subject ("wann habe ich die rote Schraube genommen?" -> "when
// have i taken the red bolt"), a separable verb's particle taken back to its verb ("schraub
// den Würfel an" -> "screw the cube"). The dialog answers in English, and its reply is
// rewritten into German by the file's sentence patterns, noun phrases with the article and
// adjective endings of their case and gender ("the red round bolt" as a dative: "der roten
// Rundkopfschraube").
//
//   const German& de = German::standard();
//   de.to_english("Nimm die rote Schraube!");          // "take the red bolt"
//   de.reply("Your left hand holds the green hexagon bolt.");
//       // "Deine linke Hand hält die grüne Sechskantschraube."
//   de.german_words("was habe ich in der linken Hand?", Lexicon::standard());  // 3

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/dialog/lexicon.hpp"

namespace werkbank::dialog {

enum class Language { en, de };
// --lang: a fixed language, or each utterance's own (German when it has more words only
// German knows than words only English knows; a tie keeps the language of the turn before).
enum class LanguageChoice { en, de, automatic };
std::string_view to_string(Language language);
// "en", "de", "auto"; nullopt otherwise.
std::optional<LanguageChoice> language_choice(std::string_view word);

// Lower case for German: A-Z and Ä, Ö, Ü (UTF-8); every other byte stays.
std::string german_lower(std::string_view text);

class German {
 public:
  struct Noun {
    std::string de;      // "Schraube"
    char gender = 'f';   // m, f, n
    std::string plural;  // "Schrauben"
    std::string en;      // "bolt"
  };
  struct Pattern {
    std::regex en;
    std::string en_text;  // the pattern as written, for messages
    std::string de;       // the template: {1}, {1:nom}, {1:acc}, {1:dat}, {1:adj}, {1:ago} …
  };

  static Result<German> parse(std::string_view json_text, std::string_view source);
  static Result<German> load_file(const std::filesystem::path& path);
  // data_file("dialog/lexicon-de.json"), loaded once; aborts with the message when broken.
  static const German& standard();

  // How many words of `utterance` only German knows (not the English lexicon), counting a
  // word with ä, ö, ü or ß as German, minus the words only English knows.
  int german_words(std::string_view utterance, const Lexicon& english) const;
  // The utterance in the parser's English; a word German does not know stays as typed.
  std::string to_english(std::string_view utterance) const;
  // An English reply in German: sentence by sentence; a sentence no pattern matches stays
  // English (untranslated() counts them).
  std::string reply(const std::string& english) const;
  // A noun phrase of werkbank's English ("the red round bolt", "a cube", "your left hand",
  // "the red one or the green one") in German, in a case: "nom", "acc" or "dat". `context`:
  // the gender "one" stands for ('m', 'f', 'n'), updated to the last noun's.
  std::string noun_phrase(const std::string& english, const std::string& grammatical_case,
                          char* context = nullptr) const;
  // The German word nearest to `word` (edit distance at most 2), or "".
  std::string closest_word(std::string_view word) const;
  // Whether this single (lower-case) word is German the lexicon knows.
  bool knows(std::string_view word) const;

  const std::vector<Noun>& nouns() const { return nouns_; }
  const std::vector<Pattern>& patterns() const { return patterns_; }

 private:
  struct Reader;  // german.cpp: reads the file's sections
  struct Token {
    std::string english;  // what it becomes; "" when dropped
    std::string kind;     // "noun", "adj", "number", "word", "verb", "unknown"
    std::string german;   // the one German word it came from, or "" (a phrase, a quote)
  };
  // An utterance's words while it is rewritten: lower case, as typed, and the positions
  // whose English is fixed already (a separable verb, a moved participle).
  struct Clause {
    std::vector<std::string> words, originals;
    std::map<std::size_t, std::string> fixed;
    void erase(std::size_t i);
  };
  void join_separable_verb(Clause& clause) const;
  void move_final_verb(Clause& clause) const;
  std::vector<Token> translate(const Clause& clause) const;
  std::vector<Token> translate(const std::vector<std::string>& words,
                               const std::vector<std::string>& originals) const;
  static void read_articles(std::vector<Token>& tokens);
  std::string sentence(const std::string& english) const;
  std::string fill_slot(const std::string& how, const std::string& text, char& context) const;
  std::string one_noun_phrase(std::string english, const std::string& grammatical_case,
                              char& gender_in_out) const;
  std::string place_of(std::string& english) const;
  const Noun* head_of(const std::string& english, bool& plural, std::string& modifiers) const;
  std::string adjective_de(const std::string& english) const;  // "red" -> "rot", or ""

  std::vector<std::string> endings_;
  std::vector<Noun> nouns_;
  std::map<std::string, std::size_t, std::less<>> noun_forms_;       // lower-case form -> noun
  std::map<std::string, bool, std::less<>> plural_forms_;            // lower-case form -> plural?
  std::map<std::string, std::string, std::less<>> adjectives_;       // stem -> English
  std::map<std::string, std::string, std::less<>> adjective_reply_;  // English -> stem
  std::map<std::vector<std::string>, std::string> words_;            // phrase -> English
  std::map<std::string, std::string, std::less<>> final_verbs_;
  std::vector<std::string> verb_slots_, clause_final_drop_;
  std::map<std::vector<std::string>, std::string> separable_;  // {verb, particle} -> English
  std::vector<Pattern> patterns_;
  std::set<std::string, std::less<>> vocabulary_;  // every known single word, for closest_word
  FrequentWords frequent_;  // "frequent_words": frequent German words, for closest_word
};

}  // namespace werkbank::dialog
