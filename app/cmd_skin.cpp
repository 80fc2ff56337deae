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

#include "command_failure.hpp"
#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/person_camera_demos.hpp"
#include "werkbank/eval/skin_evaluation.hpp"
#include "werkbank/eval/skin_fitting.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/perception/video/frame_source.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::app {
namespace {

namespace fs = std::filesystem;
using namespace werkbank::perception;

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

// ------------------------------------------------------------------------------------
// skin run

struct RunArgs {
  std::string input, init = "face", model, out, options;
  int max_frames = 0;
  double wave_seconds = 3.0;
  bool jsonl =
      false;  // the regions stream (docs/streams.md) instead of one readable line per frame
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

// The Workbench's person camera until the regions: one line per frame (the regions stream's,
// or a readable summary), the pictures of --out, a progress bar on a terminal.
int run_skin(const RunArgs& a) {
  const char* who = "werkbank skin run: ";
  pipeline::WorkbenchOptions options;
  options.stages = {pipeline::StreamType::image, pipeline::StreamType::regions, false, false};
  auto& camera = options.person_camera;
  camera.skin_options = a.options;
  camera.skin_model = a.model;
  camera.skin_init = a.init;
  camera.skin_pictures = a.out;
  camera.skin_frame_names = true;
  auto source = pipeline::VideoSource::open(a.input, pipeline::Camera::person, a.max_frames);
  if (failed(source, who)) return 1;
  const int total = source.value()->total();
  camera.skin_init_retries = total != 1;  // a single image has no later frame
  camera.skin_wave_frames =
      std::max(1, static_cast<int>(std::ceil(a.wave_seconds * source.value()->fps())));
  if (total > 0) camera.skin_wave_frames = std::min(camera.skin_wave_frames, total);
  auto bench = pipeline::Workbench::create(options);
  if (failed(bench, who)) return 1;
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
      std::cerr << who << "cannot create " << a.out << ": " << ec.message() << "\n";
      return 1;
    }
  }
  const int shown = a.max_frames > 0 && total > 0 ? std::min(a.max_frames, total)
                                                  : (a.max_frames > 0 ? a.max_frames : total);
  int done = 0;
  bool started = false;
  bench.value().tap_streams([&](const pipeline::Packet& p) {
    if (std::holds_alternative<pipeline::Image>(p)) ++done;
    const auto* frame = std::get_if<RegionsFrame>(&p);
    if (!frame) return;
    started = started || frame->note.empty();
    write_frame(*frame, a.jsonl);
    if (total > 0) progress(done, shown);
  });
  bench.value().on_problem([who](const std::string& p) { std::cerr << who << p << "\n"; });
  bench.value().add_source(std::move(source).value());
  if (auto s = bench.value().run(); !s) {
    std::cerr << who << s.error().message << "\n";
    return 1;
  }
  if (!started) {
    std::cerr << who << "the model was never initialised (" << a.init << ")\n";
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
  if (failed(options, "werkbank skin eval: ")) return 1;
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
  if (failed(global, "werkbank skin eval: ")) return 1;
  eval::PhotoEvaluationOptions o;
  if (a.baseline != "none") {
    auto baseline = SkinModel::load_file(a.baseline.empty() ? data_file("skin/gaussian-uci.json")
                                                            : fs::path(a.baseline));
    if (failed(baseline, "werkbank skin eval: ")) return 1;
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
  if (failed(report, "werkbank skin eval: ")) return 1;
  for (const auto& s : report->skipped) std::cerr << "werkbank skin eval: " << s << ", skipped\n";
  table << eval::format_photo_summary(*report);
  if (a.json) std::cout << eval::photo_summary_json(*report, *split);
  return 0;
}

// ------------------------------------------------------------------------------------
// skin pixels, fit, locus

auto load_split(const std::string& file) { return eval::load_pixel_split(file); }

struct PixelsArgs {
  std::string file, locus, model, options;
};

int run_pixels(const PixelsArgs& a) {
  auto options = load_options(a.options);
  if (failed(options, "werkbank skin pixels: ")) return 1;
  auto fitted =
      SkinLocus::load_file(a.locus.empty() ? data_file("skin/locus-uci.json") : fs::path(a.locus));
  if (failed(fitted, "werkbank skin pixels: ")) return 1;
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
  if (failed(table, "werkbank skin pixels: ")) return 1;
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
  auto model = eval::fit_global_skin_model(split->first, *options, a.kind, a.components,
                                           fs::path(a.file).filename().string());
  if (failed(model, "werkbank skin fit: ")) return 1;
  if (a.out.empty()) {
    std::cout << model->to_json_text();
  } else if (auto s = model->save_file(a.out); !s) {
    std::cerr << "werkbank skin fit: " << s.error().message << "\n";
    return 1;
  } else {
    std::cerr << "wrote " << a.out << "\n";
  }
  return 0;
}

struct LocusArgs {
  std::string fit, out, locus, test;
  double fraction = 0.95;
};

int run_locus_fit(const LocusArgs& a) {
  auto split = load_split(a.fit);
  if (failed(split, "werkbank skin locus: ")) return 1;
  auto fit = eval::fit_skin_locus_on(split->first, a.fraction, fs::path(a.fit).filename().string());
  if (failed(fit, "werkbank skin locus: ")) return 1;
  std::cout << "enclosed: " << fit->enclosed << " of " << fit->pixels << " skin pixels (tail "
            << fit->tail << ")\n";
  if (a.out.empty()) {
    std::cout << fit->locus.to_json_text();
  } else if (auto s = fit->locus.save_file(a.out); !s) {
    std::cerr << "werkbank skin locus: " << s.error().message << "\n";
    return 1;
  } else {
    std::cout << "wrote " << a.out << "\n";
  }
  return 0;
}

int run_locus(const LocusArgs& a) {
  if (!a.fit.empty()) return run_locus_fit(a);
  auto locus = a.locus == "thesis"
                   ? Result<SkinLocus>(SkinLocus::thesis())
                   : SkinLocus::load_file(a.locus.empty() ? data_file("skin/locus-uci.json")
                                                          : fs::path(a.locus));
  if (failed(locus, "werkbank skin locus: ")) return 1;
  std::cout << eval::describe_locus(*locus);
  if (a.test.empty()) return 0;
  auto pixels = eval::load_uci_pixels(a.test);
  if (failed(pixels, "werkbank skin locus: ")) return 1;
  std::cout << eval::locus_test_line(*locus, *pixels);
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
                "Write the regions stream (JSON Lines, docs/streams.md) for `werkbank track -`");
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
  int regions = 0;
  const int code = eval::skin_demo(context.out, &regions);
  if (code == 0) context.facts["skin.regions"] = std::to_string(regions);
  return code;
}

const CommandRegistration registration{60, &setup};
const DemoRegistration demo{60, "Skin colour segmentation", &demo_skin};

}  // namespace
}  // namespace werkbank::app
