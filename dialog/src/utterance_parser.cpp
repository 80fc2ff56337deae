// The utterance parser (parser.hpp): its tokens, the token helpers and parse().
#include <algorithm>
#include <cctype>
#include <set>

#include "parser.hpp"
#include "werkbank/core/enum_words.hpp"
#include "werkbank/dialog/tokeniser.hpp"
#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {

namespace {
constexpr core::EnumWords<Intent, 37> kIntentWords{{{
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
    {Intent::ask_held_at, "ask_held_at"},
    {Intent::ask_mistakes, "ask_mistakes"},
    {Intent::hand_ellipsis, "hand_ellipsis"},
    {Intent::stop_guide, "stop_guide"},
    {Intent::restart_guide, "restart_guide"},
    {Intent::unscrew, "unscrew"},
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

bool is_quoted(const std::string& token) { return !token.empty() && token.front() == '"'; }

// Plurals: "bolts" -> "bolt", "assemblies" -> "assembly" when only the singular is a known
// word or a word of a known name; "" when the word is no such plural.
std::string singular_of(const std::string& w, const Lexicon& lexicon,
                        const std::set<std::string>& name_words) {
  if (is_quoted(w) || lexicon.knows(w) || name_words.count(w) || w.size() <= 3 || w.back() != 's')
    return "";
  std::string singular = w.substr(0, w.size() - 1);
  if (w.size() > 4 && w.compare(w.size() - 3, 3, "ies") == 0)
    singular = w.substr(0, w.size() - 3) + "y";
  return lexicon.knows(singular) || name_words.count(singular) ? singular : "";
}

}  // namespace

UtteranceParser::UtteranceParser(std::string_view text, const Lexicon& lexicon,
                                 const KnownNames& names)
    : lexicon_(lexicon) {
  std::set<std::string> name_words;
  for (const auto& n : names) {
    auto words = phrase_words(n);
    if (!words.empty()) names_.push_back({words, n});
    name_words.insert(words.begin(), words.end());
  }
  for (auto& t : utterance_tokens(text, TokenStyle::english)) {
    // A quoted span is one token: '"' and its text as typed.
    std::string w = t.quoted ? "\"" + t.word : t.word;
    const std::string singular = singular_of(w, lexicon, name_words);
    words_.push_back(singular.empty() ? w : singular);
    originals_.push_back(t.original);
    hyphen_.push_back(t.hyphen);
    plural_.push_back(!singular.empty());
  }
  std::sort(names_.begin(), names_.end(),
            [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  in_name_.assign(words_.size(), false);
  for (std::size_t i = 0; i < words_.size(); ++i)
    if (auto n = name_at(i)) std::fill_n(in_name_.begin() + i, n->first, true);
}

Utterance UtteranceParser::parse() {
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
    for (auto& c : unknown.word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    unknown.suggestion = lexicon_.closest_word(words_[i]);
    return unknown;
  }
  return u;
}

const std::string& UtteranceParser::peek(std::size_t k) const {
  static const std::string none;
  return pos_ + k < end() ? words_[pos_ + k] : none;
}

namespace {

// Whether `phrase` is words[at, at + phrase.size()) with every word before `end`.
bool phrase_is_at(const std::vector<std::string>& phrase, const std::vector<std::string>& words,
                  std::size_t at, std::size_t end) {
  if (at + phrase.size() > end) return false;
  return std::equal(phrase.begin(), phrase.end(), words.begin() + static_cast<std::ptrdiff_t>(at));
}

}  // namespace

bool UtteranceParser::phrase_at(std::size_t at, std::string_view key) const {
  for (const auto& phrase : lexicon_.phrases(key))
    if (phrase_is_at(phrase, words_, at, end())) return true;
  return false;
}

bool UtteranceParser::accept(std::string_view key) {
  for (const auto& phrase : lexicon_.phrases(key)) {
    if (!phrase_is_at(phrase, words_, pos_, end())) continue;
    pos_ += phrase.size();
    return true;
  }
  return false;
}

bool UtteranceParser::contains(std::string_view key) const {
  for (const auto& phrase : lexicon_.phrases(key))
    if (std::find(words_.begin(), words_.end(), phrase.front()) != words_.end()) return true;
  return false;
}

std::optional<UtteranceParser::NameMatch> UtteranceParser::name_at(std::size_t at) const {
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

std::string UtteranceParser::text_of(std::size_t from, std::size_t to) const {
  std::string out;
  for (std::size_t i = from; i < to && i < originals_.size(); ++i)
    out += (i == from ? "" : hyphen_[i - 1] ? "-" : " ") + originals_[i];
  return out;
}

std::string UtteranceParser::rest_as_name() {
  accept("article");
  std::size_t end = words_.size();
  auto trailing_filler = [&](const std::string& w) {
    for (const auto& phrase : lexicon_.phrases("filler.after_name"))
      if (phrase.size() == 1 && phrase.front() == w) return true;
    return false;
  };
  while (end > pos_ && trailing_filler(words_[end - 1])) --end;
  if (end == pos_ + 1 && is_quoted(words_[pos_])) {
    pos_ = end;
    return originals_[end - 1];
  }
  std::string name = text_of(pos_, end);
  pos_ = words_.size();
  return name;
}

void UtteranceParser::skip_trailing_fillers() {
  while (accept("filler.trailing")) {
  }
}

std::optional<Hand> UtteranceParser::accept_hand_word() {
  if (accept("hand.left")) return Hand::left;
  if (accept("hand.right")) return Hand::right;
  return std::nullopt;
}

std::optional<Hand> UtteranceParser::accept_hand_phrase() {
  const std::size_t start = pos_;
  accept("hand.owner");
  if (auto h = accept_hand_word()) {
    accept("hand.after");
    return h;
  }
  pos_ = start;
  return std::nullopt;
}

Utterance UtteranceParser::fail(std::size_t from) const {
  Utterance u;
  u.intent = Intent::not_understood;
  u.word = text_of(from, words_.size());
  return u;
}

Utterance UtteranceParser::finish_or_fail(Utterance u) {
  skip_trailing_fillers();
  if (!at_end()) return fail(pos_);
  return u;
}

std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> out;
  for (auto& t : utterance_tokens(text, TokenStyle::english))
    out.push_back(t.quoted ? "\"" + t.original : t.word);
  return out;
}

Utterance parse_utterance(std::string_view text, const Lexicon& lexicon, const KnownNames& names) {
  return UtteranceParser(text, lexicon, names).parse();
}

}  // namespace werkbank::dialog
