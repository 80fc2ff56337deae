// core::EnumWords: one table prints and parses an enum's words.
#include "werkbank/core/enum_words.hpp"

#include <gtest/gtest.h>

namespace werkbank::core {
namespace {

enum class Colour { red, green, blue };
constexpr EnumWords<Colour, 3> kColours{{{
    {Colour::red, "red"},
    {Colour::green, "green"},
    {Colour::blue, "blue"},
}}};

TEST(EnumWords, PrintsAndParsesFromTheSameTable) {
  static_assert(kColours.word(Colour::green) == "green");
  static_assert(kColours.parse("blue") == Colour::blue);
  EXPECT_EQ(kColours.word(Colour::red), "red");
  EXPECT_EQ(kColours.parse("green"), Colour::green);
  EXPECT_FALSE(kColours.parse("Green").has_value());
  EXPECT_FALSE(kColours.parse("").has_value());
  EXPECT_EQ(kColours.list(), "red, green, blue");
  EXPECT_EQ(kColours.list("|"), "red|green|blue");
}

TEST(EnumWords, AValueMissingFromTheTableIsAQuestionMark) {
  constexpr EnumWords<Colour, 1> partial{{{{Colour::red, "red"}}}};
  EXPECT_EQ(partial.word(Colour::blue), "?");
}

}  // namespace
}  // namespace werkbank::core
