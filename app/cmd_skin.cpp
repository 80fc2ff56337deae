// `werkbank skin run|eval|pixels|fit|locus`: adaptive skin colour segmentation (thesis Ch. 4).
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/perception/video/frame_source.hpp"

namespace werkbank::app {
namespace {

namespace fs = std::filesystem;
using namespace werkbank::perception;
using eval::kPixelSplitSeed;
using eval::LabelledPixel;
using eval::PixelRates;

// A progress bar on stderr, only when stderr is a terminal (not in pipes and logs).
void progress(int done, int total) {
  if (total <= 0 || !isatty(STDERR_FILENO)) return;
  const int width = 30;
  const int filled = std::min(width, done * width / std::max(1, total));
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done
            << "/" << total << std::flush;
  if (done >= total) std::cerr << "\n";
}

Result<SkinOptions> load_options(const std::string& file) {
  return SkinOptions::load_file(file.empty() ? data_file("skin/options.json") : fs::path(file));
}

Result<SkinModel> load_model(const std::string& file) {
  return SkinModel::load_file(file.empty() ? data_file("skin/global-model.json") : fs::path(file));
}

cv::Mat overlay(const cv::Mat& bgr, const SkinFrame& f) {
  cv::Mat out = bgr.clone();
  cv::Mat tint(bgr.size(), CV_8UC3, cv::Scalar(255, 0, 255));
  cv::Mat blended;
  cv::addWeighted(bgr, 0.5, tint, 0.5, 0, blended);
  blended.copyTo(out, f.mask);
  for (const auto& r : f.regions) {
    cv::polylines(out, r.polygon, true, r.face ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 255, 255),
                  2);
    cv::circle(out, cv::Point(static_cast<int>(r.x), static_cast<int>(r.y)), 3,
               cv::Scalar(0, 255, 0), -1);
  }
  return out;
}

// ------------------------------------------------------------------------------------
// skin run

struct RunArgs {
  std::string input, init = "face", model, out, options;
  int max_frames = 0;
  double wave_seconds = 3.0;
  bool jsonl = false;  // the regions stream (DESIGN.md) instead of one readable line per frame
};

// One frame's regions: the regions stream's line, or a readable summary.
void write_frame(const RegionsFrame& f, bool jsonl) {
  if (jsonl) {
    std::cout << to_json_line(f) << "\n";
    return;
  }
  std::cout << f.frame << " t=" << std::fixed << std::setprecision(2) << f.t << ": ";
  if (!f.note.empty()) {
    std::cout << f.note << "\n";
    return;
  }
  std::cout << f.regions.size() << " regions";
  for (const auto& r : f.regions)
    std::cout << " (" << std::setprecision(1) << r.cx << ", " << r.cy << " area "
              << static_cast<int>(r.area) << (r.is_face ? " face" : "") << ")";
  if (f.training_pixels > 0) std::cout << ", model updated from " << f.training_pixels << " px";
  std::cout << "\n";
  std::cout.unsetf(std::ios::fixed);
}

Status initialise(SkinSegmenter& seg, const std::string& init, const std::string& model_file,
                  const cv::Mat& first, const FaceDetector* detector) {
  if (init == "global") {
    auto m = load_model(model_file);
    if (!m) return m.error();
    seg.initialise_model(*m);
    return ok_status();
  }
  if (init == "face") {
    if (detector == nullptr) return Error{"no face detector"};
    auto prior = load_model(model_file);  // faces are kept where the global model sees skin
    if (!prior) return prior.error();
    return seg.initialise_face(first, *detector, &*prior);
  }
  if (init.rfind("patch:", 0) == 0) {
    int x, y, w, h;
    char tail;
    if (std::sscanf(init.c_str() + 6, "%d,%d,%d,%d%c", &x, &y, &w, &h, &tail) != 4 || w <= 0 ||
        h <= 0)
      return Error{"--init patch:X,Y,W,H needs four integers with W, H > 0, got '" + init + "'"};
    return seg.initialise_patch(first, cv::Rect(x, y, w, h));
  }
  return Error{"--init must be face, patch:X,Y,W,H, wave or global, got '" + init + "'"};
}

int run_skin(const RunArgs& a) {
  auto options = load_options(a.options);
  if (!options) {
    std::cerr << "werkbank skin run: " << options.error().message << "\n";
    return 1;
  }
  auto created = SkinSegmenter::create(*options);
  if (!created) {
    std::cerr << "werkbank skin run: " << created.error().message << "\n";
    return 1;
  }
  auto opened = FrameSource::open(a.input);
  if (!opened) {
    std::cerr << "werkbank skin run: " << opened.error().message << "\n";
    return 1;
  }
  SkinSegmenter* seg = &created.value();
  FrameSource* source = &opened.value();
  std::unique_ptr<FaceDetector> detector;
  if (a.init == "face" || options->face_interval > 0) {
    auto d = FaceDetector::create();
    if (!d) {
      std::cerr << "werkbank skin run: " << d.error().message << "\n";
      return 1;
    }
    detector = std::make_unique<FaceDetector>(std::move(d).value());
    seg->set_face_detector(detector.get());
  }
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
      std::cerr << "werkbank skin run: cannot create " << a.out << ": " << ec.message() << "\n";
      return 1;
    }
  }
  const int total = a.max_frames > 0 && source->total() > 0
                        ? std::min(a.max_frames, source->total())
                        : (a.max_frames > 0 ? a.max_frames : source->total());
  cv::Mat frame;
  double t = 0;
  std::string name;
  int done = 0;
  std::vector<cv::Mat> wave;
  while ((a.max_frames <= 0 || done < a.max_frames) && source->next(frame, t, name)) {
    for (const auto& p : source->take_problems()) std::cerr << "werkbank skin run: " << p << "\n";
    if (!seg->initialised()) {
      if (a.init == "wave") {
        wave.push_back(frame.clone());
        if (static_cast<double>(wave.size()) < a.wave_seconds * source->fps() &&
            (source->total() < 0 || static_cast<int>(wave.size()) < source->total())) {
          ++done;
          continue;
        }
        if (auto s = seg->initialise_wave(wave); !s) {
          std::cerr << "werkbank skin run: " << s.error().message << "\n";
          return 1;
        }
      } else if (auto s = initialise(*seg, a.init, a.model, frame, detector.get()); !s) {
        // A face may appear later in a video; a single image has no later frame.
        if (a.init == "face" && source->total() != 1) {
          RegionsFrame note;
          note.t = t;
          note.frame = name;
          note.note = s.error().message;
          write_frame(note, a.jsonl);
          ++done;
          if (source->total() > 0) progress(done, total);
          continue;
        }
        std::cerr << "werkbank skin run: " << name << ": " << s.error().message << "\n";
        return 1;
      }
    }
    const SkinFrame f = seg->process(frame, t);
    write_frame(regions_frame(f, name), a.jsonl);
    if (!a.out.empty()) {
      cv::imwrite((fs::path(a.out) / (name + "-overlay.png")).string(), overlay(frame, f));
      cv::imwrite((fs::path(a.out) / (name + "-label.png")).string(), f.mask);
    }
    ++done;
    if (source->total() > 0) progress(done, total);
  }
  for (const auto& p : source->take_problems()) std::cerr << "werkbank skin run: " << p << "\n";
  if (auto verdict = source->verdict(); !verdict) {
    std::cerr << "werkbank skin run: " << verdict.error().message << "\n";
    return 1;
  }
  if (!seg->initialised()) {
    std::cerr << "werkbank skin run: the model was never initialised (" << a.init << ")\n";
    return 1;
  }
  return 0;
}

