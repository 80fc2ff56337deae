#pragma once
// Object recognition on table images (thesis p. 36-38, §7.3): from a BGR image to the
// per-frame list of parts the part memory reads (the `table` stream, docs/streams.md).
//
// 1. Colour-based region segmentation (p. 36): the image, scaled to `processing_width`, is
//    smoothed by mean shift (Comaniciu & Meer; cv::pyrMeanShiftFiltering), each pixel is given
//    the colour class with the highest posterior of the trained colour model (one histogram
//    per catalogue colour and one of the table), and regions of one colour class are the
//    connected pixels of that class.
// 2. The segmentation hierarchy (p. 38, Fig. 2.8): independent areas (connected non-table
//    pixels) contain elementary areas (the colour regions); same-coloured areas of one
//    independent area compete as one object or as several.
// 3. Voting (p. 38): each area's evidences — the region classifier (shape features into an
//    OpenCV random forest trained from labelled examples; optionally a second forest on the
//    area's appearance, averaged with it), the expectations of §7.3 — are
//    summed per type; the most votes wins, a tie goes to the earlier evidence.
//    With a part detector (options.part_detector): the patches around focus points (maxima of
//    each colour mask's distance transform) are classified by a third forest; their
//    hypotheses for object parts vote in the area containing the point, and where no area's
//    hypothesis survived they may become objects of their own (p. 37, Fig. 2.7(d)).
// 4. Geometry rules (p. 38) prune impossible results: a bolt contains no other element; one
//    hole of a bar holds at most one bolt (object_rules.hpp).
// 5. With `judgement` on, competing interpretations of close hypotheses are judged with the
//    votes and the catalogue's assemblage knowledge (p. 38, object_judgement.hpp).
//
// The recogniser knows no baufix: colours and types are whatever the training labels name
// (the LEGO photos' "2x4 red" as well as "round-bolt red"). A model is one file.
//
//   auto set = read_labelled_images("train/", "train/").value();
//   auto recogniser = ObjectRecogniser::train(set, {}).value();
//   recogniser.save("data/objects/baufix/model.yml.gz");
//   for (const auto& h : recogniser.recognise(image)) h.type;   // "round-bolt"
//
// The baseline of the evaluation (`recognise_baseline`): the same colour classes on the raw
// pixels, connected components, one object per component, the type the training saw most
// often with that colour at the nearest mean area — no mean shift, no classifier, no
// hierarchy, no rules.

#include <filesystem>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/objects/object_labels.hpp"
#include "werkbank/perception/objects/object_rules.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::perception {

