// Fusion (§7.2) of recognised clusters with the process the hands really give: the plan
// generate_plan makes for the assembly, run by reasoning's two-hand model, read as fusion
// reads it (process_structure) — not the truth handed to fusion as the process.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "../assembly/random_assemblies.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/recognition.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::assembly {
namespace {

// The same 300 random assemblies (seed 77) and occluded parts as
// AssemblyRecognitionEvaluation.RecoveryRates in tests/assembly; results.md quotes the numbers.
TEST(FusionOfRecognisedClusters, OneSmallPartOccludedThenFusedWithThePlansProcess) {
  testing_support::RandomAssemblies random(77);
  int occluded = 0, planned = 0, plan_builds_truth = 0, fused_ok = 0, truth_fused_ok = 0;
  for (int i = 0; i < 300; ++i) {
    const Assembly truth = random.complete(4 + i % 12);
    auto cluster = lay_out(truth);
    if (!cluster) continue;
    const LiaisonGraph expected = LiaisonGraph::from_assembly(truth);
    std::vector<std::size_t> small;
    for (std::size_t k = 0; k < cluster->parts.size(); ++k)
      if (is_small(cluster->parts[k].part)) small.push_back(k);
    // Draw as the recognition test does, so that the same parts are occluded.
    if (small.empty()) {
      random.rng()();  // the wrong-label draw of the recognition test
      continue;
    }
    ++occluded;
    Cluster seen = *cluster;
    const std::size_t gone = small[random.rng()() % small.size()];
    seen.parts.erase(seen.parts.begin() + static_cast<long>(gone));
    random.rng()();  // the wrong-label draw of the recognition test
    auto visual = recognise(seen);
    ASSERT_TRUE(visual.ok());
    auto plan = generate_plan(truth);
    if (!plan) continue;
    const auto run = reasoning::run_plan(*plan);
    if (!run.ok() || !run.result) continue;
    ++planned;
    plan_builds_truth += isomorphic(LiaisonGraph::from_assembly(*run.result), expected);
    auto fused = fuse(visual->graph, pipeline::process_structure(*run.result, "A"));
    fused_ok += fused && isomorphic(fused->fused, expected);
    // For comparison: the truth's liaison lines handed to fusion as a flat process.
    std::string truth_text;
    for (const auto& l : expected.line_texts()) truth_text += "built: " + l + "\n";
    auto truth_process = parse_process(truth_text);
    ASSERT_TRUE(truth_process.ok());
    auto truth_fused = fuse(visual->graph, *truth_process);
    truth_fused_ok += truth_fused && isomorphic(truth_fused->fused, expected);
  }
  std::printf(
      "  one small part occluded: %d clusters; a plan ran for %d (it builds the truth: %d)\n"
      "  ... fused with the plan's process (§7.2), = truth:     %d/%d\n"
      "  ... fused with the truth's lines as the process:      %d/%d\n",
      occluded, planned, plan_builds_truth, fused_ok, occluded, truth_fused_ok, occluded);
  EXPECT_EQ(occluded, 149);
  EXPECT_EQ(planned, occluded);
  EXPECT_EQ(plan_builds_truth, planned);
  // docs/results.md: 130 of 149 (margin 2 %, 3 clusters).
  EXPECT_GE(fused_ok, 130 - 3);
}

}  // namespace
}  // namespace werkbank::assembly
