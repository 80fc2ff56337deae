// The 2.5D mapping of table objects to syntactic assembly recognition (table_assembly.hpp),
// on hand-built detections drawn to the table camera's sizes (0.8 mm per pixel: a bar's hole
// pitch is 31.25 px, a bolt head's radius 12.5 px, a cube's side 31.25 px).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "werkbank/perception/objects/table_assembly.hpp"

using namespace werkbank::perception;

namespace {

constexpr double kPi = 3.14159265358979323846;

ObjectHypothesis object(std::string type, std::string colour, std::vector<cv::Point2d> outline,
                        std::vector<cv::Point2d> holes = {}) {
  ObjectHypothesis h;
  h.type = std::move(type);
  h.colour = std::move(colour);
  h.confidence = 1;
  std::vector<cv::Point> points;
  for (const auto& p : outline) points.emplace_back(std::lround(p.x), std::lround(p.y));
  cv::convexHull(points, h.hull);
  h.box = cv::boundingRect(h.hull);
  const cv::Moments m = cv::moments(h.hull);
  h.centre = {m.m10 / m.m00, m.m01 / m.m00};
  h.holes = std::move(holes);
  return h;
}

std::vector<cv::Point2d> circle(cv::Point2d c, double r) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < 24; ++i)
    out.push_back(c + r * cv::Point2d(std::cos(2 * kPi * i / 24), std::sin(2 * kPi * i / 24)));
  return out;
}

std::vector<cv::Point2d> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A square of side `side` centred at `c`, turned by `angle`.
std::vector<cv::Point2d> square(cv::Point2d c, double side, double angle) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < 4; ++i) {
    const double a = angle + kPi / 4 + kPi / 2 * i;
    out.push_back(c + side / std::sqrt(2.0) * cv::Point2d(std::cos(a), std::sin(a)));
  }
  return out;
}

}  // namespace

// A round bolt standing in the left hole of a bar3 whose left end its head covers, over a
// cube turned under the bar: the cube and the bar lie under the head, the cube (a nut) ends
// the bolt, and the bar's grid is found from its two visible holes.
TEST(TableAssembly, StandingBoltThroughABarIntoACube) {
  const cv::Point2d head(200, 200);
  const std::vector<ObjectHypothesis> objects{
      object("cube", "blue", square(head, 31.25, 0.6)),
      object("bar3", "wood", rectangle(205, 187.5, 275, 212.5), {{231.25, 200}, {262.5, 200}}),
      object("round-bolt", "red", circle(head, 12.5)),
  };
  auto r = recognise_table_assembly(objects);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->cluster.parts.size(), 3u);
  EXPECT_TRUE(r->cluster.parts[2].standing);
  EXPECT_EQ(r->cluster.parts[1].layer, 0);  // the bar
  EXPECT_EQ(r->cluster.parts[0].layer, 1);  // the cube, a nut part, last
  // The bar's centre moved so that its left hole is at the head.
  EXPECT_NEAR(r->cluster.parts[1].x, 231.25, 0.2);  // the outline is rounded to pixels
  EXPECT_EQ(r->recognition.graph.print(), "red-round-bolt - wood-bar3 - blue-cube");
  ASSERT_TRUE(r->recognition.structure.has_value());
  EXPECT_EQ(r->recognition.structure->notation(), "(red-round-bolt wood-bar3 blue-cube)");
  EXPECT_TRUE(r->recognition.unexplained.empty());
}

// A hexagon bolt lying with its head to the right and a cube screwed on its thread's end
// (covering it), and a bar lying beyond the head: the head end is the wider one, the cube is
// on the axis within reach, the bar behind the head is not on the bolt.
TEST(TableAssembly, CubeOnALyingBolt) {
  auto bolt_outline = circle({300, 100}, 12.5);
  for (const auto& p : rectangle(241.9, 95, 290, 105)) bolt_outline.push_back(p);
  const std::vector<ObjectHypothesis> objects{
      object("hexagon-bolt", "yellow", bolt_outline),
      object("cube", "green", square({257.5, 100}, 31.25, 0)),
      object("bar3", "wood", rectangle(330, 60, 355, 154)),
  };
  auto r = recognise_table_assembly(objects);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& bolt = r->cluster.parts[0];
  EXPECT_FALSE(bolt.standing);
  EXPECT_NEAR(bolt.x, 312.5, 1.0);  // the head's outer end
  EXPECT_NEAR(bolt.axis_x, -1.0, 1e-3);
  EXPECT_EQ(r->recognition.graph.print(), "yellow-hexagon-bolt - green-cube");
  EXPECT_EQ(r->recognition.unexplained, std::vector<int>{2});
}

// What the camera cannot explain stays unexplained, and a type outside the catalogue (a LEGO
// brick) is left out with a reason.
TEST(TableAssembly, ForeignTypesAreLeftOutAndBadOptionsNamed) {
  const std::vector<ObjectHypothesis> objects{
      object("2x4", "red", rectangle(0, 0, 40, 20)),
      object("cube", "red", square({100, 100}, 31.25, 0)),
  };
  auto r = recognise_table_assembly(objects);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->from, std::vector<int>{1});
  EXPECT_EQ(r->report.front(), "object 0 (2x4) is no catalogue part and is left out");
  EXPECT_EQ(r->recognition.graph.print(), "red-cube");
  TableAssemblyOptions o;
  o.mm_per_pixel = 0;
  EXPECT_EQ(recognise_table_assembly(objects, o).error().message,
            "table_assembly.mm_per_pixel must be > 0, got 0");
}
