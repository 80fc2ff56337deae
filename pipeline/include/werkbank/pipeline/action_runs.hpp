#pragma once
// The Workbench with action recognition only (thesis Ch. 6; no person camera, no symbolic
// layer) on recorded hands and objects streams: `werkbank actions recognize` (one event line
// per recognised action) and `werkbank actions areas` (the unified context areas of every
// frame as an `areas` stream, p. 117, and one frame's as a picture).
//
//   ActionRunOptions o;
//   o.inputs = {"hands.jsonl", "objects.jsonl"};
//   auto counts = recognise_actions(o, std::move(models), [](const std::string& p) {
//     std::cerr << p << "\n";
//   });

#include <functional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::pipeline {

// Where a run's messages go, one line without newline each.
using LineSink = std::function<void(const std::string& line)>;

// Hands and objects streams (files, `-` for standard input) in time order; at the same time
// the objects come first, so a frame's hands see its scene. Each stream's problems go to
// `problem`, its other streams are left out.
Result<std::vector<reasoning::Observation>> read_hands_and_objects(
    const std::vector<std::string>& inputs, const LineSink& problem);

struct ActionRunOptions {
  std::string domain = "construction";  // a name under data/domains/ or an actions file
  // The trained trajectory models' file ("" = train now): read by the caller, who passes the
  // models (eval::trajectory_models).
  std::string models;
  std::string out;    // the event (or areas) lines; "" = standard output
  std::string trace;  // recognise: one JSON line per frame and hand written here ("" = none)
  std::vector<std::string> inputs;  // hands and objects streams
};

struct RecognisedActions {
  int actions = 0;        // event lines written
  std::size_t lines = 0;  // hands and objects lines read
};

// The event lines of every action recognised on the trained `models` of the domain.
Result<RecognisedActions> recognise_actions(const ActionRunOptions& options,
                                            perception::GestureModelSet models,
                                            const LineSink& problem);

struct AreaRunOptions : ActionRunOptions {
  AreaRunOptions() { domain = "office"; }
  double min_weight = -1;  // < 0: the domain's
  std::string svg;         // the picture of one frame's areas ("" = none)
  double at = -1;          // the picture's time (s); < 0: the frame with the heaviest areas
};

struct DrawnAreas {
  int frames = 0;
  double picture_t = -1;  // the time of the frame drawn (-1: none)
};

// The `areas` line of every frame of action recognition on the domain's trained `models`, and
// one frame's areas over its objects and hands as an SVG picture.
Result<DrawnAreas> draw_action_areas(const AreaRunOptions& options,
                                     perception::GestureModelSet models, const LineSink& problem);

}  // namespace werkbank::pipeline
