#include "werkbank/perception/skin/skin_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"

namespace werkbank::perception {

using nlohmann::json;

// ---------------------------------------------------------------------------------------
// Options

Status SkinOptions::validate() const {
  auto fail = [](const std::string& what) { return Status(Error{"skin." + what}); };
  if (locus_file.empty()) return fail("locus_file must name a locus file");
  if (model.mixture_components < 1 || model.mixture_components > 16)
    return fail("mixture_components must be in [1,16], got " +
                std::to_string(model.mixture_components));
  if (!(model.classification_fraction > 0.0 && model.classification_fraction <= 1.0))
    return fail("classification_fraction must be in (0,1], got " +
                std::to_string(model.classification_fraction));
  if (!(model.training_fraction > 0.0 && model.training_fraction <= 1.0))
    return fail("training_fraction must be in (0,1], got " +
                std::to_string(model.training_fraction));
  if (auto s = model.clamp.validate(); !s) return s;
  if (median_size < 1 || median_size % 2 == 0 || median_size > 15)
    return fail("median_size must be odd and in [1,15], got " + std::to_string(median_size));
  if (min_region_area < 1) return fail("min_region_area must be >= 1");
  if (min_intensity < 0 || min_intensity > 765)
    return fail("min_intensity must be in [0,765], got " + std::to_string(min_intensity));
  if (!(update_area_factor >= 1.0 && update_area_factor <= 10.0))
    return fail("update_area_factor must be in [1,10], got " + std::to_string(update_area_factor));
  if (!(motion_threshold >= 0.0)) return fail("motion_threshold must be >= 0");
  if (min_training_pixels < 3) return fail("min_training_pixels must be >= 3");
  if (max_training_pixels < min_training_pixels)
    return fail("max_training_pixels must be >= min_training_pixels");
  if (!(face_skin_share >= 0.0 && face_skin_share <= 1.0))
    return fail("face_skin_share must be in [0,1], got " + std::to_string(face_skin_share));
  if (!(face_ellipse_scale > 0.0 && face_ellipse_scale <= 1.0))
    return fail("face_ellipse_scale must be in (0,1], got " + std::to_string(face_ellipse_scale));
  if (face_interval < 0) return fail("face_interval must be >= 0");
  if (roi_margin < -1) return fail("roi_margin must be -1 (off) or >= 0");
  if (wave_difference < 0 || wave_difference > 765) return fail("wave_difference in [0,765]");
  return ok_status();
}

Result<SkinOptions> SkinOptions::from_json_text(const std::string& text, const std::string& where) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{where + ": not a JSON object"};
  SkinOptions o;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    auto num = [&](double& out) -> Status {
      if (!v.is_number()) return Error{where + ": " + k + " must be a number"};
      out = v.get<double>();
      return ok_status();
    };
    auto integer = [&](int& out) -> Status {
      if (!v.is_number_integer()) return Error{where + ": " + k + " must be an integer"};
      const auto x = v.get<long long>();
      if (x < -1000000000LL || x > 1000000000LL) return Error{where + ": " + k + " too large"};
      out = static_cast<int>(x);
      return ok_status();
    };
    Status s = ok_status();
    if (k == "about" || k == "documentation") {
      if (k == "about" && v.is_string()) o.about = v.get<std::string>();
    } else if (k == "locus_file") {
      if (!v.is_string()) return Error{where + ": locus_file must be a string"};
      o.locus_file = v.get<std::string>();
    } else if (k == "model") {
      if (v == "mixture")
        o.model.kind = ModelKind::mixture;
      else if (v == "unimodal")
        o.model.kind = ModelKind::unimodal;
      else
        return Error{where + ": model must be \"mixture\" or \"unimodal\""};
    } else if (k == "classify_in_locus") {
      if (!v.is_boolean()) return Error{where + ": classify_in_locus must be true or false"};
      o.classify_in_locus = v.get<bool>();
    } else if (k == "adapt") {
      if (!v.is_boolean()) return Error{where + ": adapt must be true or false"};
      o.adapt = v.get<bool>();
    } else if (k == "mixture_components") {
      s = integer(o.model.mixture_components);
    } else if (k == "classification_fraction") {
      s = num(o.model.classification_fraction);
    } else if (k == "training_fraction") {
      s = num(o.model.training_fraction);
    } else if (k == "histogram_bins") {
      return Error{where +
                   ": 'histogram_bins' is no longer an option: S_class and S_train (Eq. 4.12, "
                   "4.13) are exact quantiles of the training probabilities"};
    } else if (k == "sigma_min") {
      s = num(o.model.clamp.sigma_min);
    } else if (k == "sigma_max") {
      s = num(o.model.clamp.sigma_max);
    } else if (k == "max_correlation") {
      s = num(o.model.clamp.max_correlation);
    } else if (k == "median_size") {
      s = integer(o.median_size);
    } else if (k == "min_region_area") {
      s = integer(o.min_region_area);
    } else if (k == "min_intensity") {
      s = integer(o.min_intensity);
    } else if (k == "update_area_factor") {
      s = num(o.update_area_factor);
    } else if (k == "motion_threshold") {
      s = num(o.motion_threshold);
    } else if (k == "min_training_pixels") {
      s = integer(o.min_training_pixels);
    } else if (k == "max_training_pixels") {
      s = integer(o.max_training_pixels);
    } else if (k == "face_skin_share") {
      s = num(o.face_skin_share);
    } else if (k == "face_ellipse_scale") {
      s = num(o.face_ellipse_scale);
    } else if (k == "face_interval") {
      s = integer(o.face_interval);
    } else if (k == "roi_margin") {
      s = integer(o.roi_margin);
    } else if (k == "wave_difference") {
      s = integer(o.wave_difference);
    } else {
      return Error{where + ": unknown option '" + k + "' (see data/skin/options.json)"};
    }
    if (!s) return s.error();
  }
  if (auto s = o.validate(); !s) return Error{where + ": " + s.error().message};
  return o;
}

