// The dialog's one tokeniser (dialog/tokeniser.hpp), English and German: quotes, hyphens,
// apostrophes and umlauts.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "werkbank/dialog/tokeniser.hpp"
#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {
namespace {

// Each token as word, "|" original when it differs, "\"" when quoted, "-" before a hyphen.
std::string show(std::string_view text, TokenStyle style) {
  std::string out;
  for (const auto& t : utterance_tokens(text, style)) {
    out += out.empty() ? "" : " ";
    out += (t.quoted ? "\"" : "") + t.word;
    if (t.original != t.word) out += "|" + t.original;
    if (t.hyphen) out += "-";
  }
  return out;
}

TEST(Tokeniser, QuotedSpansAreOneTokenAsTyped) {
  EXPECT_EQ(show("call it \"The Red  Plane\"!", TokenStyle::english), "call it \"The Red  Plane");
  EXPECT_EQ(show("nenne es \"Roter Flieger\"", TokenStyle::german), "nenne es \"Roter Flieger");
  // Spaces at the ends trimmed, an empty quote no token, an unclosed one runs to the end.
  EXPECT_EQ(show("name it \"  wing \" now", TokenStyle::english), "name it \"wing now");
  EXPECT_EQ(show("take \"\" it", TokenStyle::english), "take it");
  EXPECT_EQ(show("call it \"big wing", TokenStyle::english), "call it \"big wing");
  EXPECT_EQ(tokenize("Call it \"Big Wing\""),
            (std::vector<std::string>{"call", "it", "\"Big Wing"}));
}

TEST(Tokeniser, HyphensSplitAndAreRemembered) {
  EXPECT_EQ(show("Take the three-hole bar", TokenStyle::english), "take|Take the three- hole bar");
  EXPECT_EQ(show("nimm die 3-Loch-Leiste", TokenStyle::german),
            "nimm die 3- loch|Loch- leiste|Leiste");
  // A hyphen before a space or at the end joins nothing.
  EXPECT_EQ(show("bar- and bolt-", TokenStyle::english), "bar and bolt");
}

TEST(Tokeniser, ApostrophesAreContractionsInEnglishAndDroppedInGerman) {
  EXPECT_EQ(show("What's in my hand? I'm sure", TokenStyle::english),
            "what|What is in my hand i|I am sure");
  EXPECT_EQ(show("don't, can't, won't, let's", TokenStyle::english),
            "do not can not will not let us");
  EXPECT_EQ(show("rock'n'roll o'", TokenStyle::english), "rockn'roll o");
  EXPECT_EQ(show("geht's gut", TokenStyle::german), "gehts gut");
  EXPECT_EQ(show("wie geht's?", TokenStyle::german), "wie gehts");
}

TEST(Tokeniser, UmlautsAreLoweredInGermanOnly) {
  EXPECT_EQ(show("NIMM DEN GRÜNEN WÜRFEL", TokenStyle::german),
            "nimm|NIMM den|DEN grünen|GRÜNEN würfel|WÜRFEL");
  EXPECT_EQ(show("Größe Ärger", TokenStyle::german), "größe|Größe ärger|Ärger");
  EXPECT_EQ(show("ÄRGER", TokenStyle::english), "Ärger|ÄRGER");
}

}  // namespace
}  // namespace werkbank::dialog