// ------------------------------------------------------------------------------------
// skin eval

struct EvalArgs {
  std::string images, masks, init = "face", model, options, baseline, split = "all";
  int ramp = 0;  // frames of a lighting ramp per image (0 = single photos)
  int max_images = 0;
  int max_side = 0;
  bool json = false;
};

int run_eval(const EvalArgs& a) {
  auto options = load_options(a.options);
  if (!options) {
    std::cerr << "werkbank skin eval: " << options.error().message << "\n";
    return 1;
  }
  if (a.init != "face" && a.init != "global") {
    std::cerr << "werkbank skin eval: --init must be face or global, got '" << a.init << "'\n";
    return 2;
  }
  auto split = eval::parse_photo_split(a.split);
  if (!split) {
    std::cerr << "werkbank skin eval: " << split.error().message << "\n";
    return 2;
  }
  auto global = load_model(a.model);
  if (!global) {
    std::cerr << "werkbank skin eval: " << global.error().message << "\n";
    return 1;
  }
  eval::PhotoEvaluationOptions o;
  if (a.baseline != "none") {
    auto baseline = SkinModel::load_file(a.baseline.empty() ? data_file("skin/gaussian-uci.json")
                                                            : fs::path(a.baseline));
    if (!baseline) {
      std::cerr << "werkbank skin eval: " << baseline.error().message << "\n";
      return 1;
    }
    o.baseline = *baseline;
  }
  o.images = a.images;
  o.masks = a.masks;
  o.init = a.init;
  o.ramp = a.ramp;
  o.max_images = a.max_images;
  o.max_side = a.max_side;
  o.split = *split;
  o.options = *options;
  o.global = *global;
  std::ostream& table = a.json ? std::clog : std::cout;
  table << eval::format_photo_header(a.init, a.ramp, o.baseline.has_value()) << std::flush;
  auto report = eval::evaluate_photos(o, [&](const eval::PhotoRow& row, int done, int total) {
    table << eval::format_photo_row(row, a.ramp, o.baseline.has_value()) << std::flush;
    progress(done, total);
  });
  if (!report) {
    std::cerr << "werkbank skin eval: " << report.error().message << "\n";
    return 1;
  }
  for (const auto& s : report->skipped) std::cerr << "werkbank skin eval: " << s << ", skipped\n";
  table << eval::format_photo_summary(*report);
  if (a.json) std::cout << eval::photo_summary_json(*report, *split);
  return 0;
}

