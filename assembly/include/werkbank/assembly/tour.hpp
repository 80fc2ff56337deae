#pragma once
// The demo's sections on the part catalogue and on assemblies: example notations with their liaison
// graphs, a mistake named with its column, the three descriptions of Fig. 2.5 as one assembly, the
// fusion of Fig. 7.4 (§7.2) and a two-hand plan for Fig. 2.5(c) (Fig. 7.6).
//
//   AssemblyTour tour{examples, fig25};  // Fig. 7.4's files are read from data/examples/
//   std::string key;
//   const bool all_well = write_assembly_tour(tour, std::cout, key);

#include <iosfwd>
#include <string>
#include <vector>

namespace werkbank::assembly {

struct AssemblyTour {
  std::vector<std::string> examples;  // assemblies in the notation, one per entry
  std::vector<std::string> fig25;     // the three structural descriptions of Fig. 2.5
};

// The section on the part catalogue: the standard catalogue's table and how a part is written.
// Leaves `out` left-aligned, as the later sections expect.
void write_catalogue_tour(std::ostream& out);

// Writes the section to `out`; Fig. 2.5's canonical key goes to `fig25_key` once it is known.
// False when a step failed (after saying why) or the three descriptions differ.
bool write_assembly_tour(const AssemblyTour& tour, std::ostream& out, std::string& fig25_key);

}  // namespace werkbank::assembly
