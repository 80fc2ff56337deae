#pragma once
// The construction activities on generated persons (thesis Ch. 5.4, Table 5.1): training the
// child models and the Put/Screw references from labelled sequences of sim/'s persons, and
// the evaluation of the continuous recogniser on persons never used in training.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/activity_recogniser.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/put_screw.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::eval {

using perception::ConnectExample;
using perception::Domain;
using perception::FeatureExample;
using perception::GestureModelSet;

struct ActivityTrainingOptions {
  int first_person = 1;
  int persons = 5;
  int sequences_per_person = 12;
  std::uint64_t seed = 1;
  bool via_points = false;  // the training persons move by via-points (issue 28)
};
struct ActivityEvaluationOptions {
  int first_person = 101;  // never used in training
  int persons = 6;
  int sequences_per_person = 6;
  std::uint64_t seed = 2;
  int late_frames = 12;        // how long after the end of an activity its recognition may come
  bool outside_range = false;  // persons by SimPerson::outside_range instead of ::random
  sim::Script script = sim::Script::thesis;
  // The test persons move by via-points (SimPerson::Motion::via_points, issue 28) instead of
  // the minimum-jerk lines the models are trained on.
  bool via_points = false;
};

// The labelled child segments and Connect examples of generated training sequences.
std::vector<FeatureExample> segment_examples(const sim::ActivitySequence& sequence);
std::vector<ConnectExample> connect_examples(const sim::ActivitySequence& sequence);

// The generated training sequences of `options` (Screw L/R/LR in turn).
std::vector<sim::ActivitySequence> training_sequences(const ActivityTrainingOptions& options);

// Trains the child models of `spec` on generated persons, and the Put/Screw references when
// the domain has a put_screw post-processor (with its reject_factor).
Result<GestureModelSet> train_construction_models(const GestureModelSet& spec, const Domain& domain,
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

ActivityReport evaluate_activities(const GestureModelSet& models, const Domain& domain,
                                   const ActivityEvaluationOptions& options);
// Table 5.1 style text of a report.
std::string format_report(const ActivityReport& report);

// `werkbank eval activities`: train on generated persons, evaluate on unseen ones.
// Besides the test persons of `evaluation` (the training population and script), the same
// number of persons outside the training range (ids from `outside_first_person`), once with
// the thesis's script and once in the other order; reported separately.
struct ActivityTableOptions {
  ActivityTrainingOptions train;
  ActivityEvaluationOptions evaluation;
  int samples = 0;  // override N (0: the spec's)
  bool outside = true;
  int outside_first_person = 501;
};
struct ActivityTable {
  ActivityTrainingOptions train;
  int samples = 0, window = 0;
  double threshold = 0;  // D_rec (Eq. 5.11)
  ActivityReport report;
  std::optional<ActivityReport> outside, outside_reordered;
};
Result<ActivityTable> activity_table(const GestureModelSet& spec, const Domain& domain,
                                     const ActivityTableOptions& options);
// The header line, the report, the outside-range reports and "parent models recognised:
// 0.xxx" (of the in-range test persons).
std::string format_activity_table(const ActivityTable& table);

}  // namespace werkbank::eval
