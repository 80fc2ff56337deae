// The dialog's lexicon: data/dialog/lexicon.json plus the catalogue's colours and words.
#include "werkbank/dialog/lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/json_problems.hpp"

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

FrequentWords FrequentWords::of(const std::vector<std::string>& words_by_frequency) {
  FrequentWords f;
  for (const auto& w : words_by_frequency) f.rank.emplace(w, static_cast<int>(f.rank.size()));
  return f;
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

int Lexicon::ordinal(std::string_view token) const {
  auto it = ordinals_.find(token);
  return it == ordinals_.end() ? 0 : it->second;
}

const Lexicon::PhraseList& Lexicon::phrases(std::string_view key) const {
  auto it = phrases_.find(key);
  if (it == phrases_.end()) {
    std::cerr << "werkbank: the parser asked the lexicon for phrases." << key
              << ", a list the lexicon does not read (lexicon.cpp, kParserPhraseKeys)\n";
    std::abort();
  }
  return it->second;
}

bool Lexicon::knows(std::string_view word) const {
  return words_.count(word) > 0 || number(word).has_value();
}

std::string closest_word(std::string_view word, const std::set<std::string, std::less<>>& known,
                         int max_distance, const FrequentWords* frequent) {
  // Words much longer than any known word cannot be within a small distance.
  if (word.size() > 40) return "";
  if (frequent && frequent->rank.count(word)) return "";  // a real word, not a typo
  auto rank = [&](const std::string& w) {
    if (!frequent) return 0;
    auto it = frequent->rank.find(w);
    return it == frequent->rank.end() ? static_cast<int>(frequent->rank.size()) : it->second;
  };
  std::string best;
  int best_distance = max_distance + 1;
  for (const auto& k : known) {
    if (k.size() < 3) continue;  // "a", "in": suggesting them helps nobody
    const int gap = std::abs(static_cast<int>(k.size()) - static_cast<int>(word.size()));
    if (gap > best_distance) continue;
    const int d = edit_distance(word, k);
    if (d < best_distance || (d == best_distance && !best.empty() && rank(k) < rank(best))) {
      best_distance = d;
      best = k;
    }
  }
  if (best.empty() || !frequent) return best;
  for (const auto& [w, r] : frequent->rank) {
    if (known.count(w) || w.size() < 3) continue;
    const int gap = std::abs(static_cast<int>(w.size()) - static_cast<int>(word.size()));
    if (gap < best_distance && edit_distance(word, w) < best_distance) return "";
  }
  return best;
}

std::string Lexicon::closest_word(std::string_view word) const {
  return dialog::closest_word(word, words_, options_.suggestion_distance, &frequent_);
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

namespace {

// The lists of "phrases" the parser reads (parser.hpp); a lexicon file has each and no other.
// clang-format off
constexpr std::string_view kParserPhraseKeys[] = {
    "filler.politeness", "filler.trailing", "filler.after_name", "article", "article.the",
    "hand.owner", "hand.left", "hand.right", "hand.after", "hand.noun", "hand.in", "side.left",
    "side.right", "side.front", "side.back", "size.longest", "size.shortest", "size.biggest",
    "size.smallest", "np.both", "np.both_after", "np.them_both", "np.it", "np.what_i_hold",
    "np.demonstrative", "np.one", "np.determiner", "np.other", "np.modifier_word", "np.hole",
    "np.head.round", "np.head.hexagon", "np.leftmost", "np.rightmost", "np.no_extreme_before",
    "np.nearest", "np.to", "np.to_me", "np.middle", "np.farthest", "np.counted_from", "np.with",
    "np.with_article", "np.with_head.round", "np.with_head.hexagon", "np.in_from", "np.in_hands",
    "np.of", "np.on_table", "np.nearest_to_me", "np.nearest_to", "np.farthest_from", "np.between",
    "np.between_and", "np.held_by_me", "np.side_lead", "np.in_front", "np.side", "np.behind",
    "np.next_to", "greeting", "thanks", "help", "help.after", "when.opener", "why.opener",
    "why.after", "how_built.opener", "how_built.verb", "how_built.participle",
    "past.verb_with_up", "verb.up", "past.particle", "past.target", "past.table", "what.opener",
    "what.help", "what.buildable", "what.buildable_after", "what.last", "what.done",
    "what.done_after", "past.subject", "past.just", "past.do", "past.first", "past.last",
    "past.before_that", "past.wrong", "mistakes.question", "time.count", "time.second",
    "time.minute", "time.hour", "time.ago", "guide.stop", "guide.restart", "hand_ellipsis.lead",
    "unscrew.particle", "unscrew.from", "held_before.in", "held_before.hands", "held_before.holding",
    "held_before.holding_hands", "held_before.before", "held_before.subject",
    "what.next_anywhere", "what.next", "what.made_of_opener", "what.made_of", "fits.verb",
    "fits.preposition", "what.table_word", "what.hand_word", "next.opener", "how_many.opener",
    "how_many.after", "used.opener", "used.after", "how_many.on_table", "how_many.held",
    "build.opener", "build.after", "where.opener", "hand_question.opener", "hand_question.state",
    "is.opener", "complete", "match.like", "where.after_is", "match.opener", "match.verb",
    "match.verb_after", "holding.opener", "holding.object", "naming.lead", "naming.verb",
    "naming.as", "naming.called", "naming.is", "naming.not_a_name", "take.verb_with_up",
    "place.on_table_at_end", "put.place_particle", "place.on_table", "screw.in",
    "instruction.target", "instruction.into", "instruction.hand_preposition", "fragment.left",
    "fragment.right", "fragment.back", "fragment.front"};
// clang-format on

using nlohmann::json;

// One list of phrases, "section.key": each a string of one or more words.
Result<Lexicon::PhraseList> read_phrase_list(const json& list, const std::string& where,
                                             const std::string& name) {
  using Out = Result<Lexicon::PhraseList>;
  if (!list.is_array()) return Out::failure(where + ": " + name + " must be a list of phrases");
  Lexicon::PhraseList phrases;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string entry = where + ": " + name + "[" + std::to_string(i) + "]";
    if (!list[i].is_string())
      return Out::failure(entry + " must be a phrase (a string), got " + list[i].dump());
    auto words = phrase_words(list[i].get<std::string>());
    if (words.empty()) return Out::failure(entry + " is an empty phrase");
    phrases.push_back(std::move(words));
  }
  return phrases;
}

}  // namespace

// Reads the sections of a lexicon file into a Lexicon; every failure names the file and
// the key.
struct Lexicon::Reader {
  Lexicon& lexicon;
  const std::string& where;
  const assembly::Catalogue& catalogue;

  Status options(const json& j) {
    if (j.contains("options")) {
      const auto& o = j.at("options");
      auto& options = lexicon.options_;
      options.near_distance = o.value("near_distance", options.near_distance);
      options.suggestion_distance = o.value("suggestion_distance", options.suggestion_distance);
      options.max_input_length = o.value("max_input_length", options.max_input_length);
    }
    if (auto valid = lexicon.options_.validate(); !valid)
      return Status::failure(where + ": " + valid.error().message);
    return ok_status();
  }

  // verbs, nouns or colours: meaning -> phrases; their words are known words.
  Status meanings(const json& j, const char* section, PhraseTable& into) {
    if (!j.contains(section) || !j.at(section).is_object())
      return Status::failure(where + ": " + section + " must be an object");
    for (const auto& [meaning, list] : j.at(section).items()) {
      auto phrases = read_phrase_list(list, where, std::string(section) + "." + meaning);
      if (!phrases) return Status::failure(phrases.error().message);
      for (auto& words : *phrases) {
        lexicon.words_.insert(words.begin(), words.end());
        into[words] = meaning;
      }
      if (&into == &lexicon.verbs_)
        for (const auto& p : list) lexicon.verb_phrases_[meaning].push_back(p.get<std::string>());
    }
    return ok_status();
  }

  Status meanings_are_known(const json& j) {
    static const std::set<std::string> classes{"bolt", "bar", "nut", "assembly", "part", "one"};
    for (const auto& [meaning, phrases] : j.at("nouns").items())
      if (!classes.count(meaning) && !catalogue.find_type(meaning))
        return Status::failure(where + ": nouns." + meaning +
                               " is neither a catalogue type nor one of bolt, bar, nut, "
                               "assembly, part, one");
    for (const auto& [meaning, phrases] : j.at("colours").items())
      if (!catalogue.is_colour(meaning))
        return Status::failure(where + ": colours." + meaning +
                               " is not a colour of the catalogue");
    return ok_status();
  }

  // function_words, numbers and ordinals: known words; frequent_words (optional): the
  // language's frequent words, most frequent first, for the typo corrector.
  Status words(const json& j) {
    if (j.contains("frequent_words")) {
      if (!j.at("frequent_words").is_array())
        return Status::failure(where + ": frequent_words must be a list of words");
      std::vector<std::string> frequent;
      for (const auto& w : j.at("frequent_words")) {
        if (!w.is_string())
          return Status::failure(where + ": frequent_words must be a list of words, got " +
                                 w.dump());
        frequent.push_back(w.get<std::string>());
      }
      lexicon.frequent_ = FrequentWords::of(frequent);
    }
    for (const auto& w : j.at("function_words")) lexicon.words_.insert(w.get<std::string>());
    for (const char* section : {"numbers", "ordinals"}) {
      auto& into = std::string_view(section) == "numbers" ? lexicon.numbers_ : lexicon.ordinals_;
      if (!j.contains(section) || !j.at(section).is_object())
        return Status::failure(where + ": " + section + " must be an object of words and numbers");
      for (const auto& [word, value] : j.at(section).items()) {
        if (!value.is_number_integer() || value.get<int>() < 0)
          return Status::failure(where + ": " + section + "." + word +
                                 " must be a whole number, got " + value.dump());
        into[word] = value.get<int>();
        lexicon.words_.insert(word);
      }
    }
    return ok_status();
  }

  // The parser's phrases: every list of kParserPhraseKeys, in the order of the file. Their
  // words are not made known by them (function_words does that).
  Status phrases(const json& j) {
    if (!j.contains("phrases") || !j.at("phrases").is_object())
      return Status::failure(where + ": phrases must be an object of phrase lists");
    const std::set<std::string_view> keys(std::begin(kParserPhraseKeys),
                                          std::end(kParserPhraseKeys));
    for (const auto& [key, list] : j.at("phrases").items()) {
      if (!keys.count(key))
        return Status::failure(where + ": phrases." + key + " is no list the parser reads");
      auto phrases = read_phrase_list(list, where, "phrases." + key);
      if (!phrases) return Status::failure(phrases.error().message);
      lexicon.phrases_[key] = std::move(phrases).value();
    }
    for (const auto key : kParserPhraseKeys)
      if (!lexicon.phrases_.count(key))
        return Status::failure(where + ": phrases." + std::string(key) +
                               " is missing (a list the parser reads)");
    return ok_status();
  }

  // The catalogue's own words: every colour, every type name and its English words.
  void catalogue_words() {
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
        lexicon.words_.insert(words.begin(), words.end());
        lexicon.nouns_.emplace(words, type.name);
      }
    }
  }
};

