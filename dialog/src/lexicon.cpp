// The dialog's lexicon: data/dialog/lexicon.json plus the catalogue's colours and words.
#include "werkbank/dialog/lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"

namespace werkbank::dialog {

Status DialogOptions::validate() const {
  if (!(near_distance > 0))
    return Status::failure("dialog.near_distance must be > 0, got " +
                           std::to_string(near_distance));
  if (suggestion_distance < 0)
    return Status::failure("dialog.suggestion_distance must be >= 0, got " +
                           std::to_string(suggestion_distance));
  if (max_input_length < 16)
    return Status::failure("dialog.max_input_length must be >= 16, got " +
                           std::to_string(max_input_length));
  return ok_status();
}

int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> phrase_words(std::string_view phrase) {
  std::vector<std::string> words;
  std::string current;
  for (char c : phrase) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || u >= 0x80) {
      current += static_cast<char>(std::tolower(u));
    } else if (!current.empty()) {
      words.push_back(current);
      current.clear();
    }
  }
  if (!current.empty()) words.push_back(current);
  return words;
}

std::optional<PhraseMatch> Lexicon::longest(const PhraseTable& table,
                                            const std::vector<std::string>& tokens,
                                            std::size_t at) {
  std::optional<PhraseMatch> best;
  // Phrases are at most a few words long; try the longest first.
  for (std::size_t n = std::min<std::size_t>(5, tokens.size() - std::min(at, tokens.size()));
       n >= 1; --n) {
    std::vector<std::string> key(tokens.begin() + static_cast<std::ptrdiff_t>(at),
                                 tokens.begin() + static_cast<std::ptrdiff_t>(at + n));
    if (auto it = table.find(key); it != table.end()) return PhraseMatch{it->second, n};
  }
  return best;
}

std::optional<PhraseMatch> Lexicon::verb(const std::vector<std::string>& tokens,
                                         std::size_t at) const {
  return longest(verbs_, tokens, at);
}
std::optional<PhraseMatch> Lexicon::noun(const std::vector<std::string>& tokens,
                                         std::size_t at) const {
  return longest(nouns_, tokens, at);
}
std::optional<PhraseMatch> Lexicon::colour(const std::vector<std::string>& tokens,
                                           std::size_t at) const {
  return longest(colours_, tokens, at);
}

