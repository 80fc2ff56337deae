// werkbank's German (german.hpp): German -> the parser's English, English replies -> German.
#include "werkbank/dialog/german.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/json_problems.hpp"
#include "werkbank/dialog/tokeniser.hpp"

namespace werkbank::dialog {

std::string_view to_string(Language language) { return language == Language::de ? "de" : "en"; }

std::optional<LanguageChoice> language_choice(std::string_view word) {
  if (word == "en") return LanguageChoice::en;
  if (word == "de") return LanguageChoice::de;
  if (word == "auto") return LanguageChoice::automatic;
  return std::nullopt;
}

std::string german_lower(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == 0xC3 && i + 1 < text.size()) {
      const auto next = static_cast<unsigned char>(text[i + 1]);
      out += static_cast<char>(u);
      // Ä Ö Ü (C3 84, 96, 9C) -> ä ö ü (C3 A4, B6, BC).
      out += static_cast<char>(next == 0x84 || next == 0x96 || next == 0x9C ? next + 0x20 : next);
      ++i;
      continue;
    }
    out += static_cast<char>(std::tolower(u));
  }
  return out;
}

namespace {

bool has_umlaut(std::string_view w) {
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const auto a = static_cast<unsigned char>(w[i]), b = static_cast<unsigned char>(w[i + 1]);
    if (a == 0xC3 && (b == 0xA4 || b == 0xB6 || b == 0xBC || b == 0x9F)) return true;
  }
  return false;
}

// The words of an utterance, lower case and as typed (tokeniser.hpp, German style); a quoted
// span is one token, kept with its quotes.
void split_words(std::string_view text, std::vector<std::string>& words,
                 std::vector<std::string>& originals) {
  for (auto& token : utterance_tokens(text, TokenStyle::german)) {
    if (token.quoted) {
      words.push_back("\"" + token.original + "\"");
      originals.push_back(words.back());
    } else {
      words.push_back(std::move(token.word));
      originals.push_back(std::move(token.original));
    }
  }
}

std::string english_plural(const std::string& noun) {
  if (noun.size() > 1 && noun.back() == 'y') return noun.substr(0, noun.size() - 1) + "ies";
  return noun + "s";
}

// Articles and adjective endings: the determiner kind ('d' definite, 'i' indefinite, 'p'
// "dein", 'n' none), gender (m, f, n, or 'p' for plural) and case (0 nom, 1 acc, 2 dat).
std::string article(char kind, char gender, int c) {
  if (kind == 'd') {
    static const char* table[4][3] = {
        {"der", "den", "dem"}, {"die", "die", "der"}, {"das", "das", "dem"}, {"die", "die", "den"}};
    const int g = gender == 'm' ? 0 : gender == 'f' ? 1 : gender == 'n' ? 2 : 3;
    return table[g][c];
  }
  if (kind == 'i' || kind == 'p') {
    static const char* table[4][3] = {{"ein", "einen", "einem"},
                                      {"eine", "eine", "einer"},
                                      {"ein", "ein", "einem"},
                                      {"", "", ""}};
    const int g = gender == 'm' ? 0 : gender == 'f' ? 1 : gender == 'n' ? 2 : 3;
    std::string a = table[g][c];
    if (kind == 'p') a = gender == 'p' ? std::string(c == 2 ? "deinen" : "deine") : "d" + a;
    return a;
  }
  return "";
}

std::string ending(char kind, char gender, int c) {
  if (gender == 'p') return kind == 'n' ? (c == 2 ? "en" : "e") : "en";
  if (c == 2) return kind == 'n' ? (gender == 'f' ? "er" : "em") : "en";
  if (kind == 'd') return c == 1 && gender == 'm' ? "en" : "e";
  // indefinite, "dein", or none (strong).
  if (gender == 'm') return c == 1 ? "en" : "er";
  if (gender == 'n') return "es";
  return "e";
}

int case_index(const std::string& c) { return c == "acc" ? 1 : c == "dat" ? 2 : 0; }

