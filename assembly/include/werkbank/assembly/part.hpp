#pragma once
// A baufix part as it occurs in an assembly: colour, type and an optional identity
// (docs/streams.md, "Parts"). Tokens are `colour-type#id`: `red-round-bolt#1`, `wood-bar3`,
// `cube#2`, `bolt#a`. The colour may be left out (`bar3`); the type `bolt` stands for a bolt
// whose head is not known (the thesis's own examples, Fig. 2.5, write "bolt 1").
//
//   auto p = parse_part("red-round-bolt#1");   // Part{"red", "round-bolt", "1"}
//   to_string(*p);                              // "red-round-bolt#1"
//   function_of(*p);                            // PartFunction::bolt

#include <string>
#include <string_view>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/core/result.hpp"

namespace werkbank::assembly {

struct Part {
  std::string colour;  // a catalogue colour, or empty when unknown
  std::string type;    // a catalogue type name, or "bolt" (either bolt type)
  std::string id;      // identity: letters and digits ("1", "a"); empty when none

  // colour-type without the identity ("red-round-bolt", "bar3").
  std::string kind() const;
  friend bool operator==(const Part&, const Part&) = default;
  friend auto operator<=>(const Part&, const Part&) = default;
};

// "red-round-bolt#1". Inverse of parse_part.
std::string to_string(const Part& part);

// Parses a part token against the catalogue (Catalogue::standard() when null). Errors:
// "unknown part type \"sprocket\"", "unknown colour \"pink\" (colours: …)", "a cube does
// not come in wood (its colours: red, yellow, blue, green)", "identity after '#' must be
// letters or digits".
Result<Part> parse_part(std::string_view token, const Catalogue* catalogue = nullptr);

// The catalogue entry of the part's type; for "bolt" the round-bolt entry with the name
// "bolt" and the shorter of the two bolts' thread lengths. Null for unknown types.
const PartType* type_of(const Part& part, const Catalogue* catalogue = nullptr);
PartFunction function_of(const Part& part, const Catalogue* catalogue = nullptr);
// Small parts the camera easily misses (thesis p. 141): thickness <= 1 and not a bolt or a
// part that takes all thread (so: ring, rhomb nut; not the cube).
bool is_small(const Part& part, const Catalogue* catalogue = nullptr);

// A part pattern as used in plans and the dialog: `red-round-bolt`, `bar3`, `bolt`
// (either bolt type), optionally with an identity. Empty fields match anything.
struct PartPattern {
  std::string colour;
  std::string type;
  std::string id;
  bool matches(const Part& part) const;
};
Result<PartPattern> parse_part_pattern(std::string_view text, const Catalogue* catalogue = nullptr);
std::string to_string(const PartPattern& pattern);

}  // namespace werkbank::assembly
