// Kalman tracking of skin regions, merged-region split and hand selection (thesis p. 97-100).
#include "werkbank/perception/tracking/hand_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace werkbank::perception {

Status TrackerOptions::validate() const {
  if (!(gate > 0)) return Status::failure("tracker options: gate must be > 0 pixels");
  if (max_misses < 0) return Status::failure("tracker options: max_misses must be >= 0");
  if (!(merge_area_fraction >= 0))
    return Status::failure("tracker options: merge_area_fraction must be >= 0");
  if (!(process_noise > 0 && measurement_noise > 0))
    return Status::failure("tracker options: process and measurement noise must be > 0");
  if (selection != "travel" && selection != "area")
    return Status::failure("tracker options: selection must be travel or area, got " + selection);
  if (!(min_area_share > 0 && min_area_share <= 1))
    return Status::failure("tracker options: min_area_share must be in (0,1]");
  return ok_status();
}

HandTracker::HandTracker(TrackerOptions options) : options_(options) {}

std::pair<std::optional<std::array<double, 2>>, std::optional<std::array<double, 2>>>
HandTracker::split_by_bisector(const std::vector<std::pair<int, int>>& pixels,
                               std::array<double, 2> a, std::array<double, 2> b) {
  // A pixel p lies on a's side of the perpendicular bisector of a-b when it is nearer to a:
  // (p - m) · (b - a) < 0 with m the midpoint.
  const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  double sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0};
  for (const auto& [px, py] : pixels) {
    const double side = (px - mx) * dx + (py - my) * dy;
    double* s = side < 0 ? sa : sb;
    s[0] += px;
    s[1] += py;
    s[2] += 1;
  }
  std::optional<std::array<double, 2>> ca, cb;
  if (sa[2] > 0) ca = std::array<double, 2>{sa[0] / sa[2], sa[1] / sa[2]};
  if (sb[2] > 0) cb = std::array<double, 2>{sb[0] / sb[2], sb[1] / sb[2]};
  return {ca, cb};
}

namespace {
double area_of(const TrackerRegion& r) {
  if (r.area > 0) return r.area;
  if (!r.pixels.empty()) return static_cast<double>(r.pixels.size());
  return static_cast<double>(r.width) * r.height;
}
std::vector<std::pair<int, int>> region_pixels(const TrackerRegion& r) {
  if (!r.pixels.empty()) return r.pixels;
  std::vector<std::pair<int, int>> px;
  for (int y = r.y; y < r.y + std::max(1, r.height); ++y)
    for (int x = r.x; x < r.x + std::max(1, r.width); ++x) px.emplace_back(x, y);
  return px;
}
}  // namespace

HandsFrame HandTracker::step(const std::vector<TrackerRegion>& regions, double image_area) {
  image_area_ = image_area;
  // 1. Every filter predicts and takes the nearest region within the gate.
  std::vector<int> assigned(tracks_.size(), -1);
  std::vector<std::array<double, 2>> previous(tracks_.size());
  for (size_t i = 0; i < tracks_.size(); ++i) {
    previous[i] = {tracks_[i].x, tracks_[i].y};
    tracks_[i].filter.predict();
    const auto p = tracks_[i].filter.position();
    double best = options_.gate;
    for (size_t r = 0; r < regions.size(); ++r) {
      const double d = std::hypot(regions[r].cx - p[0], regions[r].cy - p[1]);
      if (d <= best) {
        best = d;
        assigned[i] = static_cast<int>(r);
      }
    }
  }
  std::map<int, std::vector<size_t>> by_region;
  for (size_t i = 0; i < tracks_.size(); ++i)
    if (assigned[i] >= 0) by_region[assigned[i]].push_back(i);
  for (auto& [r, owners] : by_region) {
    if (owners.size() < 2) continue;
    double expected = 0;
    for (size_t i : owners) expected += tracks_[i].area;
    const TrackerRegion& region = regions[static_cast<size_t>(r)];
    if (area_of(region) >= options_.merge_area_fraction * expected) continue;
    // Too small to hold them all: the nearest filter keeps it, the others miss this frame.
    size_t best = owners[0];
    double bd = INFINITY;
    for (size_t i : owners) {
      const auto p = tracks_[i].filter.position();
      const double d = std::hypot(region.cx - p[0], region.cy - p[1]);
      if (d < bd) {
        bd = d;
        best = i;
      }
    }
    for (size_t i : owners)
      if (i != best) assigned[i] = -1;
    owners = {best};
  }
  for (auto& [r, owners] : by_region) {
    const TrackerRegion& region = regions[static_cast<size_t>(r)];
    if (owners.size() == 1) {
      Track& t = tracks_[owners[0]];
      t.filter.update(region.cx, region.cy);
      t.merged = false;
      t.area = area_of(region);
      if (region.is_face) t.face = true;
      continue;
    }
    // Merged region: split it. With two filters, by the perpendicular bisector of their
    // previous centres (Fig. 5.2); with more, the same rule pairwise (each pixel to the
    // nearest previous centre, which is the bisector for two).
    const auto pixels = region_pixels(region);
    std::vector<std::array<double, 3>> sums(owners.size(), {0, 0, 0});
    for (const auto& [px, py] : pixels) {
      size_t best = 0;
      double bd = INFINITY;
      for (size_t k = 0; k < owners.size(); ++k) {
        const double d = std::hypot(px - previous[owners[k]][0], py - previous[owners[k]][1]);
        if (d < bd) {
          bd = d;
          best = k;
        }
      }
      sums[best][0] += px;
      sums[best][1] += py;
      sums[best][2] += 1;
    }
    for (size_t k = 0; k < owners.size(); ++k) {
      Track& t = tracks_[owners[k]];
      t.merged = true;
      if (sums[k][2] > 0)
        t.filter.update(sums[k][0] / sums[k][2], sums[k][1] / sums[k][2]);  // imaginary COM
    }
  }
  // Bookkeeping: lifetime, misses, distance from the start point; end stale filters.
  std::vector<bool> taken(regions.size(), false);
  for (size_t i = 0; i < tracks_.size(); ++i) {
    Track& t = tracks_[i];
    if (assigned[i] >= 0) {
      taken[static_cast<size_t>(assigned[i])] = true;
      ++t.lifetime;
      t.misses = 0;
    } else {
      ++t.misses;
    }
    const auto p = t.filter.position();
    t.x = p[0];
    t.y = p[1];
    t.max_distance = std::max(t.max_distance, std::hypot(t.x - t.start_x, t.y - t.start_y));
  }
  std::erase_if(tracks_, [&](const Track& t) { return t.misses > options_.max_misses; });
  // 2. Every untracked region starts a new filter, anywhere in the image.
  for (size_t r = 0; r < regions.size(); ++r) {
    if (taken[r]) continue;
    const auto& region = regions[r];
    Track t{next_id_++,
            frame_,
            1,
            0,
            false,
            region.is_face,
            region.cx,
            region.cy,
            0.0,
            region.cx,
            region.cy,
            KalmanFilter(region.cx, region.cy, options_.process_noise, options_.measurement_noise),
            area_of(region)};
    tracks_.push_back(std::move(t));
  }
  select_hands();
  HandsFrame out;
  out.frame = frame_++;
  for (const auto& t : tracks_) {
    if (t.id == left_id_) out.left = {true, t.id, t.x, t.y, hand_score(t)};
    if (t.id == right_id_) out.right = {true, t.id, t.x, t.y, hand_score(t)};
  }
  return out;
}

