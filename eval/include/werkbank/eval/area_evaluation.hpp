#pragma once
// Unified context areas (thesis Ch. 6.7) measured on generated sequences: per frame the share
// of the image inside the object-specific unified areas, and the share of the manipulated
// objects that lie inside the area of their type when the hand reaches them (recall), on the
// office (right hand) or the construction sequences (both hands), for several min_weight
// values in one run (the recogniser does not depend on it).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"

namespace werkbank::eval {

struct AreaEvaluationOptions {
  int first_person = 101;  // test persons; 201.. validation
  int persons = 6;
  int sequences_per_person = 2;  // construction
  int repetitions = 10;          // office
  std::uint64_t seed = 2;
  int samples = 0;  // override N (0: the domain's)
  int width = 192, height = 144;
  std::vector<double> min_weights{0.0, 0.001, 0.003, 0.01, 0.03, 0.1};
};

struct AreaRow {
  double min_weight = 0;
  int frames = 0;
  double mean_share = 0, p95_share = 0;  // of the image, 0..1
  int manipulated = 0, inside = 0;       // objects reached, of them inside their type's area
  std::map<std::string, std::pair<int, int>> by_type;  // type: (reached, inside)
  // Each object outside its type's area: when, where, and which child models the samples'
  // weight was in at that frame ("person 201 t=12.32 s phone o3 at (40,96), hand (41,95):
  // lift left 0.62, reach left/2 0.30, …"; /k: the context segment of a child with context).
  std::vector<std::string> misses;
  double recall() const { return manipulated ? static_cast<double>(inside) / manipulated : 0; }
};

std::vector<AreaRow> evaluate_areas(const perception::ActionDomain& domain,
                                    const perception::GestureModelSet& trajectories,
                                    const AreaEvaluationOptions& options);
// With `misses`: every object outside its area at the first min_weight (AreaRow::misses).
std::string format_area_rows(const std::vector<AreaRow>& rows, bool misses = false);

}  // namespace werkbank::eval
