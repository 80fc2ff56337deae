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
