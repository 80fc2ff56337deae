// The recogniser's grammar from the dialog's lexicon, and the word error rate.
#include "werkbank/speech/grammar.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "werkbank/core/data_files.hpp"

namespace werkbank::speech {
namespace {

// Builds the generated rules, keeping only phrases every word of which can be said.
class RuleWriter {
 public:
  explicit RuleWriter(const Pronounceable& pronounceable) : pronounceable_(pronounceable) {}

  // One rule, its alternatives each a phrase (a list of words). A class with no phrase left
  // (no names stored yet) stands for the word "one", which every noun phrase may end in
  // anyway: sphinxbase cannot compile <VOID> (the grammar then matches nothing at all).
  void rule(const std::string& name, const std::vector<std::vector<std::string>>& phrases) {
    std::set<std::string> alternatives;
    for (const auto& phrase : phrases) {
      if (phrase.empty()) continue;
      bool sayable = true;
      for (const auto& w : phrase)
        if (!can_say(w)) sayable = false;
      if (!sayable) continue;
      std::string text;
      for (const auto& w : phrase) {
        text += (text.empty() ? "" : " ") + w;
        words_.insert(w);
      }
      alternatives.insert(text);
    }
    text_ += "<" + name + "> = ";
    if (alternatives.empty()) text_ += "one";
    bool first = true;
    for (const auto& a : alternatives) {
      text_ += (first ? "" : "\n    | ") + a;
      first = false;
    }
    text_ += ";\n";
  }

  std::string text() const { return text_; }
  const std::set<std::string>& words() const { return words_; }
  const std::set<std::string>& left_out() const { return left_out_; }

  bool can_say(const std::string& w) {
    // A person says numbers as words ("three hole bar"); "bar3" is a spelling, not speech.
    const bool digit =
        std::any_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
    if (digit || (pronounceable_ && !pronounceable_(w))) {
      left_out_.insert(w);
      return false;
    }
    return true;
  }

 private:
  const Pronounceable& pronounceable_;
  std::string text_;
  std::set<std::string> words_, left_out_;
};

// "bolt" -> "bolts", "assembly" -> "assemblies": the plurals the dialog's parser reads.
std::string plural(const std::string& word) {
  if (word.size() > 1 && word.back() == 'y' &&
      std::string("aeiou").find(word[word.size() - 2]) == std::string::npos)
    return word.substr(0, word.size() - 1) + "ies";
  return word + "s";
}

std::vector<std::vector<std::string>> keys(const dialog::Lexicon::PhraseTable& table,
                                           std::string_view meaning = {}) {
  std::vector<std::vector<std::string>> out;
  for (const auto& [words, m] : table)
    if (meaning.empty() || m == meaning) out.push_back(words);
  return out;
}

// The words of a line as a person says them (see spoken_words), without number words.
std::vector<std::string> split_spoken(std::string_view text) {
  std::vector<std::string> words;
  std::string current;
  auto flush = [&] {
    while (!current.empty() && current.front() == '\'') current.erase(current.begin());
    while (!current.empty() && current.back() == '\'') current.pop_back();
    if (!current.empty()) words.push_back(current);
    current.clear();
  };
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'')
      current += static_cast<char>(std::tolower(u));
    else
      flush();
  }
  flush();
  return words;
}

}  // namespace

Result<Grammar> Grammar::generate(const dialog::Lexicon& lexicon,
                                  const std::vector<std::string>& names,
                                  const Pronounceable& pronounceable,
                                  const std::filesystem::path& frames_file) {
  const auto path = frames_file.empty() ? data_file("speech/sentences.jsgf") : frames_file;
  std::ifstream in(path);
  if (!in) return Result<Grammar>::failure(path.string() + ": cannot open the sentence frames");
  std::stringstream frames;
  frames << in.rdbuf();

  RuleWriter writer(pronounceable);
  for (const char* verb : {"take", "put", "screw", "place", "connect"})
    writer.rule(std::string("verb_") + verb, keys(lexicon.verb_phrases(), verb));
  const auto nouns = keys(lexicon.noun_phrases());
  writer.rule("noun", nouns);
  std::vector<std::vector<std::string>> plurals;
  for (auto phrase : nouns) {
    phrase.back() = plural(phrase.back());
    plurals.push_back(phrase);
  }
  writer.rule("nouns", plurals);
  writer.rule("colour", keys(lexicon.colour_phrases()));
  std::vector<std::vector<std::string>> numbers;
  for (const auto& [word, value] : lexicon.number_words()) numbers.push_back({word});
  writer.rule("number", numbers);
  std::vector<std::vector<std::string>> name_phrases;
  for (const auto& name : names) name_phrases.push_back(split_spoken(name));
  writer.rule("name", name_phrases);
  // A new name is one or two words the recogniser knows: a stored name's, or the lexicon's.
  std::vector<std::vector<std::string>> name_words;
  for (const auto& phrase : name_phrases)
    for (const auto& w : phrase) name_words.push_back({w});
  for (const auto& w : lexicon.known_words()) name_words.push_back({w});
  writer.rule("name_word", name_words);

  Grammar grammar;
  grammar.jsgf = frames.str() + "\n// Generated from the lexicon, the catalogue and the names.\n" +
                 writer.text() + "<any_name> = <name> | <name_word> [<name_word>];\n";
  grammar.words.assign(writer.words().begin(), writer.words().end());
  grammar.left_out.assign(writer.left_out().begin(), writer.left_out().end());
  return grammar;
}

std::string spoken_words(std::string_view text, const dialog::Lexicon& lexicon) {
  std::map<int, std::string> number_word;
  for (const auto& [word, value] : lexicon.number_words()) number_word.emplace(value, word);
  std::string out;
  for (auto& w : split_spoken(text)) {
    // Digits and letters apart, as they are spoken ("3hole" -> "three hole").
    std::vector<std::string> parts;
    std::string part;
    for (char c : w) {
      const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
      if (!part.empty() && digit != (std::isdigit(static_cast<unsigned char>(part.back())) != 0)) {
        parts.push_back(part);
        part.clear();
      }
      part += c;
    }
    parts.push_back(part);
    for (const auto& p : parts) {
      std::string said = p;
      if (std::isdigit(static_cast<unsigned char>(p[0]))) {
        if (auto it = number_word.find(std::stoi(p.substr(0, 6))); it != number_word.end())
          said = it->second;
      }
      out += (out.empty() ? "" : " ") + said;
    }
  }
  return out;
}

WordErrors word_errors(std::string_view reference, std::string_view hypothesis) {
  const auto ref = split_spoken(reference);
  const auto hyp = split_spoken(hypothesis);
  std::vector<int> row(hyp.size() + 1);
  for (std::size_t j = 0; j <= hyp.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= ref.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= hyp.size(); ++j) {
      const int above = row[j];
      row[j] =
          std::min({row[j] + 1, row[j - 1] + 1, diagonal + (ref[i - 1] == hyp[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return {row[hyp.size()], static_cast<int>(ref.size())};
}

}  // namespace werkbank::speech
