#pragma once
// The Kalman filter that tracks the centre of mass of one skin region (thesis p. 97-98): a
// constant-acceleration model, state (x, y, vx, vy, ax, ay), one frame per step, each axis an
// independent 3-state filter driven by a white jerk (discrete Wiener process acceleration).
//
//   KalmanFilter k(64.9, 62.1, /*process_noise=*/0.5, /*measurement_noise=*/1.0);
//   k.predict();
//   k.update(65.8, 62.4);
//   auto [x, y] = k.position();

#include <array>

namespace werkbank::perception {

// Constant-acceleration Kalman filter of one point: state (x, y, vx, vy, ax, ay), dt = 1 frame.
class KalmanFilter {
 public:
  KalmanFilter(double x, double y, double process_noise, double measurement_noise);
  void predict();
  void update(double x, double y);
  std::array<double, 2> position() const { return {state_[0], state_[1]}; }
  std::array<double, 2> velocity() const { return {state_[2], state_[3]}; }
  std::array<double, 2> acceleration() const { return {state_[4], state_[5]}; }
  double position_variance() const { return cov_[0]; }

 private:
  // Each axis is an independent 3-state filter (position, velocity, acceleration).
  std::array<double, 6> state_{};
  std::array<double, 18> cov_{};  // two 3x3 covariances, row-major (x axis, then y axis)
  double q_, r_;
};

}  // namespace werkbank::perception
