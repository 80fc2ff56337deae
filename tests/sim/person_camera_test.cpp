// The generated person camera and the lighting ramp (sim/person_camera.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "werkbank/sim/person_camera.hpp"

using namespace werkbank::sim;

TEST(PersonCamera, HandsAndFaceAreShadedSkinOnTheBackground) {
  const auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
  PersonCameraOptions o;
  o.noise = 0;
  const cv::Mat f = render_person_frame(seq, 0, o);
  ASSERT_EQ(f.type(), CV_8UC3);
  EXPECT_EQ(f.cols, 192);
  EXPECT_EQ(f.rows, 144);
  const auto at = [&](std::array<double, 2> p) {
    return f.at<cv::Vec3b>(static_cast<int>(std::lround(p[1])),
                           static_cast<int>(std::lround(p[0])));
  };
  // The centre of a hand is the brightest skin: (110, 140, 200) less at most the shading of a
  // sub-pixel offset from the exact centre.
  for (const auto& p : {seq.left[0], seq.right[0], seq.face[0]}) {
    const auto px = at(p);
    EXPECT_NEAR(px[2], 200, 2);
    EXPECT_NEAR(px[1], 140, 2);
    EXPECT_NEAR(px[0], 110, 2);
  }
  // The corner is the background, 150, 125, 95 at the top row.
  EXPECT_EQ(f.at<cv::Vec3b>(0, 0), cv::Vec3b(150, 125, 95));
  // At 0.9 of a hand's radius the shading has darkened it by 0.3 x 0.81.
  const auto rim = at({seq.right[0][0] + 0.9 * o.hand_radius, seq.right[0][1]});
  EXPECT_NEAR(rim[2], 200 * (1 - 0.3 * 0.81), 12);
  // The hands move: the right hand is down at the table in the middle of its first Pick/Place.
  const int later = (seq.activities[0].start + seq.activities[0].end) / 2;
  EXPECT_GT(
      std::hypot(seq.right[later][0] - seq.right[0][0], seq.right[later][1] - seq.right[0][1]),
      10.0);
}

TEST(PersonCamera, WritesOneImagePerFrame) {
  auto seq = generate_construction_sequence(SimPerson::random(2, 1), 1);
  seq.left.resize(5);
  seq.right.resize(5);
  seq.face.resize(5);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "werkbank_person_camera";
  std::filesystem::remove_all(dir);
  auto n = write_person_frames(seq, {}, dir);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(*n, 5);
  const cv::Mat last = cv::imread((dir / "frame0004.png").string());
  EXPECT_EQ(last.cols, 192);
  EXPECT_FALSE(std::filesystem::exists(dir / "frame0005.png"));
}

TEST(LightingRamp, GainsAndBrightnessAtBothEnds) {
  cv::Mat grey(1, 1, CV_8UC3, cv::Scalar(100, 100, 100));
  const cv::Mat end = lighting_ramp_frame(grey, 1.0);
  const auto px = end.at<cv::Vec3b>(0, 0);
  EXPECT_EQ(px[0], 28);  // 100 * 0.5 * 0.55 = 27.5
  EXPECT_EQ(px[1], 41);  // 100 * 0.75 * 0.55 = 41.25
  EXPECT_EQ(px[2], 55);  // 100 * 0.55
  EXPECT_EQ(lighting_ramp_frame(grey, 0.0).at<cv::Vec3b>(0, 0)[0], 100);
}
