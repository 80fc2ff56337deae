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
//   PlacedAssemblyOptions o;  o.placements = 100;  o.seed = 5;
//   auto run = evaluate_placed_assemblies(recogniser, o);
//   run.with.assemblies_right;  // placements whose every part was found with type and colour
#include <cstdint>
#include <string>

#include "werkbank/eval/object_evaluation.hpp"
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
};

struct PlacedAssemblyScores {
  ObjectScores parts;        // over the assemblies' parts only
  int assemblies_right = 0;  // every part found with the right type and colour
};

struct PlacedAssemblyRun {
  PlacedAssemblyScores without, with;  // without / with the expectations of §7.3
  // With the previous placement's assembly as the expectation (the first placement has none).
  PlacedAssemblyScores misled;
  int placements = 0, scenes = 0;
  // Placements right with the expectations and wrong without, and the other way round.
  int turned_right = 0, turned_wrong = 0;
};

PlacedAssemblyRun evaluate_placed_assemblies(const perception::ObjectRecogniser& recogniser,
                                             const PlacedAssemblyOptions& options,
                                             const EvaluationProgress& progress = {});

// The table of the run (rows without / with, columns parts, found, named right, assemblies
// right), then `assemblies right without: 0.xxx` and `assemblies right with: 0.xxx`.
std::string format_placed_assemblies(const PlacedAssemblyRun& run);

}  // namespace werkbank::eval
