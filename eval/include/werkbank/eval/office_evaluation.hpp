#pragma once
// The office domain on generated persons (thesis Ch. 6.6, Table 6.3): training the right
// hand's 14 trajectory models on generated training persons (sim/office_scene.hpp), and the
// evaluation on persons never used in training, each doing every action `repetitions` times:
// per action the total, the recognised (the parent's event within the action's frames) and
// whether the object is the one manipulated.

#include <cstdint>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/sim/office_scene.hpp"

namespace werkbank::eval {

// The right hand's labelled examples of a generated office sequence: "reach left R", ….
std::vector<FeatureExample> office_examples(const sim::OfficeSequence& sequence);

struct OfficeTrainingOptions {
  int first_person = 1;  // training persons 1..5 (tests: 101.., validation: 201..)
  int persons = 5;
  int sequences_per_person = 1;  // each with every action `repetitions` times
  int repetitions = 10;
  std::uint64_t seed = 1;
};

// The sequences of training persons (seed `seed`), or of test persons (seed 2).
sim::OfficeSequence office_sequence(int person, int sequence, std::uint64_t seed, int repetitions);

Result<GestureModelSet> train_office_trajectories(const GestureModelSet& spec,
                                                  const OfficeTrainingOptions& options);

struct OfficeEvaluationOptions {
  int first_person = 101;  // never used in training
  int persons = 6;
  int repetitions = 10;
  std::uint64_t seed = 2;
  int late_frames = 12;  // how long after the end of an action its event may come
  int samples = 0;       // override N (0: the domain's)
};

struct OfficeRow {
  std::string action;
  int total = 0, recognised = 0, object_right = 0;
};
struct OfficeReport {
  int persons = 0;
  std::vector<OfficeRow> rows;  // the 7 actions, Table 6.3's order
  int false_events = 0;         // events matching no action
  // Each action not recognised: its person, name and frames, and the events in its frames
  // ("person 201 stop drinking 30.20-32.04 s: pick up phone at 30.88 s (object o2)").
  std::vector<std::string> misses;
  int total() const;
  int recognised() const;
  int object_right() const;
};

OfficeReport evaluate_office(const perception::ActionDomain& domain,
                             const GestureModelSet& trajectories,
                             const OfficeEvaluationOptions& options);
// Table 6.3 layout; with `misses` the actions not recognised below it.
std::string format_office_report(const OfficeReport& report, int samples, bool misses = false);

}  // namespace werkbank::eval
