// The person camera's stages on perception's components (person_camera.hpp). The stages'
// components are included here only; the streams between them are perception's and
// reasoning's types (streams.hpp), so the Workbench's stages and the commands of the pipe
// chain (`skin run --jsonl | track - | gestures recognise -`) write and read the same lines.
#include "werkbank/pipeline/person_camera.hpp"

#include <cstdio>
#include <map>
#include "werkbank/core/data_files.hpp"

#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/action_trace.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/activity_recogniser.hpp"
#include "werkbank/perception/skin/skin_initialisation.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"

namespace werkbank::pipeline {

namespace {

std::filesystem::path or_default(const std::filesystem::path& given, std::string_view relative) {
  return given.empty() ? data_file(relative) : given;
}

}  // namespace

// --- skin segmentation ------------------------------------------------------------------

struct SkinStage::Impl {
  perception::SkinSegmenter segmenter;
  PersonCameraOptions options;
  perception::MovingSkin motion;
  perception::SkinModel global;  // init global: the model; face: the prior
  // Init face or a face_interval: the detector (on the heap, the segmenter keeps a pointer).
  std::unique_ptr<perception::FaceDetector> detector;
  std::vector<cv::Mat> wave;  // init wave: the images so far
  std::optional<std::string> failure;

  // Starts the segmenter on `image`: false while it has not (and maybe a frame with a note).
  bool start(const Image& image, double t, std::vector<RegionsFrame>& out) {
    if (options.skin_init == "wave") {
      wave.push_back(image.bgr.clone());
      if (static_cast<int>(wave.size()) < options.skin_wave_frames) return false;
      if (auto s = segmenter.initialise_wave(wave); !s) {
        failure = s.error().message;
        return false;
      }
      return true;
    }
    auto s = perception::initialise_by_word(segmenter, options.skin_init, image.bgr, detector.get(),
                                            global);
    if (s) return true;
    if (options.skin_init == "face" && options.skin_init_retries) {
      RegionsFrame note;  // a face may appear later in a video
      note.t = t;
      note.frame = image.name;
      note.note = s.error().message;
      out.push_back(std::move(note));
    } else {
      failure = image.name + ": " + s.error().message;
    }
    return false;
  }
};

SkinStage::SkinStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SkinStage::SkinStage(SkinStage&&) noexcept = default;
SkinStage& SkinStage::operator=(SkinStage&&) noexcept = default;
SkinStage::~SkinStage() = default;

Result<SkinStage> SkinStage::create(const PersonCameraOptions& options) {
  auto skin =
      perception::SkinOptions::load_file(or_default(options.skin_options, "skin/options.json"));
  if (!skin) return skin.error();
  if (options.skin_adapt) skin.value().adapt = *options.skin_adapt;
  if (auto m = options.motion.validate(); !m) return m.error();
  auto segmenter = perception::SkinSegmenter::create(skin.value());
  if (!segmenter) return segmenter.error();
  auto impl = std::make_unique<Impl>(Impl{std::move(segmenter).value(),
                                          options,
                                          perception::MovingSkin(options.motion),
                                          {},
                                          {},
                                          {},
                                          {}});
  if (options.skin_init == "global" || options.skin_init == "face") {
    auto model =
        perception::SkinModel::load_file(or_default(options.skin_model, "skin/global-model.json"));
    if (!model) return model.error();
    impl->global = std::move(model).value();
  }
  if (options.skin_init == "face" || skin->face_interval > 0) {
    auto detector = perception::FaceDetector::create();
    if (!detector) return detector.error();
    impl->detector = std::make_unique<perception::FaceDetector>(std::move(detector).value());
    impl->segmenter.set_face_detector(impl->detector.get());
  }
  if (options.skin_init == "global") impl->segmenter.initialise_model(impl->global);
  return SkinStage(std::move(impl));
}

StageContract SkinStage::declared() {
  return {"skin segmentation", StreamType::image, StreamType::regions};
}

std::vector<RegionsFrame> SkinStage::process(const Image& image, double t) {
  std::vector<RegionsFrame> out;
  if (!impl_->segmenter.initialised() && !impl_->start(image, t, out)) return out;
  auto frame = impl_->segmenter.process(image.bgr, t);
  // Moving skin: the regions of the skin that moved (mode none: every skin region).
  if (impl_->options.motion.mode != perception::MotionMode::none)
    frame.regions = impl_->motion.regions(image.bgr, frame.mask);
  // A picture that cannot be written is left out, as a frame without pictures.
  if (!impl_->options.skin_pictures.empty())
    (void)perception::write_skin_pictures(impl_->options.skin_pictures, image.name, image.bgr,
                                          frame);
  // The regions stream's record, the one `werkbank skin run --jsonl` writes a line of.
  out.push_back(
      perception::regions_frame(frame, impl_->options.skin_frame_names ? image.name : ""));
  return out;
}

Status SkinStage::take_failure() {
  if (!impl_->failure) return ok_status();
  auto failure = std::exchange(impl_->failure, std::nullopt);
  return Status::failure(*failure);
}

bool SkinStage::started() const { return impl_->segmenter.initialised(); }

// --- hand tracking ----------------------------------------------------------------------

struct TrackingStage::Impl {
  perception::HandTracker tracker;
};

TrackingStage::TrackingStage(const PersonCameraOptions& options) {
  perception::TrackerOptions tracker;
  tracker.gate = options.tracker_gate;
  tracker.selection = options.tracker_selection;
  tracker.max_misses = options.tracker_max_misses;
  assert(tracker.validate().ok());
  impl_ = std::make_unique<Impl>(Impl{perception::HandTracker(tracker)});
}
TrackingStage::TrackingStage(TrackingStage&&) noexcept = default;
TrackingStage& TrackingStage::operator=(TrackingStage&&) noexcept = default;
TrackingStage::~TrackingStage() = default;

StageContract TrackingStage::declared() {
  return {"hand tracking", StreamType::regions, StreamType::hands};
}

std::vector<ImageHands> TrackingStage::process(const RegionsFrame& regions, double t) {
  // The hands `werkbank track` writes for the same regions.
  const double area = static_cast<double>(regions.width) * regions.height;
  return {ImageHands{t, perception::hand_observations(impl_->tracker.step(regions.regions, area))}};
}

// --- hand evidence ------------------------------------------------------------------------

void HandEvidence::see(const std::vector<reasoning::HandObservation>& hands) {
  for (const auto& h : hands) {
    if (!h.score) continue;
    auto& scores = scores_[h.hand == reasoning::Hand::left ? 0 : 1];
    scores.push_back(*h.score);
    if (static_cast<int>(scores.size()) > frames_) scores.erase(scores.begin());
  }
}

std::optional<double> HandEvidence::score(reasoning::Hand hand) const {
  const auto& scores = scores_[hand == reasoning::Hand::left ? 0 : 1];
  if (scores.empty()) return std::nullopt;
  double sum = 0;
  for (double s : scores) sum += s;
  return sum / static_cast<double>(scores.size());
}

std::optional<double> HandEvidence::both() const {
  const auto left = score(reasoning::Hand::left), right = score(reasoning::Hand::right);
  if (left && right) return std::min(*left, *right);
  return left ? left : right;
}

std::string HandSummary::no_hand_note(double min_hand_score) const {
  if (images == 0 || !scored || hand_frames > 0) return "";
  char scores[64];
  std::snprintf(scores, sizeof scores, "%.2f; the best was %.2f", min_hand_score, best);
  std::string note = "the person camera found no hand in its " + std::to_string(images) +
                     " images (no tracked region's hand score reached " + scores + ")";
  if (rejected > 0)
    note += ", so its " + std::to_string(rejected) + " recognised activit" +
            (rejected == 1 ? "y was" : "ies were") + " rejected";
  return note;
}

// --- activity recognition ---------------------------------------------------------------

struct ActivityStage::Impl {
  perception::ActivityRecogniser recogniser;
  HandPair hands;
  bool stepped = false;  // the recogniser has seen a frame
  HandEvidence evidence;
  double min_hand_score = 0.5;
  int rejected = 0;

