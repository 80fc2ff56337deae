#pragma once
// The database's one door to assembly/: from a notation to what the database stores about
// it (liaison lines, canonical key, nested subassemblies with their roles), and the exact
// comparison that confirms a match found by canonical key.

#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db::detail {

struct NestedAssembly {
  int position = 0;  // index of the element in its parent (0 = bolt part)
  SubassemblyRole role = SubassemblyRole::misc;
  std::string notation;  // the nested assembly on its own, e.g. "(bolt#1 bar3 cube#1)"
};

struct Structure {
  std::string notation;  // empty when the text was liaison lines, not a notation
  std::vector<std::string> liaison_lines;
  std::string canonical_key;
  std::vector<NestedAssembly> nested;  // direct subassemblies only, by position
};

// Parses and canonicalises `text`: an assembly notation ('(' or '[' first), or liaison
// lines separated by newlines or ';' (a fused structure). The error is the parser's message.
Result<Structure> describe(std::string_view text);

// Exact comparison of two stored liaison graphs (isomorphism, not text equality).
bool same_structure(const std::vector<std::string>& a, const std::vector<std::string>& b);

// Text helpers shared by the implementation files.
std::string trim_name(std::string_view name);
std::string join_lines(const std::vector<std::string>& lines);
std::vector<std::string> split_lines(std::string_view text);

}  // namespace werkbank::db::detail
