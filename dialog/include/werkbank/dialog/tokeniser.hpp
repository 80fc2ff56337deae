#pragma once
// The one tokeniser of the dialog, for English (the parser, utterance.hpp) and German (the
// front end, german.hpp): a word is a run of letters, digits and UTF-8 bytes; a quoted span
// ("call it "the red plane"") is one token as typed; a hyphen between two words splits them
// and is remembered ("three-hole" -> three, hole); everything else separates. The two
// languages differ in case and apostrophes only:
//   english: A-Z lowered; an apostrophe before a letter stays in the word and contractions
//            are expanded ("What's" -> what, is; "don't" -> do, not; "let's" -> let, us).
//   german:  A-Z and Ä Ö Ü lowered; an apostrophe inside a word is dropped ("geht's" ->
//            gehts).
//
//   utterance_tokens("Take the three-hole bar", TokenStyle::english)
//       // {take}, {the}, {three, hyphen}, {hole}, {bar}

#include <string>
#include <string_view>
#include <vector>

namespace werkbank::dialog {

enum class TokenStyle { english, german };

struct UtteranceToken {
  std::string word;      // lower case; a quoted span: its text as typed
  std::string original;  // as typed (a contraction's expansion: the expansion)
  bool quoted = false;   // a quoted span, without its quotes
  bool hyphen = false;   // a hyphen joined it to the next token
};

// The tokens of one utterance. A quoted span drops control characters and the spaces at its
// ends; an empty one is no token; an unclosed quote runs to the end of the line.
std::vector<UtteranceToken> utterance_tokens(std::string_view text, TokenStyle style);

}  // namespace werkbank::dialog
