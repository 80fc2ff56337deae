// The skin tables of docs/results.md: photos with masks (`werkbank skin eval`) and pixel models on
// a UCI-format file (`werkbank skin pixels`) (skin_evaluation.hpp).
#include <algorithm>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "werkbank/core/enum_words.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/perception/skin/face_detector.hpp"
#include "werkbank/perception/video/frame_source.hpp"
#include "werkbank/sim/person_camera.hpp"

namespace werkbank::eval {
namespace {

namespace fs = std::filesystem;
using namespace werkbank::perception;

cv::Mat load_mask(const fs::path& masks, const std::string& stem, cv::Size size) {
  for (const char* ext : {".png", ".jpg", ".jpeg", ".bmp"}) {
    const fs::path p = masks / (stem + ext);
    if (!fs::exists(p)) continue;
    cv::Mat m = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
    if (m.empty()) continue;
    if (m.size() != size) cv::resize(m, m, size, 0, 0, cv::INTER_NEAREST);
    return m;
  }
  return {};
}

template <typename F>
double mean_of(const std::vector<PhotoRow>& rows, F f) {
  if (rows.empty()) return 0.0;
  double s = 0;
  for (const auto& r : rows) s += f(r);
  return s / static_cast<double>(rows.size());
}

}  // namespace

std::vector<fs::path> image_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.is_regular_file() && is_image_file(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

namespace {
constexpr core::EnumWords<PhotoSplit, 3> kSplitWords{{{{PhotoSplit::all, "all"},
                                                       {PhotoSplit::validation, "validation"},
                                                       {PhotoSplit::test, "test"}}}};
}  // namespace

Result<PhotoSplit> parse_photo_split(const std::string& word) {
  if (auto s = kSplitWords.parse(word)) return *s;
  return Error{"--split must be " + kSplitWords.list(", ") + ", got '" + word + "'"};
}

std::string_view to_string(PhotoSplit split) { return kSplitWords.word(split); }

void RampScores::add(int frame, double f1) {
  if (frame == 0) first = f1;
  last = f1;
  min = std::min(min, f1);
}

int PhotoReport::without_face() const {
  int n = 0;
  for (const auto& r : rows) n += r.without_face ? 1 : 0;
  return n;
}
double PhotoReport::mean_precision() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.score.precision(); });
}
double PhotoReport::mean_recall() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.score.recall(); });
}
double PhotoReport::mean_f1() const {
  if (ramp > 0) return mean_of(rows, [](const PhotoRow& r) { return r.ramp.last; });
  return mean_of(rows, [](const PhotoRow& r) { return r.score.f1(); });
}
double PhotoReport::mean_f1_first() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.ramp.first; });
}
double PhotoReport::mean_f1_min() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.ramp.min; });
}
double PhotoReport::mean_fresh_last() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.fresh_last; });
}
double PhotoReport::baseline_precision() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.baseline.precision(); });
}
double PhotoReport::baseline_recall() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.baseline.recall(); });
}
double PhotoReport::baseline_f1() const {
  if (ramp > 0) return mean_of(rows, [](const PhotoRow& r) { return r.baseline_ramp.last; });
  return mean_of(rows, [](const PhotoRow& r) { return r.baseline.f1(); });
}
double PhotoReport::baseline_f1_first() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.baseline_ramp.first; });
}
double PhotoReport::baseline_f1_min() const {
  return mean_of(rows, [](const PhotoRow& r) { return r.baseline_ramp.min; });
}

