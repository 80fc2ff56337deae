// The utterance parser: tokens -> intent + noun phrases (utterance.hpp).
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "quoting.hpp"
#include "werkbank/core/enum_words.hpp"
#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {

namespace {
constexpr core::EnumWords<Intent, 31> kIntentWords{{{
    {Intent::take, "take"},
    {Intent::put, "put"},
    {Intent::screw, "screw"},
    {Intent::place, "place"},
    {Intent::connect, "connect"},
    {Intent::ask_hand, "ask_hand"},
    {Intent::ask_table, "ask_table"},
    {Intent::ask_count, "ask_count"},
    {Intent::ask_where, "ask_where"},
    {Intent::ask_made_of, "ask_made_of"},
    {Intent::ask_complete, "ask_complete"},
    {Intent::ask_fits, "ask_fits"},
    {Intent::ask_next, "ask_next"},
    {Intent::ask_match, "ask_match"},
    {Intent::name, "name"},
    {Intent::build, "build"},
    {Intent::fragment, "fragment"},
    {Intent::greeting, "greeting"},
    {Intent::thanks, "thanks"},
    {Intent::help, "help"},
    {Intent::ask_buildable, "ask_buildable"},
    {Intent::ask_last, "ask_last"},
    {Intent::ask_done, "ask_done"},
    {Intent::ask_when, "ask_when"},
    {Intent::ask_held_before, "ask_held_before"},
    {Intent::ask_how_built, "ask_how_built"},
    {Intent::ask_used, "ask_used"},
    {Intent::ask_why, "ask_why"},
    {Intent::empty, "empty"},
    {Intent::unknown_word, "unknown_word"},
    {Intent::not_understood, "not_understood"},
}}};
}  // namespace

std::string_view to_string(Intent intent) { return kIntentWords.word(intent); }

bool NounPhrase::has_attributes() const {
  return !types.empty() || assembly_only || !colour.empty() || holes > 0 || !head.empty() ||
         hand.has_value() || held || on_table || extreme != Extreme::none || ordinal > 0 ||
         size != Size::none || relation != Relation::none || pronoun != Pronoun::none ||
         !name.empty();
}

namespace {

struct Token {
  std::string word;      // lower case; a quoted span starts with '"'
  std::string original;  // as typed
  bool hyphen = false;   // the next token followed a hyphen ("three-hole")
};

std::vector<Token> split(std::string_view text) {
  std::vector<Token> tokens;
  std::string word, original;
  auto flush = [&] {
    if (word.empty()) return;
    // Contractions: what's -> what is, i'm -> i am, don't -> do not.
    const auto apostrophe = word.find('\'');
    if (apostrophe == std::string::npos) {
      tokens.push_back({word, original});
    } else {
      std::string stem = word.substr(0, apostrophe);
      std::string rest = word.substr(apostrophe + 1);
      std::string orig_stem = original.substr(0, std::min(apostrophe, original.size()));
      std::string expansion;
      if (rest == "s")
        expansion = stem == "let" ? "us" : "is";
      else if (rest == "m")
        expansion = "am";
      else if (rest == "re")
        expansion = "are";
      else if (rest == "ve")
        expansion = "have";
      else if (rest == "ll")
        expansion = "will";
      else if (rest == "d")
        expansion = "would";
      else if (rest == "t" && stem.size() > 1 && stem.back() == 'n') {
        stem.pop_back();
        orig_stem = stem;
        if (stem == "ca") stem = orig_stem = "can";
        if (stem == "wo") stem = orig_stem = "will";
        expansion = "not";
      } else {
        stem += rest;  // an apostrophe we do not understand: drop it
        orig_stem = stem;
      }
      if (!stem.empty()) tokens.push_back({stem, orig_stem});
      if (!expansion.empty()) tokens.push_back({expansion, expansion});
    }
    word.clear();
    original.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == '"') {
      flush();
      std::size_t end = 0;
      const std::string kept = quoted_span(text, i, end);
      if (!kept.empty()) tokens.push_back({"\"" + kept, kept});
      if (end == std::string_view::npos) break;
      i = end;
    } else if (std::isalnum(u) || u >= 0x80) {
      word += static_cast<char>(std::tolower(u));
      original += static_cast<char>(u);
    } else if (u == '\'' && !word.empty() && i + 1 < text.size() &&
               std::isalpha(static_cast<unsigned char>(text[i + 1]))) {
      word += '\'';
      original += '\'';
    } else {
      flush();
      if (u == '-' && !tokens.empty() && i + 1 < text.size() &&
          std::isalnum(static_cast<unsigned char>(text[i + 1])))
        tokens.back().hyphen = true;
    }
  }
  flush();
  return tokens;
}

bool is_quoted(const std::string& token) { return !token.empty() && token.front() == '"'; }

