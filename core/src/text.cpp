// Quoting input for messages and the edit distance of words (text.hpp).
#include "werkbank/core/text.hpp"

#include <algorithm>
#include <vector>

namespace werkbank::core {

namespace {

// The length of the valid UTF-8 sequence of two to four bytes at `text[i]`, or 0.
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  if (lead >= 0xc2 && lead <= 0xdf)
    length = 2;
  else if (lead >= 0xe0 && lead <= 0xef)
    length = 3;
  else if (lead >= 0xf0 && lead <= 0xf4)
    length = 4;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
  // Overlong three-byte forms, UTF-16 surrogates and code points above U+10FFFF.
  if (lead == 0xe0 && byte(i + 1) < 0xa0) return 0;
  if (lead == 0xed && byte(i + 1) >= 0xa0) return 0;
  if (lead == 0xf0 && byte(i + 1) < 0x90) return 0;
  if (lead == 0xf4 && byte(i + 1) >= 0x90) return 0;
  return length;
}

void append_hex(std::string& out, unsigned char byte) {
  constexpr char kDigits[] = "0123456789abcdef";
  out += "\\x";
  out += kDigits[byte >> 4];
  out += kDigits[byte & 0xf];
}

// Appends text[0, max_bytes) escaped; returns the number of input bytes taken (a UTF-8
// sequence is never cut).
std::size_t append_escaped(std::string& out, std::string_view text, std::size_t max_bytes,
                           bool keep_layout, bool escape_quotes) {
  std::size_t i = 0;
  while (i < text.size() && i < max_bytes) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8_sequence(text, i);
      if (n == 0) {
        append_hex(out, c);
        ++i;
        continue;
      }
      if (i + n > max_bytes) break;
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    if (keep_layout && (c == '\n' || c == '\t')) {
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      append_hex(out, c);
    } else if (escape_quotes && (c == '"' || c == '\\')) {
      out += '\\';
      out += static_cast<char>(c);
    } else {
      out += static_cast<char>(c);
    }
    ++i;
  }
  return i;
}

}  // namespace

std::string quote(std::string_view input, std::size_t max_bytes) {
  std::string out = "\"";
  const std::size_t taken = append_escaped(out, input, max_bytes, false, true);
  out += '"';
  if (taken < input.size()) out += "… (" + std::to_string(input.size()) + " bytes)";
  return out;
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  if (append_escaped(out, text, max_bytes, true, false) < text.size()) out += "…";
  return out;
}

std::string printable_message(std::string text) {
  const bool plain = std::all_of(text.begin(), text.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return (b >= 0x20 && b < 0x7f) || b == '\n' || b == '\t';
  });
  if (plain) return text;
  std::string out;
  append_escaped(out, text, text.size(), true, false);
  return out;
}

int edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the optimal string alignment table: i - 2, i - 1 and i.
  std::vector<int> before(b.size() + 1), above(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) above[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      row[j] =
          std::min({above[j] + 1, row[j - 1] + 1, above[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, above);
    std::swap(above, row);
  }
  return above[b.size()];
}

}  // namespace werkbank::core
