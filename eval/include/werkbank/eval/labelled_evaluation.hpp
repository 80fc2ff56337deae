#pragma once
// Action models measured on labelled recordings (a user's own, perception/actions/
// action_examples.hpp): the parent labels are the truth. And the F factors of Algorithm 1 chosen
// by leave-one-recording-out cross-validation inside the training recordings (issue 27, "the F
// factors are chosen by cross-validation"), so a domain taught from recordings needs no factors
// tuned by hand.
//
//   auto score = score_on_labelled(domain, models, streams, {});
//   // score->recognised of score->actions labels; score->object_right of score->with_object
//
// A label is recognised when an event of its parent's action (pick, place, connect, touch), for
// its hand (any for "both"), is recognised between the middle of the label and `late` seconds
// after its end, each event matching one label at most; its object is right when the label
// names one and the event names the same id.

#include <functional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"

namespace werkbank::eval {

struct LabelledScore {
  int actions = 0;       // parent labels
  int recognised = 0;    // with a matching event
  int with_object = 0;   // parent labels that name an object
  int object_right = 0;  // of those, matched by an event that names it
  int extra = 0;         // events that match no label
  // (recognised + object_right - extra) / (actions + with_object): one number to compare by.
  double score() const;
};

struct LabelledScoreOptions {
  double late = 0.4;  // s after a label's end an event may still come
  int samples = 0;    // > 0: N per hand in place of the domain's
};

// The models (their context section applied, as the recogniser does) on `streams`.
Result<LabelledScore> score_on_labelled(const perception::ActionDomain& domain,
                                        const perception::GestureModelSet& models,
                                        const std::vector<perception::LabelledStream>& streams,
                                        const LabelledScoreOptions& options);

// One row of the cross-validation: the factors and the summed score of its held-out folds.
struct FactorScore {
  perception::ContextFactors factors;
  LabelledScore held_out;
};
struct FactorChoice {
  perception::ContextFactors chosen;
  std::vector<FactorScore> grid;
};

// Leave-one-recording-out over `grid` (default: F_necessary 1.05, 1.3, 2, 4 with F_missing
// 0.95, 0.7, 0.5, 0.25; F_optional and F_nocontext 1): per fold, the trajectory models and
// the context areas are taught from the other recordings (train_from_labelled,
// learn_context_areas) and each grid row recognises the held-out one at `options.samples`
// (default 1000) samples per hand. The chosen row has the best summed score (of equal ones the
// first). Needs at least 3 recordings (else an error says so); parent labels alone are enough.
std::vector<perception::ContextFactors> default_factor_grid();
Result<FactorChoice> choose_factors(const perception::ActionDomain& domain,
                                    const perception::GestureModelSet& spec,
                                    const std::vector<perception::LabelledStream>& streams,
                                    const std::vector<perception::ContextFactors>& grid,
                                    LabelledScoreOptions options,
                                    const std::function<void(const std::string&)>& progress);

// "F 2.00/0.50: 30 of 36 actions, 17 of 18 objects, 2 extra (score 0.77)".
std::string describe(const FactorScore& row);

}  // namespace werkbank::eval
