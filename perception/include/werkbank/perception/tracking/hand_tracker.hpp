#pragma once
// Kalman tracking of skin-coloured regions and hand selection (thesis p. 97-100, Fig. 5.2).
// Every region's centre of mass is tracked by a constant-acceleration Kalman filter; each
// filter takes the region nearest its prediction within a gate; untracked regions start new
// filters anywhere; filters end after `max_misses` frames without a region. Two filters on
// one region (hands together, a hand at the face) split it by the perpendicular bisector of
// their previous centres and are updated with their "imaginary" centres. The two hands are
// the two tracks with the longest lifetime and the largest distance from their start point;
// a track whose own (unmerged) region was a detected face is not a hand.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/tracking/kalman_filter.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {

// The tracker's own input: one segmented region (independent of the skin segmentation's type),
// one record of the `regions` stream (regions_io.hpp).
struct TrackerRegion {
  double cx = 0, cy = 0;  // centre of mass
  double area = 0;
  int x = 0, y = 0, width = 0, height = 0;  // bounding box
  bool is_face = false;
  // The region's pixels (x, y), used to split merged regions; when empty the bounding box
  // stands in for them.
  std::vector<std::pair<int, int>> pixels;
  // The outer contour (x, y), when the segmentation gave one.
  std::vector<std::pair<int, int>> polygon;
};

struct TrackerOptions {
  double gate = 30.0;              // pixels: the farthest a region may be from a prediction
  int max_misses = 5;              // frames without a region before a filter ends
  double process_noise = 0.5;      // σ of the jerk driving the constant-acceleration model
  double measurement_noise = 1.0;  // σ of a measured centre, pixels
  // A region is taken as merged only when its area is at least this fraction of the sum of
  // its filters' last own areas; else it goes to the nearest filter alone and the others
  // count a miss (a hand occluded next to the other must not drag its filter onto it).
  double merge_area_fraction = 0.75;
  // The hand score of a selected hand in a frame (the evidence that the tracked region is a
  // hand, in [0,1]): its region's share of the image, over this share, at most 1; 0 in a frame
  // where its track took no region. A workbench camera sees a hand large: a region smaller
  // than this is a speck of skin colour (a distant face, a brown patch of a street).
  double min_area_share = 0.003;
  // How the two hands are chosen among the tracks: "travel" = the p. 100 score, lifetime x
  // (1 + largest distance from its start point); "area" = the largest own regions (with moving
  // skin the better on the real clips' validation split, docs/results.md).
  std::string selection = "travel";
  Status validate() const;
};

struct Track {
  int id = 0;
  int born = 0;      // frame
  int lifetime = 0;  // frames with a region
  int misses = 0;
  bool merged = false;  // shares its region with another filter this frame
  bool face = false;
  double start_x = 0, start_y = 0;
  double max_distance = 0;  // from the start point
  double x = 0, y = 0;      // filtered position
  KalmanFilter filter;
  double area = 0;  // area of its last region of its own (not merged)
};

struct HandState {
  bool valid = false;
  int track = -1;
  double x = 0, y = 0;
  double score = -1;  // the hand score (TrackerOptions::min_area_share); -1 = image size unknown
};
struct HandsFrame {
  int frame = 0;
  HandState left, right;  // left: the hand at smaller image x when first selected
};

class HandTracker {
 public:
  explicit HandTracker(TrackerOptions options = {});
  // One frame of regions; returns the two hands after it. With the image's area (pixels) the
  // hands carry their hand score.
  HandsFrame step(const std::vector<TrackerRegion>& regions, double image_area = 0);
  // The hand score of a track in the last frame (TrackerOptions::min_area_share); -1 when the
  // image's area is unknown.
  double hand_score(const Track& track) const;
  const std::vector<Track>& tracks() const { return tracks_; }
  // One hand (a person with one hand in view): of the tracks that took a region this frame
  // (misses == 0) and are not faces, the one with the highest p. 100 score, lifetime x (1 +
  // largest distance from its start point), without the two-hand selection's wait for a
  // second track and its keeping of a side; nullptr when there is none.
  const Track* best_track() const;
  int frame() const { return frame_; }

  // Fig. 5.2: splits `pixels` by the perpendicular bisector of a and b; returns the centres
  // of mass of the a-side and the b-side (a centre is nullopt when its side is empty).
  static std::pair<std::optional<std::array<double, 2>>, std::optional<std::array<double, 2>>>
  split_by_bisector(const std::vector<std::pair<int, int>>& pixels, std::array<double, 2> a,
                    std::array<double, 2> b);

 private:
  void select_hands();
  TrackerOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
  int frame_ = 0;
  int left_id_ = -1, right_id_ = -1;
  double image_area_ = 0;
};

// The valid hands of a frame as the `hands` stream's records (left first, with their hand
// score when known), for reasoning::to_json_line(t, hands).
std::vector<reasoning::HandObservation> hand_observations(const HandsFrame& hands);

}  // namespace werkbank::perception