// ------------------------------------------------------------------------------------
// skin pixels, fit, locus

auto load_split(const std::string& file) { return eval::load_pixel_split(file); }
using eval::skin_chromaticities;

ModelTrainOptions train_options(const SkinOptions& o, const std::string& kind, int components) {
  ModelTrainOptions t = o.model;
  if (kind == "unimodal") t.kind = ModelKind::unimodal;
  if (kind == "mixture") t.kind = ModelKind::mixture;
  if (components > 0) t.mixture_components = components;
  return t;
}

struct PixelsArgs {
  std::string file, locus, model, options;
};

int run_pixels(const PixelsArgs& a) {
  auto options = load_options(a.options);
  if (!options) {
    std::cerr << "werkbank skin pixels: " << options.error().message << "\n";
    return 1;
  }
  auto fitted =
      SkinLocus::load_file(a.locus.empty() ? data_file("skin/locus-uci.json") : fs::path(a.locus));
  if (!fitted) {
    std::cerr << "werkbank skin pixels: " << fitted.error().message << "\n";
    return 1;
  }
  eval::PixelTableOptions o;
  o.file = a.file;
  o.fitted = *fitted;
  o.fitted_name = fs::path(a.locus.empty() ? "locus-uci.json" : a.locus).filename().string();
  o.options = *options;
  if (auto g = load_model(a.model); g)
    o.global = *g;
  else
    std::cerr << "werkbank skin pixels: " << g.error().message << " (row skipped)\n";
  auto table = eval::evaluate_pixel_models(o);
  if (!table) {
    std::cerr << "werkbank skin pixels: " << table.error().message << "\n";
    return 1;
  }
  std::cout << eval::format_pixel_table(*table);
  std::clog << eval::pixel_table_json_lines(*table);
  return 0;
}

struct FitArgs {
  std::string file, out, kind = "mixture", options;
  int components = 0;
};

