#pragma once
// The assembly notation (docs/streams.md, "Assemblies"):
//
//   assembly := part-token | '(' element+ ')' | '[' element+ ']'
//   element  := part-token | role [ '@' ref ] ':' assembly
//   role     := 'bolt' | 'misc' | 'nut'
//   ref      := part-token | number          (the function part of the subassembly)
//
// `(BOLT MISC* NUT)` is complete, `[BOLT MISC+]` partial. The `@ref` names the part
// through which a subassembly acts when it is not the default one (the first suitable
// part, parts on the subassembly's own bolt first): `misc@wood-bar3#2:(…)`, or `misc@3:(…)`
// for the third part of the subassembly in notation order.
//
//   parse_assembly("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))")
//   parse_assembly("(bolt cube bar3)")   // error at column 11: ...

#include <string>
#include <string_view>

#include "werkbank/assembly/assembly.hpp"

namespace werkbank::assembly {

struct NotationError {
  int column = 0;  // 1-based character position in the text
  std::string reason;
  // "error at column N: REASON"
  std::string message() const;
};

// The parsed assembly, or the column and reason of the first error.
struct ParsedAssembly {
  std::optional<Assembly> assembly;
  NotationError error;
  explicit operator bool() const { return assembly.has_value(); }
};

ParsedAssembly parse_notation(std::string_view text, const Catalogue* catalogue = nullptr);
// The same as a Result whose message is "error at column N: REASON".
Result<Assembly> parse_assembly(std::string_view text, const Catalogue* catalogue = nullptr);

// Normal form: single spaces, explicit `@ref` only where the function part is not the
// default. parse_assembly(print_notation(a)) == a.
std::string print_notation(const Assembly& assembly);

}  // namespace werkbank::assembly
