// The regions stream (perception/regions_io.hpp): the line of docs/streams.md, round trips, errors.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "werkbank/perception/skin/skin_regions.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"

namespace werkbank::perception {
namespace {

TEST(RegionsStream, ReadsDesignsExampleLine) {
  auto r = parse_regions_line(
      R"({"t":0.04,"stream":"regions","regions":[{"cx":64.9,"cy":62.1,"area":240,"bbox":[56,54,17,17],"face":false}]})");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->has_value());
  const RegionsFrame& f = **r;
  EXPECT_DOUBLE_EQ(f.t, 0.04);
  ASSERT_EQ(f.regions.size(), 1u);
  EXPECT_DOUBLE_EQ(f.regions[0].cx, 64.9);
  EXPECT_DOUBLE_EQ(f.regions[0].cy, 62.1);
  EXPECT_DOUBLE_EQ(f.regions[0].area, 240);
  EXPECT_EQ(f.regions[0].x, 56);
  EXPECT_EQ(f.regions[0].height, 17);
  EXPECT_FALSE(f.regions[0].is_face);
  EXPECT_TRUE(f.regions[0].pixels.empty());
}

TEST(RegionsStream, WritesWhatItReads) {
  RegionsFrame f;
  f.t = 1.25;
  f.frame = "frame0031";
  f.training_pixels = 812;
  TrackerRegion a;
  a.cx = 10.5;
  a.cy = 20.25;
  a.area = 30;
  a.x = 8;
  a.y = 18;
  a.width = 5;
  a.height = 6;
  a.is_face = true;
  a.polygon = {{8, 18}, {12, 18}, {12, 23}, {8, 23}};
  f.regions.push_back(a);
  const std::string line = to_json_line(f);
  EXPECT_NE(line.find(R"("stream":"regions")"), std::string::npos) << line;
  EXPECT_NE(line.find(R"("bbox":[8,18,5,6])"), std::string::npos) << line;
  EXPECT_NE(line.find(R"("area":30,)"), std::string::npos) << line;
  auto back = parse_regions_line(line);
  ASSERT_TRUE(back && back->has_value()) << line;
  const auto& g = **back;
  EXPECT_EQ(g.frame, "frame0031");
  EXPECT_EQ(g.training_pixels, 812);
  ASSERT_EQ(g.regions.size(), 1u);
  EXPECT_DOUBLE_EQ(g.regions[0].cy, 20.25);
  EXPECT_TRUE(g.regions[0].is_face);
  EXPECT_EQ(g.regions[0].polygon, a.polygon);
  // The pixels are filled from the polygon: a 5 x 6 rectangle, border included.
  EXPECT_EQ(g.regions[0].pixels.size(), 30u);
}

TEST(RegionsStream, OtherStreamsPassAndBadLinesSayWhy) {
  auto hands = parse_regions_line(R"({"t":1,"stream":"hands","hands":[]})");
  ASSERT_TRUE(hands);
  EXPECT_FALSE(hands->has_value());
  auto event = parse_regions_line(R"({"t":1,"event":"activity","parent":"Connect"})");
  ASSERT_TRUE(event);
  EXPECT_FALSE(event->has_value());
  // The tracker's older input without "stream" is still a regions line.
  auto old = parse_regions_line(R"({"t":1,"regions":[{"cx":1,"cy":2,"pixels":[[1,2]]}]})");
  ASSERT_TRUE(old && old->has_value());
  EXPECT_EQ((**old).regions[0].pixels.size(), 1u);
  struct Case {
    const char* line;
    const char* reason;
  };
  const Case cases[] = {
      {R"({"stream":"regions","regions":[]})", "no numeric \"t\""},
      {R"([1,2])", "not a JSON object"},
      {R"({"t":0,"stream":"regions"})", "a regions line needs \"regions\":[{\"cx\":…,\"cy\":…}]"},
      {R"({"t":0,"stream":"regions","regions":[{"cx":1}]})",
       "region 1 has no numeric \"cx\" and \"cy\""},
      {R"({"t":0,"stream":"regions","regions":[{"cx":1,"cy":1,"bbox":[1,2,3]}]})",
       "region 1: \"bbox\" must be [x,y,width,height]"},
      {R"({"t":0,"stream":"regions","regions":[{"cx":1,"cy":1},{"cx":1,"cy":1,"face":1}]})",
       "region 2: \"face\" must be true/false"},
      {R"({"t":0,"stream":"regions","regions":[{"cx":1,"cy":1,"polygon":[[1]]}]})",
       "region 1: \"polygon\" must be an array of [x,y]"},
  };
  for (const auto& c : cases) {
    auto r = parse_regions_line(c.line);
    ASSERT_FALSE(r) << c.line;
    EXPECT_EQ(r.error().message, c.reason) << c.line;
  }
  EXPECT_EQ(parse_regions_line("{").error().message.rfind("not valid JSON (", 0), 0u);
}

TEST(RegionsStream, ASegmentedDiscBecomesOneRegionWithItsContour) {
  cv::Mat mask = cv::Mat::zeros(60, 80, CV_8U);
  cv::circle(mask, {40, 30}, 10, cv::Scalar(255), -1);
  SkinFrame sf;
  sf.t = 0.08;
  sf.regions = extract_regions(mask, 50);
  sf.training_pixels = 0;
  const RegionsFrame f = regions_frame(sf, "frame0002");
  ASSERT_EQ(f.regions.size(), 1u);
  EXPECT_NEAR(f.regions[0].cx, 40.0, 0.01);
  EXPECT_NEAR(f.regions[0].cy, 30.0, 0.01);
  EXPECT_EQ(f.regions[0].x, 30);
  EXPECT_EQ(f.regions[0].width, 21);
  EXPECT_GE(f.regions[0].polygon.size(), 8u);
  // The polygon's pixels cover the disc's area within its outline's rounding.
  auto back = parse_regions_line(to_json_line(f));
  ASSERT_TRUE(back && back->has_value());
  const double area = (**back).regions[0].area;
  EXPECT_NEAR(static_cast<double>((**back).regions[0].pixels.size()), area, 0.1 * area);
  // The record is what its line reads back as: the Workbench's tracker (fed the record) and
  // `werkbank track -` (fed the line) see the same pixels.
  EXPECT_EQ(f.regions[0].pixels, (**back).regions[0].pixels);
  EXPECT_EQ(f.regions[0].polygon, (**back).regions[0].polygon);
}

}  // namespace
}  // namespace werkbank::perception