const std::map<std::string, std::string>& german_numbers() {
  static const std::map<std::string, std::string> numbers{
      {"no", "kein"},    {"one", "ein"},   {"two", "zwei"},  {"three", "drei"},
      {"four", "vier"},  {"five", "fünf"}, {"six", "sechs"}, {"seven", "sieben"},
      {"eight", "acht"}, {"nine", "neun"}, {"ten", "zehn"}};
  return numbers;
}

}  // namespace

// Reads the sections of lexicon-de.json into a German; a failure names the file and the entry.
struct German::Reader {
  German& de;
  const std::string& where;
  std::set<std::string> vocabulary;  // every known single word

  std::vector<std::string> words_of(const std::string& phrase) {
    auto w = phrase_words(german_lower(phrase));
    vocabulary.insert(w.begin(), w.end());
    return w;
  }
  void add_noun_form(const std::string& form, std::size_t index, bool plural) {
    const auto lower = german_lower(form);
    de.noun_forms_.emplace(lower, index);
    de.plural_forms_.emplace(lower, plural);
    vocabulary.insert(lower);
  }

  Status nouns(const nlohmann::json& j) {
    for (const auto& e : j.at("endings")) de.endings_.push_back(e.get<std::string>());
    std::sort(de.endings_.begin(), de.endings_.end(),
              [](const auto& a, const auto& b) { return a.size() > b.size(); });
    for (const auto& n : j.at("nouns")) {
      Noun noun;
      noun.de = n.at("de").get<std::string>();
      const std::string gender = n.at("gender").get<std::string>();
      if (gender != "m" && gender != "f" && gender != "n")
        return Status::failure(where + ": noun '" + noun.de + "': gender must be m, f or n, got '" +
                               gender + "'");
      noun.gender = gender[0];
      noun.plural = n.at("plural").get<std::string>();
      noun.en = n.at("en").get<std::string>();
      const std::size_t index = de.nouns_.size();
      de.nouns_.push_back(noun);
      for (const auto& form : {noun.de, noun.plural})
        add_noun_form(form, index, form == noun.plural && noun.plural != noun.de);
      for (const char* key : {"also", "also_plural"})
        for (const auto& also : n.value(key, std::vector<std::string>{}))
          add_noun_form(also, index, std::string(key) == "also_plural");
    }
    for (const auto& a : j.at("adjectives")) {
      const auto stem = german_lower(a.at("stem").get<std::string>());
      const auto en = a.at("en").get<std::string>();
      de.adjectives_[stem] = en;
      de.adjective_reply_.emplace(en, stem);  // the first stem of an English word
      vocabulary.insert(stem);
    }
    return ok_status();
  }

  // words, final_verbs, verb_slots, clause_final_drop, separable.
  Status words(const nlohmann::json& j) {
    for (const auto& [phrase, en] : j.at("words").items()) {
      auto w = words_of(phrase);
      if (w.empty()) return Status::failure(where + ": words has an empty phrase");
      if (w.size() > 6)
        return Status::failure(where + ": words.'" + phrase + "' is longer than six words");
      de.words_[w] = en.get<std::string>();
    }
    for (const auto& [verb, en] : j.at("final_verbs").items()) {
      de.final_verbs_[german_lower(verb)] = en.get<std::string>();
      vocabulary.insert(german_lower(verb));
    }
    for (const auto& w : j.at("verb_slots"))
      de.verb_slots_.push_back(german_lower(w.get<std::string>()));
    for (const auto& w : j.at("clause_final_drop"))
      de.clause_final_drop_.push_back(german_lower(w.get<std::string>()));
    for (const auto& [pair, en] : j.at("separable").items()) {
      auto w = words_of(pair);
      if (w.size() != 2)
        return Status::failure(where + ": separable.'" + pair +
                               "' must be a verb and its particle");
      de.separable_[w] = en.get<std::string>();
    }
    return ok_status();
  }

