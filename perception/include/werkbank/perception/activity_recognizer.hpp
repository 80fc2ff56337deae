#pragma once
// Continuous construction-activity recognition from the two hand trajectories (thesis Ch. 5.3
// and 5.4): Eq. 5.2 features -> Condensation -> recognised child/parent models, with the
// Put/Screw post-processing of every recognised Connect (p. 106-107). Training on generated
// persons and the evaluation of Table 5.1 are in eval/activity_evaluation.hpp.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/condensation.hpp"
#include "werkbank/perception/gesture_model.hpp"
#include "werkbank/perception/put_screw.hpp"

namespace werkbank::perception {

struct ActivityEvent {
  Recognition recognition;
  std::string connect_type;  // for a Connect with trained references: Put / Screw … / "" rejected
  double connect_distance = 0.0;
  int connect_start_frame = -1;
};

class ActivityRecogniser {
 public:
  explicit ActivityRecogniser(GestureModelSet models);
  void reset();
  // One frame of both hands' positions.
  std::vector<ActivityEvent> step(const std::array<double, 2>& left,
                                  const std::array<double, 2>& right, double t);
  const CondensationRecogniser& condensation() const { return filter_; }

 private:
  CondensationRecogniser filter_;
  int connect_parent_ = -1, approach_child_ = -1, move_away_child_ = -1;
  std::optional<std::array<double, 2>> last_left_, last_right_;
  std::vector<double> vy_left_, vy_right_;
  int approach_frame_ = -1;
  int frame_ = 0;
};

}  // namespace werkbank::perception
