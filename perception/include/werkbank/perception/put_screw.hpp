#pragma once
// Put/Screw post-processing of a recognised Connect (thesis p. 106-107, Fig. 5.7): the
// Fourier transform of both hands' y-velocities over the Connect; features (maximum minus
// mean magnitude per hand, duration); the nearest reference among Put, Screw L, Screw R,
// Screw LR; rejection above a distance threshold. References are trained from examples.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/perception/gesture_model.hpp"

namespace werkbank::perception {

// Magnitudes |X_k| of the discrete Fourier transform of x for k = 0..n/2.
std::vector<double> dft_magnitudes(const std::vector<double>& x);

// (max - mean of |X_k| for k >= 1, left; the same, right; duration in seconds).
std::array<double, 3> connect_features(const std::vector<double>& vy_left,
                                       const std::vector<double>& vy_right, double frame_rate);

struct ConnectExample {
  std::string label;  // Put, Screw L, Screw R, Screw LR
  std::array<double, 3> features;
};

// References = mean feature vector per label; scale = standard deviation of each feature over
// all examples (the distance is Euclidean on features divided by it); the rejection distance
// is `reject_factor` times the largest distance of a training example to its nearest reference.
ConnectClassifierModel train_connect_classifier(const std::vector<ConnectExample>& examples,
                                                double reject_factor = 1.5);

struct ConnectDecision {
  std::string label;  // empty: rejected
  double distance = 0.0;
};
ConnectDecision classify_connect(const ConnectClassifierModel& model,
                                 const std::array<double, 3>& features);

}  // namespace werkbank::perception
