// Generated construction sequences (thesis p. 105) and their skin regions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "werkbank/sim/activity_generator.hpp"

using namespace werkbank::sim;

TEST(ActivityGenerator, TheThesisTestSequence) {
  const auto person = SimPerson::random(3, 1);
  const auto seq = generate_construction_sequence(person, 5, "Screw LR");
  ASSERT_EQ(seq.activities.size(), 6u);  // 3 Pick, 2 Connect, 1 Place
  EXPECT_EQ(seq.segments.size(), 12u);   // 12 child models
  EXPECT_EQ(seq.activities[0].parent, kPickPlaceR);
  EXPECT_EQ(seq.activities[1].parent, kPickPlaceL);
  EXPECT_EQ(seq.activities[2].connect_type, "Put");
  EXPECT_EQ(seq.activities[4].connect_type, "Screw LR");
  EXPECT_EQ(seq.activities[5].parent, kPickPlaceR);
  EXPECT_EQ(seq.segments[0].child, "Hand down R");
  EXPECT_EQ(seq.segments[5].child, "Move away");
  for (size_t i = 1; i < seq.segments.size(); ++i)
    EXPECT_LE(seq.segments[i - 1].end, seq.segments[i].start);
  EXPECT_EQ(seq.left.size(), seq.right.size());
  // Hand down moves the hand towards the table (image y grows).
  const auto& d = seq.segments[0];
  EXPECT_GT(seq.right[d.end - 1][1] - seq.right[d.start][1], 30);
  // At the Connect the hands come close.
  const auto& a = seq.segments[4];
  EXPECT_LT(std::hypot(seq.left[a.end - 1][0] - seq.right[a.end - 1][0],
                       seq.left[a.end - 1][1] - seq.right[a.end - 1][1]),
            25);
}

TEST(ActivityGenerator, IsReproducibleAndVaries) {
  const auto p = SimPerson::random(4, 2);
  EXPECT_EQ(SimPerson::random(4, 2).speed, p.speed);
  EXPECT_NE(SimPerson::random(5, 2).speed, p.speed);
  const auto a = generate_construction_sequence(p, 1), b = generate_construction_sequence(p, 1);
  EXPECT_EQ(a.left, b.left);
  const auto c = generate_construction_sequence(p, 2);
  EXPECT_NE(a.left, c.left);
}

// Persons outside the training range lie outside it in speed, amplitude and pauses; both sides
// of each range occur among 40 of them.
TEST(ActivityGenerator, PersonsOutsideTheTrainingRange) {
  int slow = 0, fast = 0, small = 0, large = 0, short_pauses = 0, long_pauses = 0;
  for (int id = 1; id <= 40; ++id) {
    const auto p = SimPerson::outside_range(id, 2);
    EXPECT_TRUE((p.speed >= 0.6 && p.speed < 0.8) || (p.speed > 1.25 && p.speed <= 1.5)) << id;
    EXPECT_TRUE((p.amplitude >= 0.7 && p.amplitude < 0.85) ||
                (p.amplitude > 1.15 && p.amplitude <= 1.3))
        << id;
    EXPECT_TRUE((p.pause >= 0.3 && p.pause < 0.6) || (p.pause > 1.5 && p.pause <= 2.5)) << id;
    EXPECT_GE(p.jitter, 0.6);
    slow += p.speed < 0.8;
    fast += p.speed > 1.25;
    small += p.amplitude < 0.85;
    large += p.amplitude > 1.15;
    short_pauses += p.pause < 0.6;
    long_pauses += p.pause > 1.5;
  }
  for (int n : {slow, fast, small, large, short_pauses, long_pauses}) EXPECT_GE(n, 10);
}

TEST(ActivityGenerator, TheOtherScriptOrderScrewsFirst) {
  const auto seq =
      generate_construction_sequence(SimPerson::random(3, 1), 5, "Screw R", Script::screw_first);
  ASSERT_EQ(seq.activities.size(), 6u);
  EXPECT_EQ(seq.activities[0].parent, kPickPlaceR);
  EXPECT_EQ(seq.activities[1].parent, kPickPlaceL);
  EXPECT_EQ(seq.activities[2].connect_type, "Screw R");
  EXPECT_EQ(seq.activities[3].parent, kPickPlaceL);
  EXPECT_EQ(seq.activities[4].connect_type, "Put");
  EXPECT_EQ(seq.activities[5].parent, kPickPlaceR);
  EXPECT_EQ(seq.segments.size(), 12u);
}

