// JSON Lines reading and the "-" convention for inputs and outputs (json_lines.hpp).
#include "werkbank/core/json_lines.hpp"

#include "werkbank/core/bounded_lines.hpp"

#include <ext/stdio_sync_filebuf.h>

#include <cstdio>
#include <iostream>

#include "werkbank/core/text.hpp"

namespace werkbank::core {

std::string LineProblem::message() const {
  if (line == 0) return source + ": " + printable(reason);
  return source + ":" + std::to_string(line) + ": " + printable(reason, 400) + " - skipped";
}

Status LineProblems::verdict(const std::string& source) const {
  if (lines == 0 || skipped < lines) return ok_status();
  return Status::failure(source + ": no valid line: " +
                         (lines == 1 ? std::string("its one line was skipped")
                                     : "all " + std::to_string(lines) + " lines were skipped"));
}

namespace {

// Standard input synchronised with C's stdio has no buffer of its own: each character went
// through a virtual call and a locked getc (200 MB of one line took 5 s). Such a stream is
// read straight from its FILE, unlocked.
LineRead read_bounded_line(std::FILE* file, std::istream& in, std::string& line,
                           std::size_t max_bytes) {
  bool any = false, cut = false;
  ::flockfile(file);
  for (;;) {
    const int c = ::getc_unlocked(file);
    if (c == EOF) {
      in.setstate(any ? std::ios::eofbit : std::ios::eofbit | std::ios::failbit);
      break;
    }
    any = true;
    if (c == '\n') break;
    if (line.size() < max_bytes)
      line.push_back(static_cast<char>(c));
    else
      cut = true;
  }
  ::funlockfile(file);
  if (!any) return LineRead::end;
  return cut ? LineRead::too_long : LineRead::line;
}

}  // namespace

LineRead read_bounded_line(std::istream& in, std::string& line, std::size_t max_bytes) {
  line.clear();
  std::streambuf* buffer = in.rdbuf();
  if (buffer == nullptr || !in.good()) {
    in.setstate(std::ios::failbit | std::ios::eofbit);
    return LineRead::end;
  }
  if (auto* synced = dynamic_cast<__gnu_cxx::stdio_sync_filebuf<char>*>(buffer))
    return read_bounded_line(synced->file(), in, line, max_bytes);
  using traits = std::char_traits<char>;
  bool any = false, cut = false;
  for (;;) {
    const auto c = buffer->sbumpc();
    if (traits::eq_int_type(c, traits::eof())) {
      in.setstate(any ? std::ios::eofbit : std::ios::eofbit | std::ios::failbit);
      break;
    }
    any = true;
    if (traits::to_char_type(c) == '\n') break;
    if (line.size() < max_bytes)
      line.push_back(traits::to_char_type(c));
    else
      cut = true;
  }
  if (!any) return LineRead::end;
  return cut ? LineRead::too_long : LineRead::line;
}

std::string too_long_reason(std::size_t max_bytes) {
  return "line longer than " + std::to_string(max_bytes) +
         " bytes, the limit (the rest of it was not read)";
}

Result<std::string> read_text_lines(const std::string& path, std::size_t max_line_bytes) {
  auto opened = Input::open(path);
  if (!opened) return opened.error();
  Input input = std::move(opened).value();
  std::string text, line;
  int number = 0;
  for (;;) {
    const LineRead read = read_bounded_line(input.stream(), line, max_line_bytes);
    if (read == LineRead::end) break;
    ++number;
    if (read == LineRead::too_long)
      return Error{input.name() + ":" + std::to_string(number) + ": " +
                   too_long_reason(max_line_bytes)};
    text += line;
    text += '\n';
  }
  return text;
}

JsonLinesReader::JsonLinesReader(std::istream& in, std::string source)
    : in_(in), source_(std::move(source)) {}

bool JsonLinesReader::next(std::string& line) {
  for (;;) {
    const LineRead read = read_bounded_line(in_, line, kMaxLineBytes);
    if (read == LineRead::end) break;
    ++line_;
    if (read == LineRead::too_long) {
      ++problems_.lines;
      report(too_long_reason(kMaxLineBytes));
      line.clear();
      line.shrink_to_fit();
      continue;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) {
      ++problems_.lines;
      return true;
    }
  }
  if (unshown_ > 0 && !summarised_) {
    summarised_ = true;
    problems_.add(LineProblem{source_, 0,
                              std::to_string(unshown_) + " more problem" +
                                  (unshown_ == 1 ? "" : "s") + " not shown; " +
                                  std::to_string(problems_.skipped) + " of " +
                                  std::to_string(problems_.lines) + " lines skipped"});
  }
  return false;
}

void JsonLinesReader::report(std::string reason) {
  if (last_reported_line_ != line_) {
    last_reported_line_ = line_;
    ++problems_.skipped;
  }
  if (problems_.size() >= kProblemsShown) {
    ++unshown_;
    return;
  }
  problems_.add(LineProblem{source_, line_, std::move(reason)});
}

std::vector<LineProblem> JsonLinesReader::take_new_problems() {
  const auto& all = problems_.list();
  std::vector<LineProblem> out(all.begin() + static_cast<std::ptrdiff_t>(taken_), all.end());
  taken_ = all.size();
  return out;
}

Result<Input> Input::open(const std::string& path) {
  Input input;
  if (path == "-") {
    input.stream_ = &std::cin;
    input.name_ = "stdin";
    return input;
  }
  input.file_ = std::make_unique<std::ifstream>(path);
  if (!*input.file_) return Result<Input>::failure("cannot open " + path);
  input.stream_ = input.file_.get();
  input.name_ = path;
  return input;
}

Result<Output> Output::open(const std::string& path) {
  Output output;
  if (path.empty() || path == "-") {
    output.stream_ = &std::cout;
    output.name_ = "stdout";
    return output;
  }
  output.file_ = std::make_unique<std::ofstream>(path, std::ios::trunc);
  if (!*output.file_) return Result<Output>::failure("cannot write " + path);
  output.stream_ = output.file_.get();
  output.name_ = path;
  return output;
}

}  // namespace werkbank::core
