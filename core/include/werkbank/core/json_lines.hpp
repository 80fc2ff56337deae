#pragma once
// Reading JSON Lines streams (docs/streams.md): one record per
// line, blank lines ignored, a malformed line reported as `SOURCE:LINE: reason - skipped`
// and skipped, so nothing else in the stream is lost. The reader knows no JSON library: each
// module parses its own records (its `*_io.hpp`) and hands the parse function to it.
//
//   core::LineProblems problems;
//   auto frames = core::read_json_lines<RegionsFrame>(in, "regions.jsonl", parse_regions_line,
//                                                     problems);
//   for (const auto& p : problems.list()) std::cerr << p.message() << "\n";
//   // "regions.jsonl:7: not valid JSON (syntax error at byte 12) - skipped"
//
// A stream of garbage must not flood the screen nor pass for an empty session: the reader
// keeps the first kProblemsShown problems of a stream in detail, counts the rest and adds one
// summary at the end ("stdin: 395 more problems not shown; 400 of 400 lines skipped"), and
// verdict() fails when the stream had lines but not one of them was valid ("stdin: no valid
// line: all 400 lines were skipped"); the commands then exit 1. Reasons are made printable
// (text.hpp) so raw input bytes never reach the terminal.
//
// `-` names standard input (open_input) and standard output (open_output) everywhere, so
// stages chain through pipes: `werkbank skin run … | werkbank track - | werkbank replay -`.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::core {

// How many problems of one stream are kept and shown in detail; the rest are counted.
inline constexpr std::size_t kProblemsShown = 5;

struct LineProblem {
  std::string source;  // file name, or "stdin"
  int line = 0;        // 1-based; 0 for the summary of a stream's further problems
  std::string reason;  // what is wrong with the line, without its place
  // "SOURCE:LINE: reason - skipped", or "SOURCE: reason" for a summary
  std::string message() const;
};

// The problems of one stream, in line order, and how many lines it had and skipped.
class LineProblems {
 public:
  void add(LineProblem problem) { problems_.push_back(std::move(problem)); }
  const std::vector<LineProblem>& list() const { return problems_; }
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  // Non-blank lines read, and lines of them skipped as malformed.
  int lines = 0;
  int skipped = 0;
  // A failure "SOURCE: no valid line: all N lines were skipped" when there were lines and
  // none was valid; ok for a stream with a valid line, and for an empty one.
  Status verdict(const std::string& source) const;

 private:
  std::vector<LineProblem> problems_;
};

// Walks the non-blank lines of a stream with their numbers; report() records a problem
// with the current line. Use it when records are handled one by one (a live stage); use
// read_json_lines when the whole stream is wanted.
class JsonLinesReader {
 public:
  JsonLinesReader(std::istream& in, std::string source);
  // The next non-blank line (without '\r'); false at the end of the stream, where the
  // summary of the problems beyond kProblemsShown is added.
  bool next(std::string& line);
  int line_number() const { return line_; }
  const std::string& source() const { return source_; }
  // Records "SOURCE:LINE: reason - skipped" for the current line (kept in detail for the
  // first kProblemsShown problems, counted after that).
  void report(std::string reason);
  const LineProblems& problems() const { return problems_; }
  // The problems added since the last call, in order (what a live reader prints).
  std::vector<LineProblem> take_new_problems();
  // After the end of the stream: LineProblems::verdict of this stream.
  Status verdict() const { return problems_.verdict(source_); }

 private:
  std::istream& in_;
  std::string source_;
  int line_ = 0;
  int last_reported_line_ = 0;
  int unshown_ = 0;
  bool summarised_ = false;
  std::size_t taken_ = 0;
  LineProblems problems_;
};

// Every record of a stream: `parse` turns one line into a T or an error (the reason); bad
// lines become problems and are skipped. `problems` receives the stream's problems and
// counts (its verdict() says whether any line was valid).
template <typename T>
std::vector<T> read_json_lines(std::istream& in, std::string source,
                               const std::function<Result<T>(std::string_view)>& parse,
                               LineProblems& problems) {
  JsonLinesReader reader(in, std::move(source));
  std::vector<T> records;
  std::string line;
  while (reader.next(line)) {
    auto parsed = parse(line);
    if (!parsed) {
      reader.report(parsed.error().message);
      continue;
    }
    records.push_back(std::move(parsed).value());
  }
  problems = reader.problems();
  return records;
}

// An input stream named on the command line: a file, or standard input for "-".
class Input {
 public:
  // Fails with "cannot open PATH" when the file cannot be read.
  static Result<Input> open(const std::string& path);
  std::istream& stream() { return *stream_; }
  // "stdin" for "-", else the path as given.
  const std::string& name() const { return name_; }

 private:
  Input() = default;
  std::unique_ptr<std::ifstream> file_;
  std::istream* stream_ = nullptr;
  std::string name_;
};

// An output stream named on the command line: a file (created or truncated), or standard
// output for "-" or "".
class Output {
 public:
  static Result<Output> open(const std::string& path);
  std::ostream& stream() { return *stream_; }
  const std::string& name() const { return name_; }

 private:
  Output() = default;
  std::unique_ptr<std::ofstream> file_;
  std::ostream* stream_ = nullptr;
  std::string name_;
};

}  // namespace werkbank::core
