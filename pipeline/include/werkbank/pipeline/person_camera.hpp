#pragma once
// The person camera's stages (docs/streams.md data flow, thesis Ch. 4-5):
//
//   image ─[SkinStage]─> regions ─[TrackingStage]─> hands ─[ActivityStage]─> activities
//   (BGR frame)          (skin regions, p. 85)      (two hands, p. 97-100)   (observations of
//                                                     │                       stream activity)
//                                   objects (Θ_t) ─> [ActionStage] ─> recognised actions
//                                                                     (Pick(X)/Place(X)/Connect,
//                                                                      thesis Ch. 6)
//
// Each wraps one perception component (SkinSegmenter::process, HandTracker::step,
// ActivityRecogniser::step) behind the uniform Stage interface; the components stay in
// person_camera.cpp, the streams are perception's regions and reasoning's hands (streams.hpp).
// Activities become reasoning's `activity` observations with the meaning the domain gives each
// model (which hand acts, which symbolic action, the Connect's Put/Screw type;
// data/domains/construction/domain.json, perception/domain.hpp), so the symbolic layer never reads
// a model name.
//
//   auto skin = SkinStage::create({}).value();          // data/skin/options.json, global model
//   auto tracking = TrackingStage();
//   auto activity = ActivityStage::create({}).value();  // a trained two-hand model set
//   for (auto& regions : skin.process(image, t))
//     for (auto& hands : tracking.process(regions, t))
//       for (auto& a : activity.process(hands, t)) session.process(a);

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"
#include "werkbank/perception/skin/moving_skin.hpp"
#include "werkbank/pipeline/stage.hpp"
#include "werkbank/reasoning/action_detector.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {
struct GestureModelSet;
}

namespace werkbank::pipeline {

// Which camera took an image: the person camera (skin segmentation, hands, activities) or the
// top-down table camera (object recognition, the `table` stream; table_camera.hpp).
enum class Camera { person, table };

// One camera frame (BGR, 8 bit) at time t; the person camera's unless `camera` says otherwise.
struct Image {
  double t = 0;
  cv::Mat bgr;
  Camera camera = Camera::person;
  std::string name{};  // the frame's name at its source ("0001" of 0001.png), or ""
};

struct PersonCameraOptions {
  // Skin segmentation options; "" = data/skin/options.json.
  std::filesystem::path skin_options;
  // The global skin model the segmenter starts from (thesis p. 84, initialisation 4);
  // "" = data/skin/global-model.json.
  std::filesystem::path skin_model;
  // How the segmenter starts (thesis p. 82-84, perception/skin/skin_initialisation.hpp):
  // "global" (skin_model), "face" (the first face found, skin_model as its prior), "patch:X,Y,
  // W,H" (a patch of the first image) or "wave" (the waving hands of the first
  // skin_wave_frames images, which give no regions). Until it has started, an image where
  // the face or patch gives too few skin pixels is a regions frame with a note when
  // skin_init_retries (a video: a face may come later), else the run's failure.
  std::string skin_init = "global";
  int skin_wave_frames = 75;
  bool skin_init_retries = true;
  // A folder for each image's NAME-overlay.png and NAME-label.png (the skin mask over the
  // image, and the mask; `werkbank skin run --out`); "" = none.
  std::filesystem::path skin_pictures;
  // Each regions frame carries its image's name ("frame", `werkbank skin run` writes it).
  bool skin_frame_names = false;
  // Moving skin (perception/skin/moving_skin.hpp) between the segmentation and the regions:
  // mode restrict keeps the skin pixels that changed since the previous frame (skin AND frame
  // difference, the chain `werkbank eval hands` validates; `werkbank skin run --moving`),
  // none (the default) keeps every skin region: moving skin loses a hand held still, and on
  // generated person 7 one of its six activities (docs/results.md, "Real frames").
  perception::MotionOptions motion{perception::MotionMode::none};
  // The segmenter's model update (p. 87-89) after initialisation: nullopt = skin_options'
  // `adapt`; false = a static model, as the validated chain.
  std::optional<bool> skin_adapt{};
  // Association gate (pixels) and frames without a region before a track ends (hand_tracker.hpp).
  double tracker_gate = 30.0;
  int tracker_max_misses = 5;
  // How the tracker chooses the two hands (perception::TrackerOptions::selection).
  std::string tracker_selection = "travel";
  // The recognition domain (perception/domain.hpp): a name under data/domains/ or a path;
  // "" = "construction".
  std::string domain;
  // A trained two-hand model set (Eq. 5.2 features); "" = the domain's models file, which
  // must then have been trained (`werkbank gestures train`).
  std::filesystem::path gesture_models;
  // No hands, no actions: a recognised activity is taken only when its acting hand (both for
  // a two-handed one) was a hand, i.e. the mean hand score of its last hand_evidence_frames
  // hands frames (HandEvidence) is at least min_hand_score; else it is rejected (counted in
  // ActivityStage::rejected). A hands stream without scores is not gated.
  double min_hand_score = 0.5;
  int hand_evidence_frames = 25;
};

// The evidence that the tracked hands are hands: per hand the mean of its hand scores
// (reasoning::HandObservation::score) over the last `frames` hands frames in which it was seen.
//
//   HandEvidence evidence(25);
//   evidence.see(hands.hands);
//   if (auto s = evidence.score(reasoning::Hand::right); s && *s < 0.5) { /* not a hand */ }
class HandEvidence {
 public:
  explicit HandEvidence(int frames = 25) : frames_(frames) {}
  void see(const std::vector<reasoning::HandObservation>& hands);
  // The hand's mean score; nullopt before it was seen with a score.
  std::optional<double> score(reasoning::Hand hand) const;
  // The lower of the two hands' scores (a two-handed activity); nullopt when neither has one.
  std::optional<double> both() const;

