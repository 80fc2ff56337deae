#pragma once
// The person camera's commands as configurations of the Workbench (thesis Ch. 4-5):
// `werkbank skin run` (images until the regions), `werkbank track` (regions until the hands)
// and `werkbank gestures recognise` (hands until the activities). Each returns the run's
// failure; the stages' problems go to `problem`, one line without newline each.
//
//   SkinRunOptions o;
//   o.input = "clip.mp4";
//   o.jsonl = true;
//   segment_skin(o, std::cout, [](const std::string& p) { std::cerr << p << "\n"; }, {});

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/pipeline/action_runs.hpp"
#include "werkbank/pipeline/sources.hpp"

namespace werkbank::pipeline {

struct SkinRunOptions {
  std::string input;           // an image, image folder, video file or camera index
  std::string init = "face";   // face | patch:X,Y,W,H | wave | global
  std::string model, options;  // "" = data/skin/'s global-model.json and options.json
  std::string out;             // a folder for the overlay and label pictures ("" = none)
  int max_frames = 0;          // > 0: stop after that many frames
  double fps = 0;              // frame rate, Hz; 0 = a video's own, an image folder's 25
  // Moving skin and a static model: the skin of `werkbank eval hands`'s validated chain
  // (PersonCameraOptions::motion restrict, skin_adapt false).
  bool moving = false;
  double wave_seconds = 3.0;  // the waving-hands initialisation
  // The regions stream (docs/streams.md) instead of one readable line per frame.
  bool jsonl = false;
};

// One line per frame on `out` (the regions stream's, or a readable summary), and `advance`
// (when given) told the frames done of those to come, when the source says how many.
Status segment_skin(const SkinRunOptions& options, std::ostream& out, const LineSink& problem,
                    const std::function<void(int done, int total)>& advance);

// Kalman tracks of a regions stream, the two hands as a `hands` line per regions frame (thesis
// p. 97-100), written to `out` ("" = standard output).
struct TrackRunOptions {
  std::string input, out;  // the regions stream (`-` for standard input) unless a source is given
  perception::TrackerOptions tracker;
};
Status track_hands(const TrackRunOptions& options, std::unique_ptr<Source> regions,
                   const LineSink& problem);

// Every valid line of a `hands` stream passed through (so a later stage still sees the hands),
// each parent recognition following as an `activities` line with the domain's hand, action
// and Connect type.
struct ActivityRunOptions {
  std::string models;                   // two-hand models ("" = the domain's models file)
  std::string domain = "construction";  // a name under data/domains/ or a folder/file
  std::string input, out;               // the hands stream (`-`: stdin); "" = standard output
};
Status recognise_activities(const ActivityRunOptions& options, const LineSink& problem);

}  // namespace werkbank::pipeline
