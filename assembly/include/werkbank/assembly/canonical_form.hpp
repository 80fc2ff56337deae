#pragma once
// The canonical form's limits (issue 33), beside LiaisonGraph::canonical_key() (liaison.hpp):
// the components of a graph, and the search the key was computed by before.
//
// canonical_key() gives each connected component a canonical labelling by partition
// refinement and individualisation, pruned by the automorphisms found on the way as in
// nauty (interchangeable lines known from the start, orbits of the path's stabiliser, and a
// jump back when a leaf equals the first or the best one), then sorts the components' texts
// and numbers their shared parts on. Symmetric graphs of hundreds of parts take milliseconds
// (bench/assembly_canonical.cpp); for a connected graph the key is the text the search
// before gave (tests/assembly/canonical_limits_test.cpp compares them).

#include <cstddef>
#include <optional>
#include <string>

#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

// Parts joined by lines: 1 for an assembly, 0 for the empty graph; several for liaison lines
// that describe separate assemblies (the database refuses to store them as one).
std::size_t component_count(const LiaisonGraph& g);

// The canonical key as computed before issue 33: whole rounds of refinement and a complete
// search pruned only by automorphisms between equal leaves (seconds to minutes on symmetric
// graphs). The baseline of bench/assembly_canonical.cpp and the tests' reference; nullopt
// when the search needs more than `node_budget` nodes.
std::optional<std::string> canonical_key_by_complete_search(const LiaisonGraph& g,
                                                            std::size_t node_budget);

}  // namespace werkbank::assembly
