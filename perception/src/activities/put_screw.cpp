// Put/Screw post-processing (thesis p. 106-107).
#include "werkbank/perception/activities/put_screw.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace werkbank::perception {

std::vector<double> dft_magnitudes(const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<double> out(n / 2 + 1, 0.0);
  for (size_t k = 0; k < out.size(); ++k) {
    double re = 0, im = 0;
    for (size_t t = 0; t < n; ++t) {
      const double a = -2.0 * std::numbers::pi * static_cast<double>(k * t) / n;
      re += x[t] * std::cos(a);
      im += x[t] * std::sin(a);
    }
    out[k] = std::hypot(re, im);
  }
  return out;
}

namespace {
double peak_over_mean(const std::vector<double>& v) {
  const auto mag = dft_magnitudes(v);
  if (mag.size() < 2) return 0.0;
  // The DC term (k = 0) is the mean velocity, not an oscillation: left out.
  double peak = 0, sum = 0;
  for (size_t k = 1; k < mag.size(); ++k) {
    peak = std::max(peak, mag[k]);
    sum += mag[k];
  }
  return peak - sum / static_cast<double>(mag.size() - 1);
}
}  // namespace

std::array<double, 3> connect_features(const std::vector<double>& vy_left,
                                       const std::vector<double>& vy_right, double frame_rate) {
  return {peak_over_mean(vy_left), peak_over_mean(vy_right),
          static_cast<double>(std::max(vy_left.size(), vy_right.size())) / frame_rate};
}

ConnectClassifierModel train_connect_classifier(const std::vector<ConnectExample>& examples,
                                                double reject_factor) {
  ConnectClassifierModel model;
  if (examples.empty()) return model;
  std::map<std::string, std::pair<std::array<double, 3>, int>> sums;
  std::array<double, 3> mean{0, 0, 0}, var{0, 0, 0};
  for (const auto& e : examples) {
    auto& s = sums[e.label];
    for (int j = 0; j < 3; ++j) {
      s.first[j] += e.features[j];
      mean[j] += e.features[j] / examples.size();
    }
    ++s.second;
  }
  for (const auto& e : examples)
    for (int j = 0; j < 3; ++j) var[j] += std::pow(e.features[j] - mean[j], 2) / examples.size();
  for (int j = 0; j < 3; ++j) model.scale[j] = var[j] > 0 ? std::sqrt(var[j]) : 1.0;
  for (const auto& [label, s] : sums) {
    ConnectReference r;
    r.label = label;
    r.examples = s.second;
    for (int j = 0; j < 3; ++j) r.mean.push_back(s.first[j] / s.second);
    model.references.push_back(r);
  }
  double worst = 0;
  for (const auto& e : examples) {
    model.reject_distance = 0;  // no rejection while measuring
    const auto d = classify_connect(model, e.features);
    worst = std::max(worst, d.distance);
  }
  model.reject_distance = reject_factor * worst;
  return model;
}

ConnectDecision classify_connect(const ConnectClassifierModel& model,
                                 const std::array<double, 3>& f) {
  ConnectDecision best;
  best.distance = INFINITY;
  for (const auto& r : model.references) {
    double d = 0;
    for (int j = 0; j < 3; ++j) d += std::pow((f[j] - r.mean[j]) / model.scale[j], 2);
    d = std::sqrt(d);
    if (d < best.distance) best = {r.label, d};
  }
  if (model.reject_distance > 0 && best.distance > model.reject_distance) best.label.clear();
  return best;
}

}  // namespace werkbank::perception
