#pragma once
// The one way the commands here report a failed step: `who` ("werkbank skin fit: ") and the
// error's message on standard error.
//
//   auto model = SkinModel::load_file(file);
//   if (failed(model, "werkbank skin fit: ")) return 1;

#include <iostream>

#include "werkbank/core/result.hpp"

namespace werkbank::app {

// Prints `who` and the error of a failed result; true when it failed.
template <typename T>
bool failed(const Result<T>& result, const char* who) {
  if (result) return false;
  std::cerr << who << result.error().message << "\n";
  return true;
}

}  // namespace werkbank::app
