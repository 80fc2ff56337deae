// `werkbank eval session`: generated two-camera sessions end to end through every stage
// (eval/session_evaluation.hpp): actions, the final assembly, hand contents, the dialog's
// hand answers and the time per stage. Flags, the training of the activity models when none
// are given, and progress on stderr.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/session_evaluation.hpp"

namespace werkbank::app {
namespace {

struct SessionEvalArgs {
  eval::SessionEvaluationOptions options;
  std::string level = "medium", models, action_models, table_recognition = "whole";
  bool json = false, every_table_frame = false;
};

// Trains the construction models on generated persons 1-5 (as `werkbank gestures train
// --generated`) into a temporary file.
Result<std::filesystem::path> trained_models() {
  auto domain = perception::load_domain("construction");
  if (!domain) return domain.error();
  auto spec = perception::GestureModelSet::load_file(domain->models_file);
  if (!spec) return spec.error();
  auto models = eval::train_construction_models(*spec, *domain, {});
  if (!models) return models.error();
  const auto path = std::filesystem::temp_directory_path() /
                    ("werkbank-eval-session-models-" + std::to_string(::getpid()) + ".json");
  std::ofstream out(path);
  out << models->to_json() << "\n";
  if (!out) return Error{"cannot write " + path.string()};
  return path;
}

int run_session_eval(SessionEvalArgs& a) {
  const auto level = sim::table_difficulty_from_string(a.level);
  if (!level) {
    std::cerr << "werkbank eval session: --level must be easy, medium or hard, got '" << a.level
              << "'\n";
    return 2;
  }
  a.options.level = *level;
  std::vector<pipeline::TableRecognition> modes;
  std::stringstream words(a.table_recognition == "both" ? "whole,task-based,interval"
                                                        : a.table_recognition);
  for (std::string word; std::getline(words, word, ',');) {
    const auto mode = pipeline::table_recognition_from_string(word);
    if (!mode) {
      std::cerr << "werkbank eval session: --table-recognition must be whole, task-based, "
                   "interval, a comma-separated list of them or both, got '"
                << word << "'\n";
      return 2;
    }
    modes.push_back(*mode);
  }
  if (auto s = a.options.table_camera.validate(); !s) {
    std::cerr << "werkbank eval session: " << s.error().message << "\n";
    return 2;
  }
  std::filesystem::path temporary;
  if (a.models.empty()) {
    std::cerr << "training the activity models on generated persons 1-5 …\n";
    auto trained = trained_models();
    if (!trained) {
      std::cerr << "werkbank eval session: " << trained.error().message << "\n";
      return 1;
    }
    temporary = *trained;
    a.options.gesture_models = temporary;
  } else {
    a.options.gesture_models = a.models;
  }
  a.options.action_models = a.action_models;
  a.options.reuse_identical_table_frames = !a.every_table_frame;
  const auto started = std::chrono::steady_clock::now();
  a.options.progress = [started](int done, int total) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cerr << "\rsession " << done << " of " << total << " (" << static_cast<int>(s) << " s, "
              << static_cast<int>(s / done) << " s per session)" << std::flush;
    if (done == total) std::cerr << "\n";
  };
  std::vector<eval::SessionEvaluationReport> reports;
  for (const auto mode : modes) {
    a.options.table_camera.recognition = mode;
    if (modes.size() > 1) std::cerr << "table recognition " << pipeline::to_string(mode) << ":\n";
    auto report = eval::evaluate_sessions(a.options);
    if (!report) {
      if (!temporary.empty()) std::filesystem::remove(temporary);
      std::cerr << "werkbank eval session: " << report.error().message << "\n";
      return 1;
    }
    reports.push_back(std::move(report).value());
  }
  if (!temporary.empty()) std::filesystem::remove(temporary);
  if (reports.size() == 1) {
    std::cout << (a.json ? eval::session_report_json(reports[0]) + "\n"
                         : eval::format_session_report(reports[0]));
  } else {
    std::cout << (a.json ? eval::table_recognition_comparison_json(reports) + "\n"
                         : eval::format_table_recognition_comparison(reports));
  }
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "session",
      "Generated two-camera sessions end to end: actions, final assembly, hand contents, "
      "dialog, time per stage");
  auto a = std::make_shared<SessionEvalArgs>();
  cmd->add_option("--sessions", a->options.sessions, "Generated sessions (default 50)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--level", a->level,
                  "Difficulty of both cameras: easy, medium or hard "
                  "(default medium)");
  cmd->add_option("--persons", a->options.persons,
                  "Generated persons, in turn (default 301-306: never used in training, 1-5, "
                  "or for a choice, 201-203)");
  cmd->add_option("--seed", a->options.seed, "Seed of the plans, movements and scenes (default 1)");
  cmd->add_option("--models", a->models,
                  "Trained activity models (default: trained on generated persons 1-5 first)");
  cmd->add_option("--action-models", a->action_models,
                  "Trained one-hand trajectory models (werkbank actions train --generated): run "
                  "the integrated recogniser with object context on the tracked hands in the "
                  "session's objects stream");
  cmd->add_flag("--connect-at-once,!--no-connect-at-once", a->options.connect_at_once,
                "A recognised Connect (Put/Screw) connects both hands' contents at once, not "
                "at the table camera's next disappearance (default on: chosen on validation "
                "persons 201-206)");
  cmd->add_flag("--recognise-every-table-frame", a->every_table_frame,
                "Recognise every table-camera image, also those equal to the one before (the "
                "results are the same; slower)");
  cmd->add_option("--table-recognition", a->table_recognition,
                  "The table stage: whole (every image whole), task-based (thesis §6.7: only "
                  "inside the integrated recogniser's unified context areas, so with "
                  "--action-models), interval (task-based's baseline: the whole image every "
                  "--whole-image-every images, nothing between), a comma-separated list, or "
                  "both (= whole,task-based,interval: the same sessions each way, compared; "
                  "default whole)");
  cmd->add_option("--whole-image-every", a->options.table_camera.whole_image_every,
                  "Task-based: the whole image every N table images (0 = only the first and "
                  "those without areas; default 10)");
  cmd->add_option("--area-margin", a->options.table_camera.area_margin,
                  "Task-based: table-image pixels around each area piece's box (default 40)");
  cmd->add_flag("--json", a->json,
                "One JSON object with the measures and every session (with --table-recognition "
                "both: {\"table_recognition\":[one report per recognition, in the order given]})");
  on_run(cmd, invocation, [a] { return run_session_eval(*a); });
}

const CommandRegistration registration{33, &setup};

}  // namespace
}  // namespace werkbank::app
