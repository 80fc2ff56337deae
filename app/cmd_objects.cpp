// `werkbank objects train|detect|eval`: object recognition on table images
// (perception/objects/object_recogniser.hpp; the evaluation and its tables in eval/).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/object_model_runs.hpp"

namespace werkbank::app {
namespace {

std::string default_model() { return data_file("objects/baufix/model.yml.gz").string(); }

// "\rWHAT DONE/TOTAL" on stderr every 25 steps and at the end, unless `quiet`.
eval::EvaluationProgress progress_lines(bool quiet) {
  return [quiet](const std::string& what, int done, int total) {
    if (quiet || (done != total && done % 25 != 0)) return;
    std::cerr << "\r" << what << " " << done << "/" << total << std::flush;
    if (done == total) std::cerr << "\n";
  };
}

struct TrainArgs {
  std::string images, labels, out = default_model();
  bool quiet = false;
  perception::ObjectRecogniserOptions options;
};

int run_train(const TrainArgs& a) {
  auto trained = eval::train_object_model(
      a.images, a.labels, a.out, a.options,
      [p = progress_lines(a.quiet)](int d, int n) { p("training", d, n); });
  if (trained) std::cout << *trained << "\n";
  return exit_code(trained, "werkbank objects train: ");
}

struct DetectArgs {
  eval::DetectionFiles files{"", default_model()};
  std::string expect;
  eval::DetectionOutput output;
  perception::ObjectRecogniserOptions options;
};

int run_detect(DetectArgs a) {
  if (!a.expect.empty()) {
    auto e = perception::expectations_from_assembly(a.expect);
    if (!e) return fail("objects detect", "--expect: " + e.error().message, 2);
    a.output.expected = *e;
  }
  return exit_code(eval::detect_objects(a.files, a.output, a.options, std::cout, std::cerr),
                   "werkbank objects detect: ");
}

struct EvalArgs {
  eval::ObjectEvaluationRequest request;  // its model "": default_model()
  std::string level = "hard", part_objects = "on";
  int placements = 0;
  bool quiet = false, details = false;
  std::uint64_t seed = 5;
};

// `--placements N`: placed assemblies with and without the expectations of §7.3.
int run_placements(const EvalArgs& a) {
  eval::PlacedAssemblyOptions o;
  o.placements = a.placements;
  o.seed = a.seed;
  o.details = a.details;
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level)
    return fail("objects eval", "--level must be easy, medium or hard, got " + a.level, 2);
  o.difficulty = *level;
  const auto& r = a.request;
  auto report =
      eval::placed_assembly_text(r.model, o, a.level, r.options, r.json, progress_lines(a.quiet));
  if (!report) return fail("objects eval", report.error().message);
  std::cout << report->text;
  return report->evaluated ? 0 : 1;
}

int run_eval(EvalArgs a) {
  a.request.options.part_objects = a.part_objects == "on";
  if (a.request.model.empty()) a.request.model = default_model();
  if (a.placements > 0) return run_placements(a);
  if (a.request.images.empty())
    return fail("objects eval", "--images is required (or --placements N)", 2);
  a.request.progress = progress_lines(a.quiet);
  return printed(eval::object_evaluation_report(a.request), "werkbank objects eval: ");
}

// An off|on option that sets `flag`.
void add_switch(CLI::App* command, const std::string& name, bool& flag, const std::string& help) {
  command
      ->add_option_function<std::string>(
          name, [&flag](const std::string& v) { flag = v == "on"; }, help)
      ->check(CLI::IsMember({"off", "on"}));
}

// --judgement off|on, --judgement-weight W and --judgement-hidden-bolts off|on into `options`
// (p. 38, object_judgement.hpp).
void add_judgement_options(CLI::App* command, perception::ObjectRecogniserOptions& options) {
  add_switch(command, "--judgement", options.judgement,
             "Judge competing interpretations of close parts with the votes and the catalogue's "
             "assemblage knowledge, p. 38 (default on)");
  command
      ->add_option("--judgement-weight", options.judgement_weight,
                   "With --judgement on: the assemblage measure's weight against the log vote "
                   "shares (default 0.5)")
      ->check(CLI::Range(0.0, 100.0));
  add_switch(command, "--judgement-hidden-bolts", options.judgement_hidden_bolts,
             "With --judgement on: a bar and a cube fit together without a visible bolt (one "
             "may be hidden under the bar; default on)");
}

void setup_train(CLI::App* group, Invocation& invocation) {
  auto* train =
      group->add_subcommand("train", "Train a model from labelled images (VOC XML or YOLO txt)");
  auto t = std::make_shared<TrainArgs>();
  train->add_option("--images", t->images, "Folder of images")->required();
  train->add_option("--labels", t->labels,
                    "Folder of label files of the same base names (default: --images)");
  train->add_option("--out", t->out,
                    "Model file to write (default data/objects/baufix/model.yml.gz)");
  train->add_flag("--texture", t->options.texture_features,
                  "Also the texture features (stud size over part size; off for baufix)");
  train->add_flag("--appearance", t->options.appearance_features,
                  "Also the appearance features (oriented gradients of the part's turned and "
                  "scaled grey patch; off for baufix)");
  train->add_flag("--part-detector", t->options.part_detector,
                  "Also the detector of object parts around focus points (p. 37): a forest on "
                  "the patches around the maxima of each colour's distance transform");
  train->add_flag("--contours", t->options.contour_features,
                  "Also the contour features (p. 37): Sobel edges as straight segments and "
                  "elliptical arcs, grouped into closed contours, in a forest of their own");
  train->add_flag("--quiet", t->quiet, "No progress on stderr");
  on_run(train, invocation, [t] { return run_train(*t); });
}

void setup_detect(CLI::App* group, Invocation& invocation) {
  auto* detect =
      group->add_subcommand("detect", "Recognise objects: writes the table stream (JSON Lines)");
  auto d = std::make_shared<DetectArgs>();
  detect->add_option("input", d->files.input, "An image, a folder of images, or a video")
      ->required();
  detect->add_option("--model", d->files.model, "Model (default data/objects/baufix/model.yml.gz)");
  detect->add_option("--out", d->files.out, "Table stream file (default - = stdout)");
  detect->add_option("--draw", d->output.draw, "Folder for the images with boxes and labels drawn");
  detect->add_option("--svg", d->output.svg,
                     "Folder for each image's boxes and labels as an SVG drawing of its size, "
                     "without its pixels");
  detect->add_option("--expect", d->expect,
                     "An assembly just placed (notation): its parts enter the voting (§7.3)");
  detect->add_option("--mm-per-pixel", d->output.mm_per_pixel,
                     "Table camera scale for table coordinates (default 0.8, the simulator's)");
  add_judgement_options(detect, d->options);
  on_run(detect, invocation, [d] { return run_detect(*d); });
}

void setup_eval(CLI::App* group, Invocation& invocation) {
  auto* ev = group->add_subcommand(
      "eval", "Precision, recall and accuracy against labels, with the baseline");
  auto e = std::make_shared<EvalArgs>();
  ev->add_option("--images", e->request.images, "Folder of images (required unless --placements)");
  ev->add_option("--labels", e->request.labels, "Folder of label files (default: --images)");
  ev->add_option("--model", e->request.model, "Model (default data/objects/baufix/model.yml.gz)");
  ev->add_option("--cross-validate", e->request.cross_validate,
                 "Train and test inside the folder with K folds instead of --model")
      ->check(CLI::Range(2, 20));
  ev->add_option("--texture", e->request.texture,
                 "With --cross-validate: the texture features off, on, or chosen per fold by a "
                 "nested split of its training folds (choose)")
      ->check(CLI::IsMember({"off", "on", "choose"}));
  ev->add_option("--appearance", e->request.appearance,
                 "With --cross-validate: the appearance features off, on, or chosen per fold "
                 "(choose; with --texture choose all four combinations compete)")
      ->check(CLI::IsMember({"off", "on", "choose"}));
  ev->add_option("--min-confidence", e->request.options.min_confidence,
                 "Report a hypothesis only when its winning vote is at least this (default 0.3)")
      ->check(CLI::Range(0.0, 1.0));
  add_judgement_options(ev, e->request.options);
  ev->add_option("--part-weight", e->request.options.part_weight,
                 "With a model that has a part detector: the weight of its votes in the area "
                 "containing a focus point (default 1; 0 none)")
      ->check(CLI::Range(0.0, 100.0));
  ev->add_option("--part-min-confidence", e->request.options.part_min_confidence,
                 "With a part detector: a focus point outside every reported area becomes an "
                 "object when its best part type has at least this probability (default 0.8)")
      ->check(CLI::Range(0.01, 1.0));
  ev->add_option("--part-objects", e->part_objects,
                 "With a part detector: whether focus points may become objects of their own "
                 "(on, the default, or off)")
      ->check(CLI::IsMember({"off", "on"}));
  ev->add_option("--draw", e->request.draw,
                 "Folder for each evaluated image with its detections drawn (with "
                 "--cross-validate: by the model that did not see it)");
  ev->add_option("--placements", e->placements,
                 "Instead of --images: N rendered placed assemblies with a part partly hidden, "
                 "recognised with and without the expectations of §7.3, the parts and the "
                 "liaison graph (syntactic recognition, then fusion with the hand states' process)")
      ->check(CLI::Range(1, 100000));
  ev->add_flag("--details", e->details,
               "With --placements: one line per placement and mode (the visual and fused graph)");
  ev->add_option("--level", e->level, "With --placements: easy, medium or hard (default hard)");
  ev->add_option("--seed", e->seed, "With --placements: the scenes' seed (default 5)");
  ev->add_flag("--json", e->request.json, "One JSON object instead of the tables");
  ev->add_flag("--quiet", e->quiet, "No progress on stderr");
  on_run(ev, invocation, [e] { return run_eval(*e); });
}

void setup(CLI::App& root, Invocation& invocation) {
  command_group(root, "objects", "Object recognition on table images (p. 36-38)", invocation,
                {&setup_train, &setup_detect, &setup_eval});
}

const CommandRegistration registration{77, &setup};

}  // namespace
}  // namespace werkbank::app