Result<SkinOptions> SkinOptions::load_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open skin options " + path.string()};
  std::ostringstream s;
  s << in.rdbuf();
  return from_json_text(s.str(), path.string());
}

// ---------------------------------------------------------------------------------------
// Segmenter

SkinSegmenter::SkinSegmenter(const SkinOptions& options, const SkinLocus& locus)
    : options_(options), locus_(locus) {}

Result<SkinSegmenter> SkinSegmenter::create(const SkinOptions& options, const SkinLocus& locus) {
  if (auto s = options.validate(); !s) return s.error();
  return SkinSegmenter(options, locus);
}

Result<SkinSegmenter> SkinSegmenter::create(const SkinOptions& options) {
  std::filesystem::path p = options.locus_file;
  if (p.is_relative()) p = data_file(options.locus_file);
  auto locus = SkinLocus::load_file(p);
  if (!locus) return locus.error();
  return create(options, *locus);
}

void SkinSegmenter::set_model(SkinModel model) {
  model_ = std::move(model);
  lut_.build(model_, options_.min_intensity, options_.classify_in_locus ? &locus_ : nullptr);
}

void SkinSegmenter::initialise_model(const SkinModel& model) {
  set_model(model);
  previous_.clear();
}

Status SkinSegmenter::train_from(const std::vector<Chromaticity>& pixels, const char* how) {
  if (static_cast<int>(pixels.size()) < options_.min_training_pixels)
    return Error{std::string("skin initialisation (") + how + "): only " +
                 std::to_string(pixels.size()) + " skin-like pixels, need " +
                 std::to_string(options_.min_training_pixels)};
  auto m = train_skin_model(pixels, options_.model);
  if (!m) return m.error();
  m.value().about = std::string("initialised from ") + how;
  set_model(std::move(m).value());
  previous_.clear();
  return ok_status();
}

Status SkinSegmenter::initialise_patch(const cv::Mat& bgr, const cv::Rect& patch) {
  const cv::Rect p = patch & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (p.area() == 0) return Error{"skin initialisation (patch): the patch lies outside the image"};
  cv::Mat region = cv::Mat::zeros(bgr.size(), CV_8U);
  region(p).setTo(255);
  return initialise_mask(bgr, region, "a fixed patch");
}

Status SkinSegmenter::initialise_mask(const cv::Mat& bgr, const cv::Mat& region_mask,
                                      const char* how) {
  return train_from(skin_like_pixels(bgr, region_mask, locus_, options_.min_intensity,
                                     options_.max_training_pixels * 4),
                    how);
}

Status SkinSegmenter::initialise_wave(const std::vector<cv::Mat>& frames) {
  if (frames.size() < 2) return Error{"skin initialisation (wave): need at least two frames"};
  std::vector<Chromaticity> pixels;
  const int per_frame =
      std::max(10, options_.max_training_pixels * 4 / static_cast<int>(frames.size() - 1));
  cv::Mat diff, sum, moving;
  for (std::size_t t = 1; t < frames.size(); ++t) {
    cv::absdiff(frames[t], frames[t - 1], diff);
    cv::transform(diff, sum, cv::Matx13f(1, 1, 1));
    cv::compare(sum, options_.wave_difference, moving, cv::CMP_GT);
    moving.convertTo(moving, CV_8U);
    auto p = skin_like_pixels(frames[t], moving, locus_, options_.min_intensity, per_frame);
    pixels.insert(pixels.end(), p.begin(), p.end());
  }
  return train_from(pixels, "waving hands");
}

