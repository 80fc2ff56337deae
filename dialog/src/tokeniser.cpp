// The dialog's one tokeniser (tokeniser.hpp), for English and German.
#include "werkbank/dialog/tokeniser.hpp"

#include <algorithm>
#include <cctype>

#include "werkbank/dialog/german.hpp"

namespace werkbank::dialog {

namespace {

// The text inside the quote that opens at text[open]: control characters dropped, spaces at
// either end trimmed, an unclosed quote running to the end. `close` becomes the index of the
// closing quote, or npos when there is none.
std::string quoted_span(std::string_view text, std::size_t open, std::size_t& close) {
  close = text.find('"', open + 1);
  const std::string_view inside = text.substr(
      open + 1, close == std::string_view::npos ? std::string_view::npos : close - open - 1);
  std::string kept;
  for (char c : inside)
    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) kept += c;
  while (!kept.empty() && kept.front() == ' ') kept.erase(kept.begin());
  while (!kept.empty() && kept.back() == ' ') kept.pop_back();
  return kept;
}

std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// What a contraction's suffix stands for in English: "s" -> "is" ("let's": "us"), "m" ->
// "am", "re" -> "are", "ve" -> "have", "ll" -> "will", "d" -> "would"; "" for another.
std::string_view suffix_expansion(std::string_view stem, std::string_view rest) {
  if (rest == "s") return stem == "let" ? "us" : "is";
  if (rest == "m") return "am";
  if (rest == "re") return "are";
  if (rest == "ve") return "have";
  if (rest == "ll") return "will";
  if (rest == "d") return "would";
  return "";
}

// An English word, its contraction expanded ("what's" -> what, is; "can't" -> can, not;
// "won't" -> will, not); an apostrophe it does not understand is dropped.
void push_english_word(const std::string& word, const std::string& original,
                       std::vector<UtteranceToken>& tokens) {
  const auto apostrophe = word.find('\'');
  if (apostrophe == std::string::npos) {
    tokens.push_back({word, original});
    return;
  }
  std::string stem = word.substr(0, apostrophe);
  const std::string rest = word.substr(apostrophe + 1);
  std::string orig_stem = original.substr(0, std::min(apostrophe, original.size()));
  std::string expansion(suffix_expansion(stem, rest));
  if (expansion.empty() && rest == "t" && stem.size() > 1 && stem.back() == 'n') {
    stem.pop_back();
    if (stem == "ca") stem = "can";
    if (stem == "wo") stem = "will";
    orig_stem = stem;
    expansion = "not";
  } else if (expansion.empty()) {
    stem += rest;
    orig_stem = stem;
  }
  if (!stem.empty()) tokens.push_back({stem, orig_stem});
  if (!expansion.empty()) tokens.push_back({expansion, expansion});
}

bool is_word_byte(unsigned char u) { return std::isalnum(u) || u >= 0x80; }

// Whether the apostrophe at text[i] belongs to the word before it.
bool apostrophe_in_word(std::string_view text, std::size_t i, const std::string& word,
                        TokenStyle style) {
  if (text[i] != '\'' || word.empty()) return false;
  if (style == TokenStyle::german) return true;
  return i + 1 < text.size() && std::isalpha(static_cast<unsigned char>(text[i + 1]));
}

}  // namespace

std::vector<UtteranceToken> utterance_tokens(std::string_view text, TokenStyle style) {
  std::vector<UtteranceToken> tokens;
  std::string original;
  auto flush = [&] {
    if (original.empty()) return;
    if (style == TokenStyle::english)
      push_english_word(ascii_lower(original), original, tokens);
    else
      tokens.push_back({german_lower(original), original});
    original.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == '"') {
      flush();
      std::size_t end = 0;
      std::string kept = quoted_span(text, i, end);
      if (!kept.empty()) tokens.push_back({kept, kept, true});
      if (end == std::string_view::npos) break;
      i = end;
    } else if (is_word_byte(u)) {
      original += static_cast<char>(u);
    } else if (apostrophe_in_word(text, i, original, style)) {
      if (style == TokenStyle::english) original += '\'';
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

}  // namespace werkbank::dialog
