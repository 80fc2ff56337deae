#include "werkbank/eval/session_choices.hpp"

#include <chrono>
#include <ostream>
#include <sstream>

namespace werkbank::eval {

Result<std::vector<pipeline::TableRecognition>> parse_table_recognitions(const std::string& text) {
  std::vector<pipeline::TableRecognition> modes;
  std::stringstream words(text == "both" ? "whole,task-based,interval" : text);
  for (std::string word; std::getline(words, word, ',');) {
    const auto mode = pipeline::table_recognition_from_string(word);
    if (!mode)
      return Error{
          "--table-recognition must be whole, task-based, interval, changed, a comma-separated "
          "list "
          "of "
          "them or both, got '" +
          word + "'"};
    modes.push_back(*mode);
  }
  return modes;
}

std::function<void(int, int)> session_progress(std::ostream& out) {
  const auto started = std::chrono::steady_clock::now();
  return [started, &out](int done, int total) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    out << "\rsession " << done << " of " << total << " (" << static_cast<int>(s) << " s, "
        << static_cast<int>(s / done) << " s per session)" << std::flush;
    if (done == total) out << "\n";
  };
}

}  // namespace werkbank::eval
