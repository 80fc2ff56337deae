// Generators run through the Workbench (scenarios/): a generated session read like a file.
#include <gtest/gtest.h>

#include <random>

#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/scenarios/generated_session.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::scenarios {
namespace {

using pipeline::Workbench;
using pipeline::WorkbenchOptions;

TEST(Sources, AGeneratedSessionIsASourceLikeAFile) {
  sim::GeneratorOptions options;
  options.noise = options.noise.scaled(0);
  auto source = generated_session_source(6, options);
  EXPECT_EQ(source->name(), "generated session 6");
  WorkbenchOptions wo;
  wo.memory = pipeline::load_part_memory_options("").value();
  auto workbench = Workbench::create(wo).value();
  workbench.add_source(std::move(source));
  ASSERT_TRUE(workbench.run().ok());
  // Without noise the detected actions are the plan's (sim/session_generator.hpp's truth).
  std::mt19937 rng(6);
  const auto truth = sim::generate_session(rng, options).truth;
  std::vector<sim::TruthAction> detected;
  for (const auto& e : workbench.scene().history)
    if (e.t >= options.start && e.kind != reasoning::ActionKind::fusion)
      detected.push_back(sim::comparable(e));
  EXPECT_EQ(detected, truth);
  EXPECT_FALSE(workbench.snapshot().stored.empty());
}

}  // namespace
}  // namespace werkbank::scenarios
