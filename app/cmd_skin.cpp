// `werkbank skin run|eval|pixels|fit|locus`: adaptive skin colour segmentation (thesis Ch. 4).
#include <unistd.h>
#include <algorithm>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/person_camera_demos.hpp"
#include "werkbank/eval/skin_runs.hpp"
#include "werkbank/pipeline/person_camera_runs.hpp"

namespace werkbank::app {
namespace {

// A progress bar on stderr, only when stderr is a terminal (not in pipes and logs).
void progress(int done, int total) {
  if (total <= 0 || !isatty(STDERR_FILENO)) return;
  const int width = 30;
  const int filled = std::min(width, done * width / std::max(1, total));
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done
            << "/" << total << std::flush;
  if (done >= total) std::cerr << "\n";
}

void setup_run(CLI::App* skin, Invocation& invocation) {
  auto* run = skin->add_subcommand("run", "Segment an image, image folder, video or camera");
  auto ra = std::make_shared<pipeline::SkinRunOptions>();
  run->add_option("INPUT", ra->input, "Image, folder of images, video file or camera index")
      ->required();
  run->add_option("--init", ra->init, "face | patch:X,Y,W,H | wave | global (default face)");
  run->add_option("--model", ra->model,
                  "Model file for --init global (default data/skin/global-model.json)");
  run->add_option("--out", ra->out, "Folder for overlay and label images");
  run->add_option("--options", ra->options, "Options file (default data/skin/options.json)");
  run->add_option("--max-frames", ra->max_frames, "Stop after N frames");
  run->add_option("--fps", ra->fps, "Frame rate of INPUT, Hz (default: a video's own, else 25)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--moving", ra->moving, "Moving skin, static model (eval hands' chain)");
  run->add_option("--wave-seconds", ra->wave_seconds, "Length of the waving-hands initialisation");
  run->add_flag("--jsonl", ra->jsonl,
                "Write the regions stream (JSON Lines, docs/streams.md) for `werkbank track -`");
  on_run(run, invocation, [ra] {
    const char* who = "werkbank skin run: ";
    return failed(pipeline::segment_skin(*ra, std::cout, lines_to_stderr(who), progress), who) ? 1
                                                                                               : 0;
  });
}

void setup_eval(CLI::App* skin, Invocation& invocation) {
  auto* eval = skin->add_subcommand("eval", "Precision, recall, F1 against ground-truth masks");
  auto ea = std::make_shared<eval::SkinPhotoRun>();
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
  on_run(eval, invocation, [ea] {
    return eval::evaluate_skin_photos(*ea, std::cout, std::clog,
                                      lines_to_stderr("werkbank skin eval: "), progress);
  });
}

// `skin pixels`, `skin fit`, `skin locus`: the pixel models and the locus on UCI-format files.
void setup_pixel_models(CLI::App* skin, Invocation& invocation) {
  auto* pixels = skin->add_subcommand("pixels", "Pixel models on a UCI-format file (B G R label)");
  auto pa = std::make_shared<eval::SkinPixelRun>();
  pixels->add_option("FILE", pa->file, "UCI-format pixel file")->required();
  pixels->add_option("--locus", pa->locus,
                     "A locus file to score (default: fitted on the training half)");
  pixels->add_option("--model", pa->model, "Global model (default data/skin/global-model.json)");
  pixels->add_option("--options", pa->options, "Options file (default data/skin/options.json)");
  on_run(pixels, invocation, [pa] {
    return eval::evaluate_skin_pixels(*pa, std::cout, std::clog,
                                      lines_to_stderr("werkbank skin pixels: "));
  });

  auto* fit = skin->add_subcommand("fit", "Fit a global skin model on UCI-format pixels");
  auto fa = std::make_shared<eval::SkinModelFit>();
  fit->add_option("FILE", fa->file, "UCI-format pixel file (the training half is used)")
      ->required();
  fit->add_option("--out", fa->out, "Model file to write (default: stdout)");
  fit->add_option("--kind", fa->kind, "mixture or unimodal");
  fit->add_option("--components", fa->components, "M (default from the options file)");
  fit->add_option("--options", fa->options, "Options file (default data/skin/options.json)");
  on_run(fit, invocation, [fa] {
    return eval::fit_skin_model(*fa, std::cout, std::cerr, lines_to_stderr("werkbank skin fit: "));
  });

  auto* locus = skin->add_subcommand("locus", "Show, test or fit a skin locus");
  auto la = std::make_shared<eval::SkinLocusRun>();
  locus->add_option("--fit", la->fit, "Fit a locus to the skin pixels of this UCI-format file");
  locus->add_option("--fraction", la->fraction, "Share of skin pixels to enclose (default 0.95)");
  locus->add_option("--out", la->out, "Locus file to write");
  locus->add_option("--locus", la->locus, "Locus file to show (or 'thesis')");
  locus->add_option("--test", la->test, "UCI-format file: share of skin/non-skin inside");
  on_run(locus, invocation, [la] {
    return eval::run_skin_locus(*la, std::cout, lines_to_stderr("werkbank skin locus: "));
  });
}

void setup(CLI::App& root, Invocation& invocation) {
  command_group(root, "skin", "Adaptive skin colour segmentation (thesis Ch. 4)", invocation,
                {&setup_run, &setup_eval, &setup_pixel_models});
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