 private:
  int frames_;
  std::vector<double> scores_[2];  // the last `frames_` scores of left, right
};

// What the person camera saw of hands over a run (Workbench::person_camera): frames, the hands
// frames in which some hand's evidence (HandEvidence) reached min_hand_score, the best evidence
// and the activities rejected for want of a hand. scored = false: no hands frame had scores.
struct HandSummary {
  int images = 0, hand_frames = 0, hands_frames = 0, rejected = 0;
  bool scored = false;
  double best = 0;
  // "" or, when images were seen and no hand: why no activity can come of them.
  std::string no_hand_note(double min_hand_score) const;
};

// The three stages have the same movable pimpl shape on purpose (`duplicates` pairs them):
// it keeps perception's components (and their OpenCV and Eigen types) out of this header.
class SkinStage : public Stage<Image, RegionsFrame> {
 public:
  // Fails when the options, the global model or (init face, or a face_interval) the face
  // detector cannot be read.
  static Result<SkinStage> create(const PersonCameraOptions& options);
  SkinStage(SkinStage&&) noexcept;
  SkinStage& operator=(SkinStage&&) noexcept;
  ~SkinStage() override;
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  // Before the segmenter has started: nothing (wave), a frame with a note, or nothing and a
  // failure (take_failure).
  std::vector<RegionsFrame> process(const Image& image, double t) override;
  // Why the segmenter could not start ("NAME: reason"), once; ok otherwise.
  Status take_failure();
  bool started() const;

