// Trajectory files, feature frames (Eq. 5.2), the $1 baseline and Put/Screw post-processing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "werkbank/perception/activities/dollar_recogniser.hpp"
#include "werkbank/perception/activities/gesture_training.hpp"
#include "werkbank/perception/activities/put_screw.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

using namespace werkbank::perception;

TEST(TrajectoryIo, RoundTripsAnExample) {
  TrajectoryExample e{"circle", "s02", {{"speed", "fast"}}, {0, 0.1}, {{1, 2}, {3, 4}}, {}};
  auto back = parse_example_line(to_json_line(e), "mem");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->label, "circle");
  EXPECT_EQ(back->extra.at("speed"), "fast");
  EXPECT_EQ(back->right[1][1], 4);
  EXPECT_TRUE(back->left.empty());
}

TEST(TrajectoryIo, BadLinesNameTheirLine) {
  const auto path = std::filesystem::temp_directory_path() / "werkbank_traj_bad.jsonl";
  {
    std::ofstream out(path);
    out << R"({"label":"a","t":[0],"hands":{"right":[[1,2]]}})"
        << "\n"
        << R"({"label":"a","t":[0,1],"hands":{"right":[[1,2]]}})"
        << "\n";
  }
  auto r = read_examples(path);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find(":2:"), std::string::npos) << r.error().message;
  std::filesystem::remove(path);
}

TEST(TrajectoryIo, FuzzedLinesDoNotCrash) {
  std::mt19937 rng(11);
  const std::string base =
      R"({"label":"x","subject":"s","t":[0,1],"hands":{"right":[[1,2],[3,4]]}})";
  for (int i = 0; i < 2000; ++i) {
    std::string s = base;
    for (int e = 0; e < 1 + static_cast<int>(rng() % 4); ++e)
      s[rng() % s.size()] = static_cast<char>(rng() % 256);
    (void)parse_example_line(s, "fuzz");
  }
}

TEST(TrajectoryIo, TwoHandFeaturesAreEq52) {
  const auto f = two_hand_features({{0, 0}, {1, 2}}, {{10, 0}, {13, 4}});
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1], (std::vector<double>{1, 2, 3, 4, std::hypot(12.0, 2.0)}));
  EXPECT_EQ(f[0], (std::vector<double>{0, 0, 0, 0, 10}));
  const auto one = one_hand_features({{0, 0}, {0, 50}}, 3);  // 3 points, scaled to 100
  ASSERT_EQ(one.size(), 2u);
  EXPECT_DOUBLE_EQ(one[0][1], 50);
}

TEST(Dollar, ResamplesAndRecognises) {
  std::vector<Point2> circle, tri, line;
  for (int i = 0; i <= 40; ++i) {
    const double a = 2 * std::numbers::pi * i / 40;
    circle.push_back({std::cos(a) * 50, std::sin(a) * 50});
  }
  tri = {{0, 0}, {50, 80}, {100, 0}, {0, 0}};
  const auto r = DollarRecogniser::resample(tri, 64);
  ASSERT_EQ(r.size(), 64u);
  const double step = DollarRecogniser::path_length(tri) / 63;
  EXPECT_NEAR(std::hypot(r[1][0] - r[0][0], r[1][1] - r[0][1]), step, 1e-9);
  DollarRecogniser d;
  d.add_template("circle", circle);
  d.add_template("triangle", tri);
  std::vector<Point2> c2;
  for (const auto& p : circle) c2.push_back({p[0] * 0.5 + 7, p[1] * 0.6 - 3});
  EXPECT_EQ(d.recognise(c2).first, "circle");
  EXPECT_EQ(d.recognise({{0, 0}, {45, 85}, {95, 5}, {3, -2}}).first, "triangle");
}

// A spec listing x, y, vx, vy gets the position relative to the centroid (in the 100-unit box)
// before the velocities; a (vx, vy) spec only the velocities.
TEST(GestureFeatures, PositionsBesideVelocities) {
  GestureModelSet spec;
  spec.resample = 3;
  spec.features = {"x", "y", "vx", "vy"};
  TrajectoryExample e;
  e.right = {{0, 0}, {0, 50}};  // resampled to (0,0), (0,25), (0,50); scaled by 2
  const auto f = example_features(spec, e);
  ASSERT_EQ(f.size(), 2u);
  const std::vector<std::vector<double>> expected{{0, 0, 0, 50}, {0, 50, 0, 50}};
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(f[i].size(), 4u);
    for (size_t j = 0; j < 4; ++j) EXPECT_NEAR(f[i][j], expected[i][j], 1e-9) << i << " " << j;
  }
  spec.features = {"vx", "vy"};
  EXPECT_EQ(example_features(spec, e)[1].size(), 2u);
}

