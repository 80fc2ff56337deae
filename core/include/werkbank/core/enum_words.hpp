#pragma once
// The words of an enum's values in one table, so that printing and parsing cannot drift
// apart and no module writes the same switch again:
//
//   enum class StepKind { pick, put, screw };
//   constexpr core::EnumWords<StepKind, 3> kStepWords{{{
//       {StepKind::pick, "pick"}, {StepKind::put, "put"}, {StepKind::screw, "screw"}}}};
//   kStepWords.word(StepKind::put);     // "put"
//   kStepWords.parse("screw");          // StepKind::screw; nullopt for an unknown word
//   kStepWords.list();                  // "pick, put, screw" (for "steps: …" in messages)

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace werkbank::core {

template <typename Enum, std::size_t N>
struct EnumWords {
  std::array<std::pair<Enum, std::string_view>, N> words;

  // The value's word; "?" for a value the table does not list (a bug in the table).
  constexpr std::string_view word(Enum value) const {
    for (const auto& [e, w] : words)
      if (e == value) return w;
    return "?";
  }
  constexpr std::optional<Enum> parse(std::string_view text) const {
    for (const auto& [e, w] : words)
      if (w == text) return e;
    return std::nullopt;
  }
  // Every word in table order, joined by `separator`.
  std::string list(std::string_view separator = ", ") const {
    std::string out;
    for (const auto& [e, w] : words) {
      if (!out.empty()) out += separator;
      out += w;
    }
    return out;
  }
};

}  // namespace werkbank::core
