// Visual fusion in the Workbench (thesis §7.2-7.4): a placed assembly that the two-camera
// session draws assembled (sim/two_camera_session.hpp) is one table object, that assembly, at
// the table stage (TableObjectStage with the 2.5D mapping), and fusion gets its liaison graph
// as the visual structure.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::pipeline {
namespace {

// A plan's session by person 301, seed 1.
sim::TwoCameraSession session_of(const std::string& plan_text) {
  auto plan = assembly::parse_plan(plan_text, "plan");
  EXPECT_TRUE(plan) << plan.error().message;
  auto session = sim::script_two_camera_session(*plan, sim::SimPerson::random(301, 1), 1, {});
  EXPECT_TRUE(session) << session.error().message;
  return std::move(session).value();
}

// The demo propeller: red round bolt, wood bar3, yellow cube.
sim::TwoCameraSession propeller_session() {
  std::ifstream in(data_file("plans/demo-propeller.plan"));
  std::stringstream text;
  text << in.rdbuf();
  return session_of(text.str());
}

// What the table stage sees in the session's last frame.
std::vector<reasoning::TableObject> seen_last(const sim::TwoCameraSession& session,
                                              const TableCameraOptions& options = {}) {
  auto created = TableObjectStage::create(options);
  EXPECT_TRUE(created) << created.error().message;
  if (!created) return {};
  auto stage = std::move(created).value();
  const cv::Mat image = sim::render_session_table_frame(session, session.frame_count() - 1);
  return stage.process(Image{1.0, image, Camera::table}, 1.0).at(0).table.objects;
}

// The last frame shows the placed propeller: its three parts stacked (the cube under the bar,
// the bolt standing in a hole of the bar, seen as its head). The table stage sees one object,
// an assembly: the bolt in the bar. The cube under the bar shows only its corners, which the
// recogniser does not find (nor with the §7.3 expectations), and fusion, which inserts small
// parts only, does not add it
// (VisualFusion.TheWorkbenchStoresTheFusedAssemblyWithItsVisualGraph). Without the mapping,
// the parts seen are two table objects.
TEST(VisualFusion, APlacedAssemblyDrawnAssembledIsOneGraphAtTheTableStage) {
  const auto session = propeller_session();
  ASSERT_EQ(session.placed.size(), 1u);
  const auto& last = session.frames.back().table;
  ASSERT_EQ(last.size(), 3u);
  EXPECT_EQ(last[0].type, "cube");  // drawn first: at the bottom
  EXPECT_EQ(last[2].type, "round-bolt");
  EXPECT_TRUE(last[2].standing);
  EXPECT_EQ(last[0].table_xy, last[2].table_xy);  // the bolt stands over the cube
  const auto seen = seen_last(session);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].assembly, "[red-round-bolt wood-bar3]");
  TableCameraOptions parts_only;
  parts_only.assemblies = false;
  EXPECT_EQ(seen_last(session, parts_only).size(), 2u);
}

// The session's table images into a Workbench with a table camera (what `werkbank run --table
// DIR` configures): the parts picked one by one, then the propeller put down, seen as the bolt
// in the bar. The symbolic layer takes it as placed, and fusion gets the camera's bolt in the
// bar as the visual graph. Fusion inserts only small parts the camera missed (thesis p. 141:
// ring, rhomb nut), so the stored graph is the camera's, without the hidden cube that the
// process structure has: what the table camera costs (docs/results.md).
TEST(VisualFusion, TheWorkbenchStoresTheFusedAssemblyWithItsVisualGraph) {
  const auto session = propeller_session();
  WorkbenchOptions options;
  auto memory = load_part_memory_options("");
  ASSERT_TRUE(memory) << memory.error().message;
  options.memory = *memory;
  options.stages.table_camera = true;
  auto created = Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto bench = std::move(created).value();
  std::vector<StoredAssembly> stored;
  bench.subscribe([&](const WorkbenchEvent& e) {
    if (e.kind == WorkbenchEvent::Kind::stored) stored.push_back(e.stored);
  });
  for (int f = 0; f < session.frame_count(); f += 3)
    ASSERT_TRUE(bench.push(Image{session.frames[static_cast<size_t>(f)].t,
                                 sim::render_session_table_frame(session, f), Camera::table}));
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].visual_lines, (std::vector<std::string>{"red-round-bolt - wood-bar3"}));
  EXPECT_EQ(stored[0].liaison_lines, stored[0].visual_lines);
  EXPECT_EQ(stored[0].process_lines,
            (std::vector<std::string>{"red-round-bolt#1 - wood-bar3#2 - yellow-cube#3"}));
}

// One table, two cameras (docs/streams.md): the simulator draws the person camera's hands
// over the table camera's image by the homography the Workbench maps tracked hands with.
TEST(VisualFusion, TheSimulatorAndTheWorkbenchShareThePersonCamerasHomography) {
  EXPECT_EQ(sim::TwoCameraSessionOptions{}.person_to_table, TableCameraOptions{}.person_to_table);
}

}  // namespace
}  // namespace werkbank::pipeline
