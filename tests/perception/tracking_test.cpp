// Kalman tracking, merged-region split (Fig. 5.2) and hand selection (thesis p. 97-100).
#include <gtest/gtest.h>

#include <cmath>

#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/sim/activity_generator.hpp"

using namespace werkbank::perception;

namespace {
TrackerRegion disc_region(double cx, double cy, double r, bool face = false) {
  TrackerRegion t;
  double sx = 0, sy = 0;
  for (int y = static_cast<int>(cy - r); y <= static_cast<int>(cy + r); ++y)
    for (int x = static_cast<int>(cx - r); x <= static_cast<int>(cx + r); ++x)
      if (std::hypot(x - cx, y - cy) <= r) {
        t.pixels.emplace_back(x, y);
        sx += x;
        sy += y;
      }
  t.cx = sx / t.pixels.size();
  t.cy = sy / t.pixels.size();
  t.area = static_cast<double>(t.pixels.size());
  t.is_face = face;
  return t;
}
TrackerRegion from_sim(const werkbank::sim::SimRegion& s) {
  TrackerRegion t;
  t.cx = s.cx;
  t.cy = s.cy;
  t.area = static_cast<double>(s.pixels.size());
  t.x = s.x;
  t.y = s.y;
  t.width = s.width;
  t.height = s.height;
  t.is_face = s.is_face && s.sources == 4;  // the face detector fires on the face alone
  t.pixels = s.pixels;
  return t;
}
}  // namespace

TEST(Tracking, ConstantAccelerationIsPredictedExactly) {
  KalmanFilter k(0, 0, 0.01, 0.5);
  // x = t²/2 (a = 1), y = 3t (v = 3).
  for (int t = 1; t <= 30; ++t) {
    k.predict();
    k.update(0.5 * t * t, 3.0 * t);
  }
  k.predict();
  EXPECT_NEAR(k.position()[0], 0.5 * 31 * 31, 0.05);
  EXPECT_NEAR(k.position()[1], 93.0, 0.05);
  EXPECT_NEAR(k.velocity()[0], 31.0, 0.05);
  EXPECT_NEAR(k.acceleration()[0], 1.0, 0.01);
}

TEST(Tracking, PerpendicularBisectorSplitsAMergedRegion) {
  // Fig. 5.2: a 10 x 1 bar of pixels x = 0..9 with previous centres (2,0) and (6,0): the
  // bisector x = 4 gives x = 0..3 (COM 1.5) to the first and 4..9 (COM 6.5) to the second.
  std::vector<std::pair<int, int>> px;
  for (int x = 0; x < 10; ++x) px.emplace_back(x, 0);
  auto [a, b] = HandTracker::split_by_bisector(px, {2, 0}, {6, 0});
  ASSERT_TRUE(a && b);
  EXPECT_DOUBLE_EQ((*a)[0], 1.5);
  EXPECT_DOUBLE_EQ((*b)[0], 6.5);
  auto [c, d] = HandTracker::split_by_bisector(px, {20, 0}, {30, 0});
  EXPECT_TRUE(c && !d);
}

