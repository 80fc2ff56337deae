// JSON Lines reading and the "-" convention for inputs and outputs (json_lines.hpp).
#include "werkbank/core/json_lines.hpp"

#include <iostream>

namespace werkbank::core {

std::string LineProblem::message() const {
  return source + ":" + std::to_string(line) + ": " + reason + " - skipped";
}

JsonLinesReader::JsonLinesReader(std::istream& in, std::string source)
    : in_(in), source_(std::move(source)) {}

bool JsonLinesReader::next(std::string& line) {
  while (std::getline(in_, line)) {
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) return true;
  }
  return false;
}

void JsonLinesReader::report(std::string reason) {
  problems_.add(LineProblem{source_, line_, std::move(reason)});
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