int run_fit(const FitArgs& a) {
  auto split = load_split(a.file);
  auto options = load_options(a.options);
  if (!split || !options) {
    std::cerr << "werkbank skin fit: " << (!split ? split.error().message : options.error().message)
              << "\n";
    return 1;
  }
  if (a.kind != "mixture" && a.kind != "unimodal") {
    std::cerr << "werkbank skin fit: --kind must be mixture or unimodal\n";
    return 2;
  }
  const auto skin = skin_chromaticities(split->first);
  auto m = train_skin_model(skin, train_options(*options, a.kind, a.components));
  if (!m) {
    std::cerr << "werkbank skin fit: " << m.error().message << "\n";
    return 1;
  }
  SkinModel model = *m;
  std::ostringstream about;
  about << "Global skin model ("
        << (model.kind == ModelKind::unimodal
                ? std::string("a single Gaussian, Eq. 4.14/4.15")
                : "mixture of " + std::to_string(model.components.size()) +
                      " components, online k-means p. 89, Eq. 4.14/4.15")
        << ", S_class at " << options->model.classification_fraction * 100
        << " % (Eq. 4.12)) fitted by 'werkbank skin fit " << fs::path(a.file).filename().string()
        << "' on the " << skin.size() << " skin pixels of the training half (seed "
        << kPixelSplitSeed
        << ") of the UCI Skin Segmentation data set (Bhatt & Dhall, UCI ML Repository, CC BY 4.0): "
           "numbers only, no pixels.";
  model.about = about.str();
  if (!a.out.empty()) {
    if (auto s = model.save_file(a.out); !s) {
      std::cerr << "werkbank skin fit: " << s.error().message << "\n";
      return 1;
    }
    std::cerr << "wrote " << a.out << "\n";
  } else {
    std::cout << model.to_json_text();
  }
  return 0;
}

struct LocusArgs {
  std::string fit, out, locus, test;
  double fraction = 0.95;
};

