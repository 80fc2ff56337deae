#pragma once
// Measuring table-image object recognition against labelled boxes (docs/results.md, "Object
// recognition on table images"): detections are matched to the labelled objects one to one at IoU
// >= 0.5 (largest IoU first, whatever the class); a match to a <difficult> object counts neither
// way. precision = matched / detections, recall = matched / objects, accuracy = type and colour
// right among the matched; per class of the truth, and a type confusion matrix.
//
//   ObjectScores s;
//   s.add(truth_objects, recogniser.recognise(image));
//   std::cout << format_object_scores(s, "recogniser");   // ends in precision:/recall:/accuracy:

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/objects/object_labels.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"

namespace werkbank::eval {

struct ObjectClassScore {
  int objects = 0;                                       // labelled (not difficult)
  int found = 0;                                         // matched at IoU >= 0.5
  int type_right = 0, colour_right = 0, both_right = 0;  // among found
  int detections = 0;                                    // detections labelled with this class
  int detections_right = 0;  // of those, matched to an object of this class
};

class ObjectScores {
 public:
  // One image: its labelled objects and what a recogniser reported.
  void add(const std::vector<perception::LabelledObject>& truth,
           const std::vector<perception::ObjectHypothesis>& detections);
  // Adds another run's counts (the folds of a cross-validation).
  void merge(const ObjectScores& other);

  int objects() const { return objects_; }
  int detections() const { return detections_; }
  int matched() const { return matched_; }
  double precision() const;
  double recall() const;
  double accuracy() const;  // type and colour right among the matched
  double type_accuracy() const;
  double colour_accuracy() const;
  const std::map<std::string, ObjectClassScore>& classes() const { return classes_; }
  // truth type -> detected type -> count, among the matched.
  const std::map<std::string, std::map<std::string, int>>& confusion() const { return confusion_; }

 private:
  int objects_ = 0, detections_ = 0, matched_ = 0, type_right_ = 0, colour_right_ = 0,
      both_right_ = 0;
  std::map<std::string, ObjectClassScore> classes_;  // "TYPE COLOUR"
  std::map<std::string, std::map<std::string, int>> confusion_;
};

// The per-class table, the confusion matrix (when `confusion`), then the summary lines
// `precision: 0.xxx`, `recall: 0.xxx`, `accuracy: 0.xxx`, `type accuracy: …`, `colour accuracy: …`.
std::string format_object_scores(const ObjectScores& scores, const std::string& title,
                                 bool confusion = true);

// Cross-validation inside one labelled folder: images are grouped by capture minute (the
// file name up to its 13th character, "20201123_0953", or the whole stem when shorter), so
// near-identical shots of one burst never sit on both sides; group g goes to fold g mod k.
std::vector<int> fold_of_images(const std::vector<perception::LabelledImage>& images, int folds);

struct ObjectEvaluationRun {
  ObjectScores recogniser, baseline;
  double recogniser_ms = 0, baseline_ms = 0;  // mean time per image
  int images = 0;
  // A cross-validation with several candidate options: per outer fold, the candidate chosen
  // and every candidate's accuracy on the nested split of that fold's training images.
  std::vector<int> chosen;
  std::vector<std::vector<double>> inner_accuracy;
};
using EvaluationProgress = std::function<void(const std::string& what, int done, int total)>;
// Told every evaluated image with what the recogniser found in it (`werkbank objects eval
// --draw`: in a cross-validation, by the model of the folds that did not hold the image).
using DetectionSink = std::function<void(const perception::LabelledImage& image, const cv::Mat& bgr,
                                         const std::vector<perception::ObjectHypothesis>& found)>;

// Runs the recogniser and the baseline over the images (the same run).
ObjectEvaluationRun evaluate_objects(const perception::ObjectRecogniser& recogniser,
                                     const std::vector<perception::LabelledImage>& images,
                                     const EvaluationProgress& progress = {},
                                     const DetectionSink& sink = {});
// k-fold cross-validation (fold_of_images): train on k-1 folds, evaluate on the k-th. With
// more than one candidate, each outer fold chooses its candidate by a nested kInnerFolds-fold
// cross-validation of its own training images only (fold_of_images on them; the most
// accurate candidate, ties to the earlier one), then trains on all its training images with
// it: the fold it is scored on takes no part in the choice.
constexpr int kInnerFolds = 3;
Result<ObjectEvaluationRun> cross_validate_objects(
    const std::vector<perception::LabelledImage>& images, int folds,
    const std::vector<perception::ObjectRecogniserOptions>& candidates,
    const EvaluationProgress& progress = {}, const DetectionSink& sink = {});

}  // namespace werkbank::eval
