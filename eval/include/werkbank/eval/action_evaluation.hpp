#pragma once
// Integrated action recognition on generated sequences (thesis Ch. 6.5, Table 6.2): training
// the one-hand trajectory models and the Put/Screw references on generated training persons,
// and the evaluation on persons never used in training with sim/'s symbolic scene — child and
// parent models per hand, Pick told from Place, the manipulated object (Eq. 6.9) against a
// nearest-object baseline, and the Ch. 5 activity recogniser on the same sequences.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/sim/action_scene.hpp"

namespace werkbank::eval {

using perception::ActionDomain;
using perception::ContextFactors;

// One-hand examples of a generated sequence: "Hand down L" from the left hand, "Approach"
// as "Approach L" (left hand) and "Approach R" (right hand), …; features (vx, vy).
std::vector<FeatureExample> hand_examples(const sim::ActivitySequence& sequence);

// Trains `spec` (data/gestures/construction_hands.json) and the Put/Screw references on
// generated persons (the persons and sequences of `options`).
Result<GestureModelSet> train_hand_trajectories(const GestureModelSet& spec,
                                                const ActivityTrainingOptions& options,
                                                double reject_factor = 3.0);

// The labelled example stream of a generated sequence (perception/action_examples.hpp): per
// frame its objects and hands lines, and before a frame's hands line a label line for every
// child and parent instance that starts there, named by `domain`'s models (a Pick/Place L
// activity whose truth is a pick: parent "Pick", children "Pick down", "Pick up", hand left).
// An error when a segment has no model in `domain`.
Result<std::string> labelled_stream_text(const sim::ActivitySequence& sequence,
                                         const sim::ActionScene& scene, const ActionDomain& domain);
// The training sequences of train_hand_trajectories with their scenes (seeded as the
// evaluation seeds a test sequence's), in person order.
struct GeneratedTraining {
  sim::ActivitySequence sequence;
  sim::ActionScene scene;
  int person = 0, index = 0;  // the sequence's number for its person
};
std::vector<GeneratedTraining> generated_training(const ActivityTrainingOptions& options);

struct ActionEvaluationOptions {
  int first_person = 101;  // never used in training
  int persons = 6;
  int sequences_per_person = 6;
  std::uint64_t seed = 2;
  int late_frames = 12;  // how long after the end of an activity its recognition may come
  sim::SceneNoise noise;
  std::optional<ContextFactors> factors;  // override the domain's
  int samples = 0;                        // override N (0: the domain's)
  bool compare_activities = true;         // run the Ch. 5 recogniser beside it
  // The nearest-object baseline: the object of the right type nearest to the hand's end of
  // reach in each of the reach's last `baseline_frames` frames, and the majority of those.
  // Chosen on validation persons 201-206 over 1, 2, 4, 8, 12 (docs/results.md).
  int baseline_frames = 8;
};

struct ActionRow {
  std::string name;
  int total = 0, recognised = 0;
  int activity_recognised = -1;  // the Ch. 5 recogniser's count (-1: not compared)
};
struct ActionReport {
  int persons = 0, sequences = 0;
  std::vector<ActionRow> children, parents;
  int pick_place = 0, pick_place_correct = 0;  // recognised Pick/Place with the right label
  int picks = 0, picks_object = 0, picks_recognised_object = 0;  // object of Eq. 6.9 right
  int baseline_object = 0;  // nearest object of the right type at the end of the reach (majority)
  int false_actions = 0;    // events matching no activity
  double mean_distinct_objects = 0;  // distinct bound objects among the samples (diversity)
  int contents_after_connect = 0, contents_resolved = 0;  // GHC resolved by the next action
  double parent_rate() const;
  double pick_place_rate() const;
};

ActionReport evaluate_actions(const ActionDomain& domain, const GestureModelSet& trajectories,
                              const GestureModelSet& activity_models,
                              const perception::Domain& activity_domain,
                              const ActionEvaluationOptions& options);
// Table 6.2 layout.
std::string format_action_report(const ActionReport& report, const ContextFactors& factors,
                                 int samples);

}  // namespace werkbank::eval
