// `werkbank run --table` on a generated session (`werkbank sim session`): the demo propeller
// placed, drawn assembled in the table images, is stored fused with the table camera's visual
// liaison graph (the bolt standing in the bar; the cube under the bar is hidden) beside the
// process structure (VisualFusion.* in the pipeline tests show the same without the binary).
#include <filesystem>
#include <string>

#include "run_werkbank.hpp"

namespace werkbank::testing_support {
namespace {

TEST(VisualFusionCli, RunTableStoresAFusedAssemblyWithAVisualGraph) {
  const std::string dir = ::testing::TempDir() + "werkbank_cli_visual_fusion";
  std::filesystem::remove_all(dir);
  const auto sim = werkbank("sim session --plan " + std::string(WERKBANK_SOURCE_DIR) +
                            "/data/plans/demo-propeller.plan --seed 1 --out " + dir);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto run = werkbank("run --table " + dir + "/table --db " + dir + "/session.db");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(R"("liaison":["red-round-bolt - wood-bar3"],)"
                         R"("process":["red-round-bolt#1 - wood-bar3#2 - yellow-cube#3"],)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find(R"("visual":["red-round-bolt - wood-bar3"])"), std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("1 assembly stored"), std::string::npos) << run.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace werkbank::testing_support
