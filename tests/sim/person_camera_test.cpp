// The generated person camera and the lighting ramp (sim/person_camera.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/written_folders.hpp"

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

// --- issue 28: a person camera outside the skin and hand models' family ----------------------

namespace {

// The mean colour of the skin pixels within 2 px of a point (B, G, R).
cv::Vec3d mean_near(const cv::Mat& f, std::array<double, 2> p) {
  cv::Vec3d sum(0, 0, 0);
  int n = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const auto px = f.at<cv::Vec3b>(static_cast<int>(std::lround(p[1])) + dy,
                                      static_cast<int>(std::lround(p[0])) + dx);
      for (int k = 0; k < 3; ++k) sum[k] += px[k];
      ++n;
    }
  return sum / n;
}

}  // namespace

TEST(SkinTones, TheDerivedTableOfRealSkinPixels) {
  auto tones = load_skin_tones();
  ASSERT_TRUE(tones) << tones.error().message;
  ASSERT_EQ(tones->size(), 6u);  // k = 6 (scripts/derive-skin-tones.py)
  double shares = 0;
  for (const auto& t : *tones) shares += t.share;
  EXPECT_NEAR(shares, 1.0, 0.001);
  // From dark to light: the darkest centre's red is 141.0, the lightest's 252.7.
  EXPECT_DOUBLE_EQ(tones->front().bgr[2], 141.0);
  EXPECT_DOUBLE_EQ(tones->back().bgr[2], 252.7);
  const auto bad = std::filesystem::path(::testing::TempDir()) / "werkbank_bad_tones.json";
  { std::ofstream(bad) << R"({"tones": [{"bgr": [1, 2], "sigma": [1, 1, 1], "share": 1}]})"; }
  auto refused = load_skin_tones(bad);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("tone 1 needs bgr [3]"), std::string::npos);
}

// Done when (issue 28): two persons with different skin tones. Each person's options come
// from the table; the same frame of the same movements, rendered for persons 1 and 2 of
// session 1, differs at the hand by tens of grey levels.
TEST(PersonCamera, TwoPersonsHaveDifferentSkinTones) {
  auto tones = load_skin_tones();
  ASSERT_TRUE(tones) << tones.error().message;
  const auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
  auto a = PersonCameraOptions::of_person(*tones, 1, 1);
  auto b = PersonCameraOptions::of_person(*tones, 2, 1);
  a.noise = b.noise = 0;
  const cv::Vec3d ha = mean_near(render_person_frame(seq, 0, a), seq.right[0]);
  const cv::Vec3d hb = mean_near(render_person_frame(seq, 0, b), seq.right[0]);
  // Person 1: skin (103.9, 139.4, 218.9) under a warmer light (gains 0.884, 0.969, 1.052);
  // person 2: (154.7, 183.3, 234.5), gains 0.979, 0.991, 0.998. At the right hand, in the
  // images: (87.9, 128.2, 219.7) against (145.3, 173.0, 223.4).
  EXPECT_NEAR(a.skin[0], 103.9, 0.1);
  EXPECT_NEAR(b.skin[0], 154.7, 0.1);
  EXPECT_NEAR(ha[0], 87.9, 0.1);
  EXPECT_NEAR(hb[0], 145.3, 0.1);
  EXPECT_GT(hb[0] - ha[0], 50);  // blue
  EXPECT_GT(hb[1] - ha[1], 40);  // green
  EXPECT_EQ(a.hand_shape, HandShape::palm_fingers);
  EXPECT_EQ(a.skin_things.size(), 4u);
  EXPECT_EQ(b.skin_things.size(), 3u);
  // Without a table: the earlier skin.
  EXPECT_EQ(PersonCameraOptions::of_person({}, 1, 1).skin, cv::Scalar(110, 140, 200));
}

// The earlier simulator's skin is still the default; the table's tones and the light's
// balance move the colours of skin and background alike; the skin varies per pixel.
TEST(PersonCamera, TheLightsBalanceAndThePerPixelVariation) {
  const auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
  PersonCameraOptions o;
  o.noise = 0;
  o.white_balance = cv::Scalar(0.8, 1.0, 1.1);  // warm light
  const cv::Mat warm = render_person_frame(seq, 0, o);
  EXPECT_EQ(warm.at<cv::Vec3b>(0, 0), cv::Vec3b(120, 125, 105));  // 150 x 0.8, 125, 95 x 1.1
  const auto hand = mean_near(warm, seq.right[0]);
  EXPECT_LT(hand[0], 0.82 * 110);
  EXPECT_GT(hand[2], 200);
  o.white_balance = cv::Scalar(1, 1, 1);
  o.skin_variation = cv::Scalar(8, 8, 8);
  const cv::Mat varied = render_person_frame(seq, 0, o);
  cv::Mat patch = varied(
      cv::Rect(static_cast<int>(seq.right[0][0]) - 2, static_cast<int>(seq.right[0][1]) - 2, 5, 5));
  cv::Scalar mean, sd;
  cv::meanStdDev(patch, mean, sd);
  // The 5 x 5 patch at the hand's centre: σ 8.80, 6.13, 8.08 (the shading adds little there).
  EXPECT_NEAR(sd[0], 8.80, 0.01);
  EXPECT_NEAR(sd[1], 6.13, 0.01);
  EXPECT_NEAR(sd[2], 8.08, 0.01);
}