int run_locus(const LocusArgs& a) {
  if (!a.fit.empty()) {
    auto split = load_split(a.fit);
    if (!split) {
      std::cerr << "werkbank skin locus: " << split.error().message << "\n";
      return 1;
    }
    const auto skin = skin_chromaticities(split->first);
    LocusFitOptions o;
    o.fraction = a.fraction;
    auto fit = fit_skin_locus(skin, o);
    if (!fit) {
      std::cerr << "werkbank skin locus: " << fit.error().message << "\n";
      return 1;
    }
    std::ostringstream about;
    about << "Skin locus fitted by 'werkbank skin locus --fit "
          << fs::path(a.fit).filename().string() << " --fraction " << a.fraction
          << "' (thesis p. 78-80): two quadratics enclosing " << std::fixed << std::setprecision(4)
          << fit->enclosed << " of the " << skin.size()
          << " skin pixels of the training half (seed " << kPixelSplitSeed
          << ") of the UCI Skin Segmentation data set (CC BY 4.0); white box of Eq. 4.8.";
    SkinLocus locus(fit->locus.upper(), fit->locus.lower(), fit->locus.white(), about.str());
    std::cout << "enclosed: " << fit->enclosed << " of " << skin.size() << " skin pixels (tail "
              << fit->tail << ")\n";
    if (!a.out.empty()) {
      if (auto s = locus.save_file(a.out); !s) {
        std::cerr << "werkbank skin locus: " << s.error().message << "\n";
        return 1;
      }
      std::cout << "wrote " << a.out << "\n";
    } else {
      std::cout << locus.to_json_text();
    }
    return 0;
  }
  auto locus = a.locus == "thesis"
                   ? Result<SkinLocus>(SkinLocus::thesis())
                   : SkinLocus::load_file(a.locus.empty() ? data_file("skin/locus-uci.json")
                                                          : fs::path(a.locus));
  if (!locus) {
    std::cerr << "werkbank skin locus: " << locus.error().message << "\n";
    return 1;
  }
  const auto& u = locus->upper();
  const auto& d = locus->lower();
  std::cout << std::setprecision(4) << "F_u(r) = " << u.a << " r^2 + " << u.b << " r + " << u.c
            << "\nF_d(r) = " << d.a << " r^2 + " << d.b << " r + " << d.c << "\ncurves meet at r =";
  for (double r : locus->crossings()) std::cout << " " << r;
  std::cout << "\n";
  if (!a.test.empty()) {
    auto pixels = eval::load_uci_pixels(a.test);
    if (!pixels) {
      std::cerr << "werkbank skin locus: " << pixels.error().message << "\n";
      return 1;
    }
    const PixelRates r = eval::rate_pixels(
        *pixels, [&](const LabelledPixel& p) { return locus->contains(p.chroma()); });
    std::cout << "skin inside: " << r.true_positive_rate()
              << ", non-skin inside: " << r.false_positive_rate() << " (" << pixels->size()
              << " pixels)\n";
  }
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* skin = root.add_subcommand("skin", "Adaptive skin colour segmentation (thesis Ch. 4)");
  skin->require_subcommand(1);

  auto* run = skin->add_subcommand("run", "Segment an image, image folder, video or camera");
  auto ra = std::make_shared<RunArgs>();
  run->add_option("INPUT", ra->input, "Image, folder of images, video file or camera index")
      ->required();
  run->add_option("--init", ra->init, "face | patch:X,Y,W,H | wave | global (default face)");
  run->add_option("--model", ra->model,
                  "Model file for --init global (default data/skin/global-model.json)");
  run->add_option("--out", ra->out, "Folder for overlay and label images");
  run->add_option("--options", ra->options, "Options file (default data/skin/options.json)");
  run->add_option("--max-frames", ra->max_frames, "Stop after N frames");
  run->add_option("--wave-seconds", ra->wave_seconds, "Length of the waving-hands initialisation");
  run->add_flag("--jsonl", ra->jsonl,
                "Write the regions stream (JSON Lines, DESIGN.md) for `werkbank track -`");
  on_run(run, invocation, [ra] { return run_skin(*ra); });

  auto* eval = skin->add_subcommand("eval", "Precision, recall, F1 against ground-truth masks");
  auto ea = std::make_shared<EvalArgs>();
  eval->add_option("--images", ea->images, "Folder of photos")->required();
  eval->add_option("--masks", ea->masks, "Folder of masks of the same base names")->required();
  eval->add_option("--init", ea->init, "face (adaptive) or global (static model)");
  eval->add_option("--model", ea->model, "Global model (default data/skin/global-model.json)");
  eval->add_option("--options", ea->options, "Options file (default data/skin/options.json)");
  eval->add_option("--ramp", ea->ramp, "Frames of a lighting ramp made from every photo (0 = off)");
  eval->add_option("--max-images", ea->max_images, "Only the first N photos (of the split)");
  eval->add_option("--max-side", ea->max_side, "Scale photos down to this longest side (0 = off)");
  eval->add_option("--split", ea->split,
                   "all | validation (photos 1, 3, 5, ... in name order: for choosing options) | "
                   "test (photos 2, 4, 6, ...: for reporting)");
  eval->add_option("--baseline", ea->baseline,
                   "Baseline model scored in the same run: static, no locus, the same median "
                   "(default data/skin/gaussian-uci.json, a single Gaussian; 'none' = off)");
  eval->add_flag("--json", ea->json, "One JSON summary on stdout (the table goes to stderr)");
  on_run(eval, invocation, [ea] { return run_eval(*ea); });

  auto* pixels = skin->add_subcommand("pixels", "Pixel models on a UCI-format file (B G R label)");
  auto pa = std::make_shared<PixelsArgs>();
  pixels->add_option("FILE", pa->file, "UCI-format pixel file")->required();
  pixels->add_option("--locus", pa->locus, "Fitted locus (default data/skin/locus-uci.json)");
  pixels->add_option("--model", pa->model, "Global model (default data/skin/global-model.json)");
  pixels->add_option("--options", pa->options, "Options file (default data/skin/options.json)");
  on_run(pixels, invocation, [pa] { return run_pixels(*pa); });

  auto* fit = skin->add_subcommand("fit", "Fit a global skin model on UCI-format pixels");
  auto fa = std::make_shared<FitArgs>();
  fit->add_option("FILE", fa->file, "UCI-format pixel file (the training half is used)")
      ->required();
  fit->add_option("--out", fa->out, "Model file to write (default: stdout)");
  fit->add_option("--kind", fa->kind, "mixture or unimodal");
  fit->add_option("--components", fa->components, "M (default from the options file)");
  fit->add_option("--options", fa->options, "Options file (default data/skin/options.json)");
  on_run(fit, invocation, [fa] { return run_fit(*fa); });

  auto* locus = skin->add_subcommand("locus", "Show, test or fit a skin locus");
  auto la = std::make_shared<LocusArgs>();
  locus->add_option("--fit", la->fit, "Fit a locus to the skin pixels of this UCI-format file");
  locus->add_option("--fraction", la->fraction, "Share of skin pixels to enclose (default 0.95)");
  locus->add_option("--out", la->out, "Locus file to write");
  locus->add_option("--locus", la->locus, "Locus file to show (or 'thesis')");
  locus->add_option("--test", la->test, "UCI-format file: share of skin/non-skin inside");
  on_run(locus, invocation, [la] { return run_locus(*la); });
}