  Status replies(const nlohmann::json& j) {
    for (const auto& p : j.at("replies")) {
      Pattern pattern;
      pattern.en_text = p.at("en").get<std::string>();
      try {
        pattern.en = std::regex(pattern.en_text);
      } catch (const std::regex_error& e) {
        return Status::failure(where + ": replies: '" + pattern.en_text +
                               "' is no valid pattern: " + e.what());
      }
      pattern.de = p.at("de").get<std::string>();
      de.patterns_.push_back(std::move(pattern));
    }
    return ok_status();
  }
};

Result<German> German::parse(std::string_view json_text, std::string_view source) {
  const std::string where(source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    return Result<German>::failure(where + ": " + core::json_problem(json_text, e.what()));
  }
  if (!j.is_object() || j.value("format", "") != "werkbank-lexicon-de/1")
    return Result<German>::failure(where + ": format must be \"werkbank-lexicon-de/1\"");
  German de;
  Reader read{de, where, {}};
  try {
    if (auto s = read.nouns(j); !s) return Result<German>::failure(s.error().message);
    if (auto s = read.words(j); !s) return Result<German>::failure(s.error().message);
    if (auto s = read.replies(j); !s) return Result<German>::failure(s.error().message);
  } catch (const nlohmann::json::exception& e) {
    return Result<German>::failure(where + ": " + core::json_library_words(e.what()));
  }
  de.vocabulary_.insert(read.vocabulary.begin(), read.vocabulary.end());
  if (j.contains("frequent_words")) {
    std::vector<std::string> frequent;
    for (const auto& w : j.at("frequent_words"))
      frequent.push_back(german_lower(w.get<std::string>()));
    de.frequent_ = FrequentWords::of(frequent);
  }
  return de;
}

Result<German> German::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Result<German>::failure(path.string() + ": cannot open the German lexicon");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

const German& German::standard() {
  static const German german = [] {
    auto loaded = load_file(data_file("dialog/lexicon-de.json"));
    if (!loaded) {
      std::cerr << "werkbank: the shipped German lexicon is broken: " << loaded.error().message
                << "\n";
      std::abort();
    }
    return std::move(loaded).value();
  }();
  return german;
}

bool German::knows(std::string_view word) const {
  if (noun_forms_.count(word) || adjectives_.count(word) || final_verbs_.count(word)) return true;
  if (words_.count(std::vector<std::string>{std::string(word)})) return true;
  for (const auto& e : endings_)
    if (word.size() > e.size() + 2 && word.substr(word.size() - e.size()) == e &&
        adjectives_.count(word.substr(0, word.size() - e.size())))
      return true;
  return std::find(verb_slots_.begin(), verb_slots_.end(), word) != verb_slots_.end();
}

int German::german_words(std::string_view utterance, const Lexicon& english) const {
  std::vector<std::string> words, originals;
  split_words(utterance, words, originals);
  int score = 0;
  for (const auto& w : words) {
    if (w.empty() || w[0] == '"') continue;
    const bool en = english.knows(w), de = knows(w) || has_umlaut(w);
    if (de && !en) ++score;
    if (en && !de) --score;
  }
  return score;
}

std::string German::closest_word(std::string_view word) const {
  return dialog::closest_word(word, vocabulary_, 2, &frequent_);
}

