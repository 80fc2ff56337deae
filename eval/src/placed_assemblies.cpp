// Placed assemblies with and without the expectations of §7.3 (placed_assemblies.hpp).
#include "werkbank/eval/placed_assemblies.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"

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

// The pixels showing one of the assembly's parts (255), from the scene's label image.
cv::Mat assembly_mask(const sim::TableScene& scene, const sim::TableAssemblyTruth& assembly) {
  cv::Mat mask = cv::Mat::zeros(scene.labels.size(), CV_8U);
  for (const int id : assembly.parts) mask.setTo(255, scene.labels == id);
  return mask;
}

// The recognised objects with at least `share` of their hull's pixels on the assembly.
std::vector<perception::ObjectHypothesis> region_objects(
    const cv::Mat& mask, const std::vector<perception::ObjectHypothesis>& found, double share) {
  std::vector<perception::ObjectHypothesis> out;
  for (const auto& h : found) {
    cv::Mat area = cv::Mat::zeros(mask.size(), CV_8U);
    if (h.hull.size() >= 3)
      cv::fillConvexPoly(area, h.hull, cv::Scalar(255));
    else
      area(h.box & cv::Rect(0, 0, mask.cols, mask.rows)).setTo(255);
    const int pixels = cv::countNonZero(area);
    if (pixels > 0 && cv::countNonZero(area & mask) >= share * pixels) out.push_back(h);
  }
  return out;
}

// What one mode gives for one placement: the recognised objects and the process structure
// of the hand states (none without one).
struct ModeInput {
  std::vector<perception::ObjectHypothesis> found;
  const assembly::ProcessStructure* process = nullptr;
  const assembly::Assembly* process_assembly = nullptr;  // what the process says was built
};

// Whether the graph holds a bolt with at least one part on it (the camera saw an assembly).
bool has_connection(const assembly::LiaisonGraph& g) {
  for (const auto& line : g.lines())
    if (line.size() >= 2) return true;
  return false;
}

// Adds one placement; true when every part was found and named right.
// `detail`, when not null, gets what the visual and the fused graph were.
bool score(PlacedAssemblyScores& s, const std::vector<perception::LabelledObject>& truth,
           const ModeInput& in, const cv::Mat& mask, const assembly::LiaisonGraph& truth_graph,
           const PlacedAssemblyOptions& options, std::string* detail) {
  ObjectScores one;
  one.add(truth, in.found);
  s.parts.merge(one);
  const bool right = one.matched() == one.objects() && one.accuracy() == 1.0;
  s.assemblies_right += right;
  // §2.2.3: the visual liaison graph of the region's objects; §7.2: fused with the process.
  const auto visual = perception::recognise_table_assembly(
      region_objects(mask, in.found, options.region_share), options.table_assembly);
  if (!visual) return right;  // invalid table_assembly options: no graph, counted wrong
  const auto& graph = visual->recognition.graph;
  const bool graph_right = assembly::isomorphic(graph, truth_graph);
  if (detail)
    *detail = "visual " + (graph.empty() ? std::string("(none)") : graph.print("; ")) +
              (graph_right ? " [right]" : " [wrong]");
  if (detail && !graph_right) {
    // Why: the region's parts as recognised and the 2.5D mapping's decisions.
    std::string seen;
    for (const auto& p : visual->cluster.parts)
      seen += (seen.empty() ? "" : ", ") + assembly::to_string(p.part);
    *detail += " (region: " + (seen.empty() ? std::string("nothing") : seen);
    for (const auto& r : visual->report) *detail += "; " + r;
    *detail += ")";
  }
  s.graphs_right += graph_right;
  s.graphs_right_when_parts_right += graph_right && right;
  if (in.process == nullptr) {
    s.fused_right += graph_right;
    s.fused_or_process_right += graph_right;
    return right;
  }
  // The Workbench's rule (pipeline FusionStage): when the camera saw no assembly, the
  // process structure stands for the visual one.
  if (!has_connection(graph))
    s.fused_or_process_right += assembly::isomorphic(
        assembly::LiaisonGraph::from_assembly(*in.process_assembly), truth_graph);
  const auto fused = assembly::fuse(graph, *in.process);
  if (!fused) {
    ++s.fusion_failures;  // and wrong in both fused columns
    if (detail) *detail += "; fusion failed: " + fused.error().message;
    return right;
  }
  const bool fused_right = assembly::isomorphic(fused->fused, truth_graph);
  s.fused_right += fused_right;
  if (has_connection(graph)) s.fused_or_process_right += fused_right;
  if (detail)
    *detail += "; fused " +
               (fused->fused.empty() ? std::string("(none)") : fused->fused.print("; ")) +
               (fused_right ? " [right]" : " [wrong]");
  return right;
}

}  // namespace

