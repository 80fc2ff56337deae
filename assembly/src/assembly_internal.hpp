#pragma once
// Shared inside assembly/src: compose with the index of the failing component, so the
// notation parser can point at its column; trimming a line or a name.
#include <string>
#include <string_view>

#include "werkbank/assembly/assembly.hpp"

namespace werkbank::assembly::internal {

struct ComposeFailure {
  int component = -1;  // index of the component at fault, -1 for the whole
  std::string reason;
};

// Like Assembly::compose; on failure `failure` says which component and why.
std::optional<Assembly> compose(std::vector<Assembly> components, std::vector<int> functions,
                                bool complete, ComposeFailure& failure);

// Indices into a.parts() that can give `a` the role, preferred first (parts on the
// assembly's own bolt first, then those of its subassemblies in order).
std::vector<int> function_candidates(const Assembly& a, Role role);

// `s` without leading and trailing blanks (spaces, tabs, carriage returns, line feeds).
inline std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace werkbank::assembly::internal
