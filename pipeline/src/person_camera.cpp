// The person camera's stages on perception's components (person_camera.hpp). The only file of
// pipeline/ that includes perception/: when perception's headers move, only this one changes.
#include "werkbank/pipeline/person_camera.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/activity_recognizer.hpp"
#include "werkbank/perception/hand_tracker.hpp"
#include "werkbank/perception/skin_segmenter.hpp"

namespace werkbank::pipeline {

namespace {

std::filesystem::path or_default(const std::filesystem::path& given, std::string_view relative) {
  return given.empty() ? data_file(relative) : given;
}

}  // namespace

Result<std::map<std::string, ActivityMeaning>> load_activity_meanings(
    const std::filesystem::path& file) {
  using Meanings = std::map<std::string, ActivityMeaning>;
  std::ifstream in(file);
  if (!in) return Result<Meanings>::failure("cannot open activity meanings " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("models") || !j["models"].is_object())
    return Result<Meanings>::failure(
        file.string() + ": expected {\"models\":{\"MODEL\":{\"hand\":…,\"action\":…}}}");
  Meanings meanings;
  for (const auto& [model, m] : j["models"].items()) {
    ActivityMeaning meaning;
    if (m.contains("hand")) {
      const auto name = m.value("hand", std::string());
      meaning.hand = reasoning::hand_from_string(name);
      if (!meaning.hand)
        return Result<Meanings>::failure(file.string() + ": model \"" + model + "\" has hand \"" +
                                         name + "\", expected \"left\" or \"right\"");
    }
    meaning.action = m.value("action", std::string());
    meanings[model] = meaning;
  }
  return meanings;
}

// --- skin segmentation ------------------------------------------------------------------

struct SkinStage::Impl {
  perception::SkinSegmenter segmenter;
};

SkinStage::SkinStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SkinStage::SkinStage(SkinStage&&) noexcept = default;
SkinStage& SkinStage::operator=(SkinStage&&) noexcept = default;
SkinStage::~SkinStage() = default;

Result<SkinStage> SkinStage::create(const PersonCameraOptions& options) {
  auto skin =
      perception::SkinOptions::load_file(or_default(options.skin_options, "skin/options.json"));
  if (!skin) return skin.error();
  auto model =
      perception::SkinModel::load_file(or_default(options.skin_model, "skin/global-model.json"));
  if (!model) return model.error();
  auto segmenter = perception::SkinSegmenter::create(skin.value());
  if (!segmenter) return segmenter.error();
  auto impl = std::make_unique<Impl>(Impl{std::move(segmenter).value()});
  impl->segmenter.initialise_model(model.value());
  return SkinStage(std::move(impl));
}

StageContract SkinStage::contract() const {
  return {"skin segmentation", StreamType::image, StreamType::regions};
}

std::vector<RegionsFrame> SkinStage::process(const Image& image, double t) {
  const auto frame = impl_->segmenter.process(image.bgr, t);
  RegionsFrame out;
  out.t = t;
  for (const auto& r : frame.regions)
    out.regions.push_back({r.x, r.y, static_cast<double>(r.area), r.box.x, r.box.y, r.box.width,
                           r.box.height, r.face});
  return {out};
}

// --- hand tracking ----------------------------------------------------------------------

struct TrackingStage::Impl {
  perception::HandTracker tracker;
};

TrackingStage::TrackingStage(const PersonCameraOptions& options) {
  perception::TrackerOptions tracker;
  tracker.gate = options.tracker_gate;
  tracker.max_misses = options.tracker_max_misses;
  assert(tracker.validate().ok());
  impl_ = std::make_unique<Impl>(Impl{perception::HandTracker(tracker)});
}
TrackingStage::TrackingStage(TrackingStage&&) noexcept = default;
TrackingStage& TrackingStage::operator=(TrackingStage&&) noexcept = default;
TrackingStage::~TrackingStage() = default;

StageContract TrackingStage::contract() const {
  return {"hand tracking", StreamType::regions, StreamType::hands};
}

std::vector<ImageHands> TrackingStage::process(const RegionsFrame& regions, double t) {
  std::vector<perception::TrackerRegion> in;
  for (const auto& r : regions.regions) {
    perception::TrackerRegion tr;
    tr.cx = r.cx;
    tr.cy = r.cy;
    tr.area = r.area;
    tr.x = r.x;
    tr.y = r.y;
    tr.width = r.width;
    tr.height = r.height;
    tr.is_face = r.face;
    in.push_back(tr);
  }
  const auto hands = impl_->tracker.step(in);
  ImageHands out;
  out.t = t;
  if (hands.left.valid) out.left = std::array<double, 2>{hands.left.x, hands.left.y};
  if (hands.right.valid) out.right = std::array<double, 2>{hands.right.x, hands.right.y};
  return {out};
}

// --- activity recognition ---------------------------------------------------------------

struct ActivityStage::Impl {
  perception::ActivityRecogniser recogniser;
  std::map<std::string, ActivityMeaning> meanings;
  std::optional<std::array<double, 2>> left, right;
};

ActivityStage::ActivityStage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ActivityStage::ActivityStage(ActivityStage&&) noexcept = default;
ActivityStage& ActivityStage::operator=(ActivityStage&&) noexcept = default;
ActivityStage::~ActivityStage() = default;

Result<ActivityStage> ActivityStage::create(const PersonCameraOptions& options) {
  const auto file = or_default(options.gesture_models, "gestures/construction.json");
  auto models = perception::GestureModelSet::load_file(file);
  if (!models) return models.error();
  if (models->feature_count() != 5)
    return Result<ActivityStage>::failure(
        file.string() + " is not a two-hand model set (Eq. 5.2 needs 5 features)");
  if (!models->trained())
    return Result<ActivityStage>::failure(
        file.string() + " is not trained: train it first (`werkbank gestures train`)");
  auto meanings = load_activity_meanings(
      or_default(options.activity_meanings, "pipeline/activity-meanings.json"));
  if (!meanings) return meanings.error();
  return ActivityStage(std::make_unique<Impl>(
      Impl{perception::ActivityRecogniser(std::move(models).value()), meanings.value(), {}, {}}));
}

StageContract ActivityStage::contract() const {
  return {"activity recognition", StreamType::hands, StreamType::observations};
}

std::vector<reasoning::Observation> ActivityStage::process(const ImageHands& hands, double t) {
  if (hands.left) impl_->left = hands.left;
  if (hands.right) impl_->right = hands.right;
  if (!impl_->left || !impl_->right) return {};
  std::vector<reasoning::Observation> out;
  for (const auto& e : impl_->recogniser.step(*impl_->left, *impl_->right, t)) {
    if (!e.recognition.is_parent) continue;
    reasoning::Observation o;
    o.t = e.recognition.t;
    o.stream = reasoning::StreamKind::activity;
    o.activity.model = e.recognition.name;
    o.activity.p_end = e.recognition.end_probability;
    if (auto it = impl_->meanings.find(e.recognition.name); it != impl_->meanings.end()) {
      o.activity.hand = it->second.hand;
      o.activity.action = it->second.action;
    }
    if (e.connect_start_frame >= 0 && !e.connect_type.empty()) o.activity.connect = e.connect_type;
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace werkbank::pipeline
