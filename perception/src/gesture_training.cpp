// Training gesture models from trajectory examples (gesture_training.hpp).
#include "werkbank/perception/gesture_training.hpp"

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

}  // namespace werkbank::perception
