// `werkbank eval session` end to end (session_reports.hpp).
#include "werkbank/eval/session_reports.hpp"

#include <unistd.h>

#include <fstream>

#include "werkbank/eval/activity_evaluation.hpp"

namespace werkbank::eval {
namespace {

// Trains the construction models on generated persons 1-5 into a temporary file.
Result<std::filesystem::path> trained_models() {
  auto domain = perception::load_domain("construction");
  if (!domain) return domain.error();
  auto spec = perception::GestureModelSet::load_file(domain->models_file);
  if (!spec) return spec.error();
  auto models = train_construction_models(*spec, *domain, {});
  if (!models) return models.error();
  const auto path = std::filesystem::temp_directory_path() /
                    ("werkbank-eval-session-models-" + std::to_string(::getpid()) + ".json");
  std::ofstream out(path);
  out << models->to_json() << "\n";
  if (!out) return Error{"cannot write " + path.string()};
  return path;
}

}  // namespace

Result<std::string> session_reports(SessionEvaluationOptions options,
                                    const std::vector<pipeline::TableRecognition>& recognitions,
                                    bool json,
                                    const std::function<void(const std::string&)>& note) {
  std::filesystem::path temporary;
  if (options.gesture_models.empty()) {
    note("training the activity models on generated persons 1-5 …");
    auto trained = trained_models();
    if (!trained) return trained.error();
    temporary = options.gesture_models = *trained;
  }
  std::vector<SessionEvaluationReport> reports;
  for (const auto recognition : recognitions) {
    options.table_camera.recognition = recognition;
    if (recognitions.size() > 1)
      note("table recognition " + std::string(pipeline::to_string(recognition)) + ":");
    auto report = evaluate_sessions(options);
    if (!report) {
      if (!temporary.empty()) std::filesystem::remove(temporary);
      return report.error();
    }
    reports.push_back(std::move(report).value());
  }
  if (!temporary.empty()) std::filesystem::remove(temporary);
  if (reports.size() == 1)
    return json ? session_report_json(reports[0]) + "\n" : format_session_report(reports[0]);
  return json ? table_recognition_comparison_json(reports) + "\n"
              : format_table_recognition_comparison(reports);
}

}  // namespace werkbank::eval