std::vector<German::Token> German::translate(const std::vector<std::string>& words,
                                             const std::vector<std::string>& originals) const {
  std::vector<Token> out;
  for (std::size_t i = 0; i < words.size();) {
    const std::string& w = words[i];
    if (!w.empty() && w[0] == '"') {
      out.push_back({originals[i], "word", ""});
      ++i;
      continue;
    }
    // Phrases of two to six words, the longest first.
    bool matched = false;
    for (std::size_t n = std::min<std::size_t>(6, words.size() - i); n >= 2; --n) {
      std::vector<std::string> key(words.begin() + static_cast<std::ptrdiff_t>(i),
                                   words.begin() + static_cast<std::ptrdiff_t>(i + n));
      if (auto it = words_.find(key); it != words_.end()) {
        out.push_back({it->second, "word", ""});
        i += n;
        matched = true;
        break;
      }
    }
    if (matched) continue;
    const auto word = words_.find(std::vector<std::string>{w});
    const auto noun = noun_forms_.find(w);
    // The first word of a sentence is read as a verb before a noun ("Schraube die Schraube
    // an": screw the bolt).
    if (word != words_.end() && (out.empty() || noun == noun_forms_.end())) {
      out.push_back({word->second, "word", w});
    } else if (noun != noun_forms_.end()) {
      const auto& en = nouns_[noun->second].en;
      out.push_back({plural_forms_.at(w) ? english_plural(en) : en, "noun", w});
    } else if (auto a = adjectives_.find(w); a != adjectives_.end()) {
      out.push_back({a->second, "adj", w});
    } else if (auto v = final_verbs_.find(w); v != final_verbs_.end()) {
      out.push_back({v->second, "verb", w});
    } else {
      std::string adjective;
      for (const auto& e : endings_)
        if (w.size() > e.size() + 2 && w.compare(w.size() - e.size(), e.size(), e) == 0)
          if (auto s = adjectives_.find(w.substr(0, w.size() - e.size())); s != adjectives_.end()) {
            adjective = s->second;
            break;
          }
      if (!adjective.empty())
        out.push_back({adjective, "adj", w});
      else if (std::all_of(w.begin(), w.end(),
                           [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        out.push_back({w, "number", w});
      else
        out.push_back({originals[i], "unknown", w});
    }
    ++i;
  }
  return out;
}

void German::Clause::erase(std::size_t i) {
  words.erase(words.begin() + static_cast<std::ptrdiff_t>(i));
  originals.erase(originals.begin() + static_cast<std::ptrdiff_t>(i));
}

// "bitte" at the end dropped; a separable verb's particle at the end goes back to the verb.
void German::join_separable_verb(Clause& clause) const {
  auto& words = clause.words;
  while (!words.empty() && words.back() == "bitte") clause.erase(words.size() - 1);
  std::size_t verb = 0;
  while (verb < words.size() && (words[verb] == "bitte" || words[verb] == "jetzt" ||
                                 words[verb] == "dann" || words[verb] == "nun"))
    ++verb;
  if (words.size() >= verb + 2) {
    if (auto it = separable_.find({words[verb], words.back()}); it != separable_.end()) {
      clause.fixed[verb] = it->second;
      clause.erase(words.size() - 1);
    }
  }
}

// A clause-final participle or infinitive goes behind its subject (the last verb slot
// before it); an auxiliary after it is dropped, unless a phrase of the lexicon ends the
// clause ("was habe ich zuletzt gemacht").
void German::move_final_verb(Clause& clause) const {
  auto& words = clause.words;
  auto& originals = clause.originals;
  if (words.size() >= 3 &&
      std::find(clause_final_drop_.begin(), clause_final_drop_.end(), words.back()) !=
          clause_final_drop_.end() &&
      final_verbs_.count(words[words.size() - 2]))
    clause.erase(words.size() - 1);
  auto phrase_ends_last = [&] {
    for (std::size_t n = 2; n <= 6 && n <= words.size(); ++n)
      if (words_.count(
              std::vector<std::string>(words.end() - static_cast<std::ptrdiff_t>(n), words.end())))
        return true;
    return false;
  };
  if (words.size() < 3 || !final_verbs_.count(words.back()) || phrase_ends_last()) return;
  const std::size_t last = words.size() - 1;
  for (std::size_t s = last; s-- > 0;) {
    if (std::find(verb_slots_.begin(), verb_slots_.end(), words[s]) == verb_slots_.end()) continue;
    if (s + 1 < last) {
      const std::string w = words.back(), o = originals.back();
      clause.erase(last);
      words.insert(words.begin() + static_cast<std::ptrdiff_t>(s + 1), w);
      originals.insert(originals.begin() + static_cast<std::ptrdiff_t>(s + 1), o);
      std::map<std::size_t, std::string> shifted;
      for (auto& [k, v] : clause.fixed) shifted[k > s ? k + 1 : k] = v;
      clause.fixed = std::move(shifted);
      clause.fixed[s + 1] = final_verbs_.at(w);
    }
    break;
  }
}

// The fixed words alone, the rest phrase by phrase.
std::vector<German::Token> German::translate(const Clause& clause) const {
  const auto& words = clause.words;
  std::vector<Token> tokens;
  for (std::size_t i = 0; i < words.size();) {
    if (auto f = clause.fixed.find(i); f != clause.fixed.end()) {
      tokens.push_back({f->second, "verb", words[i]});
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < words.size() && !clause.fixed.count(j)) ++j;
    auto part = translate({words.begin() + static_cast<std::ptrdiff_t>(i),
                           words.begin() + static_cast<std::ptrdiff_t>(j)},
                          {clause.originals.begin() + static_cast<std::ptrdiff_t>(i),
                           clause.originals.begin() + static_cast<std::ptrdiff_t>(j)});
    tokens.insert(tokens.end(), part.begin(), part.end());
    i = j;
  }
  return tokens;
}

// An article before a place is a head of its own: "die in meiner Hand" -> "the one in my
// hand", "der am nächsten zur Schraube" -> "the one nearest to the bolt"; "das" / "dies"
// with no noun after it is a pronoun: "this".
void German::read_articles(std::vector<Token>& tokens) {
  static const std::set<std::string> articles{"der", "die", "das", "den", "dem"};
  static const std::set<std::string> pronouns{"das", "dies", "dieses"};
  static const std::vector<std::string> place_words{
      "in ", "on ", "nearest", "farthest", "between", "next to", "left of", "right of", "behind"};
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const bool last = k + 1 == tokens.size();
    const Token* next = last ? nullptr : &tokens[k + 1];
    if (articles.count(tokens[k].german) && next && next->kind == "word" &&
        std::any_of(place_words.begin(), place_words.end(),
                    [&](const std::string& p) { return (next->english + " ").rfind(p, 0) == 0; })) {
      tokens[k].english = "the one";
      continue;
    }
    if (!pronouns.count(tokens[k].german)) continue;
    const bool np_follows =
        next && (next->kind == "noun" || next->kind == "adj" || next->kind == "number" ||
                 next->kind == "unknown" || next->english.rfind('"', 0) == 0);
    if (!np_follows) tokens[k].english = "this";
  }
}

std::string German::to_english(std::string_view utterance) const {
  Clause clause;
  split_words(utterance, clause.words, clause.originals);
  join_separable_verb(clause);
  move_final_verb(clause);
  auto tokens = translate(clause);
  read_articles(tokens);
  std::string out;
  for (const auto& t : tokens) {
    if (t.english.empty()) continue;
    out += (out.empty() ? "" : " ") + t.english;
  }
  return out;
}

// --- replies ---

std::string German::adjective_de(const std::string& english) const {
  auto it = adjective_reply_.find(english);
  return it == adjective_reply_.end() ? "" : it->second;
}

// The longest German noun whose English ends `en` ("red round bolt": Rundkopfschraube);
// `plural` set when the English is a plural, `modifiers` the words before it.
const German::Noun* German::head_of(const std::string& en, bool& plural,
                                    std::string& modifiers) const {
  const Noun* head = nullptr;
  for (const auto& n : nouns_) {
    for (const auto& form : {n.en, english_plural(n.en)}) {
      const bool matches =
          en == form ||
          (en.size() > form.size() && en.compare(en.size() - form.size(), form.size(), form) == 0 &&
           en[en.size() - form.size() - 1] == ' ');
      if (!matches || (head && head->en.size() >= n.en.size())) continue;
      head = &n;
      plural = plural || form != n.en;
      modifiers = en.size() > form.size() ? en.substr(0, en.size() - form.size() - 1) : "";
    }
  }
  return head;
}

// The place after a noun phrase ("… in your left hand", "… on the table at (150, 100)",
// "… next to the red cube") in German, cut off `en`; "" when there is none.
std::string German::place_of(std::string& en) const {
  std::string place;
  for (const char* hand : {"left", "right"}) {
    const std::string tail = std::string(" in your ") + hand + " hand";
    if (en.size() > tail.size() && en.compare(en.size() - tail.size(), tail.size(), tail) == 0) {
      en.resize(en.size() - tail.size());
      place = " in deiner " + adjective_de(hand) + "en Hand";
    }
  }
  for (const auto& [tail, german] : std::vector<std::pair<std::string, std::string>>{
           {" in your hands", " in deinen Händen"}, {" in your hand", " in deiner Hand"}})
    if (place.empty() && en.size() > tail.size() &&
        en.compare(en.size() - tail.size(), tail.size(), tail) == 0) {
      en.resize(en.size() - tail.size());
      place = german;
    }
  if (auto at = en.rfind(" at (");
      at != std::string::npos && place.empty() && en.find(" on the table") == std::string::npos) {
    place = " bei " + en.substr(at + 4);  // "a red cube at (150, 100)"
    en.resize(at);
  }
  if (auto at = en.find(" on the table"); at != std::string::npos && place.empty()) {
    std::string rest = en.substr(at + 13);
    en.resize(at);
    place = " auf dem Tisch" + (rest.rfind(" at ", 0) == 0 ? " bei " + rest.substr(4) : rest);
  }
  // A relation to a landmark: its German preposition and the landmark in the dative.
  static const std::vector<std::pair<std::string, std::string>> relations{
      {" next to ", " neben "},
      {" left of ", " links von "},
      {" right of ", " rechts von "},
      {" in front of ", " vor "},
      {" behind ", " hinter "},
      {" nearest to ", " am nächsten zu "},
      {" closest to ", " am nächsten zu "},
      {" farthest from ", " am weitesten von "},
      {" between ", " zwischen "}};
  for (const auto& [from, to] : relations) {
    const auto at = en.find(from);
    if (at == std::string::npos) continue;
    place = to + noun_phrase(en.substr(at + from.size()), "dat") + place;
    en.resize(at);
    break;
  }
  return place;
}

std::string German::one_noun_phrase(std::string en, const std::string& grammatical_case,
                                    char& gender) const {
  const int c = case_index(grammatical_case);
  for (const char* article : {"The ", "A ", "An ", "Your "})
    if (en.rfind(article, 0) == 0) en[0] = static_cast<char>(std::tolower(en[0]));
  auto starts = [&](const std::string& prefix) {
    if (en.rfind(prefix, 0) != 0) return false;
    en = en.substr(prefix.size());
    return true;
  };
  std::string place = place_of(en);
  char kind = 'n';
  if (starts("the "))
    kind = 'd';
  else if (starts("a ") || starts("an "))
    kind = 'i';
  else if (starts("your "))
    kind = 'p';
  std::string number;
  {
    const auto space = en.find(' ');
    if (space != std::string::npos) {
      if (auto n = german_numbers().find(en.substr(0, space));
          n != german_numbers().end() && n->first != "one" && n->first != "no") {
        number = n->second;
        en = en.substr(space + 1);
      }
    }
  }
  // A notation after "assembly" stays as it is.
  std::string notation;
  if (auto paren = std::min(en.find(" ("), en.find(" [")); paren != std::string::npos) {
    notation = en.substr(paren);
    en.resize(paren);
  }
  // The head noun: the longest English noun at the end.
  bool plural = !number.empty();
  std::string modifiers = en;
  const Noun* head = head_of(en, plural, modifiers);
  std::string noun;
  if (head) {
    gender = head->gender;
    noun = plural ? head->plural : head->de;
  } else if (en == "one" || (en.size() > 4 && en.compare(en.size() - 4, 4, " one") == 0)) {
    modifiers = en == "one" ? "" : en.substr(0, en.size() - 4);  // "the red one": die rote
  } else if (kind == 'd' && en.find(' ') == std::string::npos && !en.empty() &&
             adjective_de(en).empty()) {
    // A name: "the propeller" -> die Baugruppe „propeller“.
    gender = 'f';
    return article('d', 'f', c) + " Baugruppe „" + en + "“" + notation + place;
  } else {
    return (kind == 'd' ? article('d', gender, c) + " " : "") + en + notation + place;
  }
  const char g = plural ? 'p' : gender;
  std::string out = kind == 'n' ? "" : article(kind, g, c);
  if (!number.empty()) out += (out.empty() ? "" : " ") + number;
  std::istringstream mods(modifiers);
  for (std::string m; mods >> m;) {
    std::string stem = adjective_de(m);
    if (m == "partial") stem = "unfertig";
    if (stem.empty()) {
      out += (out.empty() ? "" : " ") + m;
      continue;
    }
    out += (out.empty() ? "" : " ") + stem + ending(kind, g, c);
  }
  if (!noun.empty()) out += (out.empty() ? "" : " ") + noun;
  return out + notation + place;
}

std::string German::noun_phrase(const std::string& english, const std::string& grammatical_case,
                                char* context) const {
  // A list: "a, b and c", "the red one or the green one".
  std::vector<std::string> items;
  std::vector<std::string> joins;
  std::string rest = english;
  int depth = 0;
  bool between = false;
  std::string current;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const char ch = rest[i];
    if (ch == '(') ++depth;
    if (ch == ')') --depth;
    if (rest.compare(i, 9, " between ") == 0) between = true;  // "between X and Y" is one
    if (depth == 0 && !between) {
      std::string joiner;
      if (rest.compare(i, 2, ", ") == 0)
        joiner = ", ";
      else if (rest.compare(i, 5, " and ") == 0)
        joiner = " and ";
      else if (rest.compare(i, 4, " or ") == 0)
        joiner = " or ";
      if (!joiner.empty()) {
        items.push_back(current);
        between = false;
        joins.push_back(joiner == " and " ? " und " : joiner == " or " ? " oder " : ", ");
        current.clear();
        i += joiner.size() - 1;
        continue;
      }
    }
    current += ch;
  }
  items.push_back(current);
  std::string out;
  char gender = context ? *context : 'n';
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += one_noun_phrase(items[i], grammatical_case, gender);
    if (i < joins.size()) out += joins[i];
  }
  if (context) *context = gender;
  return out;
}

