#pragma once
// Small text helpers every module's messages use.

#include <sstream>
#include <string>

namespace werkbank::core {

// A number as a stream prints it by default (up to 6 significant digits, no trailing
// zeros): 0.8 -> "0.8", 150 -> "150", 1.0/3 -> "0.333333". For messages and reasons.
inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace werkbank::core
