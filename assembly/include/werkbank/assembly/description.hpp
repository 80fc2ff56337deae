#pragma once
// Structural descriptions (thesis p. 35, Fig. 2.5/2.6): an assembly with several bolts has
// several descriptions in the recursive grammar, one for each choice of the top-level bolt,
// of which rhomb nut closes a bolt subassembly, and recursively inside each subassembly.
// describe() enumerates all of them for a liaison graph; every one has that liaison graph.
//
//   auto g = LiaisonGraph::from_assembly(fig_2_5a);
//   for (const Assembly& d : describe(g)) std::cout << d.notation() << "\n";

#include <vector>

#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

struct DescribeOptions {
  // Stop after this many descriptions (the count grows quickly with the number of bolts).
  std::size_t max_descriptions = 10000;
};

// Every structural description whose liaison graph is `graph`, without duplicates, in
// notation order. Empty when the graph has a cycle the tree-shaped grammar cannot express
// (two bolts through the same two bars, say).
std::vector<Assembly> describe(const LiaisonGraph& graph, const DescribeOptions& options = {});

// Every structural description of the assembly `assembly` describes (its own among them),
// written with its own part tokens (identities the liaison graph had to add are left out).
std::vector<Assembly> describe(const Assembly& assembly, const DescribeOptions& options = {});

}  // namespace werkbank::assembly
