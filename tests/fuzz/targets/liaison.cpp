// Liaison lines and process structures (assembly/liaison.hpp, fusion.hpp): a parsed graph
// prints to lines that parse to the same canonical key; a graph and a process fuse or fail.
#include "werkbank/assembly/liaison.hpp"
#include "../fuzz_target.hpp"
#include "werkbank/assembly/fusion.hpp"

using namespace werkbank::assembly;

WERKBANK_FUZZ_TARGET(liaison) {
  auto graph = LiaisonGraph::parse(input, "fuzz");
  if (graph) {
    auto again = LiaisonGraph::parse(graph->print("\n"));
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->canonical_key() == graph->canonical_key());
  }
  auto process = parse_process(input, "fuzz");
  if (process && graph) (void)fuse(*graph, *process);
  (void)parse_structure(input);
}
