// Lines with a limit (issue 33): one 200 MB line took replay to 873 MB; now a reader keeps
// at most the limit of a line and reports the line by its number.
#include "werkbank/core/bounded_lines.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>

#include "werkbank/core/json_lines.hpp"

namespace werkbank::core {
namespace {

// A stream of `size` bytes of 'x' and then "\n{}\n", generated as it is read (never held).
class EndlessLine : public std::streambuf {
 public:
  explicit EndlessLine(std::size_t size) : left_(size) {}
  std::size_t handed_out() const { return handed_; }

 protected:
  int_type underflow() override {
    if (left_ > 0) {
      const std::size_t n = std::min(left_, sizeof(chunk_));
      std::fill(chunk_, chunk_ + n, 'x');
      left_ -= n;
      handed_ += n;
      setg(chunk_, chunk_, chunk_ + n);
      return traits_type::to_int_type(chunk_[0]);
    }
    if (!tail_done_) {
      tail_done_ = true;
      static char tail[] = "\n{}\n";
      setg(tail, tail, tail + 4);
      return traits_type::to_int_type(tail[0]);
    }
    return traits_type::eof();
  }

 private:
  std::size_t left_, handed_ = 0;
  bool tail_done_ = false;
  char chunk_[1 << 16];
};

TEST(BoundedLines, AWholeLineAndTheLastLineWithoutANewline) {
  std::istringstream in("first\nsecond");
  std::string line;
  EXPECT_EQ(read_bounded_line(in, line, 100), LineRead::line);
  EXPECT_EQ(line, "first");
  EXPECT_EQ(read_bounded_line(in, line, 100), LineRead::line);
  EXPECT_EQ(line, "second");
  EXPECT_EQ(read_bounded_line(in, line, 100), LineRead::end);
  EXPECT_EQ(line, "");
}

TEST(BoundedLines, ALongLineKeepsOnlyTheLimitAndTheNextLineIsWhole) {
  std::istringstream in("abcdefghij\nnext\n");
  std::string line;
  EXPECT_EQ(read_bounded_line(in, line, 4), LineRead::too_long);
  EXPECT_EQ(line, "abcd");
  EXPECT_EQ(read_bounded_line(in, line, 4), LineRead::line);
  EXPECT_EQ(line, "next");
}

TEST(BoundedLines, A200MegabyteLineIsReportedByItsNumberAndNeverHeld) {
  EndlessLine buffer(200u << 20);
  std::istream in(&buffer);
  JsonLinesReader reader(in, "stdin");
  std::string line;
  ASSERT_TRUE(reader.next(line));  // the line after the long one
  EXPECT_EQ(line, "{}");
  EXPECT_EQ(reader.line_number(), 2);
  EXPECT_LE(line.capacity(), kMaxLineBytes + 64);
  EXPECT_EQ(buffer.handed_out(), 200u << 20);
  ASSERT_EQ(reader.problems().size(), 1u);
  EXPECT_EQ(reader.problems().list()[0].message(),
            "stdin:1: line longer than 1048576 bytes, the limit (the rest of it was not read) - "
            "skipped");
  EXPECT_FALSE(reader.next(line));
  EXPECT_TRUE(reader.verdict().ok());
}

TEST(BoundedLines, AFileWithATooLongLineFailsNamingTheLine) {
  const auto file = std::filesystem::path(testing::TempDir()) / "bounded_lines_plan.txt";
  {
    std::ofstream out(file);
    out << "pick bolt\n" << std::string(kMaxLineBytes + 1, 'y') << "\nput\n";
  }
  auto text = read_text_lines(file.string());
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().message, file.string() +
                                      ":2: line longer than 1048576 bytes, the limit (the rest "
                                      "of it was not read)");
  {
    std::ofstream out(file);
    out << "pick bolt\nput";
  }
  auto whole = read_text_lines(file.string());
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(*whole, "pick bolt\nput\n");
}

}  // namespace
}  // namespace werkbank::core