struct ObjectRecogniserOptions {
  // Images wider than this are scaled down before segmentation (pixels).
  int processing_width = 320;
  // Mean shift: spatial and colour window radii, pyramid levels (cv::pyrMeanShiftFiltering).
  double mean_shift_spatial = 5, mean_shift_colour = 12;
  int mean_shift_levels = 1;
  // A pixel belongs to a colour class when that class's posterior is at least this.
  double colour_posterior = 0.5;
  // Regions smaller than this (pixels at processing resolution) are ignored.
  int min_area = 25;
  // Hypotheses whose winning vote share is below this are not reported; in [0, 1], default 0.3
  // (how it was chosen: docs/results.md, "Object recognition on table images").
  double min_confidence = 0.3;
  // The weight of one expectation of §7.3 as an evidence (a classifier gives at most 1).
  double expectation_weight = 1.0;
  // The texture features (texture_scales in object_recogniser.cpp: the size of the studs of a
  // toy brick as a share of the brick's). Off: those features are 0. A model file keeps the
  // value it was trained with (load overrides this).
  bool texture_features = false;
  // The appearance features (a histogram of oriented gradients of the part's grey patch, turned
  // to its minimum rectangle and scaled to a fixed size: what the part looks like, whatever its
  // orientation and distance) into a second forest of their own, whose votes are averaged with
  // the shape forest's. Off: not computed, one forest. A model file keeps the value it was
  // trained with (load overrides this).
  bool appearance_features = false;
  // The contour features (p. 37, contour_elements.hpp: Sobel edges approximated by straight
  // segments and elliptical arcs, grouped into closed contours by the proximity of their ends;
  // 12 values per area: the outline's edge support, segment directions, closed elliptical
  // contours inside) into a forest of their own, whose votes are averaged with the others'.
  // Off: not computed. A model file keeps the value it was trained with (load overrides this).
  bool contour_features = false;
  // The holistic detector of object parts around focus points (p. 37, focus_points.hpp):
  // train a third forest on fixed-size patches of the colour classes around the maxima of each
  // colour mask's distance transform. A model file keeps whether it has one (load overrides
  // this); without, the two options below do nothing.
  bool part_detector = false;
  // The weight of the part detector's class probabilities (averaged over the focus points an
  // area contains) as evidences in that area's voting; >= 0, 0: no votes; default 1.
  double part_weight = 1.0;
  // A focus point in no area whose hypothesis survived becomes an object of its own when its
  // best part type has at least part_min_confidence (in [0, 1], default 0.8) and wins its own
  // vote; part_objects false: never. The choice of both defaults: docs/results.md.
  bool part_objects = true;
  double part_min_confidence = 0.8;
  // Focus points need an inscribed circle of at least this radius (processing pixels).
  double focus_min_radius = 2.0;
  // Random forest: trees and depth.
  int forest_trees = 60, forest_depth = 12;
  // The judgement of competing interpretations after the geometry rules (p. 38,
  // object_judgement.hpp): groups of close hypotheses take the interpretation whose log vote
  // shares plus judgement_weight times the assemblage measure (how many elements fit an
  // assembly of the others; with judgement_hidden_bolts a misc and a nut part fit without a
  // visible bolt) are best. judgement_weight >= 0, default 0.5; the judgement and the hidden
  // bolts are on by default (how they were chosen: docs/results.md, "The judgement's
  // settings").
  bool judgement = true;
  double judgement_weight = 0.5;
  bool judgement_hidden_bolts = true;
  Status validate() const;
};

// §7.3: a part the hand states say an assembly just placed holds.
struct Expectation {
  std::string type, colour;
};
// The parts of an assembly in the assembly notation (one per part, in notation order).
Result<std::vector<Expectation>> expectations_from_assembly(std::string_view notation);

class ObjectRecogniser {
 public:
  using Progress = std::function<void(int done, int total)>;
  // Trains the colour model and the region classifier from labelled images.
  static Result<ObjectRecogniser> train(const std::vector<LabelledImage>& images,
                                        const ObjectRecogniserOptions& options,
                                        const Progress& progress = {});
  static Result<ObjectRecogniser> load(const std::filesystem::path& path,
                                       const ObjectRecogniserOptions& options = {});
  Status save(const std::filesystem::path& path) const;

  ObjectRecogniser(ObjectRecogniser&&) noexcept;
  ObjectRecogniser& operator=(ObjectRecogniser&&) noexcept;
  ~ObjectRecogniser();

  // The objects in `bgr` (box and centre in its pixels). `expectations` (§7.3) enter the
  // voting when given: pass them when several new objects appeared at once.
  std::vector<ObjectHypothesis> recognise(const cv::Mat& bgr,
                                          const std::vector<Expectation>& expectations = {}) const;
  // Only inside `area` (task-based recognition, §6.7): the same, on the crop.
  std::vector<ObjectHypothesis> recognise_in(const cv::Mat& bgr, cv::Rect area) const;
  // The colour-threshold + connected-components baseline (above).
  std::vector<ObjectHypothesis> recognise_baseline(const cv::Mat& bgr) const;
  // The colour class of every pixel (index into colours(), -1 table) at processing
  // resolution, after mean shift: the segmentation of step 1.
  cv::Mat colour_classes(const cv::Mat& bgr, bool mean_shift = true) const;

  const std::vector<std::string>& colours() const;
  const std::vector<std::string>& types() const;
  // Whether the model has the detector of object parts around focus points (p. 37).
  bool has_part_detector() const;

 private:
  struct Impl;
  explicit ObjectRecogniser(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The `table` stream's frame of what was recognised in an image of `image_size`: positions in
// table coordinates of a top-down camera at `mm_per_pixel` whose image's bottom edge is the
// person's side (origin its middle, x right, y away from the person; sim/table_camera.hpp).
reasoning::TableFrame table_frame(const std::vector<ObjectHypothesis>& hypotheses, double t,
                                  cv::Size image_size, double mm_per_pixel);

}  // namespace werkbank::perception