Result<PhotoReport> evaluate_photos(const PhotoEvaluationOptions& o,
                                    const std::function<void(const PhotoRow&, int, int)>& on_row) {
  if (o.init != "face" && o.init != "global")
    return Error{"--init must be face or global, got '" + o.init + "'"};
  if (!fs::is_directory(o.images)) return Error{o.images.string() + " is not a folder"};
  std::unique_ptr<FaceDetector> detector;
  if (o.init == "face") {
    auto d = FaceDetector::create();
    if (!d) return d.error();
    detector = std::make_unique<FaceDetector>(std::move(d).value());
  }
  std::vector<fs::path> files;
  {
    const auto all = image_files(o.images);
    for (std::size_t i = 0; i < all.size(); ++i)
      if (o.split == PhotoSplit::all || (i % 2 == 0) == (o.split == PhotoSplit::validation))
        files.push_back(all[i]);
  }
  if (o.max_images > 0 && static_cast<int>(files.size()) > o.max_images)
    files.resize(static_cast<size_t>(o.max_images));
  if (files.empty()) return Error{"no images in " + o.images.string()};
  // The baseline: static, no locus, its own S_class, the same median.
  SkinOptions baseline_options = o.options;
  baseline_options.adapt = false;
  baseline_options.classify_in_locus = false;
  PhotoReport report;
  report.init = o.init;
  report.ramp = o.ramp;
  report.has_baseline = o.baseline.has_value();
  int done = 0;
  for (const auto& file : files) {
    ++done;
    cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (!image.empty() && o.max_side > 0 && std::max(image.cols, image.rows) > o.max_side) {
      const double f = static_cast<double>(o.max_side) / std::max(image.cols, image.rows);
      cv::resize(image, image, cv::Size(), f, f, cv::INTER_AREA);
    }
    const cv::Mat truth =
        image.empty() ? cv::Mat() : load_mask(o.masks, file.stem().string(), image.size());
    if (image.empty() || truth.empty()) {
      report.skipped.push_back(
          file.filename().string() +
          (image.empty() ? ": unreadable image" : ": no mask in " + o.masks.string()));
      continue;
    }
    SkinOptions so = o.options;
    if (o.init == "global") so.adapt = false;
    auto created = SkinSegmenter::create(so);
    if (!created) return created.error();
    SkinSegmenter* seg = &created.value();
    std::optional<SkinSegmenter> baseline;
    if (o.baseline) {
      auto b = SkinSegmenter::create(baseline_options);
      if (!b) return b.error();
      baseline.emplace(std::move(b).value());
      baseline->initialise_model(*o.baseline);
    }
    PhotoRow row;
    row.image = file.filename().string();
    if (o.init == "face") {
      if (auto s = seg->initialise_face(image, *detector, &o.global); !s) {
        seg->initialise_model(o.global);  // no face: the global model, said so
        row.without_face = true;
      }
    } else {
      seg->initialise_model(o.global);
    }
    if (o.ramp <= 0) {
      row.score = score_mask(seg->process(image, 0.0).mask, truth);
      if (baseline) row.baseline = score_mask(baseline->process(image, 0.0).mask, truth);
    } else {
      cv::Mat frame;
      for (int k = 0; k < o.ramp; ++k) {
        const double s = o.ramp > 1 ? static_cast<double>(k) / (o.ramp - 1) : 0.0;
        frame = sim::lighting_ramp_frame(image, s);
        row.ramp.add(k, score_mask(seg->process(frame, k / 25.0).mask, truth).f1());
        if (baseline)
          row.baseline_ramp.add(k, score_mask(baseline->process(frame, k / 25.0).mask, truth).f1());
      }
      if (o.init == "face") {
        // What the last frame allows: a model initialised afresh from the face in it.
        auto fresh = SkinSegmenter::create(so);
        if (!fresh) return fresh.error();
        if (!fresh.value().initialise_face(frame, *detector, &o.global))
          fresh.value().initialise_model(o.global);
        row.fresh_last = score_mask(fresh.value().process(frame, 0.0).mask, truth).f1();
      }
    }
    report.rows.push_back(row);
    if (on_row) on_row(report.rows.back(), done, static_cast<int>(files.size()));
  }
  if (report.rows.empty()) return Error{"no image had a mask"};
  return report;
}

std::string format_photo_header(const std::string& init, int ramp, bool baseline) {
  std::ostringstream out;
  if (ramp > 0)
    out << "image  F1(frame 0)  F1(last frame)  min F1  (" << init << ", " << ramp
        << "-frame lighting ramp)";
  else
    out << "image  precision  recall  F1  (" << init << ")";
  if (baseline) out << "  |  the same for the baseline (single Gaussian + median)";
  out << "\n";
  return out.str();
}

