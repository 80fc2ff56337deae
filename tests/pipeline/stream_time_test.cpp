// Time that only goes forward (issue 33): a stream whose `t` went backwards was accepted and
// gave a wrong scene (ten objects on the table instead of one assembly), exit 0; now such a
// line, and one whose `t` is not finite, is reported by file and line and skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
