// `werkbank objects train|detect|eval`: object recognition on table images
// (perception/object_recogniser.hpp, eval/object_evaluation.hpp).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/perception/frame_source.hpp"
#include "werkbank/perception/object_recogniser.hpp"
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
  bool quiet = false;
};

int run_train(const TrainArgs& a) {
  auto set = labelled(a.images, a.labels);
  if (!set) {
    std::cerr << "werkbank objects train: " << set.error().message << "\n";
    return 1;
  }
  auto model = perception::ObjectRecogniser::train(*set, {}, [&](int d, int n) {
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
  std::string input, model = default_model(), out = "-", draw, expect;
  double mm_per_pixel = 0.8;
};

cv::Scalar draw_colour(const std::string& colour) {
  if (colour == "red") return {0, 0, 255};
  if (colour == "blue") return {255, 128, 0};
  if (colour == "green") return {0, 200, 0};
  if (colour == "yellow") return {0, 255, 255};
  return {255, 255, 255};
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
  auto model = perception::ObjectRecogniser::load(a.model);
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
  cv::Mat frame;
  double t = 0;
  std::string name;
  while (source->next(frame, t, name)) {
    const auto found = model->recognise(frame, expected);
    const auto tf = perception::table_frame(found, t, frame.size(), a.mm_per_pixel);
    out << reasoning::to_json_line(tf) << "\n";
    if (!a.draw.empty()) {
      cv::Mat shown = frame.clone();
      for (const auto& h : found) {
        cv::rectangle(shown, h.box, draw_colour(h.colour), 2);
        cv::putText(shown, h.type, h.box.tl() + cv::Point(2, -4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    cv::Scalar(0, 0, 0), 3);
        cv::putText(shown, h.type, h.box.tl() + cv::Point(2, -4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                    draw_colour(h.colour), 1);
      }
      cv::imwrite((std::filesystem::path(a.draw) / (name + ".png")).string(), shown);
    }
  }
  for (const auto& p : source->take_problems()) std::cerr << p << "\n";
  return 0;
}

struct EvalArgs {
  std::string images, labels, model;
  int cross_validate = 0;
  perception::ObjectRecogniserOptions options;
  bool json = false, quiet = false;
};

int run_eval(const EvalArgs& a) {
  auto set = labelled(a.images, a.labels);
  if (!set) {
    std::cerr << "werkbank objects eval: " << set.error().message << "\n";
    return 1;
  }
  const auto progress = [&](const std::string& what, int d, int n) {
    if (!a.quiet) progress_line(what, d, n);
  };
  eval::ObjectEvaluationRun run;
  std::string how;
  if (a.cross_validate > 0) {
    auto r = eval::cross_validate_objects(*set, a.cross_validate, a.options, progress);
    if (!r) {
      std::cerr << "werkbank objects eval: " << r.error().message << "\n";
      return 1;
    }
    run = *r;
    how = std::to_string(a.cross_validate) +
          "-fold cross-validation inside the folder (images grouped by capture minute)";
  } else {
    auto model =
        perception::ObjectRecogniser::load(a.model.empty() ? default_model() : a.model, a.options);
    if (!model) {
      std::cerr << "werkbank objects eval: " << model.error().message << "\n";
      return 1;
    }
    run = eval::evaluate_objects(*model, *set, progress);
    how = "model " + (a.model.empty() ? default_model() : a.model);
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
    std::cout << nlohmann::json{{"images", run.images},
                                {"recogniser", j(run.recogniser, run.recogniser_ms)},
                                {"baseline", j(run.baseline, run.baseline_ms)}}
                     .dump()
              << "\n";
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
  train->add_flag("--quiet", t->quiet, "No progress on stderr");
  on_run(train, invocation, [t] { return run_train(*t); });

  auto* detect =
      group->add_subcommand("detect", "Recognise objects: writes the table stream (JSON Lines)");
  auto d = std::make_shared<DetectArgs>();
  detect->add_option("input", d->input, "An image, a folder of images, or a video")->required();
  detect->add_option("--model", d->model, "Model file (default data/objects/baufix/model.yml.gz)");
  detect->add_option("--out", d->out, "Table stream file (default - = stdout)");
  detect->add_option("--draw", d->draw, "Folder for each image with its boxes and labels drawn");
  detect->add_option("--expect", d->expect,
                     "An assembly just placed (notation): its parts enter the voting (§7.3)");
  detect->add_option("--mm-per-pixel", d->mm_per_pixel,
                     "Table camera scale for table coordinates (default 0.8, the simulator's)");
  on_run(detect, invocation, [d] { return run_detect(*d); });

  auto* ev = group->add_subcommand(
      "eval", "Precision, recall and accuracy against labels, with the baseline");
  auto e = std::make_shared<EvalArgs>();
  ev->add_option("--images", e->images, "Folder of images")->required();
  ev->add_option("--labels", e->labels, "Folder of label files (default: --images)");
  ev->add_option("--model", e->model, "Model file (default data/objects/baufix/model.yml.gz)");
  ev->add_option("--cross-validate", e->cross_validate,
                 "Train and test inside the folder with K folds instead of --model")
      ->check(CLI::Range(2, 20));
  ev->add_option("--min-confidence", e->options.min_confidence,
                 "Report a hypothesis only when its winning vote is at least this (default 0.3)")
      ->check(CLI::Range(0.0, 1.0));
  ev->add_flag("--json", e->json, "One JSON object instead of the tables");
  ev->add_flag("--quiet", e->quiet, "No progress on stderr");
  on_run(ev, invocation, [e] { return run_eval(*e); });
}

const CommandRegistration registration{77, &setup};

}  // namespace
}  // namespace werkbank::app
