// core's JSON Lines reader: line numbers, blank lines, CRLF, problems named file:line.
#include "werkbank/core/json_lines.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "werkbank/core/data_files.hpp"

namespace werkbank::core {
namespace {

Result<int> parse_number(std::string_view line) {
  if (line.empty() || line.find_first_not_of("0123456789") != std::string_view::npos)
    return Result<int>::failure("not a number: \"" + std::string(line) + "\"");
  return std::stoi(std::string(line));
}

TEST(JsonLinesReader, CountsEveryLineSkipsBlankOnesAndStripsCarriageReturns) {
  std::istringstream in("1\n\n  \n2\r\nthree\n4");
  JsonLinesReader reader(in, "numbers.jsonl");
  std::string line;
  std::vector<std::pair<int, std::string>> seen;
  while (reader.next(line)) seen.emplace_back(reader.line_number(), line);
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0], (std::pair<int, std::string>{1, "1"}));
  EXPECT_EQ(seen[1], (std::pair<int, std::string>{4, "2"}));
  EXPECT_EQ(seen[2], (std::pair<int, std::string>{5, "three"}));
  EXPECT_EQ(seen[3], (std::pair<int, std::string>{6, "4"}));
}

TEST(JsonLinesReader, ReadsTheGoodRecordsAndNamesEveryBadLine) {
  std::istringstream in("1\nx\n\n22\n-3\n");
  LineProblems problems;
  const auto values = read_json_lines<int>(in, "n.jsonl", parse_number, problems);
  EXPECT_EQ(values, (std::vector<int>{1, 22}));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems.list()[0].message(), "n.jsonl:2: not a number: \"x\" - skipped");
  EXPECT_EQ(problems.list()[1].line, 5);
  EXPECT_EQ(problems.list()[1].reason, "not a number: \"-3\"");
}

// A new user's first try: 100 kB of random bytes. A handful of messages, one summary, and a
// verdict that says the stream had nothing in it.
TEST(JsonLinesReader, AStreamOfGarbageGivesAFewProblemsOneSummaryAndAFailedVerdict) {
  std::string garbage;
  for (int i = 0; i < 40; ++i) garbage += "\x01\xfe{not json " + std::to_string(i) + "\n";
  std::istringstream in(garbage);
  LineProblems problems;
  const auto values = read_json_lines<int>(in, "stdin", parse_number, problems);
  EXPECT_TRUE(values.empty());
  ASSERT_EQ(problems.size(), kProblemsShown + 1);
  EXPECT_EQ(problems.list()[0].message(),
            "stdin:1: not a number: \"\\x01\\xfe{not json 0\" - skipped");
  EXPECT_EQ(problems.list().back().message(),
            "stdin: 35 more problems not shown; 40 of 40 lines skipped");
  EXPECT_EQ(problems.lines, 40);
  EXPECT_EQ(problems.skipped, 40);
  const auto verdict = problems.verdict("stdin");
  ASSERT_FALSE(verdict);
  EXPECT_EQ(verdict.error().message, "stdin: no valid line: all 40 lines were skipped");
}

TEST(JsonLinesReader, OneValidLineOrAnEmptyStreamIsNoFailure) {
  std::istringstream mixed("x\n7\ny\n");
  LineProblems problems;
  EXPECT_EQ(read_json_lines<int>(mixed, "m", parse_number, problems), (std::vector<int>{7}));
  EXPECT_EQ(problems.size(), 2u);  // no summary: nothing was left out
  EXPECT_TRUE(problems.verdict("m"));
  std::istringstream empty("\n \n");
  JsonLinesReader reader(empty, "e");
  std::string line;
  EXPECT_FALSE(reader.next(line));
  EXPECT_TRUE(reader.verdict());
}

TEST(JsonLinesReader, TakeNewProblemsHandsEachProblemOnceAndTheSummaryAtTheEnd) {
  std::istringstream in("a\nb\nc\nd\ne\nf\ng\n");
  JsonLinesReader reader(in, "s");
  std::string line;
  std::vector<std::string> shown;
  while (reader.next(line)) {
    reader.report("bad");
    reader.report("also bad");  // a second problem of the same line skips no second line
    for (const auto& p : reader.take_new_problems()) shown.push_back(p.message());
  }
  for (const auto& p : reader.take_new_problems()) shown.push_back(p.message());
  ASSERT_EQ(shown.size(), kProblemsShown + 1);
  EXPECT_EQ(shown[1], "s:1: also bad - skipped");
  EXPECT_EQ(shown.back(), "s: 9 more problems not shown; 7 of 7 lines skipped");
}

TEST(Input, OpensFilesAndNamesStdinForADash) {
  auto dash = Input::open("-");
  ASSERT_TRUE(dash);
  EXPECT_EQ(dash.value().name(), "stdin");
  auto missing = Input::open("/nonexistent/werkbank/file.jsonl");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "cannot open /nonexistent/werkbank/file.jsonl");
  const auto path = std::filesystem::temp_directory_path() / "werkbank_core_input_test.jsonl";
  {
    auto out = Output::open(path.string());
    ASSERT_TRUE(out);
    out.value().stream() << "7\n";
  }
  auto file = Input::open(path.string());
  ASSERT_TRUE(file);
  std::string line;
  std::getline(file.value().stream(), line);
  EXPECT_EQ(line, "7");
  std::filesystem::remove(path);
}

TEST(DataFiles, FindsTheCatalogueInTheDataDirectory) {
  EXPECT_TRUE(std::filesystem::exists(data_file("parts.json"))) << data_file("parts.json");
}

}  // namespace
}  // namespace werkbank::core
