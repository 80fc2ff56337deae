// Isolated-gesture evaluation: Condensation vs. the $1 and 1-NN baselines (gesture_evaluation.hpp).
#include "werkbank/eval/gesture_evaluation.hpp"

#include <algorithm>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "werkbank/core/data_files.hpp"

#include "werkbank/perception/activities/condensation.hpp"
#include "werkbank/perception/activities/dollar_recogniser.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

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

namespace {
template <class Recogniser>
ClassificationResult evaluate_templates(const std::vector<TrajectoryExample>& train,
                                        const std::vector<TrajectoryExample>& test) {
  Recogniser r;
  for (const auto& e : train) r.add_template(e.label, e.right);
  ClassificationResult result;
  for (const auto& e : test) result.add(e.label, r.recognise(e.right).first);
  return result;
}
}  // namespace

ClassificationResult evaluate_dollar(const std::vector<TrajectoryExample>& train,
                                     const std::vector<TrajectoryExample>& test) {
  return evaluate_templates<DollarRecogniser>(train, test);
}

ClassificationResult evaluate_nearest_neighbour(const std::vector<TrajectoryExample>& train,
                                                const std::vector<TrajectoryExample>& test) {
  return evaluate_templates<NearestNeighbourRecogniser>(train, test);
}

std::vector<TrajectoryExample> select_examples(std::vector<TrajectoryExample> all,
                                               const std::vector<std::string>& subjects,
                                               const std::string& split) {
  const std::set<std::string> wanted(subjects.begin(), subjects.end());
  std::vector<TrajectoryExample> out;
  for (auto& e : all) {
    if (!wanted.empty() && !wanted.count(e.subject)) continue;
    if (!split.empty() && (!e.extra.count("split") || e.extra.at("split") != split)) continue;
    out.push_back(std::move(e));
  }
  return out;
}

Result<IsolatedGestureReport> evaluate_isolated_gestures(const IsolatedGestureOptions& o) {
  auto test_all = read_examples(o.test);
  if (!test_all) return test_all.error();
  const auto test = select_examples(*test_all, o.test_subjects, o.test_split);
  std::vector<TrajectoryExample> train;
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("give --models or --train");
  if (!o.models.empty()) {
    models = GestureModelSet::load_file(o.models);
  } else if (!o.train.empty()) {
    auto train_all = read_examples(o.train);
    if (!train_all) return train_all.error();
    train = select_examples(*train_all, o.train_subjects, o.train_split);
    auto spec =
        GestureModelSet::load_file(o.spec.empty() ? data_file("gestures/one_hand.json") : o.spec);
    if (!spec) return spec.error();
    models = train_from_examples(*spec, train);
  }
  if (!models) return models.error();
  if (o.samples > 0) models.value().parameters.samples = o.samples;
  IsolatedGestureReport report;
  report.train = train.size();
  report.test = test.size();
  report.models = models->parents.size();
  report.samples = models->parameters.samples;
  if (!train.empty()) {
    report.dollar = evaluate_dollar(train, test);
    report.nearest = evaluate_nearest_neighbour(train, test);
  }
  report.condensation = evaluate_condensation(*models, test);
  return report;
}

std::string isolated_report_json(const IsolatedGestureReport& r) {
  auto result = [](const ClassificationResult& c) {
    return nlohmann::json{{"correct", c.correct}, {"total", c.total}, {"accuracy", c.accuracy()}};
  };
  nlohmann::json j{{"train", r.train},
                   {"test", r.test},
                   {"models", r.models},
                   {"samples", r.samples},
                   {"condensation", result(r.condensation)}};
  if (r.dollar) j["dollar1"] = result(*r.dollar);
  if (r.nearest) j["nearest_neighbour"] = result(*r.nearest);
  return j.dump();
}

std::string format_isolated_report(const IsolatedGestureReport& r) {
  std::ostringstream out;
  out << "train " << r.train << " examples, test " << r.test << " examples, " << r.models
      << " models, N = " << r.samples << "\n";
  if (r.dollar) out << "\n$1 recogniser (Wobbrock et al. 2007, baseline):\n" << r.dollar->format();
  if (r.nearest)
    out << "\n1-nearest neighbour (resampled, scale-normalised, not rotated; baseline):\n"
        << r.nearest->format();
  out << "\nCondensation recogniser:\n" << r.condensation.format();
  if (r.dollar && r.nearest)
    out << "\nside by side: condensation " << std::fixed << std::setprecision(3)
        << r.condensation.accuracy() << "  $1 " << r.dollar->accuracy() << "  1-NN "
        << r.nearest->accuracy() << "\naccuracy: " << r.condensation.accuracy() << "\n";
  return out.str();
}

}  // namespace werkbank::eval