Status SkinSegmenter::initialise_face(const cv::Mat& bgr, const cv::Rect& face) {
  return initialise_faces(bgr, std::vector<cv::Rect>{face});
}

Status SkinSegmenter::initialise_faces(const cv::Mat& bgr, const std::vector<cv::Rect>& faces) {
  if (faces.empty()) return Error{"skin initialisation (face): no face given"};
  // p. 83: the pixels in an ellipse of face size at every detected face; several faces give
  // one pooled mixture, or one unimodal Gaussian each.
  std::vector<Chromaticity> pooled;
  SkinModel per_face;
  per_face.kind = ModelKind::unimodal;
  const int budget = options_.max_training_pixels * 4 / static_cast<int>(faces.size());
  for (const auto& face : faces) {
    const std::vector<cv::Point> ellipse = face_ellipse(face, options_.face_ellipse_scale);
    const cv::Rect box = cv::boundingRect(ellipse) & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (box.area() == 0) continue;
    cv::Mat region = cv::Mat::zeros(box.size(), CV_8U);
    cv::fillPoly(region, std::vector<std::vector<cv::Point>>{ellipse}, 255, cv::LINE_8, 0,
                 -box.tl());
    auto p = skin_like_pixels(bgr(box), region, locus_, options_.min_intensity, budget);
    if (static_cast<int>(p.size()) >= options_.min_training_pixels / 4 + 3)
      per_face.components.push_back({1.0, fit_gaussian(p, options_.model.clamp)});
    pooled.insert(pooled.end(), p.begin(), p.end());
  }
  Status s = ok_status();
  if (options_.model.kind == ModelKind::unimodal && per_face.components.size() > 1) {
    set_thresholds(per_face, pooled, options_.model);
    per_face.about = "initialised from detected faces";
    set_model(std::move(per_face));
    previous_.clear();
  } else {
    s = train_from(pooled, "a detected face");
  }
  if (s) faces_ = faces;
  return s;
}

std::vector<cv::Rect> SkinSegmenter::skin_coloured_faces(const cv::Mat& bgr,
                                                         std::vector<cv::Rect> faces,
                                                         const SkinModel& prior) const {
  if (prior.empty() || options_.face_skin_share <= 0.0) return faces;
  ChromaticityLut lut;
  lut.build(prior, options_.min_intensity, options_.classify_in_locus ? &locus_ : nullptr);
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  cv::Mat skin, region;
  std::erase_if(faces, [&](const cv::Rect& face) {
    const std::vector<cv::Point> ellipse = face_ellipse(face, options_.face_ellipse_scale);
    const cv::Rect box = cv::boundingRect(ellipse) & frame;
    if (box.area() == 0) return true;
    region = cv::Mat::zeros(box.size(), CV_8U);
    cv::fillPoly(region, std::vector<std::vector<cv::Point>>{ellipse}, 255, cv::LINE_8, 0,
                 -box.tl());
    lut.classify(bgr(box), skin);
    const int inside = cv::countNonZero(region);
    return inside == 0 || cv::countNonZero(skin & region) < options_.face_skin_share * inside;
  });
  return faces;
}

Status SkinSegmenter::initialise_face(const cv::Mat& bgr, const FaceDetector& detector,
                                      const SkinModel* prior) {
  auto faces = detector.detect(bgr);
  if (faces.empty()) return Error{"skin initialisation (face): no face found in the image"};
  if (prior != nullptr) {
    faces = skin_coloured_faces(bgr, std::move(faces), *prior);
    if (faces.empty())
      return Error{"skin initialisation (face): no detected face is skin-coloured under the prior"};
  }
  return initialise_faces(bgr, faces);
}

