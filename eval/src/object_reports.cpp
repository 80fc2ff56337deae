// The text and JSON of `werkbank objects eval` (object_reports.hpp).
#include "werkbank/eval/object_reports.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "werkbank/eval/detection_pictures.hpp"

namespace werkbank::eval {
namespace {

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

nlohmann::json judgement_json(const perception::ObjectRecogniserOptions& options) {
  return {{"on", options.judgement},
          {"weight", options.judgement_weight},
          {"hidden_bolts", options.judgement_hidden_bolts}};
}

nlohmann::json scores_json(const ObjectScores& s, double ms) {
  return nlohmann::json{{"objects", s.objects()},
                        {"detections", s.detections()},
                        {"matched", s.matched()},
                        {"precision", s.precision()},
                        {"recall", s.recall()},
                        {"accuracy", s.accuracy()},
                        {"type_accuracy", s.type_accuracy()},
                        {"colour_accuracy", s.colour_accuracy()},
                        {"ms_per_image", ms}};
}

nlohmann::json placed_json(const PlacedAssemblyScores& s) {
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
}

}  // namespace

Result<std::vector<perception::LabelledImage>> read_labelled_folder(const std::string& images,
                                                                    const std::string& labels) {
  auto set = perception::read_labelled_images(images, labels.empty() ? images : labels);
  if (set && set->empty())
    return Error{"no image in " + images + " has a label file (.xml or .txt) in " +
                 (labels.empty() ? images : labels)};
  return set;
}

Result<std::string> object_evaluation_report(const ObjectEvaluationRequest& r) {
  auto set = read_labelled_folder(r.images, r.labels);
  if (!set) return set.error();
  DetectionSink sink;
  if (!r.draw.empty()) {
    std::filesystem::create_directories(r.draw);
    sink = [&r](const perception::LabelledImage& li, const cv::Mat& bgr, const auto& found) {
      cv::imwrite((std::filesystem::path(r.draw) / (li.image.stem().string() + ".jpg")).string(),
                  draw_detections(bgr, found));
    };
  }
  ObjectEvaluationRun run;
  std::string how;
  FeatureCandidates candidates;  // with cross_validate
  if (r.cross_validate > 0) {
    candidates = feature_candidates(r.options, r.texture, r.appearance);
    auto cv = cross_validate_objects(*set, r.cross_validate, candidates.options, r.progress, sink);
    if (!cv) return cv.error();
    run = *cv;
    how = cross_validation_text(r.cross_validate, candidates, run);
  } else {
    auto model = perception::ObjectRecogniser::load(r.model, r.options);
    if (!model) return model.error();
    run = evaluate_objects(*model, *set, r.progress, sink);
    how = "model " + r.model + ", " + judgement_text(r.options);
  }
  return r.json ? object_evaluation_json(run, candidates.names, r.options) + "\n"
                : format_object_evaluation(run, how);
}

std::string judgement_text(const perception::ObjectRecogniserOptions& options) {
  if (!options.judgement) return "judgement off";
  std::ostringstream s;
  s << "judgement on, weight " << options.judgement_weight
    << (options.judgement_hidden_bolts ? ", hidden bolts" : "");
  return s.str();
}

FeatureCandidates feature_candidates(const perception::ObjectRecogniserOptions& base,
                                     const std::string& texture, const std::string& appearance) {
  FeatureCandidates out;
  for (const bool t : {false, true})
    for (const bool a : {false, true}) {
      if ((texture == "on" && !t) || (texture == "off" && t) || (appearance == "on" && !a) ||
          (appearance == "off" && a))
        continue;
      out.options.push_back(base);
      out.options.back().texture_features = t;
      out.options.back().appearance_features = a;
      out.names.push_back(t && a ? "texture+appearance"
                          : t    ? "texture"
                          : a    ? "appearance"
                                 : "shape");
    }
  return out;
}

std::string cross_validation_text(int folds, const FeatureCandidates& candidates,
                                  const ObjectEvaluationRun& run) {
  const auto& names = candidates.names;
  const std::string grouped =
      std::to_string(folds) +
      "-fold cross-validation inside the folder (images grouped by capture minute)";
  if (names.size() <= 1) return grouped + ", features " + names.front();
  std::string how = grouped + "; the features chosen per fold by a nested " +
                    std::to_string(kInnerFolds) + "-fold split of its training folds:";
  for (std::size_t k = 0; k < run.chosen.size(); ++k) {
    how += "\n  fold " + std::to_string(k + 1) + ": " +
           names[static_cast<std::size_t>(run.chosen[k])] + " (inner accuracy";
    for (std::size_t c = 0; c < names.size(); ++c)
      how += (c ? ", " : " ") + names[c] + " " + fixed3(run.inner_accuracy[k][c]);
    how += ")";
  }
  return how;
}

std::string format_object_evaluation(const ObjectEvaluationRun& run, const std::string& how) {
  std::ostringstream out;
  char ms[128];
  out << run.images << " images, " << how << "\n\n";
  out << format_object_scores(run.baseline, "baseline: colour classes + connected components");
  std::snprintf(ms, sizeof ms, "%.1f ms per image\n\n", run.baseline_ms);
  out << ms;
  out << format_object_scores(
      run.recogniser, "recogniser: mean shift, hierarchy, region classifier, geometry rules");
  std::snprintf(ms, sizeof ms, "ms per image: %.1f\n", run.recogniser_ms);
  out << ms;
  return out.str();
}

std::string object_evaluation_json(const ObjectEvaluationRun& run,
                                   const std::vector<std::string>& feature_sets,
                                   const perception::ObjectRecogniserOptions& options) {
  nlohmann::json out{{"images", run.images},
                     {"recogniser", scores_json(run.recogniser, run.recogniser_ms)},
                     {"baseline", scores_json(run.baseline, run.baseline_ms)},
                     {"judgement", judgement_json(options)}};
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
  return out.dump();
}

std::string format_placed_assembly_report(const PlacedAssemblyRun& run, const std::string& level,
                                          std::uint64_t seed, const std::string& model,
                                          const perception::ObjectRecogniserOptions& options) {
  std::ostringstream out;
  out << "level " << level << ", seed " << seed << ", model " << model << ", "
      << judgement_text(options) << "\n"
      << format_placed_assemblies(run);
  if (!run.details.empty()) out << "\n";
  for (const auto& d : run.details) out << d << "\n";
  return out.str();
}

std::string placed_assemblies_json(const PlacedAssemblyRun& run,
                                   const perception::ObjectRecogniserOptions& options) {
  return nlohmann::json{{"placements", run.placements},        {"scenes", run.scenes},
                        {"without", placed_json(run.without)}, {"with", placed_json(run.with)},
                        {"wrong", placed_json(run.misled)},    {"turned_right", run.turned_right},
                        {"turned_wrong", run.turned_wrong},    {"details", run.details},
                        {"judgement", judgement_json(options)}}
      .dump();
}

}  // namespace werkbank::eval