std::vector<std::string> Lexicon::verb_phrases(std::string_view meaning) const {
  auto it = verb_phrases_.find(meaning);
  return it == verb_phrases_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<int> Lexicon::number(std::string_view token) const {
  if (auto it = numbers_.find(token); it != numbers_.end()) return it->second;
  if (token.empty() || token.size() > 3) return std::nullopt;
  for (char c : token)
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  return std::atoi(std::string(token).c_str());
}

bool Lexicon::knows(std::string_view word) const {
  return words_.count(word) > 0 || number(word).has_value();
}

std::string closest_word(std::string_view word, const std::set<std::string, std::less<>>& known,
                         int max_distance) {
  // Words much longer than any known word cannot be within a small distance.
  if (word.size() > 40) return "";
  std::string best;
  int best_distance = max_distance + 1;
  for (const auto& k : known) {
    if (k.size() < 3) continue;  // "a", "in": suggesting them helps nobody
    const int gap = std::abs(static_cast<int>(k.size()) - static_cast<int>(word.size()));
    if (gap >= best_distance) continue;
    const int d = edit_distance(word, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

std::string Lexicon::closest_word(std::string_view word) const {
  return dialog::closest_word(word, words_, options_.suggestion_distance);
}

std::vector<std::string> Lexicon::types_of(std::string_view noun_meaning) const {
  std::vector<std::string> types;
  if (noun_meaning == "bolt" || noun_meaning == "bar" || noun_meaning == "nut") {
    const auto wanted = noun_meaning == "bolt"  ? assembly::PartFunction::bolt
                        : noun_meaning == "nut" ? assembly::PartFunction::nut
                                                : assembly::PartFunction::misc;
    for (const auto& t : catalogue_->types()) {
      if (t.function != wanted) continue;
      if (noun_meaning == "bar" && t.name.rfind("bar", 0) != 0) continue;
      types.push_back(t.name);
    }
  } else if (catalogue_->find_type(noun_meaning)) {
    types.emplace_back(noun_meaning);
  }
  return types;
}

Result<Lexicon> Lexicon::parse(std::string_view json_text, std::string_view source,
                               const assembly::Catalogue& catalogue) {
  const std::string where(source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return Result<Lexicon>::failure(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "werkbank-lexicon/1")
    return Result<Lexicon>::failure(where + ": format must be \"werkbank-lexicon/1\"");
  Lexicon lexicon;
  lexicon.catalogue_ = &catalogue;
  try {
    if (j.contains("options")) {
      const auto& o = j.at("options");
      lexicon.options_.near_distance = o.value("near_distance", lexicon.options_.near_distance);
      lexicon.options_.suggestion_distance =
          o.value("suggestion_distance", lexicon.options_.suggestion_distance);
      lexicon.options_.max_input_length =
          o.value("max_input_length", lexicon.options_.max_input_length);
    }
    if (auto valid = lexicon.options_.validate(); !valid)
      return Result<Lexicon>::failure(where + ": " + valid.error().message);
    auto add_all = [&](const nlohmann::json& table, PhraseTable& into,
                       const char* section) -> Status {
      if (!table.is_object()) return Status::failure(where + ": " + section + " must be an object");
      for (const auto& [meaning, phrases] : table.items()) {
        if (!phrases.is_array())
          return Status::failure(where + ": " + section + "." + meaning +
                                 " must be a list of phrases");
        for (const auto& p : phrases) {
          auto words = phrase_words(p.get<std::string>());
          if (words.empty())
            return Status::failure(where + ": " + section + "." + meaning + " has an empty phrase");
          for (const auto& w : words) lexicon.words_.insert(w);
          into[words] = meaning;
        }
      }
      return ok_status();
    };
    if (auto s = add_all(j.at("verbs"), lexicon.verbs_, "verbs"); !s)
      return Result<Lexicon>::failure(s.error().message);
    for (const auto& [meaning, phrases] : j.at("verbs").items())
      for (const auto& p : phrases) lexicon.verb_phrases_[meaning].push_back(p.get<std::string>());
    if (auto s = add_all(j.at("nouns"), lexicon.nouns_, "nouns"); !s)
      return Result<Lexicon>::failure(s.error().message);
    if (auto s = add_all(j.at("colours"), lexicon.colours_, "colours"); !s)
      return Result<Lexicon>::failure(s.error().message);
    for (const auto& [meaning, phrases] : j.at("nouns").items()) {
      (void)phrases;
      static const std::set<std::string> classes{"bolt", "bar", "nut", "assembly", "part", "one"};
      if (!classes.count(meaning) && !catalogue.find_type(meaning))
        return Result<Lexicon>::failure(where + ": nouns." + meaning +
                                        " is neither a catalogue type nor one of bolt, bar, "
                                        "nut, assembly, part, one");
    }
    for (const auto& [meaning, phrases] : j.at("colours").items()) {
      (void)phrases;
      if (!catalogue.is_colour(meaning))
        return Result<Lexicon>::failure(where + ": colours." + meaning +
                                        " is not a colour of the catalogue");
    }
    for (const auto& w : j.at("function_words")) lexicon.words_.insert(w.get<std::string>());
    for (const auto& [word, value] : j.at("numbers").items()) {
      lexicon.numbers_[word] = value.get<int>();
      lexicon.words_.insert(word);
    }
  } catch (const nlohmann::json::exception& e) {
    return Result<Lexicon>::failure(where + ": " + e.what());
  }
  // The catalogue's own words: every colour, every type name and its English words.
  for (const auto& colour : catalogue.colours()) {
    lexicon.colours_.emplace(std::vector<std::string>{colour}, colour);
    lexicon.words_.insert(colour);
  }
  for (const auto& type : catalogue.types()) {
    std::vector<std::string> phrases = type.words;
    phrases.push_back(type.name);
    for (const auto& phrase : phrases) {
      auto words = phrase_words(phrase);
      if (words.empty()) continue;
      for (const auto& w : words) lexicon.words_.insert(w);
      lexicon.nouns_.emplace(words, type.name);
    }
  }
  return lexicon;
}

Result<Lexicon> Lexicon::load_file(const std::filesystem::path& path,
                                   const assembly::Catalogue& catalogue) {
  std::ifstream in(path);
  if (!in) return Result<Lexicon>::failure(path.string() + ": cannot open the lexicon file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string(), catalogue);
}

const Lexicon& Lexicon::standard() {
  static const Lexicon lexicon = [] {
    auto loaded = load_file(data_file("dialog/lexicon.json"), assembly::Catalogue::standard());
    if (!loaded) {
      std::cerr << "werkbank: the shipped lexicon is broken: " << loaded.error().message << "\n";
      std::abort();
    }
    return std::move(loaded).value();
  }();
  return lexicon;
}

}  // namespace werkbank::dialog
