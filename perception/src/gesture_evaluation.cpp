// Isolated-gesture evaluation: Condensation vs. the $1 baseline.
#include "werkbank/perception/gesture_evaluation.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "werkbank/perception/condensation.hpp"
#include "werkbank/perception/dollar_recognizer.hpp"

namespace werkbank::perception {

std::vector<std::vector<double>> example_features(const GestureModelSet& spec,
                                                  const TrajectoryExample& e) {
  if (spec.feature_count() == 5 && !e.left.empty()) return two_hand_features(e.left, e.right);
  return one_hand_features(e.right, spec.resample);
}

Result<GestureModelSet> train_from_examples(const GestureModelSet& spec,
                                            const std::vector<TrajectoryExample>& examples) {
  std::vector<FeatureExample> fe;
  for (const auto& e : examples) fe.push_back({e.label, e.subject, example_features(spec, e)});
  return train_models(spec, fe);
}

void ClassificationResult::add(const std::string& truth, const std::string& predicted) {
  auto index = [&](const std::string& l) {
    auto it = std::find(labels.begin(), labels.end(), l);
    if (it != labels.end()) return static_cast<size_t>(it - labels.begin());
    labels.push_back(l);
    for (auto& row : confusion) row.push_back(0);
    confusion.emplace_back(labels.size(), 0);
    return labels.size() - 1;
  };
  const size_t t = index(truth);
  const size_t p = index(predicted.empty() ? "(none)" : predicted);
  ++confusion[t][p];
  ++total;
  correct += truth == predicted;
}

std::string ClassificationResult::format() const {
  std::ostringstream out;
  out << std::left << std::setw(22) << "label" << std::right << std::setw(7) << "n" << std::setw(10)
      << "accuracy"
      << "\n";
  for (size_t i = 0; i < labels.size(); ++i) {
    int n = 0;
    for (int c : confusion[i]) n += c;
    if (n == 0) continue;
    out << std::left << std::setw(22) << labels[i] << std::right << std::setw(7) << n
        << std::setw(10) << std::fixed << std::setprecision(3)
        << static_cast<double>(confusion[i][i]) / n << "\n";
  }
  out << "\nconfusion matrix (rows truth, columns predicted, in label order above):\n";
  for (size_t i = 0; i < labels.size(); ++i) {
    int n = 0;
    for (int c : confusion[i]) n += c;
    if (n == 0) continue;
    out << std::left << std::setw(22) << labels[i].substr(0, 21);
    for (int c : confusion[i]) out << std::right << std::setw(4) << c;
    out << "\n";
  }
  out << "accuracy: " << std::fixed << std::setprecision(3) << accuracy() << "\n";
  return out.str();
}

ClassificationResult evaluate_condensation(const GestureModelSet& models,
                                           const std::vector<TrajectoryExample>& test, int tail) {
  ClassificationResult result;
  for (const auto& p : models.parents) result.labels.push_back(p.name);
  result.confusion.assign(result.labels.size(), std::vector<int>(result.labels.size(), 0));
  CondensationRecogniser rec(models);
  for (const auto& e : test) {
    const auto frames = example_features(models, e);
    const int best = classify_sequence(rec, frames, tail);
    result.add(e.label, best >= 0 ? models.parents[best].name : "");
  }
  return result;
}

ClassificationResult evaluate_dollar(const std::vector<TrajectoryExample>& train,
                                     const std::vector<TrajectoryExample>& test) {
  DollarRecognizer d;
  for (const auto& e : train) d.add_template(e.label, e.right);
  ClassificationResult result;
  for (const auto& e : test) result.add(e.label, d.recognize(e.right).first);
  return result;
}

}  // namespace werkbank::perception