// ------------------------------------------------------------------------------------
// demo

int demo_skin(DemoContext& context) {
  auto& out = context.out;
  auto options = load_options("");
  if (!options) {
    out << "skin options: " << options.error().message << "\n";
    return 1;
  }
  auto created = SkinSegmenter::create(*options);
  if (!created) {
    out << created.error().message << "\n";
    return 1;
  }
  SkinSegmenter* seg = &created.value();
  const fs::path photo = shared_data_directory() / "images" / "messi5.jpg";
  cv::Mat image = fs::exists(photo) ? cv::imread(photo.string()) : cv::Mat();
  std::string what;
  cv::Rect face;
  if (!image.empty()) {
    auto detector = FaceDetector::create();
    if (detector) {
      const auto faces = detector->detect(image);
      if (!faces.empty()) face = faces.front();
    }
    what = photo.string();
  }
  if (image.empty() || face.area() == 0) {
    // A generated frame: a skin-coloured face ellipse and two hands on a wooden-grey table.
    image = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 110, 120));
    cv::ellipse(image, {160, 80}, {30, 40}, 0, 0, 360, cv::Scalar(120, 150, 205), -1);
    cv::circle(image, {80, 190}, 22, cv::Scalar(115, 145, 200), -1);
    cv::circle(image, {240, 185}, 22, cv::Scalar(118, 148, 204), -1);
    face = cv::Rect(130, 40, 60, 80);
    what = "a generated frame (../shared/data/images/messi5.jpg not found)";
  }
  std::string init = "initialised from the face at " + std::to_string(face.x) + "," +
                     std::to_string(face.y) + " " + std::to_string(face.width) + "x" +
                     std::to_string(face.height) + " (p. 83)";
  if (auto s = seg->initialise_face(image, face); !s) {
    // A small face's ellipse (face_ellipse_scale) may hold too few pixels: say so and use
    // the global model, as `skin eval` does.
    auto global = load_model("");
    if (!global) {
      out << s.error().message << "\n" << global.error().message << "\n";
      return 1;
    }
    seg->initialise_model(*global);
    init = "the global model (" + s.error().message + ")";
  }
  const SkinFrame f = seg->process(image, 0.0);
  out << "Skin colour segmentation of " << what << " (" << image.cols << "x" << image.rows << "), "
      << init << ":\n";
  out << "model: " << to_string(seg->model().kind) << " with " << seg->model().components.size()
      << " components, S_class = " << std::setprecision(4) << seg->model().s_class << "\n";
  out << "regions (area >= " << options->min_region_area << " px):\n";
  for (const auto& r : f.regions)
    out << "  area " << r.area << " at (" << std::fixed << std::setprecision(1) << r.x << ", "
        << r.y << "), box " << r.box.width << "x" << r.box.height << ", compactness "
        << std::setprecision(2) << r.compactness << ", eccentricity " << r.eccentricity
        << (r.face ? ", face" : "") << "\n";
  out.unsetf(std::ios::fixed);
  context.facts["skin.regions"] = std::to_string(f.regions.size());
  return 0;
}

const CommandRegistration registration{60, &setup};
const DemoRegistration demo{60, "Skin colour segmentation", &demo_skin};

}  // namespace
}  // namespace werkbank::app
