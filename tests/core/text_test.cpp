// Quoting input for messages: escapes, UTF-8, truncation.
#include "werkbank/core/text.hpp"

#include <gtest/gtest.h>

namespace werkbank::core {
namespace {

TEST(Quote, QuotesEscapesAndKeepsValidUtf8) {
  EXPECT_EQ(quote("pick bar3"), "\"pick bar3\"");
  EXPECT_EQ(quote("say \"hi\"\\"), "\"say \\\"hi\\\"\\\\\"");
  EXPECT_EQ(quote(std::string("a\0b\n\x7f", 5)), "\"a\\x00b\\x0a\\x7f\"");
  EXPECT_EQ(quote("Schraube \xc3\xbc \xe2\x80\xa6"), "\"Schraube \xc3\xbc \xe2\x80\xa6\"");
  // A lone continuation byte, a truncated sequence, an overlong form, a surrogate.
  EXPECT_EQ(quote("\x80 \xe2\x80 \xc0\xaf \xed\xa0\x80"),
            "\"\\x80 \\xe2\\x80 \\xc0\\xaf \\xed\\xa0\\x80\"");
}

TEST(Quote, CutsLongInputAndSaysHowLongItWas) {
  EXPECT_EQ(quote(std::string(500, 'a'), 4), "\"aaaa\"… (500 bytes)");
  // A UTF-8 sequence is never cut in half.
  EXPECT_EQ(quote("ab\xc3\xbc", 3), "\"ab\"… (4 bytes)");
}

TEST(Printable, EscapesRawBytesInALibrarysMessageButKeepsLines) {
  EXPECT_EQ(printable("last read: '\x01\xff'\nnext"), "last read: '\\x01\\xff'\nnext");
  EXPECT_EQ(printable("abcdef", 3), "abc…");
}

}  // namespace
}  // namespace werkbank::core
