#pragma once
// The integrated recogniser with object context on real hands and objects (issue 12): the
// Something-Else clips (../shared/data/person/something-else, hand_evaluation.hpp's reader)
// give a hand box and the object boxes per annotated frame. Each clip becomes a hands stream
// and an objects stream in the person camera's coordinates — box centres scaled from the
// clip's 427 px width to the person camera's 192 px, the 12 fps resampled to the models' 25 Hz
// by linear interpolation of the hand centre between annotated hand frames (held before the
// first and after the last), each frame's objects those of the nearest clip frame, ids the
// annotation's ("object 0" -> o0) and types the object names — and the construction domain's
// recogniser runs on it. The annotated hand is given to the right hand's recogniser; the left
// hand rests still at (60, 62), the generator's rest position.
//
// What is scored. The data carries no action label (the clip's Something-Something label is
// not in annotations.json), so pick against place/push is shown, not scored. Scored is *which
// object*: the truth is the annotated object whose box centre moves farthest from where it was
// first annotated (the manipulated one moves with the hand), against the first recognised
// action's object; the baseline in the same run is the object whose centre lies nearest the
// hand's centre, averaged over the annotated hand frames. Nothing here was chosen on the clips:
// the scale and rate are the person camera's, the hand and the rest position fixed beforehand.
//
//   auto clips = load_something_else(dir);
//   auto report = evaluate_real_actions(*clips, domain, models, {});
//   std::cout << format_real_action_report(report);

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/hand_evaluation.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/activities/gesture_model.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::eval {

struct RealActionOptions {
  double clip_fps = 12.0;              // the clips' frame rate (the shared data's README)
  double frame_rate = 25.0;            // the person camera's and the trajectory models' (p. 111)
  double scale = 192.0 / 427.0;        // clip pixels to person-camera pixels
  std::array<double, 2> rest{60, 62};  // the other (left) hand, still
  int samples = 0;                     // override N (0: the domain's)
  std::function<void(const std::string&)> progress;  // a line per clip, or nothing
};

// A clip as the recogniser's input.
struct ClipStreams {
  std::string clip;
  std::vector<double> t;
  std::vector<std::array<double, 2>> left, right;
  std::vector<std::vector<reasoning::SceneObject>> objects;
};
// An error when the clip has no hand box.
Result<ClipStreams> clip_streams(const HandClip& clip, const RealActionOptions& options);
// The hands and objects lines of docs/streams.md (what `werkbank actions recognize` reads).
std::string to_json_lines(const ClipStreams& streams);

struct RealActionRow {
  std::string clip, set;  // set: validation (the first five clips by name) or test
  int hand_frames = 0, objects = 0;
  std::string skipped;   // why the clip is not scored ("" when scored)
  std::string moved;     // truth: the object that moved farthest (id and name)
  std::string baseline;  // the object nearest the hand on average
  std::string first;     // the first recognised action's object ("" none)
  std::string events;    // every recognised action: "pick o0 0.93 @1.20 s; …"
  // Below the recognition threshold: the right hand's Pick child ("Pick down") at the frame of
  // its highest end probability (Eq. 5.10), and the object its samples were bound to most
  // there (Eq. 6.9) — what the context says even when the trajectory is not recognised.
  double pick_end = 0;
  std::string context_object;
};
struct RealActionReport {
  std::vector<RealActionRow> rows;
  struct Totals {
    int clips = 0, with_action = 0, recogniser_right = 0, baseline_right = 0, context_right = 0;
  } validation, test;
};

RealActionReport evaluate_real_actions(const std::vector<HandClip>& clips,
                                       const perception::ActionDomain& domain,
                                       const perception::GestureModelSet& trajectories,
                                       const RealActionOptions& options);
std::string format_real_action_report(const RealActionReport& report);
// One JSON object: the rows and the totals.
std::string real_action_report_json(const RealActionReport& report);

}  // namespace werkbank::eval
