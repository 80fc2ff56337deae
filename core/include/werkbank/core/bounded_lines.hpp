#pragma once
// Reading lines with a limit (issue 33): every line reader (JSON Lines streams through
// JsonLinesReader, the dialog's typed lines, plans and liaison files) keeps at most a limited
// number of bytes of a line, reads the rest of a longer line without keeping it, and says so
// with the line's number, so one endless line costs no memory (docs/guide.md, "Limits").
//
//   std::string line;
//   while (core::read_bounded_line(in, line, core::kMaxLineBytes) != core::LineRead::end) …

#include <cstddef>
#include <istream>
#include <string>

#include "werkbank/core/result.hpp"

namespace werkbank::core {

// The longest line a stream or file reader keeps: 1 MiB.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

enum class LineRead {
  line,      // a whole line is in `line`
  too_long,  // the first `max_bytes` bytes are in `line`; the rest was read and dropped
  end        // nothing was left
};
// Reads one line (up to '\n', which is not kept; the last line may lack it), keeping at most
// `max_bytes` bytes of it.
LineRead read_bounded_line(std::istream& in, std::string& line, std::size_t max_bytes);
// "line longer than N bytes, the limit (the rest of it was not read)": what readers report.
std::string too_long_reason(std::size_t max_bytes);
// A whole text file (or standard input for "-") read line by line with the limit: a longer
// line fails with "SOURCE:LINE: line longer than N bytes, the limit …". For plans and liaison
// files, whose lines are short.
Result<std::string> read_text_lines(const std::string& path,
                                    std::size_t max_line_bytes = kMaxLineBytes);

}  // namespace werkbank::core