  // The activity's hand score (its acting hand's, the lower of both for a two-handed one);
  // nullopt when the hands carry no scores.
  std::optional<double> hand_score(const reasoning::ActivityObservation& a) const {
    return a.hand ? evidence.score(*a.hand) : evidence.both();
  }
};

ActivityStage::ActivityStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ActivityStage::ActivityStage(ActivityStage&&) noexcept = default;
ActivityStage& ActivityStage::operator=(ActivityStage&&) noexcept = default;
ActivityStage::~ActivityStage() = default;

Result<ActivityStage> ActivityStage::create(const PersonCameraOptions& options) {
  auto domain = perception::load_domain(options.domain.empty() ? "construction" : options.domain);
  if (!domain) return domain.error();
  const auto file = options.gesture_models.empty() ? domain->models_file : options.gesture_models;
  auto models = perception::GestureModelSet::load_file(file);
  if (!models) return models.error();
  if (models->feature_count() != 5)
    return Result<ActivityStage>::failure(
        file.string() + " is not a two-hand model set (Eq. 5.2 needs 5 features)");
  if (!models->trained())
    return Result<ActivityStage>::failure(
        file.string() + " is not trained: train it first (`werkbank gestures train`)");
  if (auto checked = domain->check(models.value()); !checked) return checked.error();
  return ActivityStage(std::make_unique<Impl>(
      Impl{perception::ActivityRecogniser(std::move(models).value(), std::move(domain).value()),
           {},
           false,
           HandEvidence(options.hand_evidence_frames),
           options.min_hand_score,
           0}));
}

StageContract ActivityStage::declared() {
  return {"activity recognition", StreamType::hands, StreamType::observations};
}

std::vector<reasoning::Observation> ActivityStage::process(const ImageHands& hands, double t) {
  impl_->hands.see(hands.hands);
  impl_->evidence.see(hands.hands);
  const auto both = impl_->hands.positions();
  if (!both) return {};
  impl_->stepped = true;
  std::vector<reasoning::Observation> out;
  for (const auto& e : impl_->recogniser.step(both->first, both->second, t)) {
    if (!e.recognition.is_parent) continue;
    // The recogniser fills the domain's meaning (hand, action, a Connect's type).
    reasoning::Observation o;
    o.t = e.recognition.t;
    o.stream = reasoning::StreamKind::activity;
    o.activity = e.activity;
    // No hands, no actions: an activity of regions that were no hands is dropped.
    o.activity.hand_score = impl_->hand_score(o.activity);
    if (o.activity.hand_score && *o.activity.hand_score < impl_->min_hand_score) {
      ++impl_->rejected;
      continue;
    }
    out.push_back(std::move(o));
  }
  return out;
}

// --- action recognition with object context ----------------------------------------------

struct ActionStage::Impl {
  perception::ActionRecogniser recogniser;
  std::vector<perception::AreaClassifier> classifiers;  // the domain's, for the unified areas
  double area_min_weight = 0;
  std::vector<reasoning::SceneObject> objects;         // Θ_t: the last objects line
  std::map<std::string, reasoning::SceneObject> seen;  // every object by id, as last seen
  HandPair hands;
  std::vector<std::string> lines;
  std::optional<UnifiedAreasFrame> areas;