TEST(Tracking, TwoFiltersOnOneRegionGetImaginaryCentres) {
  HandTracker tracker;
  for (int f = 0; f < 10; ++f) (void)tracker.step({disc_region(40, 50, 6), disc_region(80, 50, 6)});
  // The hands touch: one region; each filter must stay on its side.
  for (int f = 0; f < 5; ++f) {
    auto merged = disc_region(54, 50, 6);
    auto other = disc_region(66, 50, 6);
    merged.pixels.insert(merged.pixels.end(), other.pixels.begin(), other.pixels.end());
    merged.cx = 60;
    merged.area = static_cast<double>(merged.pixels.size());
    (void)tracker.step({merged});
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_TRUE(tracker.tracks()[0].merged);
  EXPECT_LT(tracker.tracks()[0].x, 60);
  EXPECT_GT(tracker.tracks()[1].x, 60);
}

TEST(Tracking, FiltersEndAfterMissesAndStartAnywhere) {
  TrackerOptions o;
  o.max_misses = 2;
  HandTracker tracker(o);
  (void)tracker.step({disc_region(20, 20, 4)});
  (void)tracker.step({disc_region(150, 100, 4)});  // out of the gate: a new filter
  EXPECT_EQ(tracker.tracks().size(), 2u);
  (void)tracker.step({});
  (void)tracker.step({});
  EXPECT_EQ(tracker.tracks().size(), 1u);  // the first missed 3 > 2 frames
  (void)tracker.step({});
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracking, HandsAreTheMovingTracksNotTheFace) {
  HandTracker tracker;
  HandsFrame h;
  for (int f = 0; f < 40; ++f) {
    const double s = std::sin(f / 5.0);
    // A static skin-coloured object, a face, and two moving hands.
    h = tracker.step({disc_region(10, 130, 5), disc_region(96, 18, 10, true),
                      disc_region(50 + 20 * s, 80, 7), disc_region(140 - 20 * s, 80 + 10 * s, 7)});
  }
  ASSERT_TRUE(h.left.valid && h.right.valid);
  EXPECT_NEAR(h.left.y, 80, 3);
  EXPECT_LT(h.left.x, h.right.x);
  EXPECT_GT(h.right.y, 65);
}

TEST(Tracking, TheBestTrackIsTheOneMovingHandNotTheFaceOrTheStaticObject) {
  HandTracker tracker;
  EXPECT_EQ(tracker.best_track(), nullptr);
  for (int f = 0; f < 30; ++f) {
    // A large static skin-coloured object from the start, a face, and one hand from frame 5.
    std::vector<TrackerRegion> regions{disc_region(30, 120, 15), disc_region(96, 18, 10, true)};
    if (f >= 5) regions.push_back(disc_region(100 + 2.0 * (f - 5), 80, 7));
    tracker.step(regions);
    const Track* best = tracker.best_track();
    ASSERT_NE(best, nullptr);
    EXPECT_FALSE(best->face);
    // The static object until the hand has lived and moved; then the hand.
    if (f >= 10) {
      EXPECT_NEAR(best->x, 100 + 2.0 * (f - 5), 2) << f;
    }
    if (f < 5) {
      EXPECT_NEAR(best->x, 30, 0.5) << f;
    }
  }
  tracker.step({});  // nothing seen this frame: no best track
  EXPECT_EQ(tracker.best_track(), nullptr);
}

TEST(Tracking, HandsKeepTheirIdentityThroughEveryMerge) {
  // Generated sequences: the hands merge at every Connect, are occluded now and then, and the
  // face moves. The hands' tracks must never change, and while both hands are visible the left
  // track stays nearer the true left hand — in every such frame, none skipped after an
  // occlusion. (While a hand is occluded its filter only predicts; a region too small for two
  // filters is not taken as a merge.)
  int merges = 0, both_visible = 0;
  // Persons 1-4 (seed 3) and the demo's person 201 (seed 9, Screw R).
  const std::vector<std::pair<int, std::uint64_t>> cases{{1, 3}, {2, 3}, {3, 3}, {4, 3}, {201, 9}};
  for (const auto& [p, seed] : cases) {
    const auto person = werkbank::sim::SimPerson::random(p, seed);
    const auto seq =
        werkbank::sim::generate_construction_sequence(person, seed, p == 201 ? "Screw R" : "");
    werkbank::sim::RegionOptions ro;
    ro.occlusion_rate = 0.01;
    const auto frames =
        werkbank::sim::render_regions(seq, ro, p == 201 ? seed : static_cast<std::uint64_t>(p));
    HandTracker tracker;
    int left_id = -1, right_id = -1;
    bool in_merge = false;
    for (int f = 0; f < seq.frames(); ++f) {
      std::vector<TrackerRegion> regions;
      bool merged = false;
      int visible = 0;
      for (const auto& r : frames[f]) {
        regions.push_back(from_sim(r));
        merged |= (r.sources & 3) == 3;
        visible |= r.sources & 3;
      }
      if (merged && !in_merge) ++merges;
      in_merge = merged;
      const auto h = tracker.step(regions);
      if (!h.left.valid || !h.right.valid) continue;
      if (left_id < 0) {
        left_id = h.left.track;
        right_id = h.right.track;
      }
      ASSERT_EQ(h.left.track, left_id) << "person " << p << " frame " << f;
      ASSERT_EQ(h.right.track, right_id) << "person " << p << " frame " << f;
      if (visible != 3) continue;
      const double dl = std::hypot(h.left.x - seq.left[f][0], h.left.y - seq.left[f][1]);
      const double dr = std::hypot(h.left.x - seq.right[f][0], h.left.y - seq.right[f][1]);
      ++both_visible;
      EXPECT_LT(dl, dr + 1e-9) << "person " << p << " frame " << f;
    }
    EXPECT_GE(left_id, 0);
  }
  EXPECT_GE(merges, 10);  // two Connects per sequence
  // Every frame with both hands visible is checked, also those right after an occlusion.
  EXPECT_EQ(both_visible, 1970);
}
