// The generated table camera (sim/table_camera.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "werkbank/sim/table_camera.hpp"

using namespace werkbank::sim;

namespace {

TableCameraOptions level(TableDifficulty d, std::uint64_t seed = 1) {
  TableCameraOptions o;
  o.difficulty = d;
  o.seed = seed;
  return o;
}

double polygon_area(const std::vector<cv::Point2f>& p) { return cv::contourArea(p); }

}  // namespace

TEST(TableCamera, TheSameSeedAndIndexGiveTheSameImage) {
  const auto a = render_table_scene(level(TableDifficulty::medium), 4);
  const auto b = render_table_scene(level(TableDifficulty::medium), 4);
  const auto c = render_table_scene(level(TableDifficulty::medium), 5);
  ASSERT_EQ(a.image.size(), cv::Size(640, 480));
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_L1), 0);
  EXPECT_EQ(a.parts.size(), b.parts.size());
}

TEST(TableCamera, CalibrationMapsTheBottomMiddleToTheTableOrigin) {
  const auto s = render_table_scene(level(TableDifficulty::easy), 0);
  const auto o = s.calibration.to_table(320, 480);
  EXPECT_NEAR(o[0], 0, 1e-9);
  EXPECT_NEAR(o[1], 0, 1e-9);
  // The top left corner: 320 px left (256 mm), 480 px away from the person (384 mm).
  const auto c = s.calibration.to_table(0, 0);
  EXPECT_NEAR(c[0], -256, 1e-9);
  EXPECT_NEAR(c[1], 384, 1e-9);
}

TEST(TableCamera, EasyPartsLieAloneFullyVisibleInTheirCatalogueColour) {
  for (int i = 0; i < 3; ++i) {
    const auto s = render_table_scene(level(TableDifficulty::easy), i);
    ASSERT_GE(s.parts.size(), 3u);
    EXPECT_LE(s.parts.size(), 6u);
    EXPECT_TRUE(s.assemblies.empty());
    for (const auto& p : s.parts) {
      EXPECT_DOUBLE_EQ(p.visible, 1.0) << p.type;
      // The part's pixels in the label map fill its box.
      EXPECT_EQ(cv::boundingRect(s.labels == p.id), p.box);
    }
    // Parts that lie alone do not touch: no two boxes overlap.
    for (std::size_t a = 0; a < s.parts.size(); ++a)
      for (std::size_t b = a + 1; b < s.parts.size(); ++b)
        EXPECT_EQ((s.parts[a].box & s.parts[b].box).area(), 0);
  }
  // A cube's face shows its colour beside the centre hole: find one over a few scenes.
  bool seen = false;
  for (int i = 0; i < 10 && !seen; ++i) {
    const auto s = render_table_scene(level(TableDifficulty::easy), i);
    for (const auto& p : s.parts) {
      if (p.type != "cube") continue;
      const cv::Moments m = cv::moments(s.labels == p.id, true);
      // 8 px right of the centre: between the centre hole (5 mm) and the rim.
      const cv::Vec3b px = s.image.at<cv::Vec3b>(static_cast<int>(m.m01 / m.m00),
                                                 static_cast<int>(m.m10 / m.m00) + 8);
      const int b = px[0], g = px[1], r = px[2];
      if (p.colour == "red") {
        EXPECT_TRUE(r > 150 && g < 70 && b < 70) << r << " " << g << " " << b;
      }
      if (p.colour == "blue") {
        EXPECT_TRUE(b > 130 && r < 60) << r << " " << g << " " << b;
      }
      if (p.colour == "green") {
        EXPECT_TRUE(g > 120 && r < 90 && b < 90) << r << " " << g << " " << b;
      }
      if (p.colour == "yellow") {
        EXPECT_TRUE(r > 180 && g > 160 && b < 70) << r << " " << g << " " << b;
      }
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
}

TEST(TableCamera, PartsHaveTheCatalogueSizes) {
  // A 3-hole bar: a stadium 75 x 20 mm = 55 * 20 + pi * 10^2 mm^2, at 0.8 mm per pixel.
  const double bar3 = (55 * 20 + 3.14159265 * 100) / (0.8 * 0.8);
  // A cube: 25 x 25 mm.
  const double cube = 25 * 25 / (0.8 * 0.8);
  int bars = 0, cubes = 0;
  for (int i = 0; i < 8; ++i) {
    const auto s = render_table_scene(level(TableDifficulty::easy), i);
    for (const auto& p : s.parts) {
      if (p.type == "bar3") {
        EXPECT_NEAR(polygon_area(p.polygon), bar3, 0.06 * bar3);
        ++bars;
      }
      if (p.type == "cube") {
        EXPECT_NEAR(polygon_area(p.polygon), cube, 0.08 * cube);
        ++cubes;
      }
    }
  }
  EXPECT_GT(bars, 0);
  EXPECT_GT(cubes, 0);
}

TEST(TableCamera, HardScenesHoldAssembliesWithPartlyHiddenPartsAndHands) {
  int hidden = 0, hands = 0, assemblies = 0;
  for (int i = 0; i < 5; ++i) {
    const auto s = render_table_scene(level(TableDifficulty::hard), i);
    hands += s.hand;
    for (const auto& a : s.assemblies) {
      ++assemblies;
      ASSERT_GE(a.parts.size(), 2u);
      EXPECT_EQ(a.notation.front(), '(');
      for (int id : a.parts)
        if (s.parts[static_cast<std::size_t>(id - 1)].visible < 0.9) ++hidden;
    }
  }
  EXPECT_GE(assemblies, 2);
  EXPECT_GT(hidden, 0);
  EXPECT_GT(hands, 0);
}

TEST(TableCamera, VocLabelsNameTypeAndColourAndTheVisibleBox) {
  const auto s = render_table_scene(level(TableDifficulty::easy), 0);
  const std::string xml = table_scene_voc_xml(s, "0000.png");
  const auto& p = s.parts.front();
  EXPECT_NE(xml.find("<name>" + p.type + " " + p.colour + "</name>"), std::string::npos);
  EXPECT_NE(xml.find("<xmin>" + std::to_string(p.box.x) + "</xmin>"), std::string::npos);
  EXPECT_NE(xml.find("<width>640</width>"), std::string::npos);
  const std::string json = table_scene_truth_json(s, "0000.png");
  EXPECT_NE(json.find("\"image_to_table\""), std::string::npos);
}

TEST(TableCamera, DifficultyWordsRoundTrip) {
  for (auto d : {TableDifficulty::easy, TableDifficulty::medium, TableDifficulty::hard})
    EXPECT_EQ(table_difficulty_from_string(to_string(d)), d);
  EXPECT_FALSE(table_difficulty_from_string("brutal"));
}
