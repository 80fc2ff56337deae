#pragma once
// Continuous construction-activity recognition from the two hand trajectories (thesis Ch. 5.3
// and 5.4): Eq. 5.2 features -> Condensation -> recognised child/parent models, with the
// Put/Screw post-processing of every recognised Connect (p. 106-107). Also the thesis's
// evaluation on generated persons (Table 5.1) and the training of the models from labelled
// generated examples.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/result.hpp"
#include "werkbank/perception/condensation.hpp"
#include "werkbank/perception/gesture_model.hpp"
#include "werkbank/perception/put_screw.hpp"

namespace werkbank::sim {
struct ActivitySequence;
}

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

struct ActivityTrainingOptions {
  int first_person = 1;
  int persons = 5;
  int sequences_per_person = 12;
  std::uint64_t seed = 1;
};
struct ActivityEvaluationOptions {
  int first_person = 101;  // never used in training
  int persons = 6;
  int sequences_per_person = 6;
  std::uint64_t seed = 2;
  int late_frames = 12;  // how long after the end of an activity its recognition may come
};

// The labelled child segments and Connect examples of generated training sequences.
std::vector<FeatureExample> segment_examples(const sim::ActivitySequence& sequence);
std::vector<ConnectExample> connect_examples(const sim::ActivitySequence& sequence);

// Trains the child models and the Put/Screw references of `spec` on generated persons.
Result<GestureModelSet> train_construction_models(const GestureModelSet& spec,
                                                  const ActivityTrainingOptions& options);

struct ModelCount {
  std::string name;
  int total = 0, recognised = 0;
};
struct ActivityReport {
  int persons = 0, sequences = 0;
  std::vector<ModelCount> children, parents;
  int connects = 0, connects_recognised = 0, connect_correct = 0, connect_rejected = 0;
  int false_parent_recognitions = 0;  // parent recognitions matching no activity
  std::vector<std::string> connect_confusions;
  double parent_rate() const;
};

ActivityReport evaluate_activities(const GestureModelSet& models,
                                   const ActivityEvaluationOptions& options);
// Table 5.1 style text of a report.
std::string format_report(const ActivityReport& report);

}  // namespace werkbank::perception
