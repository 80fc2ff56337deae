// The part catalogue (assembly/catalogue.hpp, data/parts.json): a catalogue or an error
// naming the entry; a parsed catalogue's types and colours are non-empty words.
#include "werkbank/assembly/catalogue.hpp"
#include "../fuzz_target.hpp"

using namespace werkbank::assembly;

WERKBANK_FUZZ_TARGET(catalogue) {
  auto catalogue = Catalogue::parse(input, "fuzz.json");
  if (!catalogue) return;
  for (const auto& type : catalogue->types()) FUZZ_CHECK(!type.name.empty());
  for (const auto& colour : catalogue->colours()) FUZZ_CHECK(!colour.empty());
}