TEST(ActivityGenerator, RegionsMergeAtTheConnect) {
  const auto seq = generate_construction_sequence(SimPerson::random(1, 1), 1, "Screw L");
  RegionOptions o;
  o.occlusion_rate = 0;
  const auto frames = render_regions(seq, o, 1);
  ASSERT_EQ(static_cast<int>(frames.size()), seq.frames());
  EXPECT_EQ(frames[0].size(), 3u);    // two hands and the face
  const int f = seq.segments[4].end;  // end of the Approach
  ASSERT_EQ(frames[f].size(), 2u);
  int both = 0;
  for (const auto& r : frames[f]) both += (r.sources & 3) == 3;
  EXPECT_EQ(both, 1);
  EXPECT_TRUE(frames[f][1].is_face || frames[f][0].is_face);
}

// --- issue 28: movements outside the trajectory models' family --------------------------------

namespace {

SimPerson via_person(int id) {
  auto p = SimPerson::random(id, 1);
  p.motion = SimPerson::Motion::via_points;
  p.jitter = 0;
  return p;
}

// The largest distance of the hand's path in [start, end) from the straight line between its
// ends (pixels).
double off_the_line(const std::vector<std::array<double, 2>>& hand, int start, int end) {
  const auto a = hand[static_cast<size_t>(start)], b = hand[static_cast<size_t>(end - 1)];
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  double most = 0;
  for (int i = start; i < end; ++i) {
    const auto p = hand[static_cast<size_t>(i)];
    most = std::max(most,
                    std::abs((b[0] - a[0]) * (a[1] - p[1]) - (a[0] - p[0]) * (b[1] - a[1])) / len);
  }
  return most;
}

}  // namespace

// The earlier simulator stays the default: straight minimum-jerk lines, no turns.
TEST(ActivityGenerator, TheEarlierMovementsStayTheDefault) {
  auto p = SimPerson::random(3, 1);
  p.jitter = 0;
  const auto seq = generate_construction_sequence(p, 5, "Screw LR");
  EXPECT_TRUE(seq.left_turn.empty());
  const auto& down = seq.segments[0];  // Hand down R
  EXPECT_LT(off_the_line(seq.right, down.start, down.end), 0.01);
}

// Via-points: the hand down curves off the straight line, goes beyond the place it ends at
// (overshoot) and comes back; the hands turn; they shake with tremor while they hold.
TEST(ActivityGenerator, ViaPointMovementsCurveOvershootAndTurn) {
  const auto seq = generate_construction_sequence(via_person(3), 5, "Screw LR");
  ASSERT_EQ(seq.activities.size(), 6u);
  ASSERT_EQ(seq.left_turn.size(), seq.left.size());
  ASSERT_EQ(seq.right_turn.size(), seq.right.size());
  const auto& down = seq.segments[0];                                      // Hand down R
  EXPECT_NEAR(off_the_line(seq.right, down.start, down.end), 1.40, 0.01);  // pixels
  double deepest = 0;
  for (int i = down.start; i < down.end; ++i)
    deepest = std::max(deepest, seq.right[static_cast<size_t>(i)][1]);
  EXPECT_NEAR(deepest - seq.right[static_cast<size_t>(down.end - 1)][1], 1.02, 0.01);
  double turn_min = 0, turn_max = 0;
  for (double t : seq.right_turn) {
    turn_min = std::min(turn_min, t);
    turn_max = std::max(turn_max, t);
  }
  EXPECT_NEAR(turn_min, -0.47, 0.01);  // radians
  EXPECT_NEAR(turn_max, 0.64, 0.01);
}

// Screwing (via_points): the strokes differ from turn to turn in amplitude and length.
TEST(ActivityGenerator, ScrewsOfVaryingAmplitudeAndRate) {
  auto person = via_person(3);
  person.tremor = 0;  // the strokes alone
  const auto seq = generate_construction_sequence(person, 5, "Screw L");
  const auto& screw = seq.activities[4];
  ASSERT_EQ(screw.connect_type, "Screw L");
  const auto& approach = seq.segments[static_cast<size_t>(screw.segments[0])];
  // The left hand's local maxima of y between the approach and the contact (the end of the
  // screwing): their heights and the frames between them.
  std::vector<double> peaks;
  std::vector<int> at;
  for (int i = approach.end + 1; i + 1 < screw.contact; ++i) {
    const double y = seq.left[static_cast<size_t>(i)][1];
    if (y > seq.left[static_cast<size_t>(i - 1)][1] &&
        y >= seq.left[static_cast<size_t>(i + 1)][1]) {
      peaks.push_back(y);
      at.push_back(i);
    }
  }
  // Seven strokes, 58.40 to 62.03 px deep, 4 to 13 images apart (a sinusoid: all alike).
  ASSERT_EQ(peaks.size(), 7u);
  EXPECT_NEAR(
      *std::max_element(peaks.begin(), peaks.end()) - *std::min_element(peaks.begin(), peaks.end()),
      62.03 - 58.40, 0.01);
  EXPECT_EQ(at, (std::vector<int>{228, 241, 249, 253, 263, 270, 282}));
}
