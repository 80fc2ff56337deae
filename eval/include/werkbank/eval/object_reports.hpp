#pragma once
// What `werkbank objects eval` prints: the header line, the baseline's and the recogniser's
// tables of an ObjectEvaluationRun, and the same run as one JSON object; the placed-assembly
// run (placed_assemblies.hpp) likewise; and the feature-set candidates a cross-validation
// chooses among, with the text that says which fold chose what.
//
//   auto candidates = feature_candidates(options, "choose", "off");  // shape, texture
//   auto run = cross_validate_objects(images, 5, candidates.options);
//   std::cout << format_object_evaluation(*run, cross_validation_text(5, candidates, *run));

#include <string>
#include <vector>

#include "werkbank/eval/object_evaluation.hpp"
#include "werkbank/eval/placed_assemblies.hpp"

namespace werkbank::eval {

// The labelled images of the folder `images` with labels in `labels` ("" = the same folder);
// an error also when not one image has a label file.
Result<std::vector<perception::LabelledImage>> read_labelled_folder(const std::string& images,
                                                                    const std::string& labels);

// `werkbank objects eval --images DIR`: the labelled folder evaluated with the model file, or
// (`cross_validate` folds) cross-validated inside the folder over the feature candidates;
// the tables or the JSON object. `draw`: a folder for each image with its detections.
struct ObjectEvaluationRequest {
  std::string images, labels, model, draw;
  int cross_validate = 0;
  std::string texture = "off", appearance = "off";  // feature_candidates' switches
  perception::ObjectRecogniserOptions options;
  bool json = false;
  EvaluationProgress progress;
};
Result<std::string> object_evaluation_report(const ObjectEvaluationRequest& request);

// "judgement off" or "judgement on, weight 0.5, hidden bolts": which interpretation step ran.
std::string judgement_text(const perception::ObjectRecogniserOptions& options);

// The candidates of a cross-validation: every combination of the texture and appearance
// feature sets that `texture` and `appearance` ("off", "on" or "choose": both) allow, each
// `base` with those two switches set, and their names ("shape", "texture", "appearance",
// "texture+appearance").
struct FeatureCandidates {
  std::vector<perception::ObjectRecogniserOptions> options;
  std::vector<std::string> names;
};
FeatureCandidates feature_candidates(const perception::ObjectRecogniserOptions& base,
                                     const std::string& texture, const std::string& appearance);

// "5-fold cross-validation inside the folder (…), features shape", or with several candidates
// one line per fold with the candidate it chose and every candidate's inner accuracy.
std::string cross_validation_text(int folds, const FeatureCandidates& candidates,
                                  const ObjectEvaluationRun& run);

// "N images, HOW", the baseline's table and time, then the recogniser's.
std::string format_object_evaluation(const ObjectEvaluationRun& run, const std::string& how);
// One JSON object: images, recogniser and baseline scores, judgement, and with a nested
// cross-validation the feature set chosen per fold (`feature_sets`: the candidates' names).
std::string object_evaluation_json(const ObjectEvaluationRun& run,
                                   const std::vector<std::string>& feature_sets,
                                   const perception::ObjectRecogniserOptions& options);

// "level L, seed S, model M, judgement …", the table and the detail lines.
std::string format_placed_assembly_report(const PlacedAssemblyRun& run, const std::string& level,
                                          std::uint64_t seed, const std::string& model,
                                          const perception::ObjectRecogniserOptions& options);
std::string placed_assemblies_json(const PlacedAssemblyRun& run,
                                   const perception::ObjectRecogniserOptions& options);

}  // namespace werkbank::eval