namespace {

// {n:rel}, {n:verb}, {n:part}: a relation, a verb's infinitive or its participle in German.
std::string verb_or_relation(const std::string& how, const std::string& text) {
  static const std::map<std::string, std::string> words{
      {"left of", "links von"}, {"right of", "rechts von"}, {"in front of", "vor"},
      {"behind", "hinter"},     {"next to", "neben"},       {"put", "stecken"},
      {"screw", "schrauben"},   {"take", "genommen"},       {"place", "abgelegt"},
      {"connect", "verbunden"}};
  std::string key = text;
  if (how == "part" && text == "put") key = "put-part";
  if (how == "part" && text == "screw") key = "screw-part";
  static const std::map<std::string, std::string> participles{{"put-part", "gesteckt"},
                                                              {"screw-part", "geschraubt"}};
  auto p = participles.find(key);
  auto w = words.find(key);
  return p != participles.end() ? p->second : w != words.end() ? w->second : text;
}

// {n:ago}: "12 seconds ago" -> "vor 12 Sekunden"; "just now" -> "gerade eben".
std::string ago(const std::string& text) {
  static const std::map<std::string, std::pair<std::string, std::string>> units{
      {"second", {"Sekunde", "Sekunden"}},
      {"minute", {"Minute", "Minuten"}},
      {"hour", {"Stunde", "Stunden"}},
      {"day", {"Tag", "Tagen"}}};
  std::istringstream words(text);
  std::string n, unit;
  words >> n >> unit;
  const bool many = !unit.empty() && unit.back() == 's';
  if (many) unit.pop_back();
  auto u = units.find(unit);
  return text == "just now" ? "gerade eben"
         : u == units.end() ? text
                            : "vor " + n + " " + (many ? u->second.second : u->second.first);
}

std::string with_first(std::string text, int (*change)(int)) {
  if (!text.empty()) text[0] = static_cast<char>(change(static_cast<unsigned char>(text[0])));
  return text;
}

// The text after the first word: "die Schraube" -> "Schraube".
std::string without_article(std::string words) {
  if (auto space = words.find(' '); space != std::string::npos) words = words.substr(space + 1);
  return words;
}

}  // namespace

