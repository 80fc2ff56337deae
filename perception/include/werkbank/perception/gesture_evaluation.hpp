#pragma once
// Training and evaluating isolated (segmented) gestures from trajectory files: the
// Condensation recogniser next to the $1 baseline, with per-label accuracy and confusions.

#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/gesture_model.hpp"
#include "werkbank/perception/trajectory_io.hpp"

namespace werkbank::perception {

// Feature frames of an example for `spec`: Eq. 5.2 for two-hand specs (5 features), else
// (vx, vy) of the (resampled) right-hand stroke.
std::vector<std::vector<double>> example_features(const GestureModelSet& spec,
                                                  const TrajectoryExample& example);

Result<GestureModelSet> train_from_examples(const GestureModelSet& spec,
                                            const std::vector<TrajectoryExample>& examples);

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

}  // namespace werkbank::perception