Result<Lexicon> Lexicon::parse(std::string_view json_text, std::string_view source,
                               const assembly::Catalogue& catalogue) {
  const std::string where(source);
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return Result<Lexicon>::failure(where + ": " + core::json_problem(json_text, e.what()));
  }
  if (!j.is_object() || j.value("format", "") != "werkbank-lexicon/1")
    return Result<Lexicon>::failure(where + ": format must be \"werkbank-lexicon/1\"");
  Lexicon lexicon;
  lexicon.catalogue_ = &catalogue;
  Reader read{lexicon, where, catalogue};
  try {
    const std::function<Status()> steps[] = {
        [&] { return read.options(j); },
        [&] { return read.meanings(j, "verbs", lexicon.verbs_); },
        [&] { return read.meanings(j, "nouns", lexicon.nouns_); },
        [&] { return read.meanings(j, "colours", lexicon.colours_); },
        [&] { return read.meanings_are_known(j); },
        [&] { return read.words(j); },
        [&] { return read.phrases(j); }};
    for (const auto& step : steps)
      if (auto status = step(); !status) return Result<Lexicon>::failure(status.error().message);
  } catch (const json::exception& e) {
    return Result<Lexicon>::failure(where + ": " + core::json_library_words(e.what()));
  }
  read.catalogue_words();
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
