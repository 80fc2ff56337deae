#pragma once
// The choices of `werkbank eval session` beyond single options: the table recognitions to
// compare, and the progress line while the sessions run.
//
//   auto modes = parse_table_recognitions("both");   // whole, task-based, interval
//   options.progress = session_progress(std::cerr);

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/table_camera.hpp"

namespace werkbank::eval {

// whole, task-based, interval, a comma-separated list of them, or both (= all three); the
// error quotes the word that is none of them, as the --table-recognition option's message.
Result<std::vector<pipeline::TableRecognition>> parse_table_recognitions(const std::string& text);

// "\rsession N of M (S s, P s per session)" on `out`, a newline after the last session; the
// seconds count from this call.
std::function<void(int, int)> session_progress(std::ostream& out);

}  // namespace werkbank::eval
