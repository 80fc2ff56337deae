#pragma once
// The construction activities on generated persons (thesis Ch. 5.4, Table 5.1): training the
// child models and the Put/Screw references from labelled sequences of sim/'s persons, and
// the evaluation of the continuous recogniser on persons never used in training.

#include <cstdint>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activity_recognizer.hpp"
#include "werkbank/perception/gesture_model.hpp"
#include "werkbank/perception/put_screw.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::eval {

using perception::ConnectExample;
using perception::FeatureExample;
using perception::GestureModelSet;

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

}  // namespace werkbank::eval
