// `werkbank objects train|detect|eval`: object recognition on table images
// (perception/objects/object_recogniser.hpp; the evaluation and its tables in eval/).
#include <fstream>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/detection_pictures.hpp"
#include "werkbank/eval/object_reports.hpp"

namespace werkbank::app {
namespace {

std::string default_model() { return data_file("objects/baufix/model.yml.gz").string(); }

void progress_line(const std::string& what, int done, int total) {
  if (done == total || done % 25 == 0) {
    std::cerr << "\r" << what << " " << done << "/" << total << std::flush;
    if (done == total) std::cerr << "\n";
  }
}

struct TrainArgs {
  std::string images, labels, out = default_model();
  bool quiet = false;
  perception::ObjectRecogniserOptions options;
};

int run_train(const TrainArgs& a) {
  auto set = eval::read_labelled_folder(a.images, a.labels);
  if (!set) return fail("objects train", set.error().message);
  auto model = perception::ObjectRecogniser::train(*set, a.options, [&](int d, int n) {
    if (!a.quiet) progress_line("training", d, n);
  });
  if (!model) return fail("objects train", model.error().message);
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(a.out).parent_path(), ec);
  if (auto ok = model->save(a.out); !ok) return fail("objects train", ok.error().message);
  std::cout << "trained on " << set->size() << " images: " << model->colours().size()
            << " colours, " << model->types().size() << " types; wrote " << a.out << "\n";
  return 0;
}

struct DetectArgs {
  std::string input, model = default_model(), out = "-", expect;
  eval::DetectionOutput output;
  perception::ObjectRecogniserOptions options;
};

int run_detect(DetectArgs a) {
  if (!a.expect.empty()) {
    auto e = perception::expectations_from_assembly(a.expect);
    if (!e) return fail("objects detect", "--expect: " + e.error().message, 2);
    a.output.expected = *e;
  }
  auto model = perception::ObjectRecogniser::load(a.model, a.options);
  if (!model) return fail("objects detect", model.error().message);
  auto source = perception::FrameSource::open(a.input);
  if (!source) return fail("objects detect", source.error().message);
  std::ofstream file;
  if (a.out != "-") file.open(a.out);
  eval::recognise_frames(*model, source.value(), a.output, a.out == "-" ? std::cout : file);
  for (const auto& p : source.value().take_problems()) std::cerr << p << "\n";
  return 0;
}

struct EvalArgs {
  std::string images, labels, model, draw, level = "hard";
  int cross_validate = 0, placements = 0;
  std::string texture = "off", appearance = "off", part_objects = "on";
  perception::ObjectRecogniserOptions options;
  bool json = false, quiet = false, details = false;
  std::uint64_t seed = 5;
  std::string model_file() const { return model.empty() ? default_model() : model; }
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
  auto model = perception::ObjectRecogniser::load(a.model_file(), a.options);
  if (!model) return fail("objects eval", model.error().message);
  const auto run =
      eval::evaluate_placed_assemblies(*model, o, [&](const std::string& w, int d, int n) {
        if (!a.quiet) progress_line(w, d, n);
      });
  std::cout << (a.json ? eval::placed_assemblies_json(run, a.options) + "\n"
                       : eval::format_placed_assembly_report(run, a.level, a.seed, a.model_file(),
                                                             a.options));
  return run.placements > 0 ? 0 : 1;
}

int run_eval(EvalArgs a) {
  a.options.part_objects = a.part_objects == "on";
  if (a.placements > 0) return run_placements(a);
  if (a.images.empty()) return fail("objects eval", "--images is required (or --placements N)", 2);
  eval::ObjectEvaluationRequest r{a.images,  a.labels,     a.model_file(), a.draw, a.cross_validate,
                                  a.texture, a.appearance, a.options,      a.json, {}};
  r.progress = [&](const std::string& what, int d, int n) {
    if (!a.quiet) progress_line(what, d, n);
  };
  auto report = eval::object_evaluation_report(r);
  if (!report) return fail("objects eval", report.error().message);
  std::cout << *report;
  return 0;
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
  detect->add_option("input", d->input, "An image, a folder of images, or a video")->required();
  detect->add_option("--model", d->model, "Model file (default data/objects/baufix/model.yml.gz)");
  detect->add_option("--out", d->out, "Table stream file (default - = stdout)");
  detect->add_option("--draw", d->output.draw,
                     "Folder for each image with its boxes and labels drawn");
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
  ev->add_option("--images", e->images, "Folder of images (required unless --placements)");
  ev->add_option("--labels", e->labels, "Folder of label files (default: --images)");
  ev->add_option("--model", e->model, "Model file (default data/objects/baufix/model.yml.gz)");
  ev->add_option("--cross-validate", e->cross_validate,
                 "Train and test inside the folder with K folds instead of --model")
      ->check(CLI::Range(2, 20));
  ev->add_option("--texture", e->texture,
                 "With --cross-validate: the texture features off, on, or chosen per fold by a "
                 "nested split of its training folds (choose)")
      ->check(CLI::IsMember({"off", "on", "choose"}));
  ev->add_option("--appearance", e->appearance,
                 "With --cross-validate: the appearance features off, on, or chosen per fold "
                 "(choose; with --texture choose all four combinations compete)")
      ->check(CLI::IsMember({"off", "on", "choose"}));
  ev->add_option("--min-confidence", e->options.min_confidence,
                 "Report a hypothesis only when its winning vote is at least this (default 0.3)")
      ->check(CLI::Range(0.0, 1.0));
  add_judgement_options(ev, e->options);
  ev->add_option("--part-weight", e->options.part_weight,
                 "With a model that has a part detector: the weight of its votes in the area "
                 "containing a focus point (default 1; 0 none)")
      ->check(CLI::Range(0.0, 100.0));
  ev->add_option("--part-min-confidence", e->options.part_min_confidence,
                 "With a part detector: a focus point outside every reported area becomes an "
                 "object when its best part type has at least this probability (default 0.8)")
      ->check(CLI::Range(0.01, 1.0));
  ev->add_option("--part-objects", e->part_objects,
                 "With a part detector: whether focus points may become objects of their own "
                 "(on, the default, or off)")
      ->check(CLI::IsMember({"off", "on"}));
  ev->add_option("--draw", e->draw,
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
  ev->add_flag("--json", e->json, "One JSON object instead of the tables");
  ev->add_flag("--quiet", e->quiet, "No progress on stderr");
  on_run(ev, invocation, [e] { return run_eval(*e); });
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* group = root.add_subcommand("objects", "Object recognition on table images (p. 36-38)");
  group->require_subcommand(1);
  setup_train(group, invocation);
  setup_detect(group, invocation);
  setup_eval(group, invocation);
}

const CommandRegistration registration{77, &setup};

}  // namespace
}  // namespace werkbank::app
