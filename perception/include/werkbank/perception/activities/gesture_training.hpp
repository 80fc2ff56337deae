#pragma once
// Training gesture models from labelled, segmented trajectory examples (thesis p. 100): the
// feature frames of an example (Eq. 5.2 for two hands, velocities of the resampled stroke for
// one hand) and the child models' mean trajectories and deviations.
//
//   auto examples = read_examples("dollar1.jsonl");
//   auto models = train_from_examples(*GestureModelSet::load_file(spec), *examples);

#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::perception {

// Feature frames of an example for `spec`: Eq. 5.2 for two-hand specs (5 features), else
// (vx, vy) of the (resampled) right-hand stroke, or (x, y, vx, vy) when the spec lists
// "x", "y", "vx", "vy" (x, y relative to the centroid, in the same 100-unit box).
std::vector<std::vector<double>> example_features(const GestureModelSet& spec,
                                                  const TrajectoryExample& example);

Result<GestureModelSet> train_from_examples(const GestureModelSet& spec,
                                            const std::vector<TrajectoryExample>& examples);

}  // namespace werkbank::perception
