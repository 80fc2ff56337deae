#pragma once
// What `werkbank soak` prints (soak.hpp): one line per window — stream time, frames, time
// per frame, resident memory, heap, counts — and the summary with the memory target (within
// 5 % from the first window to the end), as text or JSON.
//
//   run_soak(options, [](const SoakWindow& w) { std::cout << soak_window_line(w, false); });
//   std::cout << soak_summary(*report, false);   // "memory: +1.2 % … : met"

#include <iosfwd>
#include <string>

#include "werkbank/eval/soak.hpp"

namespace werkbank::eval {

// Whether the memory grew by at most 5 % from the first window to the end.
inline bool soak_memory_flat(const SoakReport& report) { return report.memory_growth() <= 0.05; }

// One window, without a line break.
std::string soak_window_line(const SoakWindow& window, bool json);
// The summary lines (text: with the problems, indented).
std::string soak_summary(const SoakReport& report, bool json);

// `werkbank soak`: the heading (text), a line per window as it ends, the summary; the exit
// code (0 the memory flat, 1 not, 2 after `werkbank soak: …` on `err` on an error).
int print_soak(const SoakOptions& options, bool json, std::ostream& out, std::ostream& err);

}  // namespace werkbank::eval