// One slot of a reply template, {group:how}, filled with the group's English `text`;
// `context` is the gender of the last noun said, for "the red one".
std::string German::fill_slot(const std::string& how, const std::string& text,
                              char& context) const {
  if (how.empty()) return text;
  if (how == "nom" || how == "acc" || how == "dat") return noun_phrase(text, how, &context);
  if (how == "which") {
    // "Which bolt" -> "Welche Schraube"; its gender is the one of "the red one" after it.
    const std::string noun = without_article(one_noun_phrase("the " + text, "nom", context));
    return std::string(context == 'm'   ? "Welcher "
                       : context == 'n' ? "Welches "
                                        : "Welche ") +
           noun;
  }
  if (how == "plural") return without_article(one_noun_phrase("the " + text, "acc", context));
  if (how == "one" || how == "none")
    return (how == "none" ? "k" : "") + one_noun_phrase("a " + text, "nom", context);
  if (how == "rel" || how == "verb" || how == "part") return verb_or_relation(how, text);
  if (how == "adj") {
    const auto stem = adjective_de(text);
    return stem.empty() ? text : stem;
  }
  if (how == "num") {
    auto n = german_numbers().find(text);
    return n == german_numbers().end() ? text : n->second;
  }
  if (how == "ago") return ago(text);
  if (how == "suggest") {
    const auto near = closest_word(german_lower(text));
    return near.empty() ? "" : " Meinst du '" + near + "'?";
  }
  // A clause, in the word order of its place.
  if (how == "main" || how == "sub") return sentence(how + ":" + with_first(text, std::tolower));
  if (how == "cap")
    return with_first(noun_phrase(with_first(text, std::tolower), "nom", &context), std::toupper);
  return text;
}