std::string format_photo_row(const PhotoRow& r, int ramp, bool baseline) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << r.image << "  ";
  auto scores = [&](const MaskScore& m, const RampScores& s) {
    if (ramp > 0)
      out << s.first << "  " << s.last << "  " << s.min;
    else
      out << m.precision() << "  " << m.recall() << "  " << m.f1();
  };
  scores(r.score, r.ramp);
  if (baseline) {
    out << "  |  ";
    scores(r.baseline, r.baseline_ramp);
  }
  if (r.without_face) out << "  (no face found: global model)";
  out << "\n";
  return out.str();
}

std::string format_photo_summary(const PhotoReport& r) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "images: " << r.rows.size() << ", without a face: " << r.without_face() << "\n";
  if (r.ramp > 0) {
    out << "mean F1 frame 0: " << r.mean_f1_first() << "\n";
    out << "mean min F1: " << r.mean_f1_min() << "\n";
    out << "mean F1: " << r.mean_f1() << "  (last frame)\n";
    if (r.init == "face")
      out << "mean F1 of a model initialised afresh from the face in the last frame: "
          << r.mean_fresh_last() << "\n";
    if (r.has_baseline)
      out << "baseline: mean F1 frame 0 " << r.baseline_f1_first() << ", min "
          << r.baseline_f1_min() << ", last frame " << r.baseline_f1() << "\n";
  } else {
    out << "mean precision: " << r.mean_precision() << "\n";
    out << "mean recall: " << r.mean_recall() << "\n";
    out << "mean F1: " << r.mean_f1() << "\n";
    if (r.has_baseline)
      out << "baseline: mean precision " << r.baseline_precision() << ", recall "
          << r.baseline_recall() << ", F1 " << r.baseline_f1() << "\n";
  }
  return out.str();
}

std::string photo_summary_json(const PhotoReport& r, PhotoSplit split) {
  nlohmann::json j{{"images", r.rows.size()},
                   {"init", r.init},
                   {"split", to_string(split)},
                   {"ramp", r.ramp},
                   {"without_face", r.without_face()}};
  if (r.ramp > 0) {
    j["mean"] = {{"f1_first", r.mean_f1_first()},
                 {"f1_min", r.mean_f1_min()},
                 {"f1_last", r.mean_f1()},
                 {"f1_fresh_last", r.mean_fresh_last()}};
    if (r.has_baseline)
      j["baseline"] = {{"f1_first", r.baseline_f1_first()},
                       {"f1_min", r.baseline_f1_min()},
                       {"f1_last", r.baseline_f1()}};
  } else {
    j["mean"] = {
        {"precision", r.mean_precision()}, {"recall", r.mean_recall()}, {"f1", r.mean_f1()}};
    if (r.has_baseline)
      j["baseline"] = {{"precision", r.baseline_precision()},
                       {"recall", r.baseline_recall()},
                       {"f1", r.baseline_f1()}};
  }
  return j.dump() + "\n";
}

Result<std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>>> load_pixel_split(
    const fs::path& file, PixelSplit kind) {
  auto pixels = load_uci_pixels(file);
  if (!pixels) return pixels.error();
  if (pixels->empty()) return Error{file.string() + ": no pixels"};
  return kind == PixelSplit::distinct
             ? split_distinct_pixels(*pixels, kPixelTrainShare, kPixelSplitSeed)
             : split_pixels(*pixels, kPixelTrainShare, kPixelSplitSeed);
}

std::vector<Chromaticity> skin_chromaticities(const std::vector<LabelledPixel>& pixels) {
  std::vector<Chromaticity> out;
  for (const auto& p : pixels)
    if (p.skin) out.push_back(p.chroma());
  return out;
}

