#pragma once
// Observation streams of construction sessions with known ground truth: a random valid plan
// (run on the two-hand model, reasoning/plan_execution.hpp), the table images it produces, and
// noise injected at chosen rates. Used by `werkbank eval symbolic` (eval/symbolic_evaluation.hpp),
// the tests and the benchmark. A generator draws: it lives in sim/ (sim may speak reasoning's
// types).
//
// A session: the parts the plan needs lie on a grid (120 mm apart), the plan's steps start
// at `start` and take `step_duration` seconds each; a Pick removes the part from the table at
// the start of its step, a Place lays the assembly's parts out in a row (30 mm apart) in a
// free place, a New adds a part. Between, the table camera delivers `frame_rate` images per
// second with noise (NoiseOptions). Plans: one assembly — a bolt, one to three misc parts,
// a nut — and with probability `second_assembly_probability` a second one that takes the
// first as its nut or misc part (as in Fig. 2.13); sometimes a `new` part first.
//
//   std::mt19937 rng(7);
//   auto s = generate_session(rng, GeneratorOptions{});
//   for (const auto& frame : s.frames) session.process(frame);   // a reasoning::SymbolicSession

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/reasoning/action_key.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::sim {

// The noise of the table camera's recognition results. Defaults: the "default noise" of
// the evaluation of docs/results.md (level 1).
// One documented default per field (CONVENTIONS.md 3); `duplicates` pairs such option
// structs across modules by their shape alone.
struct NoiseOptions {
  // Short occlusions (a hand passing, p. 43 case 1): per visible part and second, the rate
  // at which an occlusion starts; each lasts uniformly 0.1 .. occlusion_max seconds.
  double occlusion_rate = 0.05;
  double occlusion_max = 0.4;
  // Label flips (case 3): per detection, the probability that the type is replaced by
  // another type of the same colour (a bar3 seen as a bar5).
  double label_flip_probability = 0.05;
  // Spurious detections (case 2, a hand's shade): per image, the probability that a part
  // that is not there is detected for 1 .. spurious_max_frames images.
  double spurious_probability = 0.1;
  int spurious_max_frames = 3;
  // Dropped images: per image, the probability that no result is delivered at all.
  double dropped_frame_probability = 0.05;
  // Position jitter of every detection (mm, standard deviation).
  double position_sigma = 2.0;

  // Noise with memory (issue 28; every rate 0 by default, the earlier simulator's i.i.d.
  // noise, which draws the same numbers as before). A misread: per visible part and second,
  // the rate at which the camera starts to report it as one other part for misread_min ..
  // misread_max seconds (one label all that time): with probability misread_colour_share
  // another colour of its type (a colour error), else another type of its colour.
  double misread_rate = 0;
  double misread_min = 1.0, misread_max = 4.0;
  double misread_colour_share = 0.5;
  // Long occlusions (an arm resting over a part, longer than T_skip 1.2 s): per visible part
  // and second, the rate at which one starts; each lasts long_occlusion_min .. max seconds.
  double long_occlusion_rate = 0;
  double long_occlusion_min = 1.5, long_occlusion_max = 4.0;
  // Touching parts merged: two visible parts less than merge_distance mm apart are reported as
  // one (the first's label, at their middle) for merge_min .. merge_max seconds, starting at
  // merge_rate per such pair and second.
  double merge_rate = 0;
  double merge_distance = 40;
  double merge_min = 0.5, merge_max = 3.0;

  // The noise of issue 28's world at level 1: the defaults above plus misreads (0.02 per part
  // and second, 1-4 s, half of them colour errors), long occlusions (0.01 per part and second,
  // 1.5-4 s) and merges of touching parts (0.1 per pair and second, 0.5-3 s). Not chosen on
  // any reported number: rates of the same order as the i.i.d. ones'.
  static NoiseOptions with_memory();

  // Every rate multiplied by `level` (0: no noise); durations stay.
  NoiseOptions scaled(double level) const;
};

struct GeneratorOptions {
  double frame_rate = 10;      // table images per second
  double start = 1.5;          // seconds of the initial scene before the first step
  double step_duration = 1.5;  // seconds per plan step
  double second_assembly_probability = 0.5;
  double new_part_probability = 0.3;
  NoiseOptions noise;
};

// One action of the ground truth, comparable with detected events: its kind, for a pick or
// new the colour-type of the part ("assembly" for a picked assembly), and its hand (the hand
// that picks or places, the one that keeps a Put's or Screw's result; none for new). Two
// actions are the same only with the same hand.
struct TruthAction {
  reasoning::ActionKind kind = reasoning::ActionKind::pick;
  std::string subject;
  std::optional<reasoning::Hand> hand;
  bool operator==(const TruthAction&) const = default;
};

struct GeneratedSession {
  assembly::Plan plan;
  std::vector<TruthAction> truth;             // what the plan does, step by step
  std::vector<reasoning::TableFrame> frames;  // the noisy table stream
  double start = 0;                           // actions before this time are the initial scene
};

GeneratedSession generate_session(std::mt19937& rng, const GeneratorOptions& options);

// The comparable form of a detected event (reasoning::action_key and the hand; fusion and
// error events have no subject: kind error is compared as itself so that an error counts as a
// wrong detection).
inline TruthAction comparable(const reasoning::ActionEvent& event) {
  auto key = reasoning::action_key(event);
  const bool handed = event.kind != reasoning::ActionKind::new_part &&
                      event.kind != reasoning::ActionKind::fusion &&
                      event.kind != reasoning::ActionKind::error;
  return {key.kind, std::move(key.subject), handed ? event.hand : std::nullopt};
}

}  // namespace werkbank::sim
