#pragma once
// Placed assemblies with and without the expectations of §7.3 (thesis p. 142-144, Fig. 7.5):
// when an assembly is put on the table, the hand states say which parts it holds; those parts
// enter the recogniser's voting as expectations. This evaluation renders table scenes with an
// assembly one of whose parts is partly hidden (sim/table_camera.hpp: a bolt in a bar's hole
// over a cube under the bar), recognises each scene three times — without expectations, with
// the assembly's own parts as expectations (what a correct hand state says), and with the
// previous placement's parts (a wrong hand state) — and counts, for the
// assembly's parts only, which were found (IoU >= 0.5 with the visible box) and named right.
//
// The liaison graph (thesis §2.2.3, §7.2): the recognised objects of the assembly's region
// (those with at least `region_share` of their hull's pixels on the assembly's parts — where
// the assembly lies, as a part memory's cluster would say; their recognised types and colours
// are what counts) go through the 2.5D mapping and syntactic assembly recognition of
// perception/table_assembly.hpp: the visual graph. It is fused (assembly::fuse) with the
// process structure action recognition gives in that mode — none (the visual graph alone), the
// placed assembly's own (right), the previous placement's (wrong; the first placement has
// none) — and both are compared with the truth's liaison graph up to part identities
// (assembly::isomorphic: types, colours and the lines in order).
//
//   PlacedAssemblyOptions o;  o.placements = 100;  o.seed = 5;
//   auto run = evaluate_placed_assemblies(recogniser, o);
//   run.with.assemblies_right;  // placements whose every part was found with type and colour
#include <cstdint>
#include <string>
#include <vector>

#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/perception/objects/table_assembly.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::eval {

struct PlacedAssemblyOptions {
  // Placements to evaluate; scenes without an assembly with a partly hidden part are skipped.
  int placements = 100;
  sim::TableDifficulty difficulty = sim::TableDifficulty::hard;
  std::uint64_t seed = 5;  // of the rendered scenes (not one training or validation used)
  // A part counts as partly hidden when its visible share is below this (and not difficult,
  // i.e. at least a quarter visible, so that it can be scored).
  double hidden_below = 0.95;
  // Rendered scenes at most, so that a level without assemblies ends.
  int max_scenes = 5000;
  // A recognised object is in the assembly's region when at least this share of its hull's
  // pixels shows one of the assembly's parts (a majority; not chosen on any data).
  double region_share = 0.5;
  perception::TableAssemblyOptions table_assembly;  // the 2.5D mapping (the camera's 0.8 mm/px)
  // Keep one line per placement and mode in PlacedAssemblyRun::details.
  bool details = false;
};

struct PlacedAssemblyScores {
  ObjectScores parts;        // over the assemblies' parts only
  int assemblies_right = 0;  // every part found with the right type and colour
  // The liaison graph right (isomorphic to the truth's): the visual graph of syntactic
  // assembly recognition, and after fusion with the mode's process structure (without one:
  // the visual graph).
  int graphs_right = 0, fused_right = 0;
  // The Workbench's rule (pipeline::FusionStage): when the visual graph has no bolt with a part
  // on it, the process structure stands for it; otherwise fused as above.
  int fused_or_process_right = 0;
  int graphs_right_when_parts_right = 0;  // of the assemblies_right placements
  int fusion_failures = 0;                // fuse() returned an error (counted as wrong)
};

struct PlacedAssemblyRun {
  PlacedAssemblyScores without, with;  // without / with the expectations of §7.3
  // With the previous placement's assembly as the expectation (the first placement has none).
  PlacedAssemblyScores misled;
  int placements = 0, scenes = 0;
  // Placements right with the expectations and wrong without, and the other way round.
  int turned_right = 0, turned_wrong = 0;
  // With options.details: "scene 3 (red-round-bolt#1 wood-bar3#2 blue-cube#3) without: visual
  // red-round-bolt - wood-bar3 - blue-cube; fused …" per placement and mode.
  std::vector<std::string> details;
};

PlacedAssemblyRun evaluate_placed_assemblies(const perception::ObjectRecogniser& recogniser,
                                             const PlacedAssemblyOptions& options,
                                             const EvaluationProgress& progress = {});

// The table of the run (rows without / with / wrong, columns parts, found, named right,
// assemblies right, visual graph right, fused graph right), then `assemblies right without:
// 0.xxx`, `assemblies right with: 0.xxx`, `fused graphs right without: 0.xxx` and `fused
// graphs right with: 0.xxx`.
std::string format_placed_assemblies(const PlacedAssemblyRun& run);

}  // namespace werkbank::eval
