#pragma once
// Unified context areas for task-based object recognition (thesis Ch. 6.7, p. 117): from the
// current sample set of the action recognisers, the context areas of the samples are merged
// into one area per expected object type (object-specific) and one per classifier (all the
// types one classifier knows, classifier-specific), per frame, weighted by the samples'
// weights, so that an object recogniser looks only there.
//
// All samples of one hand share the hand's position and direction, so the area of a sample is
// fixed by its child model and the context segment of its model step: the unified area is the
// union of those few pieces, each weighted by the summed weights π of its samples (O(N) per
// frame), rather than one area per sample (naive_unified_mask, the benchmark's baseline).
// Pieces with a summed weight below `min_weight` are left out: a handful of freshly
// initialised samples must not open the whole image.
//
//   std::vector<const HandActionRecogniser*> hands{&recogniser.hand(Hand::right)};
//   const auto areas = unify_context_areas(hands, domain.classifiers, 0.01);
//   for (const auto& a : areas.objects) a.contains({96, 90});   // the cup's area?
//   const auto mask = rasterise(areas.objects[0], 192, 144);    // weight per pixel
//
// Contradictions (p. 117: "applying different classifiers may lead to contradictory object
// recognition results for a single image area"): resolve_detections keeps, of detections of
// different types within `same_place` px of each other, the one whose type's unified area
// weighs most at that point (the action context expects it most); at equal weights the one of
// the classifier listed first in the domain. The dropped one is returned with the reason.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {

class HandActionRecogniser;

// The context area of one (child model, context segment) of one hand at this frame, with
// absolute image angles (a relative area turned by the hand's direction).
struct AreaPiece {
  std::array<double, 2> centre{0, 0};
  double alpha = -180, beta = 180, radius = 0;  // degrees, absolute
  double weight = 0;                            // Σ π of the samples in it
  std::string type;                             // the expected type; "X": any object
  int child = -1, segment = -1;
  bool contains(std::array<double, 2> p) const;
  // The outline: the centre (unless it is a full circle) and points along the arc.
  std::vector<std::array<double, 2>> polygon(int points_per_90_degrees = 6) const;
};

struct UnifiedArea {
  std::string name;                // the object type ("cup", "X") or the classifier's name
  std::vector<std::string> types;  // the types it is searched for
  std::vector<AreaPiece> pieces;
  double weight = 0;  // Σ of the pieces' weights
  bool contains(std::array<double, 2> p) const;
  double weight_at(std::array<double, 2> p) const;  // Σ weights of the pieces containing p
};

struct UnifiedAreas {
  std::vector<UnifiedArea> objects;      // one per expected type, heaviest first
  std::vector<UnifiedArea> classifiers;  // one per classifier of the domain
  // Whether p lies in the area of `type` (or of "X", any object).
  bool contains(const std::string& type, std::array<double, 2> p) const;
};

// From the current samples of `hands`; pieces lighter than `min_weight` are left out.
UnifiedAreas unify_context_areas(std::span<const HandActionRecogniser* const> hands,
                                 const std::vector<AreaClassifier>& classifiers, double min_weight);

// Weight per pixel (row-major, width x height; pixel centres): Σ of the weights of the pieces
// containing it.
std::vector<float> rasterise(const UnifiedArea& area, int width, int height);
// The baseline: every sample's own area rasterised, weighted by its π, for the samples whose
// context expects `type` (or "X") — what unify_context_areas + rasterise avoid. Pieces with a
// summed weight below min_weight are left out as there (the same mask).
std::vector<float> naive_unified_mask(const HandActionRecogniser& hand, const std::string& type,
                                      int width, int height, double min_weight);
// The share of pixels inside any of `areas` (0..1).
double image_share(std::span<const UnifiedArea> areas, int width, int height);

// One line of the `areas` stream:
//   {"t":3.2,"stream":"areas","objects":[{"type":"cup","weight":0.41,"pieces":[{"x":96,"y":88,
//    "alpha":50,"beta":130,"radius":55,"weight":0.41}]}],"classifiers":[{"name":"desk",…}]}
std::string to_json_line(double t, const UnifiedAreas& areas);
// The areas as a picture over the frame (SVG, `scale` px per image px): the frame's objects
// (dots with their type), the hands (circles) and each area's pieces, filled with an opacity
// that grows with their weight, one colour per type.
std::string areas_svg(const UnifiedAreas& areas, std::span<const reasoning::SceneObject> objects,
                      std::span<const std::array<double, 2>> hands, int width, int height,
                      const std::string& title, double scale = 4.0);

// A recognised object of one classifier.
struct Detection {
  std::string classifier;
  std::string type;
  std::array<double, 2> position{0, 0};
  std::string dropped;  // why it was dropped ("" when kept)
};
// The rule above; returns every detection, the dropped ones with their reason.
std::vector<Detection> resolve_detections(std::vector<Detection> detections,
                                          const UnifiedAreas& areas,
                                          const std::vector<AreaClassifier>& classifiers,
                                          double same_place = 8.0);

}  // namespace werkbank::perception
