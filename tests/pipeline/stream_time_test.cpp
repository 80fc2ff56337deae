// Time that only goes forward (issue 33): a stream whose `t` went backwards was accepted and
// gave a wrong scene (ten objects on the table instead of one assembly), exit 0; now such a
// line, and one whose `t` is not finite, is reported by file and line and skipped.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "werkbank/pipeline/replay.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {
namespace {

std::filesystem::path written(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(file) << text;
  return file;
}

std::vector<double> times_read(JsonLinesSource& source) {
  std::vector<double> times;
  while (auto packet = source.next()) times.push_back(time_of(*packet));
  return times;
}

const char* kTable = R"("stream":"table","objects":[{"type":"cube","colour":"red","x":1,"y":2}]})";

TEST(StreamTime, ALineGoingBackInTimeIsNamedAndSkipped) {
  const auto file =
      written("time_back.jsonl", std::string("{\"t\":1.0,") + kTable + "\n" + "{\"t\":2.5," +
                                     kTable + "\n" + "{\"t\":0.5," + kTable + "\n" + "{\"t\":2.5," +
                                     kTable + "\n" + "{\"t\":3," + kTable + "\n");
  auto source = JsonLinesSource::open(file.string()).value();
  EXPECT_EQ(times_read(*source), (std::vector<double>{1.0, 2.5, 2.5, 3.0}));
  EXPECT_EQ(source->take_problems(),
            std::vector<std::string>{file.string() +
                                     ":3: \"t\" 0.5 goes back from 2.5 of the line before; "
                                     "times must not decrease - skipped"});
  EXPECT_TRUE(source->verdict().ok());
}

TEST(StreamTime, ATimeThatIsNotFiniteIsNamedAndSkipped) {
  const auto file = written("time_infinite.jsonl", std::string("{\"t\":1e999,") + kTable + "\n" +
                                                       "{\"t\":-1e999," + kTable + "\n" +
                                                       "{\"t\":4," + kTable + "\n");
  auto source = JsonLinesSource::open(file.string()).value();
  EXPECT_EQ(times_read(*source), (std::vector<double>{4.0}));
  const auto problems = source->take_problems();
  ASSERT_EQ(problems.size(), 2u);
  // (The JSON reader refuses a number beyond a double already; the source checks again.)
  for (int line : {1, 2}) {
    const auto& p = problems[static_cast<std::size_t>(line - 1)];
    EXPECT_EQ(p.rfind(file.string() + ":" + std::to_string(line) + ": ", 0), 0u) << p;
    EXPECT_EQ(p.substr(p.size() - 10), " - skipped") << p;
  }
}

TEST(StreamTime, AStreamWithNoLineInTimeIsAnError) {
  const auto file = written("time_none.jsonl", std::string("{\"t\":1e999,") + kTable + "\n");
  auto source = JsonLinesSource::open(file.string()).value();
  EXPECT_TRUE(times_read(*source).empty());
  ASSERT_FALSE(source->verdict().ok());
  EXPECT_EQ(source->verdict().error().message,
            file.string() + ": no valid line: its one line was skipped");
}

}  // namespace
}  // namespace werkbank::pipeline

namespace werkbank::pipeline {
namespace {

// Issue 33: 8 table lines of 8 000 parts (3.7 MB) printed 1.03 GB: each part's New named all
// 8 000 parts of its group. Now the output grows with the parts, not with their square.
TEST(ReplayLimits, EightLinesOfEightThousandPartsPrintMegabytesNotAGigabyte) {
  std::string text;
  for (int k = 0; k < 8; ++k) {
    text += "{\"t\":" + std::to_string(0.1 * k) + ",\"stream\":\"table\",\"objects\":[";
    for (int i = 0; i < 8000; ++i)
      text += std::string(i ? "," : "") + "{\"type\":\"round-bolt\",\"colour\":\"red\",\"x\":" +
              std::to_string((i % 100) * 60) + ",\"y\":" + std::to_string((i / 100) * 60) + "}";
    text += "]}\n";
  }
  const auto file = written("eight_lines.jsonl", text);
  std::ostringstream out, err;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run_replay({file.string(), {}, false, false}, out, err), 0) << err.str();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(out.str().size(), 20u << 20);
  EXPECT_NE(out.str().find("8000 new parts at once (red-round-bolt, "), std::string::npos);
  EXPECT_NE(out.str().find(", … and 7988 more)"), std::string::npos);
  EXPECT_LT(seconds, 30.0);
}

// A time no session reaches is printed in scientific notation, not as 309 digits.
TEST(ReplayLimits, AHugeTimeIsPrintedShort) {
  const auto file = written("huge_time.jsonl", std::string("{\"t\":-1.797e308,") + kTable + "\n");
  std::ostringstream out, err;
  EXPECT_EQ(run_replay({file.string(), {}, false, true}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("at t=-1.797e+308, after 1 observations"), std::string::npos)
      << out.str();
  std::istringstream lines(out.str());
  for (std::string line; std::getline(lines, line);) EXPECT_LT(line.size(), 200u) << line;
}

}  // namespace
}  // namespace werkbank::pipeline
