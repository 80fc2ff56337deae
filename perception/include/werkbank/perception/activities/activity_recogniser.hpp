#pragma once
// Continuous construction-activity recognition from the two hand trajectories (thesis Ch. 5.3
// and 5.4): Eq. 5.2 features -> Condensation -> recognised child/parent models, with the
// post-processing the domain names (the Put/Screw classification of a recognised Connect,
// p. 106-107). The domain (domain.hpp) also says which hand and which symbolic action each
// parent model means; every parent recognition carries them as the `activities` stream's
// ActivityObservation. Training on generated persons and the evaluation of Table 5.1 are in
// eval/activity_evaluation.hpp.
//
//   ActivityRecogniser recogniser(models, domain);
//   for (const auto& e : recogniser.step(left, right, t))
//     if (e.recognition.is_parent) std::cout << reasoning::to_json_line(t, e.activity) << "\n";

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/condensation.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/put_screw.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {

struct ActivityEvent {
  Recognition recognition;
  // For a parent: its meaning in the domain (hand, action, a Connect's type); model and p_end
  // are always filled.
  reasoning::ActivityObservation activity;
  std::string connect_type;  // for a Connect with trained references: Put / Screw … / "" rejected
  double connect_distance = 0.0;
  int connect_start_frame = -1;
};

class ActivityRecogniser {
 public:
  // The domain's put_screw post-processor (when it has one and the models carry trained
  // references) refines recognitions of its trigger parent.
  ActivityRecogniser(GestureModelSet models, Domain domain);
  void reset();
  // One frame of both hands' positions.
  std::vector<ActivityEvent> step(const std::array<double, 2>& left,
                                  const std::array<double, 2>& right, double t);
  const CondensationRecogniser& condensation() const { return filter_; }
  const Domain& domain() const { return domain_; }

 private:
  CondensationRecogniser filter_;
  Domain domain_;
  int connect_parent_ = -1, approach_child_ = -1, move_away_child_ = -1;
  std::optional<std::array<double, 2>> last_left_, last_right_;
  ConnectRecording recording_;  // vertical velocities since the pending Approach
  int approach_frame_ = -1;
  int frame_ = 0;
};

}  // namespace werkbank::perception