  void unify_areas(double t) {
    std::vector<const perception::HandActionRecogniser*> hands;
    for (auto h : {reasoning::Hand::left, reasoning::Hand::right})
      if (recogniser.has_hand(h)) hands.push_back(&recogniser.hand(h));
    areas =
        UnifiedAreasFrame{t, perception::unify_context_areas(hands, classifiers, area_min_weight)};
  }
};

ActionStage::ActionStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ActionStage::ActionStage(ActionStage&&) noexcept = default;
ActionStage& ActionStage::operator=(ActionStage&&) noexcept = default;
ActionStage::~ActionStage() = default;

Result<ActionStage> ActionStage::create(const ActionRecognitionOptions& options) {
  auto loaded =
      perception::load_action_domain(options.domain.empty() ? "construction" : options.domain);
  if (!loaded) return loaded.error();
  perception::ActionDomain domain = std::move(loaded).value();
  if (options.samples > 0) domain.samples = options.samples;
  const auto file = options.models.empty() ? domain.trajectories_file : options.models;
  auto models = options.trained ? Result<perception::GestureModelSet>(*options.trained)
                                : perception::GestureModelSet::load_file(file);
  if (!models) return models.error();
  if (!models->trained())
    return Result<ActionStage>::failure(
        file.string() + " is not trained: train it first (`werkbank actions train`)");
  auto recogniser = perception::ActionRecogniser::create(domain, *models);
  if (!recogniser)
    return Result<ActionStage>::failure(file.string() + ": " + recogniser.error().message);
  return ActionStage(std::make_unique<Impl>(
      Impl{std::move(recogniser).value(),
           domain.classifiers,
           options.area_min_weight >= 0 ? options.area_min_weight : domain.area_min_weight,
           {},
           {},
           {},
           {},
           {}}));
}

StageContract ActionStage::declared() {
  return {"action recognition with object context", StreamType::hands, StreamType::observations};
}

void ActionStage::see(const std::vector<reasoning::SceneObject>& objects) {
  impl_->objects = objects;
  for (const auto& o : objects) impl_->seen[o.id] = o;
}

std::vector<reasoning::RecognisedHandAction> ActionStage::process(const ImageHands& hands,
                                                                  double t) {
  impl_->lines.clear();
  impl_->hands.see(hands.hands);
  // A hand the domain has no recogniser for (the office's left) need not be seen: the other
  // hand's position stands in for it.
  const auto& r = impl_->recogniser;
  const auto both = impl_->hands.positions(
      {r.has_hand(reasoning::Hand::left), r.has_hand(reasoning::Hand::right)});
  if (!both) return {};
  std::vector<reasoning::SceneObject> seen;
  std::vector<reasoning::RecognisedHandAction> out;
  const auto recognised = impl_->recogniser.step(both->first, both->second, impl_->objects, t);
  impl_->unify_areas(t);
  for (const auto& a : recognised) {
    impl_->lines.push_back(perception::to_json_line(a));
    if (seen.empty())
      for (const auto& [id, o] : impl_->seen) seen.push_back(o);
    if (auto r = perception::to_hand_action(a, seen)) out.push_back(std::move(*r));
  }
  return out;
}

const std::vector<std::string>& ActionStage::last_lines() const { return impl_->lines; }

const std::vector<reasoning::SceneObject>& ActionStage::scene() const { return impl_->objects; }

std::vector<std::array<double, 2>> ActionStage::hand_positions() const {
  std::vector<std::array<double, 2>> at;
  for (auto h : {reasoning::Hand::left, reasoning::Hand::right})
    if (impl_->recogniser.has_hand(h)) at.push_back(impl_->recogniser.hand(h).position());
  return at;
}

std::vector<std::string> ActionStage::trace_lines() const {
  return perception::trace_lines(impl_->recogniser, impl_->areas ? impl_->areas->t : 0.0);
}

const std::optional<UnifiedAreasFrame>& ActionStage::last_areas() const { return impl_->areas; }

int ActivityStage::rejected() const { return impl_->rejected; }

std::vector<ActivityStage::EndProbability> ActivityStage::end_probabilities() const {
  std::vector<EndProbability> out;
  if (!impl_->stepped) return out;
  const auto& filter = impl_->recogniser.condensation();
  const auto& p = filter.parent_end_probabilities();
  for (size_t v = 0; v < p.size() && v < filter.models().parents.size(); ++v)
    out.push_back({filter.models().parents[v].name, p[v]});
  return out;
}

}  // namespace werkbank::pipeline
