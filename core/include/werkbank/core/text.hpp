#pragma once
// Small text helpers every module's messages use.

#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>

namespace werkbank::core {

// A number as a stream prints it by default (up to 6 significant digits, no trailing
// zeros): 0.8 -> "0.8", 150 -> "150", 1.0/3 -> "0.333333". For messages and reasons.
inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Echoing input in a message without letting it damage the terminal or flood the screen: a
// person who feeds a binary file to a command must read one short line, not raw bytes.
//
//   quote("pick bar3")           -> "\"pick bar3\""
//   quote("\x01\xff" "abc")      -> "\"\\x01\\xffabc\""
//   quote(std::string(500, 'a')) -> "\"aaa…aaa\"… (500 bytes)" (the first 40 bytes)
//   printable(e.what())          -> a library's message with its raw bytes escaped
//
// Valid UTF-8 (umlauts, "…") passes through; control bytes, DEL and bytes that are not
// valid UTF-8 are written as \xNN.

// `input` in double quotes, `"` and `\` escaped, unprintable bytes as \xNN, and cut after
// `max_bytes` bytes of input with `… (N bytes)` after the closing quote.
std::string quote(std::string_view input, std::size_t max_bytes = 40);

// `text` with unprintable bytes as \xNN (newlines and tabs kept), cut after `max_bytes` bytes
// with "…": for messages that carry input already (a JSON library's "last read: '…'").
std::string printable(std::string_view text, std::size_t max_bytes = 200);

// printable() without a length limit, and without a copy when `text` is printable already:
// what every werkbank::Error does with its message (result.hpp).
std::string printable_message(std::string text);

// Edit distance between two words: insertions, deletions, substitutions and the
// transposition of two neighbouring letters cost 1 ("rigth" -> "right" is 1; optimal string
// alignment, Damerau 1964). The dialog's typo suggestions and the command line's "did you
// mean" both use it.
int edit_distance(std::string_view a, std::string_view b);

}  // namespace werkbank::core
