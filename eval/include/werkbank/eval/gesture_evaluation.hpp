#pragma once
// Training and evaluating isolated (segmented) gestures from trajectory files: the
// Condensation recogniser next to the $1 and 1-nearest-neighbour baselines, with per-label
// accuracy and confusions.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/gesture_training.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::eval {

using perception::GestureModelSet;
using perception::TrajectoryExample;

struct ClassificationResult {
  std::vector<std::string> labels;
  std::vector<std::vector<int>> confusion;  // [truth][predicted]
  int correct = 0, total = 0;
  double accuracy() const { return total ? static_cast<double>(correct) / total : 0.0; }
  void add(const std::string& truth, const std::string& predicted);
  std::string format() const;  // per-label accuracy, confusion matrix, last "accuracy: 0.xxx"
};

// Classifies every test example by the parent with the highest end probability in the last
// `tail` frames (its child model must have ended: Eq. 5.10).
ClassificationResult evaluate_condensation(const GestureModelSet& models,
                                           const std::vector<TrajectoryExample>& test,
                                           int tail = 3);
ClassificationResult evaluate_dollar(const std::vector<TrajectoryExample>& train,
                                     const std::vector<TrajectoryExample>& test);
// The plain 1-nearest-neighbour baseline (resampled, scale-normalised, not rotated).
ClassificationResult evaluate_nearest_neighbour(const std::vector<TrajectoryExample>& train,
                                                const std::vector<TrajectoryExample>& test);

// `werkbank gestures eval`: isolated gestures of a trajectory file, the Condensation
// recogniser (trained on `train` with `spec`, or loaded from `models`) next to the $1 and
// 1-NN baselines trained on the same examples.
struct IsolatedGestureOptions {
  std::filesystem::path models;  // a trained model file, or
  std::filesystem::path train;   // training examples, with
  std::filesystem::path spec;    // this spec (default data/gestures/one_hand.json)
  std::filesystem::path test;    // test examples (required)
  std::vector<std::string> train_subjects, test_subjects;  // empty: all
  std::string train_split, test_split;                     // "split" values; "": all
  int samples = 0;                                         // override N (0: the model's)
};

struct IsolatedGestureReport {
  std::size_t train = 0, test = 0;
  std::size_t models = 0;
  int samples = 0;
  std::optional<ClassificationResult> dollar;   // with training examples only
  std::optional<ClassificationResult> nearest;  // 1-NN, with training examples only
  ClassificationResult condensation;
};

// Only the examples of these subjects (empty: all) whose "split" is `split` ("" : any).
std::vector<TrajectoryExample> select_examples(std::vector<TrajectoryExample> all,
                                               const std::vector<std::string>& subjects,
                                               const std::string& split);

Result<IsolatedGestureReport> evaluate_isolated_gestures(const IsolatedGestureOptions& options);
// The report as `werkbank gestures eval` prints it (last line "accuracy: 0.xxx" with $1).
std::string format_isolated_report(const IsolatedGestureReport& report);
// One JSON object, no newline: the counts and each recogniser's accuracy (correct / total).
std::string isolated_report_json(const IsolatedGestureReport& report);

}  // namespace werkbank::eval