double HandTracker::hand_score(const Track& t) const {
  if (!(image_area_ > 0)) return -1;
  if (t.misses > 0) return 0;
  return std::min(1.0, t.area / (image_area_ * options_.min_area_share));
}

namespace {
double selection_score(const Track& t) { return t.lifetime * (1 + t.max_distance); }
}  // namespace

const Track* HandTracker::best_track() const {
  const Track* best = nullptr;
  for (const auto& t : tracks_)
    if (!t.face && t.misses == 0 &&
        (best == nullptr || selection_score(t) > selection_score(*best)))
      best = &t;
  return best;
}

void HandTracker::select_hands() {
  // p. 100: the two tracks with the longest lifetime and the largest distance from their start
  // point (score = lifetime x (1 + max distance)), never a face. A selected hand keeps its
  // side for as long as its track lives.
  auto alive = [&](int id) {
    for (const auto& t : tracks_)
      if (t.id == id && !t.face) return true;
    return false;
  };
  if (!alive(left_id_)) left_id_ = -1;
  if (!alive(right_id_)) right_id_ = -1;
  if (left_id_ >= 0 && right_id_ >= 0) return;
  std::vector<const Track*> candidates;
  for (const auto& t : tracks_)
    if (!t.face && t.id != left_id_ && t.id != right_id_ && t.misses == 0 && t.lifetime >= 3)
      candidates.push_back(&t);
  const bool by_area = options_.selection == "area";
  std::sort(candidates.begin(), candidates.end(), [by_area](const Track* a, const Track* b) {
    const double sa = by_area ? a->area : selection_score(*a);
    const double sb = by_area ? b->area : selection_score(*b);
    return sa != sb ? sa > sb : a->id < b->id;
  });
  if (left_id_ < 0 && right_id_ < 0 && candidates.size() >= 2) {
    const Track* a = candidates[0];
    const Track* b = candidates[1];
    if (a->x > b->x) std::swap(a, b);
    left_id_ = a->id;
    right_id_ = b->id;
    return;
  }
  if (candidates.empty()) return;
  const Track* c = candidates[0];
  if (left_id_ < 0 && right_id_ < 0) return;  // need two to tell left from right
  if (left_id_ < 0)
    left_id_ = c->id;
  else
    right_id_ = c->id;
}

std::vector<reasoning::HandObservation> hand_observations(const HandsFrame& h) {
  std::vector<reasoning::HandObservation> out;
  const auto score = [](const HandState& s) {
    return s.score >= 0 ? std::optional<double>(s.score) : std::nullopt;
  };
  if (h.left.valid) out.push_back({reasoning::Hand::left, {h.left.x, h.left.y}, score(h.left)});
  if (h.right.valid)
    out.push_back({reasoning::Hand::right, {h.right.x, h.right.y}, score(h.right)});
  return out;
}

}  // namespace werkbank::perception