Result<PixelTable> evaluate_pixel_models(const PixelTableOptions& o) {
  auto split = load_pixel_split(o.file, PixelSplit::distinct);
  if (!split) return split.error();
  const auto& [train, test] = *split;
  PixelTable table;
  table.file = o.file.string();
  table.train = train.size();
  table.test = test.size();
  table.pixels = train.size() + test.size();
  const auto skin = skin_chromaticities(train);
  auto row = [&](const std::string& name, const std::function<bool(const LabelledPixel&)>& says,
                 const std::function<double(const LabelledPixel&)>& score) {
    PixelRow r;
    r.model = name;
    r.rates = rate_pixels(test, says);
    if (score) {
      // The operating point at <= 1 % false positives, threshold chosen on the train half.
      std::vector<double> neg;
      for (const auto& p : train)
        if (!p.skin) neg.push_back(score(p));
      const double th = threshold_at_false_positive_rate(neg, 0.01);
      r.has_operating_point = true;
      r.at_operating_point =
          rate_pixels(test, [&](const LabelledPixel& p) { return score(p) >= th; });
    }
    table.rows.push_back(r);
  };
  const SkinLocus thesis = SkinLocus::thesis();
  SkinLocus fitted = thesis;
  if (o.fitted) {
    fitted = *o.fitted;
  } else {
    auto fit = fit_skin_locus(skin, LocusFitOptions{});
    if (!fit) return fit.error();
    fitted = fit->locus;
  }
  row(
      "locus of the thesis (Eq. 4.3-4.9)",
      [&](const LabelledPixel& p) { return thesis.contains(p.chroma()); }, nullptr);
  row(
      o.fitted ? "fitted locus (" + o.fitted_name + ")" : std::string("locus fitted on train half"),
      [&](const LabelledPixel& p) { return fitted.contains(p.chroma()); }, nullptr);
  for (const ModelKind kind : {ModelKind::unimodal, ModelKind::mixture}) {
    ModelTrainOptions t = o.options.model;
    t.kind = kind;
    auto m = train_skin_model(skin, t);
    if (!m) return m.error();
    const SkinModel model = *m;
    const std::string name = kind == ModelKind::unimodal
                                 ? std::string("Gaussian")
                                 : "mixture M=" + std::to_string(model.components.size());
    auto score = [model](const LabelledPixel& p) {
      const auto c = p.chroma();
      return model.probability(c.r, c.g);
    };
    row(
        name + ", S_class (Eq. 4.12)",
        [&](const LabelledPixel& p) { return score(p) >= model.s_class; }, score);
    row(
        name + " and fitted locus",
        [&](const LabelledPixel& p) {
          return score(p) >= model.s_class && fitted.contains(p.chroma());
        },
        nullptr);
  }
  if (o.global) {
    const SkinModel model = *o.global;
    auto score = [model](const LabelledPixel& p) {
      const auto c = p.chroma();
      return model.probability(c.r, c.g);
    };
    row(
        "global model file (own split), S_class",
        [&](const LabelledPixel& p) { return score(p) >= model.s_class; }, score);
  }
  return table;
}

std::string format_pixel_table(const PixelTable& t) {
  std::ostringstream out;
  out << "pixels: " << t.pixels << " (" << t.file << "), train half " << t.train << ", test half "
      << t.test << " (distinct rows, each colour in one half, seed " << kPixelSplitSeed << ")\n";
  out << std::left << std::setw(38) << "model (test half)" << std::right << std::setw(9) << "TPR"
      << std::setw(9) << "FPR" << std::setw(16) << "TPR@FPR<=1%"
      << "\n";
  out << std::fixed << std::setprecision(4);
  for (const auto& r : t.rows) {
    out << std::left << std::setw(38) << r.model << std::right << std::setw(9)
        << r.rates.true_positive_rate() << std::setw(9) << r.rates.false_positive_rate();
    if (r.has_operating_point)
      out << std::setw(9) << r.at_operating_point.true_positive_rate() << " @"
          << r.at_operating_point.false_positive_rate();
    else
      out << std::setw(16) << "-";
    out << "\n";
  }
  return out.str();
}

std::string pixel_table_json_lines(const PixelTable& t) {
  std::ostringstream out;
  for (const auto& r : t.rows)
    out << nlohmann::json{{"model", r.model},
                          {"tpr", r.rates.true_positive_rate()},
                          {"fpr", r.rates.false_positive_rate()}}
               .dump()
        << "\n";
  return out.str();
}

}  // namespace werkbank::eval