PlacedAssemblyRun evaluate_placed_assemblies(const perception::ObjectRecogniser& recogniser,
                                             const PlacedAssemblyOptions& options,
                                             const EvaluationProgress& progress) {
  PlacedAssemblyRun run;
  std::vector<perception::Expectation> previous;
  std::optional<assembly::ProcessStructure> previous_process;
  std::optional<assembly::Assembly> previous_assembly;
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
    const auto built = assembly::parse_assembly(assembly->notation);
    if (!built) continue;
    const auto truth = assembly_truth(scene, *assembly);
    const auto truth_graph = assembly::LiaisonGraph::from_assembly(*built);
    const cv::Mat mask = assembly_mask(scene, *assembly);
    auto process = pipeline::process_structure(*built, "placed");
    const auto mode = [&](const char* name, PlacedAssemblyScores& s,
                          const std::vector<perception::Expectation>& e,
                          const assembly::ProcessStructure* p, const assembly::Assembly* a) {
      std::string detail;
      const bool right = score(s, truth, {recogniser.recognise(scene.image, e), p, a}, mask,
                               truth_graph, options, options.details ? &detail : nullptr);
      if (options.details)
        run.details.push_back("scene " + std::to_string(index) + " " + assembly->notation + " " +
                              name + (right ? " (parts right)" : " (parts wrong)") + ": " + detail);
      return right;
    };
    const bool without = mode("without", run.without, {}, nullptr, nullptr);
    const bool with = mode("with", run.with, *expected, &process, &*built);
    mode("wrong", run.misled, previous, previous_process ? &*previous_process : nullptr,
         previous_assembly ? &*previous_assembly : nullptr);
    previous = *expected;
    previous_process = std::move(process);
    previous_assembly = *built;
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
  out +=
      "expectations  parts  found  recall  named right  accuracy  assemblies right  "
      "graph right  fused right  fused or process\n";
  const auto share = [&](int n) { return run.placements ? n / double(run.placements) : 0.0; };
  const auto row = [&](const char* name, const PlacedAssemblyScores& s) {
    std::snprintf(line, sizeof line,
                  "%-12s  %5d  %5d  %6.3f  %11d  %8.3f  %5d (%.3f)     %3d (%.3f)  %3d (%.3f)  "
                  "%3d (%.3f)\n",
                  name, s.parts.objects(), s.parts.matched(), s.parts.recall(),
                  static_cast<int>(s.parts.accuracy() * s.parts.matched() + 0.5),
                  s.parts.accuracy(), s.assemblies_right, share(s.assemblies_right), s.graphs_right,
                  share(s.graphs_right), s.fused_right, share(s.fused_right),
                  s.fused_or_process_right, share(s.fused_or_process_right));
    out += line;
  };
  row("without", run.without);
  row("with", run.with);
  row("wrong", run.misled);
  std::snprintf(line, sizeof line,
                "\nright only with the expectations: %d; right only without: %d\n"
                "graph right among the assemblies with every part right: %d of %d (without), "
                "%d of %d (with), %d of %d (wrong)\n"
                "fusion failures: %d (with), %d (wrong)\n",
                run.turned_right, run.turned_wrong, run.without.graphs_right_when_parts_right,
                run.without.assemblies_right, run.with.graphs_right_when_parts_right,
                run.with.assemblies_right, run.misled.graphs_right_when_parts_right,
                run.misled.assemblies_right, run.with.fusion_failures, run.misled.fusion_failures);
  out += line;
  std::snprintf(line, sizeof line,
                "assemblies right without: %.3f\nassemblies right with: %.3f\n"
                "fused graphs right without: %.3f\nfused graphs right with: %.3f\n",
                share(run.without.assemblies_right), share(run.with.assemblies_right),
                share(run.without.fused_right), share(run.with.fused_right));
  out += line;
  return out;
}

}  // namespace werkbank::eval
