// `werkbank objects train|detect|eval`: object recognition on table images
// (perception/object_recogniser.hpp, eval/object_evaluation.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/assembly_svg.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/eval/placed_assemblies.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/perception/video/frame_source.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::app {
namespace {

std::string default_model() { return data_file("objects/baufix/model.yml.gz").string(); }

void progress_line(const std::string& what, int done, int total) {
  if (done == total || done % 25 == 0) {
    std::cerr << "\r" << what << " " << done << "/" << total << std::flush;
    if (done == total) std::cerr << "\n";
  }
}

Result<std::vector<perception::LabelledImage>> labelled(const std::string& images,
                                                        const std::string& labels) {
  auto set = perception::read_labelled_images(images, labels.empty() ? images : labels);
  if (!set) return set;
  if (set->empty())
    return Error{"no image in " + images + " has a label file (.xml or .txt) in " +
                 (labels.empty() ? images : labels)};
  return set;
}

struct TrainArgs {
  std::string images, labels, out = default_model();
  bool quiet = false, texture = false, appearance = false, part_detector = false, contours = false;
};

int run_train(const TrainArgs& a) {
  auto set = labelled(a.images, a.labels);
  if (!set) {
    std::cerr << "werkbank objects train: " << set.error().message << "\n";
    return 1;
  }
  perception::ObjectRecogniserOptions options;
  options.texture_features = a.texture;
  options.appearance_features = a.appearance;
  options.part_detector = a.part_detector;
  options.contour_features = a.contours;
  auto model = perception::ObjectRecogniser::train(*set, options, [&](int d, int n) {
    if (!a.quiet) progress_line("training", d, n);
  });
  if (!model) {
    std::cerr << "werkbank objects train: " << model.error().message << "\n";
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(a.out).parent_path(), ec);
  if (auto ok = model->save(a.out); !ok) {
    std::cerr << "werkbank objects train: " << ok.error().message << "\n";
    return 1;
  }
  std::cout << "trained on " << set->size() << " images: " << model->colours().size()
            << " colours, " << model->types().size() << " types; wrote " << a.out << "\n";
  return 0;
}

struct DetectArgs {
  std::string input, model = default_model(), out = "-", draw, svg, expect;
  double mm_per_pixel = 0.8;
  perception::ObjectRecogniserOptions options;
};

// An off|on option that sets `flag`.
void add_switch(CLI::App* command, const std::string& name, bool& flag, const std::string& help) {
  command
      ->add_option_function<std::string>(
          name, [&flag](const std::string& v) { flag = v == "on"; }, help)
      ->check(CLI::IsMember({"off", "on"}));
}

// --judgement off|on, --judgement-weight W and --judgement-hidden-bolts off|on into `options`
// (p. 38, object_judgement.hpp; the defaults were chosen on validation seeds 4 and 7).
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

// "judgement off" or "judgement on, weight 0.5": which interpretation step a run used.
std::string judgement_text(const perception::ObjectRecogniserOptions& options) {
  if (!options.judgement) return "judgement off";
  std::ostringstream s;
  s << "judgement on, weight " << options.judgement_weight
    << (options.judgement_hidden_bolts ? ", hidden bolts" : "");
  return s.str();
}
nlohmann::json judgement_json(const perception::ObjectRecogniserOptions& options) {
  return {{"on", options.judgement},
          {"weight", options.judgement_weight},
          {"hidden_bolts", options.judgement_hidden_bolts}};
}

cv::Scalar draw_colour(const std::string& colour) {
  if (colour == "red") return {0, 0, 255};
  if (colour == "blue") return {255, 128, 0};
  if (colour == "green") return {0, 200, 0};
  if (colour == "yellow") return {0, 255, 255};
  return {255, 255, 255};
}

// The recogniser's boxes and types over a copy of `frame`, in each detection's colour.
cv::Mat draw_detections(const cv::Mat& frame,
                        const std::vector<perception::ObjectHypothesis>& found) {
  cv::Mat shown = frame.clone();
  // Photos of several thousand pixels get thicker lines and larger letters.
  const double scale = std::max(1.0, frame.cols / 640.0);
  const int thick = static_cast<int>(std::lround(2 * scale));
  for (const auto& h : found) {
    const auto label = h.type + (frame.cols > 640 ? " " + h.colour : "");
    const cv::Point at = h.box.tl() + cv::Point(2, static_cast<int>(-4 * scale));
    cv::rectangle(shown, h.box, draw_colour(h.colour), thick);
    cv::putText(shown, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45 * scale, cv::Scalar(0, 0, 0),
                thick + 1);
    cv::putText(shown, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45 * scale, draw_colour(h.colour),
                std::max(1, thick / 2));
  }
  return shown;
}

// The same boxes and labels as an SVG drawing of the frame's size without any of its pixels:
// to show detections beside a photo that may not be copied, or to lay them over it.
std::string detections_svg(cv::Size size, const std::vector<perception::ObjectHypothesis>& found) {
  const auto hex = [](const cv::Scalar& bgr) {
    char out[8];
    std::snprintf(out, sizeof out, "#%02x%02x%02x", static_cast<int>(bgr[2]),
                  static_cast<int>(bgr[1]), static_cast<int>(bgr[0]));
    return std::string(out);
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size.width << "\" height=\""
      << size.height << "\" viewBox=\"0 0 " << size.width << " " << size.height << "\">\n"
      << "  <rect width=\"" << size.width << "\" height=\"" << size.height
      << "\" fill=\"#f4f4f4\" stroke=\"#999\"/>\n";
  for (const auto& h : found) {
    const std::string c = h.colour == "white" || draw_colour(h.colour) == cv::Scalar(255, 255, 255)
                              ? "#555555"
                              : hex(draw_colour(h.colour));
    svg << "  <rect x=\"" << h.box.x << "\" y=\"" << h.box.y << "\" width=\"" << h.box.width
        << "\" height=\"" << h.box.height << "\" fill=\"none\" stroke=\"" << c
        << "\" stroke-width=\"2\"/>\n"
        << "  <text x=\"" << h.box.x + 2 << "\" y=\"" << std::max(10, h.box.y - 3)
        << "\" font-family=\"sans-serif\" font-size=\"10\" fill=\"" << c << "\">"
        << assembly::xml_escape(h.type + " " + h.colour) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

int run_detect(const DetectArgs& a) {
  std::vector<perception::Expectation> expected;
  if (!a.expect.empty()) {
    auto e = perception::expectations_from_assembly(a.expect);
    if (!e) {
      std::cerr << "werkbank objects detect: --expect: " << e.error().message << "\n";
      return 2;
    }
    expected = *e;
  }
  auto model = perception::ObjectRecogniser::load(a.model, a.options);
  if (!model) {
    std::cerr << "werkbank objects detect: " << model.error().message << "\n";
    return 1;
  }
  auto opened = perception::FrameSource::open(a.input);
  if (!opened) {
    std::cerr << "werkbank objects detect: " << opened.error().message << "\n";
    return 1;
  }
  perception::FrameSource* source = &opened.value();
  std::ofstream file;
  if (a.out != "-") file.open(a.out);
  std::ostream& out = a.out == "-" ? std::cout : file;
  if (!a.draw.empty()) std::filesystem::create_directories(a.draw);
  if (!a.svg.empty()) std::filesystem::create_directories(a.svg);
  cv::Mat frame;
  double t = 0;
  std::string name;
  while (source->next(frame, t, name)) {
    const auto found = model->recognise(frame, expected);
    const auto tf = perception::table_frame(found, t, frame.size(), a.mm_per_pixel);
    out << reasoning::to_json_line(tf) << "\n";
    if (!a.draw.empty())
      cv::imwrite((std::filesystem::path(a.draw) / (name + ".png")).string(),
                  draw_detections(frame, found));
    if (!a.svg.empty())
      std::ofstream(std::filesystem::path(a.svg) / (name + ".svg"))
          << detections_svg(frame.size(), found);
  }
  for (const auto& p : source->take_problems()) std::cerr << p << "\n";
  return 0;
}

struct EvalArgs {
  std::string images, labels, model;
  int cross_validate = 0;
  // With --cross-validate: each feature set off, on, or chosen per fold (nested).
  std::string texture = "off", appearance = "off";
  std::string part_objects = "on";
  perception::ObjectRecogniserOptions options;
  bool json = false, quiet = false;
  std::string draw;
  int placements = 0;
  bool details = false;
  std::string level = "hard";
  std::uint64_t seed = 5;
};

// `--placements N`: placed assemblies with and without the expectations of §7.3.
int run_placements(const EvalArgs& a) {
  eval::PlacedAssemblyOptions o;
  o.placements = a.placements;
  o.seed = a.seed;
  o.details = a.details;
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level) {
    std::cerr << "werkbank objects eval: --level must be easy, medium or hard, got " << a.level
              << "\n";
    return 2;
  }
  o.difficulty = *level;
  auto model =
      perception::ObjectRecogniser::load(a.model.empty() ? default_model() : a.model, a.options);
  if (!model) {
    std::cerr << "werkbank objects eval: " << model.error().message << "\n";
    return 1;
  }
  const auto run =
      eval::evaluate_placed_assemblies(*model, o, [&](const std::string& w, int d, int n) {
        if (!a.quiet) progress_line(w, d, n);
      });
  if (a.json) {
    const auto j = [&](const eval::PlacedAssemblyScores& s) {
      return nlohmann::json{{"parts", s.parts.objects()},
                            {"found", s.parts.matched()},
                            {"recall", s.parts.recall()},
                            {"accuracy", s.parts.accuracy()},
                            {"assemblies_right", s.assemblies_right},
                            {"graphs_right", s.graphs_right},
                            {"fused_right", s.fused_right},
                            {"fused_or_process_right", s.fused_or_process_right},
                            {"graphs_right_when_parts_right", s.graphs_right_when_parts_right},
                            {"fusion_failures", s.fusion_failures}};
    };
    std::cout << nlohmann::json{{"placements", run.placements},
                                {"scenes", run.scenes},
                                {"without", j(run.without)},
                                {"with", j(run.with)},
                                {"wrong", j(run.misled)},
                                {"turned_right", run.turned_right},
                                {"turned_wrong", run.turned_wrong},
                                {"details", run.details},
                                {"judgement", judgement_json(a.options)}}
                     .dump()
              << "\n";
  } else {
    std::cout << "level " << a.level << ", seed " << a.seed << ", model "
              << (a.model.empty() ? default_model() : a.model) << ", " << judgement_text(a.options)
              << "\n"
              << eval::format_placed_assemblies(run);
    if (!run.details.empty()) std::cout << "\n";
    for (const auto& d : run.details) std::cout << d << "\n";
  }
  return run.placements > 0 ? 0 : 1;
}

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

int run_eval(const EvalArgs& given) {
  EvalArgs a = given;
  a.options.part_objects = a.part_objects == "on";
  if (a.placements > 0) return run_placements(a);
  if (a.images.empty()) {
    std::cerr << "werkbank objects eval: --images is required (or --placements N)\n";
    return 2;
  }
  auto set = labelled(a.images, a.labels);
  if (!set) {
    std::cerr << "werkbank objects eval: " << set.error().message << "\n";
    return 1;
  }
  const auto progress = [&](const std::string& what, int d, int n) {
    if (!a.quiet) progress_line(what, d, n);
  };
  eval::DetectionSink sink;
  if (!a.draw.empty()) {
    std::filesystem::create_directories(a.draw);
    sink = [&a](const perception::LabelledImage& li, const cv::Mat& bgr,
                const std::vector<perception::ObjectHypothesis>& found) {
      cv::imwrite((std::filesystem::path(a.draw) / (li.image.stem().string() + ".jpg")).string(),
                  draw_detections(bgr, found));
    };
  }
  eval::ObjectEvaluationRun run;
  std::string how;
  std::vector<std::string> feature_sets;  // the candidates' names, with --cross-validate
  if (a.cross_validate > 0) {
    // The candidates: every combination of the feature sets asked for ("choose" tries both).
    std::vector<perception::ObjectRecogniserOptions> candidates;
    std::vector<std::string> names;
    for (const bool texture : {false, true})
      for (const bool appearance : {false, true}) {
        if ((a.texture == "on" && !texture) || (a.texture == "off" && texture) ||
            (a.appearance == "on" && !appearance) || (a.appearance == "off" && appearance))
          continue;
        candidates.push_back(a.options);
        candidates.back().texture_features = texture;
        candidates.back().appearance_features = appearance;
        names.push_back(texture && appearance ? "texture+appearance"
                        : texture             ? "texture"
                        : appearance          ? "appearance"
                                              : "shape");
      }
    auto r = eval::cross_validate_objects(*set, a.cross_validate, candidates, progress, sink);
    if (!r) {
      std::cerr << "werkbank objects eval: " << r.error().message << "\n";
      return 1;
    }
    run = *r;
    how = std::to_string(a.cross_validate) +
          "-fold cross-validation inside the folder (images grouped by capture minute), features " +
          names.front();
    if (candidates.size() > 1) {
      how = std::to_string(a.cross_validate) +
            "-fold cross-validation inside the folder (images grouped by capture minute); the "
            "features chosen per fold by a nested " +
            std::to_string(eval::kInnerFolds) + "-fold split of its training folds:";
      for (std::size_t k = 0; k < run.chosen.size(); ++k) {
        how += "\n  fold " + std::to_string(k + 1) + ": " +
               names[static_cast<std::size_t>(run.chosen[k])] + " (inner accuracy";
        for (std::size_t c = 0; c < names.size(); ++c)
          how += (c ? ", " : " ") + names[c] + " " + fixed3(run.inner_accuracy[k][c]);
        how += ")";
      }
    }
    for (const auto& n : names) feature_sets.push_back(n);
  } else {
    auto model =
        perception::ObjectRecogniser::load(a.model.empty() ? default_model() : a.model, a.options);
    if (!model) {
      std::cerr << "werkbank objects eval: " << model.error().message << "\n";
      return 1;
    }
    run = eval::evaluate_objects(*model, *set, progress, sink);
    how =
        "model " + (a.model.empty() ? default_model() : a.model) + ", " + judgement_text(a.options);
  }
  if (a.json) {
    const auto j = [](const eval::ObjectScores& s, double ms) {
      return nlohmann::json{{"objects", s.objects()},
                            {"detections", s.detections()},
                            {"matched", s.matched()},
                            {"precision", s.precision()},
                            {"recall", s.recall()},
                            {"accuracy", s.accuracy()},
                            {"type_accuracy", s.type_accuracy()},
                            {"colour_accuracy", s.colour_accuracy()},
                            {"ms_per_image", ms}};
    };
    nlohmann::json out{{"images", run.images},
                       {"recogniser", j(run.recogniser, run.recogniser_ms)},
                       {"baseline", j(run.baseline, run.baseline_ms)},
                       {"judgement", judgement_json(a.options)}};
    if (!run.chosen.empty()) {
      out["features_per_fold"] = nlohmann::json::array();
      for (std::size_t k = 0; k < run.chosen.size(); ++k) {
        nlohmann::json inner;
        for (std::size_t c = 0; c < feature_sets.size(); ++c)
          inner[feature_sets[c]] = run.inner_accuracy[k][c];
        out["features_per_fold"].push_back(
            {{"chosen", feature_sets[static_cast<std::size_t>(run.chosen[k])]},
             {"inner_accuracy", inner}});
      }
    }
    std::cout << out.dump() << "\n";
    return 0;
  }
  char ms[128];
  std::cout << run.images << " images, " << how << "\n\n";
  std::cout << eval::format_object_scores(run.baseline,
                                          "baseline: colour classes + connected components");
  std::snprintf(ms, sizeof ms, "%.1f ms per image\n\n", run.baseline_ms);
  std::cout << ms;
  std::cout << eval::format_object_scores(
      run.recogniser, "recogniser: mean shift, hierarchy, region classifier, geometry rules");
  std::snprintf(ms, sizeof ms, "ms per image: %.1f\n", run.recogniser_ms);
  std::cout << ms;
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* group = root.add_subcommand("objects", "Object recognition on table images (p. 36-38)");
  group->require_subcommand(1);

  auto* train =
      group->add_subcommand("train", "Train a model from labelled images (VOC XML or YOLO txt)");
  auto t = std::make_shared<TrainArgs>();
  train->add_option("--images", t->images, "Folder of images")->required();
  train->add_option("--labels", t->labels,
                    "Folder of label files of the same base names (default: --images)");
  train->add_option("--out", t->out,
                    "Model file to write (default data/objects/baufix/model.yml.gz)");
  train->add_flag("--texture", t->texture,
                  "Also the texture features (stud size over part size; off for baufix)");
  train->add_flag("--appearance", t->appearance,
                  "Also the appearance features (oriented gradients of the part's turned and "
                  "scaled grey patch; off for baufix)");
  train->add_flag("--part-detector", t->part_detector,
                  "Also the detector of object parts around focus points (p. 37): a forest on "
                  "the patches around the maxima of each colour's distance transform");
  train->add_flag("--contours", t->contours,
                  "Also the contour features (p. 37): Sobel edges as straight segments and "
                  "elliptical arcs, grouped into closed contours, in a forest of their own");
  train->add_flag("--quiet", t->quiet, "No progress on stderr");
  on_run(train, invocation, [t] { return run_train(*t); });

  auto* detect =
      group->add_subcommand("detect", "Recognise objects: writes the table stream (JSON Lines)");
  auto d = std::make_shared<DetectArgs>();
  detect->add_option("input", d->input, "An image, a folder of images, or a video")->required();
  detect->add_option("--model", d->model, "Model file (default data/objects/baufix/model.yml.gz)");
  detect->add_option("--out", d->out, "Table stream file (default - = stdout)");
  detect->add_option("--draw", d->draw, "Folder for each image with its boxes and labels drawn");
  detect->add_option("--svg", d->svg,
                     "Folder for each image's boxes and labels as an SVG drawing of its size, "
                     "without its pixels");
  detect->add_option("--expect", d->expect,
                     "An assembly just placed (notation): its parts enter the voting (§7.3)");
  detect->add_option("--mm-per-pixel", d->mm_per_pixel,
                     "Table camera scale for table coordinates (default 0.8, the simulator's)");
  add_judgement_options(detect, d->options);
  on_run(detect, invocation, [d] { return run_detect(*d); });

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

const CommandRegistration registration{77, &setup};

}  // namespace
}  // namespace werkbank::app
