#pragma once
// SymbolicSession: the whole symbolic layer of Fig. 2.10 on one observation stream — part
// memory, then the action detector — with a log of what happened, for replay, the demo,
// the evaluation, the pipeline's Workbench and tests.
//
// Inputs: observations (observation.hpp). Table frames go through the part memory and the
// detector; hand positions to the detector; recognised activities (perception's activities
// stream) to the detector as hints for the next Pick/Place/Connect within
// `activity_window` seconds (ActionDetector::take_activity), and into activities();
// observed explicit actions (an event line a person reports, StreamKind::action) through
// apply_observed — the detector's two-hand model, as every other action; text and other
// lines only advance the time. The session may start from a given scene (start_from: a
// scene file, reasoning/scene_io.hpp) instead of an empty table. Outputs: the scene changes with
// the action events they caused, and the scene.
//
//   SymbolicSession session(PartMemoryOptions::load_file(…).value());
//   for (const auto& o : stream.observations)
//     for (const auto& step : session.process(o)) print(step);
//   session.scene();        // table, hands, history
//   session.activities();   // the recognised activities taken, in order

#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/action_detector.hpp"
#include "werkbank/reasoning/part_memory.hpp"

namespace werkbank::reasoning {

// One scene change and the action events it caused.
struct SessionStep {
  SceneChange change;
  std::vector<ActionEvent> events;
};

// A recognised activity as the session took it.
struct TakenActivity {
  double t = 0;
  ActivityObservation activity;
};

class SymbolicSession {
 public:
  // activity_window: seconds after a recognised activity in which it chooses the hand (or
  // the connection) of the next action; >= 0. The default covers T_skip (1.2 s) plus the
  // part memory's confirmation of a disappearance.
  explicit SymbolicSession(PartMemoryOptions memory = {}, ActionDetectorOptions detector = {},
                           double activity_window = 2.0);

  // One observation of any stream (see above); returns the scene changes it caused.
  std::vector<SessionStep> process(const Observation& observation);
  std::vector<SessionStep> process(const TableFrame& frame);
  // An observed explicit action: the event line of an action observation (its `text`,
  // scene_io.hpp) parsed and applied through ActionDetector::apply_observed, at the
  // observation's time when the line gives no "t" (or 0). The error says why and changes
  // nothing: "event pick: the left hand already holds red-round-bolt", "event jump: unknown
  // event (…)". process() leaves action observations to this (their refusals have a reason).
  Result<ActionEvent> apply_observed(const Observation& observation);
  // Starts from `scene` (table, hands, history) instead of an empty table
  // (ActionDetector::start_from); the part memory is not told.
  void start_from(const SceneState& scene) { detector_.start_from(scene); }

  // A recognised action of the integrated recogniser (ActionDetector::take_recognised, with
  // `activity_window` as its window); advance(t) applies those no table change confirmed
  // before t (ActionDetector::settle_recognised). Both return the events caused.
  std::vector<ActionEvent> take_recognised(const RecognisedHandAction& action) {
    return detector_.take_recognised(action, activity_window_);
  }
  std::vector<ActionEvent> advance(double t) { return detector_.settle_recognised(t); }
  const SceneState& scene() const { return detector_.scene(); }
  const PartMemory& memory() const { return memory_; }
  const ActionDetector& detector() const { return detector_; }
  // The most recent activities taken (at most the detector's history_limit), in order.
  const std::vector<TakenActivity>& activities() const { return activities_; }
  // How many activities were taken in all (also those activities() no longer holds).
  std::size_t activities_taken() const { return activities_taken_; }
  // The placed assemblies handed on for fusion since the last call
  // (ActionDetector::take_fusion_hand_offs).
  std::vector<FusionHandOff> take_fusion_hand_offs() { return detector_.take_fusion_hand_offs(); }

 private:
  PartMemory memory_;
  ActionDetector detector_;
  double activity_window_;
  std::size_t history_limit_;
  std::vector<TakenActivity> activities_;
  std::size_t activities_taken_ = 0;
};

}  // namespace werkbank::reasoning
