// What is wrong with a file that should hold a JSON document, in words (json_problems.hpp).
#include "werkbank/core/json_problems.hpp"

#include <gtest/gtest.h>

namespace werkbank::core {
namespace {

const char* kLibrary =
    "[json.exception.parse_error.101] parse error at line 1, column 1: syntax error while "
    "parsing value - unexpected end of input; expected '[', '{', or a literal";

TEST(JsonProblem, EmptyBlankAndBinaryFiles) {
  EXPECT_EQ(json_problem("", kLibrary), "the file is empty (it must hold a JSON object)");
  EXPECT_EQ(json_problem(" \n\t\r\n", kLibrary),
            "the file holds only blanks (it must hold a JSON object)");
  EXPECT_EQ(json_problem(std::string("\x7f"
                                     "ELF\x02\x01",
                                     6),
                         kLibrary, "a scene"),
            "not a text file (byte 1 is \\x7f; it must hold a scene)");
  EXPECT_EQ(json_problem(std::string("{\"a\":\x00}", 6), kLibrary),
            "not a text file (byte 6 is \\x00; it must hold a JSON object)");
}

TEST(JsonProblem, InvalidJsonKeepsWhereAndWhatWithoutTheTag) {
  EXPECT_EQ(json_problem("{\"table\": [}",
                         "[json.exception.parse_error.101] parse error at "
                         "line 1, column 12: syntax error while parsing "
                         "value - unexpected '}'"),
            "not valid JSON: line 1, column 12: syntax error while parsing value - unexpected '}'");
  EXPECT_EQ(
      json_library_words("[json.exception.type_error.302] type must be string, but is number"),
      "type must be string, but is number");
  EXPECT_EQ(json_library_words("no tag at all"), "no tag at all");
}

}  // namespace
}  // namespace werkbank::core
