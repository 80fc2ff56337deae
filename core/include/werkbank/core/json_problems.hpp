#pragma once
// What is wrong with a file that should hold one JSON document, in words for the person who
// gave it, instead of the JSON library's own "[json.exception.parse_error.101] …":
//
//   json_problem("", msg)              -> "the file is empty (it must hold a JSON object)"
//   json_problem("\x7f" "ELF\x02…", m) -> "not a text file (byte 1 is \x7f; it must hold a
//                                         JSON object)"
//   json_problem("{\"a\":}", "[json.exception.parse_error.101] parse error at line 1,
//                column 6: syntax error …")
//                                      -> "not valid JSON: line 1, column 6: syntax error …"
//
// The parsers that read a whole file (a scene, a catalogue, a lexicon, a model, an options
// file) say `FILE: ` and then this.

#include <cstddef>
#include <string>
#include <string_view>

#include "werkbank/core/text.hpp"

namespace werkbank::core {

// `library_message` without the "[json.exception.NAME.NNN] " tag and "parse error at ".
inline std::string json_library_words(std::string_view library_message) {
  std::string_view m = library_message;
  if (m.rfind("[json.exception.", 0) == 0) {
    const auto close = m.find("] ");
    if (close != std::string_view::npos) m.remove_prefix(close + 2);
  }
  for (std::string_view prefix : {"parse error at ", "parse error: "})
    if (m.rfind(prefix, 0) == 0) m.remove_prefix(prefix.size());
  return std::string(m);
}

// Why `text` is no JSON document, `what` naming what it must hold ("a JSON object").
inline std::string json_problem(std::string_view text, std::string_view library_message,
                                std::string_view what = "a JSON object") {
  std::size_t first = 0;
  while (first < text.size() &&
         (text[first] == ' ' || text[first] == '\n' || text[first] == '\r' || text[first] == '\t'))
    ++first;
  if (first == text.size())
    return std::string(text.empty() ? "the file is empty" : "the file holds only blanks") +
           " (it must hold " + std::string(what) + ")";
  // A NUL or another control byte in the first 512 bytes: a binary file, not text.
  for (std::size_t i = 0; i < text.size() && i < 512; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7f)
      return "not a text file (byte " + std::to_string(i + 1) + " is " +
             printable(text.substr(i, 1)) + "; it must hold " + std::string(what) + ")";
  }
  return "not valid JSON: " + printable(json_library_words(library_message), 160);
}

}  // namespace werkbank::core
