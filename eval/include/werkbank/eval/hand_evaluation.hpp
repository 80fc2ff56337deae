#pragma once
// Hands on real frames (issue 15 item 4): the clips of the Something-Else data set
// (../shared/data/person/something-else: frames of a hand moving an object on a table, a hand
// box per annotated frame) through the person camera's chain — skin segmentation
// (perception/skin_segmenter), moving skin (perception/moving_skin), region tracking and hand
// selection (perception/hand_tracker) — scored against the hand boxes: the share of annotated
// frames where the selected hand's centre lies inside the true box, and the distance of that
// centre from the box's centre. In the same run, the baselines: the largest skin region of the
// global model, and the tracker on the global model's regions (what `werkbank run` does).
//
//   auto clips = load_something_else(shared_data_directory() / "person/something-else");
//   auto report = evaluate_hands(*clips, HandEvaluationOptions{});
//   std::cout << format_hand_report(*report);
//
// The clips are split by name (string order): the first five are the validation clips every
// option was chosen on, the other eight the test clips docs/results.md reports.

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/moving_skin.hpp"

namespace werkbank::eval {

struct HandBox {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  // Border included.
  bool contains(double x, double y) const { return x >= x1 && x <= x2 && y >= y1 && y <= y2; }
  double cx() const { return (x1 + x2) / 2; }
  double cy() const { return (y1 + y2) / 2; }
};

// An annotated object of a frame: its annotation id ("object 0"), its name and its box.
struct ClipObject {
  std::string id, category;
  HandBox box;
};

struct HandClip {
  std::string name;
  std::vector<std::filesystem::path> frames;     // in order
  std::vector<std::optional<HandBox>> hand;      // one per frame: the annotated hand box, if any
  std::vector<std::vector<ClipObject>> objects;  // one per frame: the other annotated boxes
  int annotated() const;                         // frames with a hand box
};

// The clips of DIR (annotations.json and videos/<clip>/NNNN.jpg), in name order. Errors
// name the file and what is wrong (a frame without its image, a label without box2d, …).
Result<std::vector<HandClip>> load_something_else(const std::filesystem::path& dir);
// The same from the annotation file's text (`where` names it in messages) and the folder of
// the clips' frames.
Result<std::vector<HandClip>> parse_something_else(const std::string& text,
                                                   const std::string& where,
                                                   const std::filesystem::path& videos);

enum class ClipSet { validation, test, all };
Result<ClipSet> parse_clip_set(const std::string& word);
std::string to_string(ClipSet set);
// The clips of the set: validation = the first five in name order, test = the others.
std::vector<HandClip> select_clips(const std::vector<HandClip>& clips, ClipSet set);

// One method's score over some frames. A frame where the method selects no hand is a miss
// and has no centre error.
struct HitScore {
  int frames = 0;              // annotated hand frames
  int hits = 0;                // selected centre inside the hand box
  int selected = 0;            // frames with a selected hand
  std::vector<double> errors;  // centre errors (pixels) of the frames with a selection
  void add(const HandBox& truth, const std::optional<std::array<double, 2>>& centre);
  void add(const HitScore& other);
  double hit_rate() const;      // hits / frames (0 without frames)
  double median_error() const;  // -1 without errors
  double mean_error() const;    // -1 without errors
};

// Rejection of skin regions that are not hands, by size, shape and persistence (a cue of its
// own in the report, and a part of the combined chain): a region is kept when it covers at
// least `min_area_share` of the image, its compactness (4 pi area / perimeter^2) is at least
// `min_compactness`, and a region of the previous frame lay within `gate` pixels of it for its
// last `min_frames` - 1 frames (it persists). The defaults: the choice on the validation clips
// (docs/results.md, "Cues side by side"): size only.
struct RegionRejection {
  double min_area_share = 0.01;
  double min_compactness = 0.0;
  int min_frames = 1;
  double gate = 30.0;
  Status validate() const;
};

// The chain being evaluated (the baselines are fixed: the global model's segmentation).
// The defaults are the choice on the validation clips (docs/results.md, "Real frames:
// something-else").
struct HandChainOptions {
  // Skin model: "global" = data/skin/global-model.json; "moving" = the global model until the
  // first frame with a moving skin region, then a model initialised from that region's pixels.
  std::string init = "global";
  bool adapt = false;  // the segmenter's model update (p. 87-89) after initialisation
  perception::MotionOptions motion;
  double gate = 30.0;  // tracker gate, pixels
  int max_misses = 5;  // tracker: frames without a region before a track ends
  // Frames the last selected centre is kept when no track took a region (a hand that stops
  // moving leaves no moving skin); 0 = none.
  int hold = 5;
  // Which track is the hand: "travel" = HandTracker::best_track() (lifetime x (1 + distance
  // from its start), p. 100), "area" = the track that took the largest region this frame (the
  // largest region, Kalman-filtered and gated). The global-model tracker baseline uses the same.
  std::string selection = "area";
  // The size/shape/persistence cue and the combined chain's rejection.
  RegionRejection rejection;
  Status validate() const;
  // The command line's words: the moving-skin mode (restrict, filter, none), the model update
  // (on, off) and, when three numbers are given, the rejection's min area share, compactness
  // and frames; then validate().
  Status set_from_words(const std::string& motion_mode, const std::string& adapt_word,
                        const std::vector<double>& rejection_numbers);
};

struct HandEvaluationOptions {
  HandChainOptions chain;
  std::filesystem::path skin_options;  // "" = data/skin/options.json
  std::filesystem::path skin_model;    // "" = data/skin/global-model.json
  double fps = 12.0;                   // the clips' frame rate (t = frame / fps)
  int max_frames = 0;                  // per clip; 0 = all
  // A folder for pictures of the annotated frames (CLIP-NNNN.png: the frame with the hand box
  // in green, the baseline's centre red, the chain's blue; beside it the global model's skin
  // in grey and the chain's moving skin in white); "" = none.
  std::filesystem::path dump;
  std::function<void(const std::string&)> progress;  // a line per clip, or nothing
};

// The methods in report order: each cue alone, then the chains that combine them, on the same
// frames in the same run. Skin: the largest skin region of the global model; tracker: the
// Kalman tracker's prediction and gate on those regions; moving skin: the largest region of
// skin AND frame difference; motion: the largest region of frame difference alone (no skin);
// rejection: the largest global-model skin region kept by RegionRejection; the chain: moving
// skin + tracker (the options' chain); combined: the rejection's regions of moving skin (the
// chain's model), or, in a frame without one, those of the still skin within the tracker's gate
// of the last hand (a hand held still), then the tracker.
inline constexpr const char* kHandMethods[] = {"skin: largest region (global model)",
                                               "tracker on skin (global model)",
                                               "moving skin: largest region",
                                               "chain: moving skin + tracker",
                                               "motion alone: largest moving region",
                                               "rejection: largest kept skin region",
                                               "combined: kept moving|still skin + tracker"};
inline constexpr int kHandMethodCount = 7;

struct HandClipRow {
  std::string clip;
  int frames = 0;
  HitScore score[kHandMethodCount];
};

struct HandReport {
  std::string set;  // validation / test / all / the clips given
  HandChainOptions chain;
  std::vector<HandClipRow> clips;
  HitScore total[kHandMethodCount];
  double seconds = 0;  // wall time of the run
};

Result<HandReport> evaluate_hands(const std::vector<HandClip>& clips,
                                  const HandEvaluationOptions& options);

std::string format_hand_report(const HandReport& report);
// One JSON object: the options, per clip and in total per method frames, hits, hit_rate,
// selected, median_error, mean_error.
std::string hand_report_json(const HandReport& report);

}  // namespace werkbank::eval
