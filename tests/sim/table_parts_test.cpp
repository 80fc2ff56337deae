// render_table_parts (sim/table_camera.hpp): exactly the parts given, where the table
// coordinates put them in the image.
#include <gtest/gtest.h>

#include "werkbank/sim/table_camera.hpp"

namespace werkbank::sim {
namespace {

TEST(TableParts, ThePartsGivenLieWhereTheirTableCoordinatesSay) {
  TableCameraOptions options;
  options.mm_per_pixel = 1.5;
  options.difficulty = TableDifficulty::easy;
  // From the origin (350, 60) at the bottom middle: (350, 300) is 160 px above it, (500, 120)
  // 100 px right and 40 px up; a part of an unknown type is not drawn.
  const auto scene = render_table_parts(options,
                                        {{"cube", "red", {350, 300}, 0},
                                         {"spaceship", "red", {0, 0}, 0},
                                         {"round-bolt", "yellow", {500, 120}, 0}},
                                        {350, 60});
  ASSERT_EQ(scene.parts.size(), 2u);
  EXPECT_FALSE(scene.hand);
  EXPECT_TRUE(scene.assemblies.empty());
  const auto centre = [](const cv::Rect& r) {
    return std::array<double, 2>{r.x + r.width / 2.0, r.y + r.height / 2.0};
  };
  EXPECT_EQ(scene.parts[0].type, "cube");
  EXPECT_NEAR(centre(scene.parts[0].box)[0], 320, 2);
  EXPECT_NEAR(centre(scene.parts[0].box)[1], 320, 2);
  EXPECT_NEAR(scene.parts[0].table_xy[0], 350, 1e-9);
  EXPECT_NEAR(scene.parts[0].table_xy[1], 300, 1e-9);
  EXPECT_EQ(scene.parts[1].colour, "yellow");
  EXPECT_NEAR(scene.parts[1].table_xy[0], 500, 1e-9);
  EXPECT_NEAR(scene.parts[1].table_xy[1], 120, 1e-9);
  // The cube's pixels are red (BGR), the table's are not.
  const auto cube = scene.image.at<cv::Vec3b>(320, 320);
  EXPECT_GT(cube[2], cube[0] + 40);
  EXPECT_EQ(scene.labels.at<std::uint16_t>(320, 320), 1);
  EXPECT_EQ(scene.labels.at<std::uint16_t>(20, 20), 0);
}

}  // namespace
}  // namespace werkbank::sim