void SkinSegmenter::update(const cv::Mat& bgr, const std::vector<UpdateRegion>& regions,
                           SkinFrame& out) {
  // Skin-locus filtering, then the training threshold (Eq. 4.13) per update region.
  std::vector<std::vector<Chromaticity>> per_region;
  std::size_t total = 0;
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  const int budget = std::max(options_.min_training_pixels,
                              options_.max_training_pixels / std::max<int>(1, regions.size()));
  for (const auto& u : regions) {
    const cv::Rect box = cv::boundingRect(u.polygon) & frame;
    if (box.area() == 0) continue;
    region_mask_.create(box.size(), CV_8U);
    region_mask_.setTo(0);
    cv::fillPoly(region_mask_, std::vector<std::vector<cv::Point>>{u.polygon}, 255, cv::LINE_8, 0,
                 -box.tl());
    auto pixels = skin_like_pixels(bgr(box), region_mask_, locus_, options_.min_intensity, budget);
    std::erase_if(pixels, [&](const Chromaticity& c) {
      return model_.probability(c.r, c.g) < model_.s_train;  // Eq. 4.13
    });
    total += pixels.size();
    per_region.push_back(std::move(pixels));
  }
  if (static_cast<int>(total) < options_.min_training_pixels) return;
  SkinModel next;
  next.kind = model_.kind;
  next.about = model_.about;
  std::vector<Chromaticity> all;
  all.reserve(total);
  for (const auto& p : per_region) all.insert(all.end(), p.begin(), p.end());
  if (model_.kind == ModelKind::unimodal) {
    // A Gaussian per update region (Eq. 4.14, 4.15).
    for (const auto& p : per_region) {
      if (static_cast<int>(p.size()) < options_.min_training_pixels / 4 + 3) continue;
      next.components.push_back({1.0, fit_gaussian(p, options_.model.clamp)});
    }
    if (next.components.empty()) return;
  } else {
    next.components =
        fit_mixture(all, options_.model.mixture_components, options_.model.clamp);  // p. 89
    if (next.components.empty()) return;
  }
  set_thresholds(next, all, options_.model);
  out.training_pixels = static_cast<int>(total);
  set_model(std::move(next));
}

SkinFrame SkinSegmenter::process(const cv::Mat& bgr, double t, const std::vector<cv::Rect>& faces) {
  CV_Assert(bgr.type() == CV_8UC3);
  SkinFrame out;
  out.t = t;
  // Classification (Eq. 4.1, 4.2, 4.10/4.11, 4.12) through the lookup table, over the whole
  // frame or only the regions of interest of the last frame (p. 89).
  const bool roi = options_.roi_margin >= 0 && !previous_.empty();
  if (roi) {
    mask_.create(bgr.size(), CV_8U);
    mask_.setTo(0);
    const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
    for (const auto& r : previous_) {
      const int m = options_.roi_margin;
      const cv::Rect box =
          cv::Rect(r.box.x - m, r.box.y - m, r.box.width + 2 * m, r.box.height + 2 * m) & frame;
      cv::Mat part = mask_(box);
      lut_.classify(bgr(box), part);
    }
  } else {
    lut_.classify(bgr, mask_);
  }
  // A fresh label image per frame: the caller keeps it.
  cv::Mat smooth;
  binary_median(mask_, smooth, options_.median_size);  // p. 85: 5x5 median (mask is 0/255)
  out.regions = extract_regions(smooth, options_.min_region_area);

  // Faces: given by the caller, found by our detector every face_interval frames, or the
  // last ones seen.
  if (!faces.empty()) {
    faces_ = faces;
  } else if (detector_ != nullptr && options_.face_interval > 0 &&
             frame_index_ % options_.face_interval == 0) {
    faces_ = detector_->detect(bgr);
  }
  // Motion: the centre of mass against the closest region of the last frame.
  for (auto& r : out.regions) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : previous_) best = std::min(best, std::hypot(r.x - p.x, r.y - p.y));
    const double reach = std::max(r.box.width, r.box.height);
    r.moving = std::isfinite(best) && best <= reach && best > options_.motion_threshold;
    for (const auto& f : faces_) {
      const cv::Point c(f.x + f.width / 2, f.y + f.height / 2);
      r.face = r.face || r.box.contains(c);
    }
  }
  if (options_.adapt && initialised()) {
    // Update regions (p. 87): a face found at a skin-coloured region gives its ellipse, which
    // replaces that region's own update region; other moving regions are stretched.
    std::vector<UpdateRegion> update_regions;
    for (const auto& f : faces_) {
      const cv::Point c(f.x + f.width / 2, f.y + f.height / 2);
      bool at_region = false;
      for (const auto& r : out.regions) at_region = at_region || r.box.contains(c);
      if (at_region) update_regions.push_back({face_ellipse(f, options_.face_ellipse_scale), true});
    }
    for (const auto& r : out.regions) {
      if (!r.moving || r.face || r.polygon.size() < 3) continue;
      update_regions.push_back(
          {stretch_polygon(r.polygon, {r.x, r.y}, options_.update_area_factor), false});
    }
    if (!update_regions.empty()) update(bgr, update_regions, out);
  }
  previous_ = out.regions;
  ++frame_index_;
  out.mask = smooth;
  return out;
}

}  // namespace werkbank::perception