// The 1-NN baseline is scale- and translation-invariant but, unlike $1, not rotation-invariant:
// a line from left to right and one from bottom to top are different gestures to it.
TEST(NearestNeighbour, ScaleInvariantButNotRotated) {
  const std::vector<Point2> right{{0, 0}, {100, 0}}, up{{0, 0}, {0, 100}};
  const auto n = NearestNeighbourRecogniser::normalise({{10, 10}, {30, 10}});
  ASSERT_EQ(n.size(), 64u);
  EXPECT_NEAR(n.front()[0], -0.5, 1e-9);  // centroid at the origin, longer side 1
  EXPECT_NEAR(n.back()[0], 0.5, 1e-9);
  EXPECT_NEAR(n.front()[1], 0, 1e-9);
  NearestNeighbourRecogniser nn;
  nn.add_template("right", right);
  nn.add_template("up", up);
  const auto r = nn.recognise({{5, 5}, {8, 5.1}});  // a short, shifted stroke to the right
  EXPECT_EQ(r.first, "right");
  EXPECT_LT(r.second, 0.01);
  EXPECT_EQ(nn.recognise({{0, 0}, {0.2, 50}}).first, "up");
  EXPECT_EQ(nn.recognise({{0, 0}, {-100, 0}}).first, "up");  // reversed: nearer "up" (0.35 vs 0.5)
}

TEST(PutScrew, FourierFeaturesOfASinusoid) {
  // x_t = sin(2π 4 t / 32): |X_4| = 16, every other |X_k| = 0 (k = 0..16).
  std::vector<double> x(32), still(32, 0.0);
  for (int t = 0; t < 32; ++t) x[t] = std::sin(2 * std::numbers::pi * 4 * t / 32);
  const auto mag = dft_magnitudes(x);
  ASSERT_EQ(mag.size(), 17u);
  EXPECT_NEAR(mag[4], 16, 1e-9);
  EXPECT_NEAR(mag[3], 0, 1e-9);
  const auto f = connect_features(x, still, 25);
  // max - mean over k = 1..16: 16 - 16/16 = 15; a still hand: 0; duration 32/25 s.
  EXPECT_NEAR(f[0], 15, 1e-9);
  EXPECT_NEAR(f[1], 0, 1e-9);
  EXPECT_DOUBLE_EQ(f[2], 1.28);
}

TEST(PutScrew, NearestReferenceAndRejection) {
  std::vector<ConnectExample> ex{{"Put", {0, 0, 1}},      {"Put", {0.2, 0.2, 1.2}},
                                 {"Screw L", {10, 0, 3}}, {"Screw L", {12, 0.4, 3.4}},
                                 {"Screw R", {0, 11, 3}}, {"Screw LR", {10, 10, 3}}};
  const auto m = train_connect_classifier(ex, 1.5);
  ASSERT_EQ(m.references.size(), 4u);
  EXPECT_EQ(classify_connect(m, {0.1, 0.1, 1.1}).label, "Put");
  EXPECT_EQ(classify_connect(m, {11, 1, 3}).label, "Screw L");
  EXPECT_EQ(classify_connect(m, {10, 10.5, 3}).label, "Screw LR");
  EXPECT_EQ(classify_connect(m, {60, -40, 20}).label, "");  // too far from every reference
}

// The soak's growth: both recognisers kept every frame's vertical velocities for a Connect
// that reads only those since its Approach. Now a frame no pending Connect can ask for goes.
TEST(PutScrew, TheRecordingKeepsOnlyTheFramesSinceThePendingApproach) {
  ConnectRecording recording;
  for (int k = 0; k < 10; ++k) {  // no Approach pending: nothing is kept after a frame
    recording.push(k, -k);
    recording.keep_from(recording.frames());
    EXPECT_EQ(recording.kept(), 0u);
  }
  const int approach = 10;
  for (int k = 10; k < 15; ++k) {
    recording.push(k, -k);
    recording.keep_from(approach);
  }
  EXPECT_EQ(recording.frames(), 15);
  EXPECT_EQ(recording.kept(), 5u);
  const auto [left, right] = recording.since(approach);
  EXPECT_EQ(left, (std::vector<double>{10, 11, 12, 13, 14}));
  EXPECT_EQ(right, (std::vector<double>{-10, -11, -12, -13, -14}));
  EXPECT_EQ(recording.since(13).first, (std::vector<double>{13, 14}));
  recording.keep_from(recording.frames());  // the Connect came: all goes
  EXPECT_EQ(recording.kept(), 0u);
  EXPECT_EQ(recording.frames(), 15);
}
