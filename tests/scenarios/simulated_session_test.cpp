// The simulated session of `werkbank serve --sim` (scenarios/simulated_session.hpp): both
// cameras' sources, the plan to guide along, the table picture of the page; and the
// generated regions stream of `werkbank track --generate`.
#include <gtest/gtest.h>

#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/scenarios/person_camera.hpp"
#include "werkbank/scenarios/simulated_session.hpp"

namespace werkbank::scenarios {
namespace {

TEST(SimulatedSession, TheTableSessionAndThePersonCamera) {
  auto sources = simulated_session_sources(7);
  ASSERT_EQ(sources.size(), 2u);
  EXPECT_EQ(sources[0]->name(), "generated session 7");
  EXPECT_EQ(sources[0]->stream(), pipeline::StreamType::observations);
  EXPECT_EQ(sources[1]->name(), "simulated person 7");
  EXPECT_EQ(sources[1]->stream(), pipeline::StreamType::image);
  const auto first = sources[1]->next();
  ASSERT_TRUE(first.has_value());
  const auto& image = std::get<pipeline::Image>(*first);
  EXPECT_EQ(image.t, 0.0);
  EXPECT_EQ(image.bgr.cols, 192);
  EXPECT_EQ(image.bgr.rows, 144);
}

TEST(SimulatedSession, ThePlanBuildsAnAssembly) {
  const auto plan = simulated_plan(7);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_FALSE(plan->plan.steps.empty());
  EXPECT_GT(plan->first_step, 0.0);
}

TEST(SimulatedSession, TheTablePictureBoxesEachPartOfTheScene) {
  const auto painter = simulated_table_painter();
  reasoning::TableItem bolt{"p1", "red-round-bolt", false, {350, 300}};
  reasoning::TableItem far{"p2", "blue-cube", false, {5000, 300}};
  const auto picture = painter->paint({bolt, far});
  EXPECT_EQ(picture.image.cols, 640);
  EXPECT_EQ(picture.image.rows, 480);
  ASSERT_EQ(picture.parts.size(), 2u);
  EXPECT_EQ(picture.parts[0].id, "p1");
  EXPECT_EQ(picture.parts[0].label, "red-round-bolt");
  EXPECT_GT(picture.parts[0].box.area(), 0);
  EXPECT_EQ(picture.parts[1].box.area(), 0);  // outside the image
  // The origin lies at the image's bottom middle, 1.5 mm per pixel.
  const auto [u, v] = painter->pixel({350, 60});
  EXPECT_DOUBLE_EQ(u, 320.0);
  EXPECT_DOUBLE_EQ(v, 480.0);
  EXPECT_DOUBLE_EQ(painter->pixel({500, 210})[0], 420.0);
  EXPECT_DOUBLE_EQ(painter->pixel({500, 210})[1], 380.0);
  const auto box = picture.parts[0].box;
  const auto [bu, bv] = painter->pixel(bolt.position);
  EXPECT_TRUE(box.contains(cv::Point(static_cast<int>(bu), static_cast<int>(bv))));
}

TEST(GeneratedRegions, OneRegionsFrameAVideoFrame) {
  const auto stream = generated_regions_stream(3);
  ASSERT_GT(stream.size(), 25u);
  EXPECT_DOUBLE_EQ(stream[0].t, 0.0);
  EXPECT_DOUBLE_EQ(stream[25].t, 1.0);
  bool regions = false;
  for (const auto& frame : stream) regions = regions || !frame.regions.empty();
  EXPECT_TRUE(regions);
}

}  // namespace
}  // namespace werkbank::scenarios
