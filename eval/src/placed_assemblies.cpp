// Placed assemblies with and without the expectations of §7.3 (placed_assemblies.hpp).
#include "werkbank/eval/placed_assemblies.hpp"

#include <cstdio>

namespace werkbank::eval {
namespace {

// The assembly's parts of the scene as labelled objects (its visible boxes).
std::vector<perception::LabelledObject> assembly_truth(const sim::TableScene& scene,
                                                       const sim::TableAssemblyTruth& assembly) {
  std::vector<perception::LabelledObject> out;
  for (const int id : assembly.parts)
    for (const auto& p : scene.parts)
      if (p.id == id) out.push_back({p.type, p.colour, p.box, p.visible < 0.25});
  return out;
}

// The first assembly with a partly hidden part that can still be scored, or nullptr.
const sim::TableAssemblyTruth* hidden_assembly(const sim::TableScene& scene, double below) {
  for (const auto& a : scene.assemblies) {
    bool hidden = false, scorable = true;
    for (const int id : a.parts)
      for (const auto& p : scene.parts)
        if (p.id == id) {
          hidden |= p.visible < below;
          scorable &= p.visible >= 0.25;
        }
    // A part wholly hidden is not in scene.parts at all.
    int present = 0;
    for (const int id : a.parts)
      for (const auto& p : scene.parts) present += p.id == id;
    if (hidden && scorable && present == static_cast<int>(a.parts.size())) return &a;
  }
  return nullptr;
}

// Adds one placement; true when every part was found and named right.
bool score(PlacedAssemblyScores& s, const std::vector<perception::LabelledObject>& truth,
           const std::vector<perception::ObjectHypothesis>& found) {
  ObjectScores one;
  one.add(truth, found);
  s.parts.merge(one);
  const bool right = one.matched() == one.objects() && one.accuracy() == 1.0;
  s.assemblies_right += right;
  return right;
}

}  // namespace

PlacedAssemblyRun evaluate_placed_assemblies(const perception::ObjectRecogniser& recogniser,
                                             const PlacedAssemblyOptions& options,
                                             const EvaluationProgress& progress) {
  PlacedAssemblyRun run;
  std::vector<perception::Expectation> previous;
  sim::TableCameraOptions camera;
  camera.difficulty = options.difficulty;
  camera.seed = options.seed;
  for (int index = 0; run.placements < options.placements && index < options.max_scenes; ++index) {
    const auto scene = sim::render_table_scene(camera, index);
    ++run.scenes;
    const auto* assembly = hidden_assembly(scene, options.hidden_below);
    if (assembly == nullptr) continue;
    const auto expected = perception::expectations_from_assembly(assembly->notation);
    if (!expected) continue;  // the renderer writes valid notations; nothing to score
    const auto truth = assembly_truth(scene, *assembly);
    const bool without = score(run.without, truth, recogniser.recognise(scene.image));
    const bool with = score(run.with, truth, recogniser.recognise(scene.image, *expected));
    score(run.misled, truth, recogniser.recognise(scene.image, previous));
    previous = *expected;
    run.turned_right += with && !without;
    run.turned_wrong += without && !with;
    ++run.placements;
    if (progress) progress("placements", run.placements, options.placements);
  }
  return run;
}

std::string format_placed_assemblies(const PlacedAssemblyRun& run) {
  char line[256];
  std::string out;
  std::snprintf(
      line, sizeof line,
      "%d placements (%d scenes rendered), each an assembly with a part partly hidden\n\n",
      run.placements, run.scenes);
  out += line;
  out += "expectations  parts  found  recall  named right  accuracy  assemblies right\n";
  const auto row = [&](const char* name, const PlacedAssemblyScores& s) {
    std::snprintf(line, sizeof line, "%-12s  %5d  %5d  %6.3f  %11d  %8.3f  %5d (%.3f)\n", name,
                  s.parts.objects(), s.parts.matched(), s.parts.recall(),
                  static_cast<int>(s.parts.accuracy() * s.parts.matched() + 0.5),
                  s.parts.accuracy(), s.assemblies_right,
                  run.placements ? s.assemblies_right / static_cast<double>(run.placements) : 0.0);
    out += line;
  };
  row("without", run.without);
  row("with", run.with);
  row("wrong", run.misled);
  std::snprintf(line, sizeof line,
                "\nright only with the expectations: %d; right only without: %d\n",
                run.turned_right, run.turned_wrong);
  out += line;
  const auto share = [&](int n) { return run.placements ? n / double(run.placements) : 0.0; };
  std::snprintf(line, sizeof line, "assemblies right without: %.3f\nassemblies right with: %.3f\n",
                share(run.without.assemblies_right), share(run.with.assemblies_right));
  out += line;
  return out;
}

}  // namespace werkbank::eval