 private:
  struct Impl;
  explicit SkinStage(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class TrackingStage : public Stage<RegionsFrame, ImageHands> {
 public:
  explicit TrackingStage(const PersonCameraOptions& options = {});
  TrackingStage(TrackingStage&&) noexcept;
  TrackingStage& operator=(TrackingStage&&) noexcept;
  ~TrackingStage() override;
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  std::vector<ImageHands> process(const RegionsFrame& regions, double t) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ActivityStage : public Stage<ImageHands, reasoning::Observation> {
 public:
  // Fails when the model set cannot be read, is not a two-hand set or is not trained.
  static Result<ActivityStage> create(const PersonCameraOptions& options);
  ActivityStage(ActivityStage&&) noexcept;
  ActivityStage& operator=(ActivityStage&&) noexcept;
  ~ActivityStage() override;
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  // Parent recognitions only (a Pick/Place or a Connect, with its Put/Screw type); frames
  // before both hands are known give nothing.
  std::vector<reasoning::Observation> process(const ImageHands& hands, double t) override;
  // After process(): each parent model's end probability p_end in that frame (thesis Fig. 5.6;
  // the Condensation filter's weight of samples at the model's last child's end), in the
  // model set's order; empty before both hands were known.
  struct EndProbability {
    std::string model;
    double p_end = 0;
  };
  std::vector<EndProbability> end_probabilities() const;
  // Recognised activities dropped because their hand evidence stayed below min_hand_score.
  int rejected() const;

 private:
  struct Impl;
  explicit ActivityStage(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Action recognition with object context (thesis Ch. 6; perception/action_recogniser.hpp).
struct ActionRecognitionOptions {
  // The trained one-hand trajectory models (`werkbank actions train`); "" = no action
  // recognition.
  std::filesystem::path models;
  // The action domain: a name under data/domains/ (NAME/actions.json) or a file;
  // "" = "construction".
  std::string domain;
  int samples = 0;  // N per hand; 0 = the domain's (3000, p. 125)
  // Models trained in this process (`werkbank actions recognize` without --models trains on
  // generated persons first): used instead of the `models` file when set.
  std::shared_ptr<const perception::GestureModelSet> trained;
  // Pieces of the unified context areas lighter than this are left out; < 0 = the domain's
  // area_min_weight.
  double area_min_weight = -1;
  bool enabled() const { return !models.empty() || trained != nullptr; }
};

// The unified context areas of one frame (thesis p. 117, perception/unified_areas.hpp): from
// the action recognisers' samples after that frame, one area per expected object type and one
// per classifier of the domain, pieces lighter than the domain's area_min_weight left out.
struct UnifiedAreasFrame {
  double t = 0;
  perception::UnifiedAreas areas;
};

// The integrated recogniser of both hands on the hands stream and the scene Θ_t of the
// `objects` stream (person-camera pixels, Eq. 6.13): each recognised Pick(X) / Place(X) /
// Connect (Put or Screw) in the symbolic layer's form (perception::to_hand_action), for
// SymbolicStage::take_recognised. A pick's label is its object's colour and type as last
// seen in the objects stream. A one-handed domain (the office: the right hand) needs only
// that hand. After each frame the stage also has the unified context areas of its samples
// (last_areas), for a task-based object recogniser that looks only there.
class ActionStage : public Stage<ImageHands, reasoning::RecognisedHandAction> {
 public:
  // Fails when the domain or the models cannot be read or the models are not trained.
  static Result<ActionStage> create(const ActionRecognitionOptions& options);
  ActionStage(ActionStage&&) noexcept;
  ActionStage& operator=(ActionStage&&) noexcept;
  ~ActionStage() override;
  // The contract without a stage (the Workbench lists its stages by it before building them).
  static StageContract declared();
  StageContract contract() const override { return declared(); }
  // The scene the next hands are seen in: an `objects` observation's objects.
  void see(const std::vector<reasoning::SceneObject>& objects);
  // Frames before the domain's hands are known give nothing; a Connect that is neither Put nor
  // Screw (no trained references) gives nothing either.
  std::vector<reasoning::RecognisedHandAction> process(const ImageHands& hands, double t) override;
  // The recogniser's event lines of the last process() call (perception::to_json_line:
  // object, P_O shares, reason).
  const std::vector<std::string>& last_lines() const;
  // The recognisers' state after the last frame they stepped on, one JSON line per hand
  // (perception/actions/action_trace.hpp; `werkbank actions recognize --trace`).
  std::vector<std::string> trace_lines() const;
  // The scene Θ_t of the last frame (the last `objects` observation's objects) and the hand
  // recognisers' positions after it (left first; a one-handed domain's one), for a picture of
  // its areas (perception::areas_svg).
  const std::vector<reasoning::SceneObject>& scene() const;
  std::vector<std::array<double, 2>> hand_positions() const;
  // The unified context areas after the last frame the recognisers stepped on (nullopt before
  // the first); its `areas` line is perception::to_json_line(frame.t, frame.areas).
  const std::optional<UnifiedAreasFrame>& last_areas() const;

 private:
  struct Impl;
  explicit ActionStage(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::pipeline
