// The assembly notation (assembly/notation.hpp) and part tokens: what parses prints back to
// the same notation, and its liaison graph has a canonical key.
#include "werkbank/assembly/notation.hpp"
#include "../fuzz_target.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/part.hpp"

using namespace werkbank::assembly;

WERKBANK_FUZZ_TARGET(notation) {
  auto parsed = parse_notation(input);
  if (parsed) {
    const std::string printed = parsed.assembly->notation();
    auto again = parse_assembly(printed);
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->notation() == printed);
    (void)LiaisonGraph::from_assembly(*parsed.assembly).canonical_key();
  } else {
    FUZZ_CHECK(parsed.error.column >= 1);
    FUZZ_CHECK(parsed.error.column <= static_cast<int>(input.size()) + 1);
  }
  (void)parse_part(input);
  (void)parse_part_pattern(input);
}