class Parser {
 public:
  Parser(std::string_view text, const Lexicon& lexicon, const KnownNames& names)
      : lexicon_(lexicon) {
    std::set<std::string> name_words;
    for (const auto& n : names) {
      auto words = phrase_words(n);
      if (!words.empty()) names_.push_back({words, n});
      name_words.insert(words.begin(), words.end());
    }
    for (auto& t : split(text)) {
      // Plurals: "bolts" -> "bolt" when only the singular is a known word.
      bool plural = false;
      std::string w = t.word;
      if (!is_quoted(w) && !lexicon.knows(w) && !name_words.count(w) && w.size() > 3 &&
          w.back() == 's') {
        std::string singular = w.substr(0, w.size() - 1);
        if (w.size() > 4 && w.compare(w.size() - 3, 3, "ies") == 0)
          singular = w.substr(0, w.size() - 3) + "y";
        if (lexicon.knows(singular) || name_words.count(singular)) {
          w = singular;
          plural = true;
        }
      }
      words_.push_back(w);
      originals_.push_back(t.original);
      hyphen_.push_back(t.hyphen);
      plural_.push_back(plural);
    }
    std::sort(names_.begin(), names_.end(),
              [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    in_name_.assign(words_.size(), false);
    for (std::size_t i = 0; i < words_.size(); ++i)
      if (auto n = name_at(i)) std::fill_n(in_name_.begin() + i, n->first, true);
  }

  Utterance parse() {
    Utterance u = classify();
    if (u.intent == Intent::name || u.intent == Intent::build || u.intent == Intent::ask_match ||
        (u.intent == Intent::ask_how_built && !u.object))
      return u;
    // An unknown word anywhere, outside known names and quotes, is what to report.
    for (std::size_t i = 0; i < words_.size(); ++i) {
      if (in_name_[i] || is_quoted(words_[i]) || lexicon_.knows(words_[i])) continue;
      Utterance unknown;
      unknown.intent = Intent::unknown_word;
      unknown.word = originals_[i];
      for (auto& c : unknown.word)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      unknown.suggestion = lexicon_.closest_word(words_[i]);
      return unknown;
    }
    return u;
  }

 private:
  // --- token helpers ---
  std::size_t end() const { return std::min(limit_, words_.size()); }
  bool at_end() const { return pos_ >= end(); }
  const std::string& peek(std::size_t k = 0) const {
    static const std::string none;
    return pos_ + k < end() ? words_[pos_ + k] : none;
  }
  bool is(std::size_t k, std::initializer_list<const char*> options) const {
    const auto& w = peek(k);
    for (const char* o : options)
      if (w == o) return true;
    return false;
  }
  bool accept(std::initializer_list<const char*> sequence) {
    std::size_t k = 0;
    for (const char* s : sequence) {
      if (peek(k) != s) return false;
      ++k;
    }
    pos_ += k;
    return true;
  }
  bool contains(const char* word) const {
    return std::find(words_.begin(), words_.end(), word) != words_.end();
  }
  std::optional<std::pair<std::size_t, std::string>> name_at(std::size_t at) const {
    for (const auto& [words, name] : names_) {
      if (at + words.size() > words_.size()) continue;
      if (std::equal(words.begin(), words.end(), words_.begin() + static_cast<std::ptrdiff_t>(at)))
        return std::make_pair(words.size(), name);
    }
    if (at < words_.size() && is_quoted(words_[at])) {
      // A quoted name: match it against the known names, ignoring case.
      auto quoted = phrase_words(originals_[at]);
      for (const auto& [words, name] : names_)
        if (words == quoted) return std::make_pair(std::size_t{1}, name);
    }
    return std::nullopt;
  }
  std::string text_of(std::size_t from, std::size_t to) const {
    std::string out;
    for (std::size_t i = from; i < to && i < originals_.size(); ++i)
      out += (i == from ? "" : hyphen_[i - 1] ? "-" : " ") + originals_[i];
    return out;
  }
  // The rest of the line as a name: articles dropped, a quoted span taken as typed.
  std::string rest_as_name() {
    accept({"the"}) || accept({"a"}) || accept({"an"});
    std::size_t end = words_.size();
    while (end > pos_ && (words_[end - 1] == "please" || words_[end - 1] == "now")) --end;
    if (end == pos_ + 1 && is_quoted(words_[pos_])) {
      pos_ = end;
      return originals_[end - 1];
    }
    std::string name = text_of(pos_, end);
    pos_ = words_.size();
    return name;
  }
  void skip_trailing_fillers() {
    while (accept({"please"}) || accept({"now"}) || accept({"for", "me"}) || accept({"again"}) ||
           accept({"then"}) || accept({"ok"}))
      ;
  }
  std::optional<Hand> accept_hand_word() {
    if (accept({"left"})) return Hand::left;
    if (accept({"right"})) return Hand::right;
    return std::nullopt;
  }
  // "my left hand", "the right hand", "your left", "left hand"
  std::optional<Hand> accept_hand_phrase() {
    const std::size_t start = pos_;
    accept({"my"}) || accept({"your"}) || accept({"the"});
    if (auto h = accept_hand_word()) {
      accept({"hand"}) || accept({"one"});
      return h;
    }
    pos_ = start;
    return std::nullopt;
  }

  // --- noun phrases ---
  // long / short (length), big / small (the whole part), in any degree.
  static std::optional<Size> size_word(const std::string& w) {
    static const std::map<std::string, Size> words{
        {"long", Size::longest},   {"longer", Size::longest},   {"longest", Size::longest},
        {"short", Size::shortest}, {"shorter", Size::shortest}, {"shortest", Size::shortest},
        {"big", Size::biggest},    {"bigger", Size::biggest},   {"biggest", Size::biggest},
        {"large", Size::biggest},  {"larger", Size::biggest},   {"largest", Size::biggest},
        {"small", Size::smallest}, {"smaller", Size::smallest}, {"smallest", Size::smallest},
        {"little", Size::smallest}};
    auto it = words.find(w);
    if (it == words.end()) return std::nullopt;
    return it->second;
  }
  static int ordinal_word(const std::string& w) {
    static const std::map<std::string, int> words{
        {"first", 1}, {"second", 2}, {"third", 3}, {"fourth", 4}, {"fifth", 5},
        {"1st", 1},   {"2nd", 2},    {"3rd", 3},   {"4th", 4},    {"5th", 5}};
    auto it = words.find(w);
    return it == words.end() ? 0 : it->second;
  }
  bool starts_modifier(std::size_t k) const {
    const auto& w = peek(k);
    if (w.empty()) return false;
    std::vector<std::string> rest(words_.begin() + static_cast<std::ptrdiff_t>(pos_ + k),
                                  words_.end());
    if (lexicon_.noun(rest, 0) || lexicon_.colour(rest, 0) || lexicon_.number(w)) return true;
    static const std::set<std::string> modifiers{
        "round",   "hex",      "hexagon",  "hexagonal", "leftmost", "rightmost", "nearest",
        "closest", "farthest", "furthest", "front",     "back",     "left",      "right",
        "other",   "one",      "first",    "second",    "third",    "fourth",    "fifth"};
    if (size_word(w)) return true;
    return modifiers.count(w) > 0 || name_at(pos_ + k).has_value();
  }

  std::optional<NounPhrase> noun_phrase(int depth = 0) {
    if (depth > 6 || at_end()) return std::nullopt;
    const std::size_t start = pos_;
    NounPhrase np;
    auto finish = [&](NounPhrase& p) {
      p.text = text_of(start, pos_);
      return std::optional<NounPhrase>(std::move(p));
    };
    if (accept({"both", "of", "them"}) || accept({"both"}) ||
        accept({"the", "two", "of", "them"}) || accept({"the", "two"})) {
      accept({"parts"}) || accept({"things"}) || accept({"together"});
      np.pronoun = Pronoun::both;
      np.plural = true;
      return finish(np);
    }
    if (accept({"them", "together"}) || accept({"them", "both"})) {
      np.pronoun = Pronoun::both;
      np.plural = true;
      return finish(np);
    }
    if (accept({"it"}) || accept({"them"})) {
      np.pronoun = Pronoun::it;
      return finish(np);
    }
    if (accept({"what", "i", "am", "holding"}) || accept({"what", "i", "hold"}) ||
        accept({"what", "i", "have"}) || accept({"what", "you", "are", "holding"})) {
      np.held = true;
      if (accept({"in"})) np.hand = accept_hand_phrase();
      return finish(np);
    }
    if (is(0, {"this", "that", "these", "those"})) {
      if (is(1, {"one"}) || !starts_modifier(1)) {
        ++pos_;
        accept({"one"});
        np.pronoun = Pronoun::this_one;
        return finish(np);
      }
      ++pos_;  // a demonstrative determiner: "that bolt"
    } else {
      accept({"the"}) || accept({"a"}) || accept({"an"}) || accept({"some"}) || accept({"any"}) ||
          accept({"my"}) || accept({"your"}) || accept({"all"});
    }
    bool head = false, modified = false;
    if (accept({"other"}) || accept({"another"})) {
      np.pronoun = Pronoun::other;
      modified = true;
    }
    // Modifiers and the head noun.
    while (!at_end() && !head) {
      if (auto name = name_at(pos_)) {
        np.name = name->second;
        pos_ += name->first;
        head = true;
        break;
      }
      if (auto noun = lexicon_.noun(words_, pos_)) {
        for (std::size_t k = 0; k < noun->length; ++k)
          if (plural_[pos_ + k]) np.plural = true;
        for (std::size_t k = 0; k < noun->length; ++k)
          np.noun += (k ? (hyphen_[pos_ + k - 1] ? "-" : " ") : "") + words_[pos_ + k];
        pos_ += noun->length;
        head = true;
        if (noun->meaning == "assembly") {
          np.assembly_only = true;
        } else if (noun->meaning == "part") {
          np.part_only = true;
        } else if (noun->meaning != "one") {
          np.types = lexicon_.types_of(noun->meaning);
          np.part_only = true;
        }
        break;
      }
      if (auto colour = lexicon_.colour(words_, pos_)) {
        np.colour = colour->meaning;
        pos_ += colour->length;
        modified = true;
        continue;
      }
      if (auto n = lexicon_.number(peek()); n && is(1, {"hole", "holes"})) {
        np.holes = *n;
        pos_ += 2;
        modified = true;
        continue;
      }
      if (auto size = size_word(peek())) {
        np.size = *size;
        ++pos_;
        modified = true;
        continue;
      }
      if (int n = ordinal_word(peek())) {
        np.ordinal = n;
        ++pos_;
        modified = true;
        continue;
      }
      if (accept({"round", "headed"}) || accept({"round", "head"}) || accept({"round"})) {
        np.head = "round";
        modified = true;
        continue;
      }
      if (accept({"hex", "headed"}) || accept({"hex", "head"}) || accept({"hexagon"}) ||
          accept({"hexagonal"}) || accept({"hex"})) {
        np.head = "hexagon";
        modified = true;
        continue;
      }
      if (accept({"leftmost"}) || (is(0, {"left"}) && !is(1, {"of", "hand"}) && accept({"left"}))) {
        np.extreme = Extreme::leftmost;
        modified = true;
        continue;
      }
      if (accept({"rightmost"}) ||
          (is(0, {"right"}) && !is(1, {"of", "hand"}) && accept({"right"}))) {
        np.extreme = Extreme::rightmost;
        modified = true;
        continue;
      }
      if ((is(1, {"to"}) && is(2, {"me"}) && (accept({"nearest"}) || accept({"closest"}))) ||
          (!is(1, {"to"}) && (accept({"nearest"}) || accept({"closest"}) || accept({"front"})))) {
        np.extreme = Extreme::nearest;
        accept({"to", "me"});
        modified = true;
        continue;
      }
      if (accept({"middle"}) || accept({"center"}) || accept({"centre"})) {
        np.extreme = Extreme::middle;
        modified = true;
        continue;
      }
      if (accept({"farthest"}) || accept({"furthest"}) || accept({"back"})) {
        np.extreme = Extreme::farthest;
        modified = true;
        continue;
      }
      break;
    }
    if (!head && !modified) {
      pos_ = start;
      return std::nullopt;
    }
    // Post-modifiers.
    while (!at_end()) {
      const std::size_t before = pos_;
      // "the second bolt from the left" (counting from the left when no side is said).
      if (np.ordinal > 0 &&
          (accept({"from", "the"}) || accept({"counting", "from", "the"}) || accept({"from"}))) {
        const Extreme side = accept({"left"})    ? Extreme::leftmost
                             : accept({"right"}) ? Extreme::rightmost
                             : accept({"front"}) ? Extreme::nearest
                             : accept({"back"})  ? Extreme::farthest
                                                 : Extreme::none;
        if (side != Extreme::none) {
          np.extreme = side;
          continue;
        }
        pos_ = before;
      }
      if (accept({"with"})) {
        if (auto n = lexicon_.number(peek()); n && is(1, {"hole", "holes"})) {
          np.holes = *n;
          pos_ += 2;
          continue;
        }
        accept({"a"}) || accept({"the"});
        if (accept({"round", "head"})) {
          np.head = "round";
          continue;
        }
        if (accept({"hex", "head"}) || accept({"hexagon", "head"}) ||
            accept({"hexagonal", "head"})) {
          np.head = "hexagon";
          continue;
        }
        pos_ = before;
        break;
      }
      if (is(0, {"in", "from"})) {
        ++pos_;
        if (auto h = accept_hand_phrase()) {
          np.hand = h;
          continue;
        }
        if (accept({"my", "hands"}) || accept({"my", "hand"}) || accept({"your", "hands"}) ||
            accept({"your", "hand"}) || accept({"the", "hands"}) || accept({"hand"})) {
          np.held = true;
          continue;
        }
        if (accept({"front"}) && !is(0, {"of"})) {
          np.extreme = Extreme::nearest;
          continue;
        }
        pos_ = before;
      }
      if (is(0, {"on", "from", "at"}) &&
          (is(1, {"table"}) || (is(1, {"the"}) && is(2, {"table"})))) {
        pos_ += is(1, {"the"}) ? 3 : 2;
        np.on_table = true;
        continue;
      }
      if (accept({"nearest", "to", "me"}) || accept({"closest", "to", "me"}) ||
          accept({"nearest", "to", "you"})) {
        np.extreme = Extreme::nearest;
        continue;
      }
      // "the cube closest to the yellow bolt", "the bar farthest from the ring".
      if (accept({"nearest", "to"}) || accept({"closest", "to"}) || accept({"nearest"}) ||
          accept({"closest"}) || accept({"farthest", "away", "from"}) ||
          accept({"furthest", "away", "from"}) || accept({"farthest", "from"}) ||
          accept({"furthest", "from"})) {
        const bool far = words_[before] == "farthest" || words_[before] == "furthest";
        if (auto landmark = noun_phrase(depth + 1)) {
          np.relation = far ? Relation::farthest_from : Relation::nearest_to;
          np.landmark = std::make_shared<NounPhrase>(std::move(*landmark));
          continue;
        }
        pos_ = before;
        break;
      }
      // "the bolt between the ring and the yellow cube".
      if (accept({"between"})) {
        auto first = noun_phrase(depth + 1);
        if (first && accept({"and"})) {
          if (auto second = noun_phrase(depth + 1)) {
            np.relation = Relation::between;
            np.landmark = std::make_shared<NounPhrase>(std::move(*first));
            np.landmark2 = std::make_shared<NounPhrase>(std::move(*second));
            continue;
          }
        }
        pos_ = before;
        break;
      }
      if (accept({"that", "i", "am", "holding"}) || accept({"i", "am", "holding"}) ||
          accept({"i", "hold"}) || accept({"i", "have"}) || accept({"that", "i", "hold"}) ||
          accept({"you", "are", "holding"})) {
        np.held = true;
        continue;
      }
      // Relations: "left of X", "to the left of X", "on the right side of X", "in front of X".
      {
        const std::size_t r = pos_;
        accept({"to"}) || accept({"on"}) || accept({"at"});
        accept({"the"});
        Relation relation = Relation::none;
        Extreme extreme = Extreme::none;
        if (accept({"left"})) {
          relation = Relation::left_of;
          extreme = Extreme::leftmost;
        } else if (accept({"right"})) {
          relation = Relation::right_of;
          extreme = Extreme::rightmost;
        } else if (pos_ == r && accept({"in", "front"})) {
          relation = Relation::in_front_of;
          extreme = Extreme::nearest;
        } else if (accept({"back"}) && pos_ - r >= 2) {
          extreme = Extreme::farthest;
        }
        if (relation != Relation::none || extreme != Extreme::none) {
          accept({"side"}) || accept({"hand", "side"});
          if (relation != Relation::none && accept({"of"})) {
            if (auto landmark = noun_phrase(depth + 1)) {
              np.relation = relation;
              np.landmark = std::make_shared<NounPhrase>(std::move(*landmark));
              continue;
            }
          } else if (pos_ - r >= 2 || relation == Relation::in_front_of) {
            np.extreme = extreme;  // "on the left", "in front"
            continue;
          }
        }
        pos_ = r;
      }
      if (accept({"behind"}) || accept({"next", "to"}) || accept({"near"}) || accept({"beside"}) ||
          accept({"close", "to"}) || accept({"by"})) {
        const bool behind = words_[before] == "behind";
        if (auto landmark = noun_phrase(depth + 1)) {
          np.relation = behind ? Relation::behind : Relation::next_to;
          np.landmark = std::make_shared<NounPhrase>(std::move(*landmark));
          continue;
        }
        pos_ = before;
      }
      break;
    }
    return finish(np);
  }

  // --- utterances ---
  void strip_politeness() {
    bool again = true;
    while (again) {
      again = accept({"please"}) || accept({"ok"}) || accept({"okay"}) || accept({"now"}) ||
              accept({"then"}) || accept({"so"}) || accept({"and"}) || accept({"next"}) ||
              accept({"could", "you"}) || accept({"can", "you"}) || accept({"would", "you"}) ||
              accept({"will", "you"}) || accept({"you", "should"}) || accept({"i", "want", "to"}) ||
              accept({"i", "would", "like", "to"}) || accept({"i", "will"}) ||
              accept({"let", "me"}) || accept({"can", "i"}) || accept({"may", "i"}) ||
              accept({"should", "i"}) || accept({"tell", "me"}) || accept({"do", "you", "know"}) ||
              accept({"i", "am", "going", "to"});
    }
  }

  Utterance fail(std::size_t from) const {
    Utterance u;
    u.intent = Intent::not_understood;
    u.word = text_of(from, words_.size());
    return u;
  }

  Utterance finish_or_fail(Utterance u) {
    skip_trailing_fillers();
    if (!at_end()) return fail(pos_);
    return u;
  }

  Utterance classify() {
    Utterance u;
    if (words_.empty()) {
      u.intent = Intent::empty;
      return u;
    }
    strip_politeness();
    if (at_end()) {
      u.intent = Intent::empty;
      return u;
    }
    const std::size_t start = pos_;
    if (accept({"hello"}) || accept({"hi"}) || accept({"hey"}) || accept({"good", "morning"})) {
      u.intent = Intent::greeting;
      pos_ = words_.size();
      return u;
    }
    if (accept({"thanks"}) || accept({"thank", "you"})) {
      u.intent = Intent::thanks;
      pos_ = words_.size();
      return u;
    }
    if (accept({"help"}) || accept({"how", "does", "this", "work"}) ||
        accept({"how", "do", "i", "use", "this"}) || accept({"how", "do", "i", "use", "you"})) {
      accept({"me"});
      u.intent = Intent::help;
      return finish_or_fail(u);
    }
    if (accept({"when", "did", "i"}) || accept({"when", "have", "i"}) ||
        accept({"when", "did", "we"})) {
      u.intent = Intent::ask_when;
      if (!past_action(u)) return fail(start);
      return finish_or_fail(u);
    }
    if (accept({"why", "is"}) || accept({"why", "are"}) || accept({"why", "am", "i", "holding"}) ||
        accept({"why", "do", "i", "have"}) || accept({"why", "do", "i", "hold"})) {
      u.intent = Intent::ask_why;
      accept({"there"});
      u.object = noun_phrase();
      if (!u.object) return fail(start);
      return finish_or_fail(u);
    }
    if (accept({"how", "did", "i"}) || accept({"how", "did", "we"}) ||
        accept({"how", "have", "i"}) || accept({"how", "was"}) || accept({"how", "were"})) {
      u.intent = Intent::ask_how_built;
      accept({"build"}) || accept({"make"}) || accept({"construct"}) || accept({"assemble"});
      const std::size_t object_start = pos_;
      if (auto np = noun_phrase()) {
        accept({"built"}) || accept({"made"}) || accept({"constructed"}) || accept({"assembled"});
        skip_trailing_fillers();
        if (at_end()) {
          u.object = np;
          u.name = np->name;
          return u;
        }
      }
      pos_ = object_start;
      u.name = rest_as_name();
      if (u.name.empty()) return fail(start);
      return u;
    }
    if (is(0, {"what", "which"})) return what_question();
    if (accept({"next"}) || accept({"next", "step"}) || accept({"and", "now"})) {
      u.intent = Intent::ask_next;
      return finish_or_fail(u);
    }
    if (accept({"how", "many"})) {
      u.intent = Intent::ask_count;
      u.object = noun_phrase();
      if (!u.object) return fail(start);
      u.object->plural = true;
      while (accept({"are", "there"}) || accept({"is", "there"}) || accept({"there", "are"}) ||
             accept({"do", "i", "have"}) || accept({"do", "you", "see"}) || accept({"are"}) ||
             accept({"lying"}) || accept({"left"})) {
      }
      if (accept({"have", "i", "used"}) || accept({"did", "i", "use"}) ||
          accept({"have", "we", "used"}) || accept({"did", "we", "use"})) {
        u.intent = Intent::ask_used;
        accept({"so", "far"}) || accept({"until", "now"}) || accept({"in", "total"}) ||
            accept({"altogether"});
        return finish_or_fail(u);
      }
      if (accept({"on", "the", "table"}) || accept({"on", "table"})) u.object->on_table = true;
      if (accept({"in", "my", "hands"}) || accept({"in", "my", "hand"})) u.object->held = true;
      return finish_or_fail(u);
    }
    if (accept({"how", "do", "i", "build"}) || accept({"how", "to", "build"}) ||
        accept({"teach", "me", "how", "to", "build"}) || accept({"teach", "me", "to", "build"}) ||
        accept({"show", "me", "how", "to", "build"}) || accept({"let", "us", "build"}) ||
        accept({"let", "us", "make"}) || accept({"lets", "build"}) || accept({"build"}) ||
        accept({"guide", "me", "through"}) || accept({"we", "build"}) ||
        accept({"let", "us", "construct"})) {
      accept({"building"});
      u.intent = Intent::build;
      u.name = rest_as_name();
      if (u.name.empty()) return fail(start);
      return u;
    }
    if (accept({"where", "is"}) || accept({"where", "are"})) {
      u.intent = Intent::ask_where;
      u.object = noun_phrase();
      if (!u.object) return fail(start);
      return finish_or_fail(u);
    }
    if (accept({"is", "my"}) || accept({"is", "the"})) {
      if (auto h = accept_hand_word(); h && accept({"hand"})) {
        accept({"empty"}) || accept({"full"});
        u.intent = Intent::ask_hand;
        u.hand = h;
        return finish_or_fail(u);
      }
      pos_ = start;
    }
    if (accept({"is"}) || accept({"are"})) return is_question(start);
    if (accept({"does"}) || accept({"do"})) {
      if (auto np = noun_phrase()) {
        if (accept({"match"}) || accept({"look", "like"}) || accept({"correspond", "to"}) ||
            accept({"equal"})) {
          accept({"with"});
          u.intent = Intent::ask_match;
          u.object = np;
          u.name = rest_as_name();
          if (u.name.empty()) return fail(start);
          return u;
        }
      }
      pos_ = start;
    }
    if (is(0, {"am"}) && is(1, {"i"}) && is(2, {"holding"})) {
      pos_ += 3;
      accept({"anything"}) || accept({"something"});
      u.intent = Intent::ask_hand;
      if (accept({"in"})) u.hand = accept_hand_phrase();
      return finish_or_fail(u);
    }
    if (auto naming = naming_statement(start)) return *naming;
    pos_ = start;
    if (auto instruction = instruction_statement()) return *instruction;
    pos_ = start;
    // A bare noun phrase: the answer to a question, or a reference on its own.
    if (auto np = noun_phrase()) {
      u.intent = Intent::fragment;
      u.object = np;
      return finish_or_fail(u);
    }
    // "in my left hand", "on the left": a post-modifier alone.
    {
      NounPhrase np;
      if (accept({"in"}) || accept({"from"})) {
        if (auto h = accept_hand_phrase()) {
          np.hand = h;
          np.text = text_of(start, pos_);
          u.intent = Intent::fragment;
          u.object = np;
          return finish_or_fail(u);
        }
      }
      pos_ = start;
      if (accept({"on", "the", "left"}) || accept({"on", "the", "right"}) ||
          accept({"at", "the", "back"}) || accept({"in", "front"})) {
        const auto& w = words_[pos_ - 1];
        np.extreme = w == "left"    ? Extreme::leftmost
                     : w == "right" ? Extreme::rightmost
                     : w == "back"  ? Extreme::farthest
                                    : Extreme::nearest;
        np.text = text_of(start, pos_);
        u.intent = Intent::fragment;
        u.object = np;
        return finish_or_fail(u);
      }
    }
    return fail(start);
  }

  Utterance what_question() {
    const std::size_t start = pos_;
    Utterance u;
    ++pos_;  // what / which
    if (accept({"can", "you", "do"}) || accept({"do", "you", "understand"}) ||
        accept({"can", "i", "say"}) || accept({"can", "i", "do"}) ||
        accept({"are", "you", "able", "to", "do"})) {
      u.intent = Intent::help;
      return finish_or_fail(u);
    }
    if (accept({"can", "i", "build"}) || accept({"could", "i", "build"}) ||
        accept({"can", "we", "build"}) || accept({"can", "i", "make"}) ||
        accept({"can", "be", "built"}) || accept({"assemblies", "can", "i", "build"}) ||
        accept({"assembly", "can", "i", "build"})) {
      accept({"now"}) || accept({"here"}) || accept({"with", "these", "parts"}) ||
          accept({"from", "these", "parts"}) || accept({"with", "what", "is", "here"});
      u.intent = Intent::ask_buildable;
      return finish_or_fail(u);
    }
    if (accept({"did", "i", "do", "last"}) || accept({"did", "i", "just", "do"}) ||
        accept({"did", "i", "do", "just", "now"}) || accept({"was", "my", "last", "action"}) ||
        accept({"was", "the", "last", "thing", "i", "did"}) ||
        accept({"was", "the", "last", "action"}) || accept({"did", "i", "do", "before"}) ||
        accept({"did", "we", "do", "last"})) {
      u.intent = Intent::ask_last;
      return finish_or_fail(u);
    }
    if (accept({"have", "i", "done"}) || accept({"did", "i", "do"}) ||
        accept({"have", "we", "done"})) {
      accept({"so", "far"}) || accept({"until", "now"}) || accept({"today"});
      u.intent = Intent::ask_done;
      return finish_or_fail(u);
    }
    {
      // "what was in my left hand before I screwed?"
      const std::size_t q = pos_;
      bool asked = false;
      if (accept({"was", "in"}) || accept({"did", "i", "have", "in"}) ||
          accept({"did", "i", "hold", "in"}) || accept({"were", "in"})) {
        asked = true;
        if (auto h = accept_hand_phrase())
          u.hand = h;
        else if (!(accept({"my", "hands"}) || accept({"the", "hands"}) ||
                   accept({"your", "hands"})))
          asked = false;
      } else if (accept({"was", "i", "holding"}) || accept({"did", "i", "hold"}) ||
                 accept({"did", "i", "have"})) {
        asked = true;
        if (accept({"in"})) {
          if (auto h = accept_hand_phrase())
            u.hand = h;
          else if (!(accept({"my", "hands"}) || accept({"the", "hands"})))
            asked = false;
        }
      }
      if (asked && accept({"before"})) {
        accept({"i"}) || accept({"we"});
        u.intent = Intent::ask_held_before;
        if (!past_action(u, true)) return fail(start);
        return finish_or_fail(u);
      }
      pos_ = q;
      u.hand.reset();
    }
    // "what next", "what now", "what do I do next", "what is the next step"
    if (contains("next") || accept({"now"}) || accept({"do", "i", "do"}) ||
        accept({"should", "i", "do"}) || accept({"shall", "i", "do"}) ||
        accept({"is", "the", "next", "step"})) {
      u.intent = Intent::ask_next;
      pos_ = words_.size();
      return u;
    }
    // "what is X made of", "what does X consist of"
    if (accept({"is"}) || accept({"are"}) || accept({"does"})) {
      const std::size_t np_start = pos_;
      if (auto np = noun_phrase()) {
        if (accept({"made", "of"}) || accept({"made", "from"}) || accept({"consist", "of"}) ||
            accept({"consists", "of"}) || accept({"contain"}) || accept({"built", "from"})) {
          u.intent = Intent::ask_made_of;
          u.object = np;
          return finish_or_fail(u);
        }
      }
      pos_ = np_start;
    }
    pos_ = start + 1;
    // "what can I put on X", "what fits on X", "what goes onto X"
    for (std::size_t i = pos_; i + 1 < words_.size(); ++i) {
      static const std::set<std::string> verbs{"put",  "screw",  "fit",   "fits", "go",
                                               "goes", "attach", "slide", "add"};
      static const std::set<std::string> preps{"on", "onto", "into", "to", "in"};
      if (!verbs.count(words_[i])) continue;
      std::size_t j = i + 1;
      while (j < words_.size() && !preps.count(words_[j])) ++j;
      if (j >= words_.size()) break;
      pos_ = j + 1;
      if (auto np = noun_phrase()) {
        u.intent = Intent::ask_fits;
        u.object = np;
        return finish_or_fail(u);
      }
      break;
    }
    pos_ = start + 1;
    if (contains("table") || contains("there") || contains("see")) {
      u.intent = Intent::ask_table;
      pos_ = words_.size();
      return u;
    }
    if (contains("hand") || contains("hands") || contains("holding") || contains("hold") ||
        contains("have")) {
      u.intent = Intent::ask_hand;
      for (std::size_t i = 0; i + 1 < words_.size(); ++i) {
        if (words_[i + 1] != "hand") continue;
        if (words_[i] == "left") u.hand = Hand::left;
        if (words_[i] == "right") u.hand = Hand::right;
      }
      pos_ = words_.size();
      return u;
    }
    // "what is this", "what is the red thing": describe it.
    if (accept({"is"}) || accept({"are"})) {
      if (auto np = noun_phrase()) {
        u.intent = Intent::ask_made_of;
        u.object = np;
        return finish_or_fail(u);
      }
    }
    return fail(start);
  }

  Utterance is_question(std::size_t start) {
    Utterance u;
    auto np = noun_phrase();
    if (!np) return fail(start);
    if (accept({"complete"}) || accept({"finished"}) || accept({"done"}) || accept({"ready"}) ||
        accept({"tightened"}) || accept({"a", "complete", "assembly"}) ||
        accept({"an", "assembly"}) || accept({"complete", "yet"}) || accept({"finished", "yet"})) {
      u.intent = Intent::ask_complete;
      u.object = np;
      return finish_or_fail(u);
    }
    accept({"the", "same", "as"}) || accept({"like"});
    if (auto name = (accept({"the"}), name_at(pos_))) {
      pos_ += name->first;
      u.intent = Intent::ask_match;
      u.object = np;
      u.name = name->second;
      return finish_or_fail(u);
    }
    if (accept({"on", "the", "table"}) || accept({"on", "table"}) || accept({"there"})) {
      u.intent = Intent::ask_where;
      u.object = np;
      return finish_or_fail(u);
    }
    return fail(start);
  }

  // The action of a question about the past: a verb (any tense), its object and target
  // ("take the red bolt", "put the ring on the bolt", "screwed"); the object is optional
  // when `object_optional`.
  bool past_action(Utterance& u, bool object_optional = false) {
    auto verb = lexicon_.verb(words_, pos_);
    if (!verb) return false;
    const bool pick = words_[pos_] == "pick" || words_[pos_] == "picked";
    pos_ += verb->length;
    u.verb = verb->meaning;
    if (pick) accept({"up"});
    if (at_end()) return object_optional;
    if (auto object = noun_phrase()) {
      u.object = object;
      if (pick) accept({"up"});
      accept({"down"}) || accept({"back"});
      if (accept({"on"}) || accept({"onto"}) || accept({"into"}) || accept({"to"}) ||
          accept({"with"})) {
        if (accept({"the", "table"}) || accept({"table"})) return true;
        u.target = noun_phrase();
        if (!u.target) return false;
      }
      return true;
    }
    return object_optional;
  }

  std::optional<Utterance> naming_statement(std::size_t start) {
    Utterance u;
    u.intent = Intent::name;
    // "call X the wing", "name X wing", "let us call X …"
    accept({"let", "us"}) || accept({"lets"}) || accept({"we"});
    if (accept({"call"}) || accept({"name"})) {
      auto np = noun_phrase();
      if (!np) return std::nullopt;
      accept({"as"});
      u.object = np;
      u.name = rest_as_name();
      if (u.name.empty()) return std::nullopt;
      return u;
    }
    pos_ = start;
    // "this is the airplane", "the assembly in my right hand is called the wing"
    auto np = noun_phrase();
    if (!np) return std::nullopt;
    const bool called = accept({"is", "called"}) || accept({"is", "named"}) ||
                        accept({"shall", "be", "called"}) || accept({"will", "be", "called"}) ||
                        accept({"should", "be", "called"}) || accept({"is", "the", "name", "of"});
    if (!called) {
      if (np->pronoun != Pronoun::this_one && np->pronoun != Pronoun::it) return std::nullopt;
      if (!accept({"is"})) return std::nullopt;
      // "this is complete?" is no naming; neither is "it is the red bolt".
      if (is(0, {"complete", "finished", "done", "ready", "not", "on", "in"})) return std::nullopt;
      const std::size_t rest = pos_;
      accept({"the"}) || accept({"a"}) || accept({"an"});
      if (lexicon_.noun(words_, pos_) && !name_at(pos_)) {
        pos_ = rest;
        return std::nullopt;
      }
      pos_ = rest;
    }
    u.object = np;
    u.name = rest_as_name();
    if (u.name.empty()) return std::nullopt;
    return u;
  }

  std::optional<Utterance> instruction_statement() {
    auto verb = lexicon_.verb(words_, pos_);
    if (!verb) return std::nullopt;
    const std::string first = words_[pos_];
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
    else
      u.intent = Intent::connect;
    // "put the bolt in my left hand on the table": the place is not part of the object.
    const std::size_t object_start = pos_;
    if (u.intent == Intent::put || u.intent == Intent::place) {
      for (std::size_t n : {4, 3, 2}) {
        if (words_.size() < pos_ + n + 1) continue;
        const std::size_t at = words_.size() - n;
        std::vector<std::string> tail(words_.begin() + static_cast<std::ptrdiff_t>(at),
                                      words_.end());
        static const std::vector<std::vector<std::string>> places{{"on", "the", "table"},
                                                                  {"onto", "the", "table"},
                                                                  {"on", "table"},
                                                                  {"back", "on", "the", "table"},
                                                                  {"down", "on", "the", "table"},
                                                                  {"back", "onto", "the", "table"}};
        if (std::find(places.begin(), places.end(), tail) == places.end()) continue;
        limit_ = at;
        auto object = noun_phrase();
        limit_ = std::string::npos;
        if (object && pos_ == at) {
          u.intent = Intent::place;
          u.object = object;
          pos_ = words_.size();
          return u;
        }
        pos_ = object_start;  // the object does not end there: parse as usual below
        break;
      }
    }
    auto object = noun_phrase();
    if (!object) return std::nullopt;
    u.object = object;
    auto hand_clause = [&] {
      const std::size_t before = pos_;
      if (accept({"with"}) || accept({"in"}) || accept({"using"}) || accept({"into"})) {
        if (auto h = accept_hand_phrase()) {
          u.hand = h;
          return true;
        }
      }
      pos_ = before;
      return false;
    };
    switch (u.intent) {
      case Intent::take:
        if (first == "pick") accept({"up"});
        hand_clause();
        // "take the bolt in my left hand": the hand that should take it.
        if (!u.hand && u.object->hand && u.object->has_attributes() &&
            (!u.object->types.empty() || !u.object->colour.empty())) {
          u.hand = u.object->hand;
          u.object->hand.reset();
        }
        break;
      case Intent::put:
      case Intent::screw:
      case Intent::connect:
      case Intent::place:
        if (u.intent == Intent::put && (accept({"down"}) || accept({"back"}) || accept({"away"}))) {
          u.intent = Intent::place;
        }
        if (accept({"on", "the", "table"}) || accept({"onto", "the", "table"}) ||
            accept({"on", "table"}) || accept({"back", "on", "the", "table"}) ||
            accept({"down", "on", "the", "table"})) {
          if (u.intent == Intent::put || u.intent == Intent::place) {
            u.intent = Intent::place;
            break;
          }
          return std::nullopt;
        }
        if (u.intent == Intent::place) break;
        if (u.intent == Intent::screw && accept({"in"})) break;
        if (accept({"on"}) || accept({"onto"}) || accept({"to"}) || accept({"over"}) ||
            accept({"through"}) || accept({"and"}) || accept({"with"}) || accept({"upon"}) ||
            (accept({"into"}) && (u.into = true))) {
          u.target = noun_phrase();
          if (!u.target) return std::nullopt;
        }
        break;
      default:
        break;
    }
    skip_trailing_fillers();
    hand_clause();
    skip_trailing_fillers();
    if (!at_end()) return std::nullopt;
    return u;
  }

  const Lexicon& lexicon_;
  std::vector<std::string> words_, originals_;
  std::vector<bool> plural_, hyphen_;
  std::size_t limit_ = std::string::npos;  // tokens from here on are not looked at
  std::vector<std::pair<std::vector<std::string>, std::string>> names_;
  std::vector<bool> in_name_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> out;
  for (auto& t : split(text)) out.push_back(t.word[0] == '"' ? "\"" + t.original : t.word);
  return out;
}

Utterance parse_utterance(std::string_view text, const Lexicon& lexicon, const KnownNames& names) {
  return Parser(text, lexicon, names).parse();
}

}  // namespace werkbank::dialog
