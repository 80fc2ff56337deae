// Case folding for assembly names: Unicode simple case mapping per code point through
// glibc's C.UTF-8 tables (towupper_l, then towlower_l, so that final sigma and long s fold
// like their capitals), UTF-8 in and out. Invalid UTF-8 bytes pass through unchanged, so
// folding never loses or merges distinct byte strings that are not text.
#include <locale.h>
#include <wctype.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "structure.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {
namespace {

locale_t utf8_locale() {
  static const locale_t locale = newlocale(LC_CTYPE_MASK, "C.UTF-8", static_cast<locale_t>(0));
  return locale;
}

// Decodes one UTF-8 sequence at text[i]; returns its length, 0 when the bytes there are not
// a valid, shortest-form sequence of a scalar value.
std::size_t decode(std::string_view text, std::size_t i, char32_t& out) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) {
    out = b0;
    return 1;
  }
  std::size_t length = 0;
  char32_t value = 0;
  if ((b0 & 0xE0) == 0xC0) {
    length = 2;
    value = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    length = 3;
    value = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    length = 4;
    value = b0 & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    value = (value << 6) | (byte(i + k) & 0x3F);
  }
  static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (value < kSmallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
    return 0;
  out = value;
  return length;
}

void encode(char32_t c, std::string& out) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

char32_t fold(char32_t c) {
  if (c < 0x80) return (c >= 'A' && c <= 'Z') ? c + ('a' - 'A') : c;
  const locale_t locale = utf8_locale();
  if (locale == static_cast<locale_t>(0)) return c;
  const auto upper = static_cast<char32_t>(towupper_l(static_cast<wint_t>(c), locale));
  const auto lower = static_cast<char32_t>(towlower_l(static_cast<wint_t>(upper), locale));
  // A mapping that leaves the code point range of valid scalars would be a table bug.
  return (lower == 0 || lower > 0x10FFFF) ? c : lower;
}

bool is_space(std::string_view text, std::size_t i, std::size_t& length) {
  char32_t c = 0;
  length = decode(text, i, c);
  if (length == 0) return false;
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || c == 0xA0 ||
         c == 0x3000 || (c >= 0x2000 && c <= 0x200A) || c == 0x202F;
}

}  // namespace

namespace detail {
std::string trim_name(std::string_view name) {
  std::size_t begin = 0;
  std::size_t length = 0;
  while (begin < name.size() && is_space(name, begin, length)) begin += length;
  std::size_t end = begin;
  for (std::size_t i = begin; i < name.size();) {
    if (is_space(name, i, length)) {
      i += length;
      continue;
    }
    char32_t c = 0;
    const std::size_t n = decode(name, i, c);
    i += n == 0 ? 1 : n;
    end = i;
  }
  return std::string(name.substr(begin, end - begin));
}
}  // namespace detail

std::string fold_name(std::string_view name) {
  const std::string trimmed = detail::trim_name(name);
  std::string out;
  out.reserve(trimmed.size());
  for (std::size_t i = 0; i < trimmed.size();) {
    char32_t c = 0;
    const std::size_t n = decode(trimmed, i, c);
    if (n == 0) {
      out += trimmed[i];
      ++i;
      continue;
    }
    encode(fold(c), out);
    i += n;
  }
  return out;
}

}  // namespace werkbank::db
