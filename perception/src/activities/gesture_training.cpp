// Training gesture models from trajectory examples (gesture_training.hpp).
#include "werkbank/perception/activities/gesture_training.hpp"

#include <algorithm>

#include "werkbank/perception/activities/dollar_recogniser.hpp"

namespace werkbank::perception {
namespace {

// (x, y, vx, vy): the position relative to the centroid of the stroke resampled and scaled to
// the 100-unit box, then the velocities of one_hand_features (one frame fewer).
std::vector<std::vector<double>> position_features(const std::vector<std::array<double, 2>>& p,
                                                   int resample) {
  auto out = one_hand_features(p, resample);
  if (resample <= 1 || p.size() < 2) return out;
  auto q = DollarRecogniser::resample(p, resample);
  const auto [w, h] = DollarRecogniser::extent(q);
  const double s = 100.0 / std::max(w, h);
  double cx = 0, cy = 0;
  for (const auto& a : q) {
    cx += a[0] / q.size();
    cy += a[1] / q.size();
  }
  for (size_t i = 0; i < out.size(); ++i)
    out[i].insert(out[i].begin(), {(q[i + 1][0] - cx) * s, (q[i + 1][1] - cy) * s});
  return out;
}

}  // namespace

std::vector<std::vector<double>> example_features(const GestureModelSet& spec,
                                                  const TrajectoryExample& e) {
  if (spec.feature_count() == 5 && !e.left.empty()) return two_hand_features(e.left, e.right);
  if (spec.feature_count() == 4 && spec.features[0] == "x")
    return position_features(e.right, spec.resample);
  return one_hand_features(e.right, spec.resample);
}

Result<GestureModelSet> train_from_examples(const GestureModelSet& spec,
                                            const std::vector<TrajectoryExample>& examples) {
  std::vector<FeatureExample> fe;
  for (const auto& e : examples) fe.push_back({e.label, e.subject, example_features(spec, e)});
  return train_models(spec, fe);
}

}  // namespace werkbank::perception
