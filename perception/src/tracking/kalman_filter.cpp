// Constant-acceleration Kalman filter of one point (kalman_filter.hpp).
#include "werkbank/perception/tracking/kalman_filter.hpp"

#include <algorithm>

namespace werkbank::perception {

KalmanFilter::KalmanFilter(double x, double y, double process_noise, double measurement_noise)
    : q_(process_noise), r_(measurement_noise) {
  state_ = {x, y, 0, 0, 0, 0};
  for (int a = 0; a < 2; ++a) {
    double* P = &cov_[a * 9];
    P[0] = r_ * r_;
    P[4] = 100.0;  // unknown velocity, (10 px/frame)²
    P[8] = 10.0;   // unknown acceleration
  }
}

void KalmanFilter::predict() {
  // Constant acceleration, dt = 1: x' = x + v + a/2, v' = v + a, a' = a; F P F^T + Q with Q
  // from a white jerk of variance q² (discrete Wiener process acceleration model).
  const double F[9] = {1, 1, 0.5, 0, 1, 1, 0, 0, 1};
  const double q2 = q_ * q_;
  const double Q[9] = {q2 / 36, q2 / 12, q2 / 6, q2 / 12, q2 / 4, q2 / 2, q2 / 6, q2 / 2, q2};
  for (int a = 0; a < 2; ++a) {
    double* s = &state_[0];
    const int p = a, v = 2 + a, acc = 4 + a;
    s[p] = s[p] + s[v] + 0.5 * s[acc];
    s[v] = s[v] + s[acc];
    double* P = &cov_[a * 9];
    double FP[9] = {}, N[9] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) FP[i * 3 + j] += F[i * 3 + k] * P[k * 3 + j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) N[i * 3 + j] += FP[i * 3 + k] * F[j * 3 + k];
        N[i * 3 + j] += Q[i * 3 + j];
      }
    std::copy(N, N + 9, P);
  }
}

void KalmanFilter::update(double x, double y) {
  const double z[2] = {x, y};
  for (int a = 0; a < 2; ++a) {
    double* P = &cov_[a * 9];
    const int idx[3] = {a, 2 + a, 4 + a};
    // H = (1 0 0): innovation variance S = P00 + r², gain K = P[:,0] / S.
    const double S = P[0] + r_ * r_;
    const double K[3] = {P[0] / S, P[3] / S, P[6] / S};
    const double innovation = z[a] - state_[idx[0]];
    for (int i = 0; i < 3; ++i) state_[idx[i]] += K[i] * innovation;
    double N[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) N[i * 3 + j] = P[i * 3 + j] - K[i] * P[j];  // (I - K H) P
    std::copy(N, N + 9, P);
  }
}

}  // namespace werkbank::perception
