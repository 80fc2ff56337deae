#pragma once
// Fusing process and visual assembly structures (thesis §7.2, p. 139-141).
//
// The visual structure is the liaison graph from syntactic assembly recognition (exact
// connections, but small parts may be missing). The process structure comes from action
// recognition: named lines `NAME: e - e - …`, where an element is a part token or the NAME
// of a subassembly (another line of the same process, or one retrieved from an
// AssemblyStore); the first line is the assembly that was built. The three steps:
//   1. complete the process graph with the subassemblies it names (store look-ups);
//   2. match visual lines to the lines of known subassemblies (identities bound as they
//      match: "bolt#c = bolt#3");
//   3. replace the subassemblies on the remaining process lines by their function parts and
//      insert small parts (thickness <= small_part_max_thickness) the visual line misses.
//
// Thesis example (p. 140-141): visual A1-A3 and process B1-B4 fuse to A1, A2*, A3 with
//   A2*: bolt#b - rhomb-nut - bar5#x - cube#b

#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/store.hpp"

namespace werkbank::assembly {

// One named line of a process structure.
struct ProcessLine {
  std::string name;
  std::vector<std::string> elements;  // part tokens or names
  int line_number = 0;                // in the source text (1-based)
};

struct ProcessStructure {
  std::vector<ProcessLine> lines;  // lines[0] is the assembly that was built
  std::string source;              // names the text in error messages
};

// Parses lines `NAME: e - e - …` ('#' comments and blank lines skipped). Errors:
// "FILE:3: expected NAME: element - element …", "FILE:4: unknown part type \"x\"" (an
// element that is not a name defined in the text is parsed as a part token only when it
// looks like one; otherwise it is left for the store).
Result<ProcessStructure> parse_process(std::string_view text, std::string_view source = "");

struct FusionOptions {
  // Parts at most this thick (catalogue units) count as small, may be missed by the camera
  // and are inserted from the process (thesis p. 141: the rhomb nut). Default 1: ring and
  // rhomb nut.
  double small_part_max_thickness = 1.0;
  Status validate() const;
};

struct FusionResult {
  LiaisonGraph fused;               // in the visual identities
  std::vector<std::string> report;  // what was matched and inserted, step by step
};

// Empty store: only names defined in `process` resolve.
Result<FusionResult> fuse(const LiaisonGraph& visual, const ProcessStructure& process,
                          const AssemblyStore* store = nullptr, const FusionOptions& options = {});

}  // namespace werkbank::assembly
