#pragma once
// A quoted span in an utterance ("call it "the red plane""): one token for both tokenisers,
// the English parser's (utterance_parser.cpp) and the German front end's (german.cpp).

#include <string>
#include <string_view>

namespace werkbank::dialog {

// The text inside the quote that opens at text[open]: control characters dropped, spaces at
// either end trimmed, an unclosed quote running to the end. `close` becomes the index of the
// closing quote, or npos when there is none.
inline std::string quoted_span(std::string_view text, std::size_t open, std::size_t& close) {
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

}  // namespace werkbank::dialog
