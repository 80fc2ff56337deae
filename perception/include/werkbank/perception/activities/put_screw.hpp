#pragma once
// Put/Screw post-processing of a recognised Connect (thesis p. 106-107, Fig. 5.7): the
// Fourier transform of both hands' y-velocities over the Connect; features (maximum minus
// mean magnitude per hand, duration); the nearest reference among Put, Screw L, Screw R,
// Screw LR; rejection above a distance threshold. References are trained from examples.

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "werkbank/perception/activities/gesture_model.hpp"

namespace werkbank::perception {

// Magnitudes |X_k| of the discrete Fourier transform of x for k = 0..n/2.
std::vector<double> dft_magnitudes(const std::vector<double>& x);

// (max - mean of |X_k| for k >= 1, left; the same, right; duration in seconds).
std::array<double, 3> connect_features(const std::vector<double>& vy_left,
                                       const std::vector<double>& vy_right, double frame_rate);

// The hands' vertical velocities the post-processing reads, frame by frame (p. 106: the
// recording starts when an Approach is detected). Frames before the earliest one a pending
// Connect can still ask for are dropped, so a recogniser that runs all day holds one
// recording, not every frame it has seen (16 bytes per frame: the soak's growth).
//
//   recording.push(vy_left, vy_right);              // frame recording.frames() - 1
//   auto [l, r] = recording.since(approach_frame);  // that frame to the last one
//   recording.keep_from(approach_frame >= 0 ? approach_frame : recording.frames());
class ConnectRecording {
 public:
  void push(double vy_left, double vy_right) {
    left_.push_back(vy_left);
    right_.push_back(vy_right);
    ++frames_;
  }
  int frames() const { return frames_; }
  std::size_t kept() const { return left_.size(); }  // frames held
  // The velocities of frames first, first + 1, ..., the last pushed (first >= the kept one).
  std::pair<std::vector<double>, std::vector<double>> since(int first) const {
    assert(first >= first_ && first <= frames_);
    const auto skip = static_cast<std::ptrdiff_t>(first - first_);
    return {std::vector<double>(left_.begin() + skip, left_.end()),
            std::vector<double>(right_.begin() + skip, right_.end())};
  }
  // Frames before `first` will not be asked for again.
  void keep_from(int first) {
    first = std::min(first, frames_);
    if (first <= first_) return;
    const auto drop = static_cast<std::ptrdiff_t>(first - first_);
    left_.erase(left_.begin(), left_.begin() + drop);
    right_.erase(right_.begin(), right_.begin() + drop);
    first_ = first;
  }
  void clear() { *this = ConnectRecording{}; }

 private:
  std::vector<double> left_, right_;  // frames first_, first_ + 1, ...
  int first_ = 0;                     // the frame of left_[0]
  int frames_ = 0;                    // frames pushed
};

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