std::string German::sentence(const std::string& english) const {
  char context = 'n';  // the gender of the last noun said, for "the red one"
  for (const auto& p : patterns_) {
    std::smatch m;
    if (!std::regex_match(english, m, p.en)) continue;
    std::string out;
    for (std::size_t i = 0; i < p.de.size(); ++i) {
      if (p.de[i] != '{') {
        out += p.de[i];
        continue;
      }
      const auto close = p.de.find('}', i);
      if (close == std::string::npos) {
        out += p.de.substr(i);
        break;
      }
      const std::string slot = p.de.substr(i + 1, close - i - 1);
      i = close;
      const auto colon = slot.find(':');
      const std::size_t group = static_cast<std::size_t>(std::atoi(slot.substr(0, colon).c_str()));
      const std::string how = colon == std::string::npos ? "" : slot.substr(colon + 1);
      out += fill_slot(how, group < m.size() ? m[group].str() : "", context);
    }
    // A German sentence starts with a capital ("du hast …" at the start: "Du hast …").
    if (!out.empty() && english.find(':') != 3 && english.find(':') != 4)
      out = with_first(out, std::toupper);
    return out;
  }
  return english;
}

std::string German::reply(const std::string& english) const {
  // Sentence by sentence: a sentence ends at '.', '?' or '!' before a space (not inside
  // quotes or parentheses).
  std::string out, current;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < english.size(); ++i) {
    const char ch = english[i];
    current += ch;
    if (ch == '(') ++depth;
    if (ch == ')') --depth;
    if (ch == '\'' && (i == 0 || english[i - 1] == ' ' || quoted)) quoted = !quoted;
    const bool end = (ch == '.' || ch == '?' || ch == '!' || ch == ':') && depth <= 0 && !quoted &&
                     (i + 1 == english.size() || english[i + 1] == ' ') && ch != ':';
    if (end) {
      out += sentence(current);
      current.clear();
      if (i + 1 < english.size()) {
        out += ' ';
        ++i;
      }
    }
  }
  if (!current.empty()) out += sentence(current);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace werkbank::dialog