// The hands are a palm with fingers pointing away from the elbow, not discs: a finger reaches
// 14 px from the hand's position, where a disc of 9 px does not; the turn moves the fingers.
TEST(PersonCamera, HandsWithPalmAndFingersThatTurn) {
  auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
  PersonCameraOptions o;
  o.noise = 0;
  o.hand_shape = HandShape::palm_fingers;
  const auto hand = seq.right[0];
  const double a = std::atan2(hand[1] - 40.0, hand[0] - 142.0);
  // Skin (reddish, not the blue-grey background) at `along` px in direction `angle` from the
  // hand's position and 1.4 px beside it: the middle of the third finger.
  auto skin_at = [&](const cv::Mat& f, double along, double angle) {
    const double x = hand[0] + along * std::cos(angle) - 1.4 * std::sin(angle);
    const double y = hand[1] + along * std::sin(angle) + 1.4 * std::cos(angle);
    const auto px =
        f.at<cv::Vec3b>(static_cast<int>(std::lround(y)), static_cast<int>(std::lround(x)));
    return px[2] > 150 && px[2] > px[0] + 40;
  };
  PersonCameraOptions discs;
  discs.noise = 0;
  EXPECT_FALSE(skin_at(render_person_frame(seq, 0, discs), 12, a));
  const cv::Mat straight = render_person_frame(seq, 0, o);
  EXPECT_TRUE(skin_at(straight, 12, a));
  EXPECT_FALSE(skin_at(straight, 12, a + 1.2));
  seq.right_turn.assign(static_cast<size_t>(seq.frames()), 1.2);
  const cv::Mat turned = render_person_frame(seq, 0, o);
  EXPECT_FALSE(skin_at(turned, 12, a));
  EXPECT_TRUE(skin_at(turned, 12, a + 1.2));
}

// Skin-coloured things at the image's sides, where no hand goes at rest.
TEST(PersonCamera, SkinColouredThingsInTheBackground) {
  const auto seq = generate_construction_sequence(SimPerson::random(7, 1), 1);
  PersonCameraOptions o;
  o.noise = 0;
  const cv::Mat plain = render_person_frame(seq, 0, o);
  o.skin_things = {cv::Scalar(106, 144, 209), cv::Scalar(132, 164, 223)};
  const cv::Mat cluttered = render_person_frame(seq, 0, o);
  int changed_left = 0, changed_right = 0, changed_middle = 0;
  for (int y = 0; y < plain.rows; ++y)
    for (int x = 0; x < plain.cols; ++x) {
      if (plain.at<cv::Vec3b>(y, x) == cluttered.at<cv::Vec3b>(y, x)) continue;
      (x < 45 ? changed_left : x >= 147 ? changed_right : changed_middle)++;
    }
  EXPECT_EQ(changed_left, 125);  // pixels of the first thing
  EXPECT_EQ(changed_right, 162);
  EXPECT_EQ(changed_middle, 0);
}

// `werkbank sim person --world 2`: issue 28's person camera, and the true hand positions
// beside the frames (for scripts/score-sim-hands.py).
TEST(PersonCamera, AFolderOfTheNewWorldWithTheHandsTruth) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "werkbank_person_world2";
  std::filesystem::remove_all(dir);
  PersonFolder folder{dir.string(), "Screw L", 7, 1, 2};
  auto text = write_person_folder(folder);
  ASSERT_TRUE(text) << text.error().message;
  std::ifstream truth(dir / "hands-truth.jsonl");
  std::string first, line;
  std::getline(truth, first);
  int lines = 1;
  while (std::getline(truth, line)) ++lines;
  EXPECT_EQ(first.rfind("{\"frame\":0,\"left\":[", 0), 0u) << first;
  EXPECT_TRUE(std::filesystem::exists(dir / "frame0000.png"));
  EXPECT_TRUE(std::filesystem::exists(
      dir / ("frame" + std::string(4 - std::to_string(lines - 1).size(), '0') +
             std::to_string(lines - 1) + ".png")));
  folder.world = 3;
  auto refused = write_person_folder(folder);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "--world must be 1 or 2");
}
