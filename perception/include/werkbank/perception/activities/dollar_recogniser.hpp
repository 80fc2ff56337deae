#pragma once
// The $1 unistroke recogniser (Wobbrock, Wilson & Li, UIST 2007), the baseline against which
// the Condensation recogniser is measured on real trajectories: resample to 64 points, rotate
// by the indicative angle, scale to a 250 square, translate to the origin, and take the
// template with the smallest path distance under a golden-section search over ±45°.

#include <array>
#include <string>
#include <vector>

namespace werkbank::perception {

using Point2 = std::array<double, 2>;

class DollarRecogniser {
 public:
  static constexpr int kPoints = 64;
  static constexpr double kSquare = 250.0;

  void add_template(const std::string& label, const std::vector<Point2>& stroke);
  // Best template label and its score 1 - d / (½ √(2·250²)); empty label without templates.
  std::pair<std::string, double> recognise(const std::vector<Point2>& stroke) const;
  size_t size() const { return templates_.size(); }

  static std::vector<Point2> resample(const std::vector<Point2>& stroke, int n);
  static std::vector<Point2> normalise(const std::vector<Point2>& stroke);
  static double path_length(const std::vector<Point2>& stroke);
  // Width and height of the stroke's bounding box, each at least 1e-9.
  static Point2 extent(const std::vector<Point2>& stroke);

 private:
  struct Template {
    std::string label;
    std::vector<Point2> points;
  };
  std::vector<Template> templates_;
};

// The plain 1-nearest-neighbour baseline: every stroke resampled to 64 points along its path,
// translated to its centroid and scaled uniformly so that the larger side of its bounding box
// is 1 (aspect ratio kept), *not* rotated; the label of the training stroke with the smallest
// mean point-to-point distance.
class NearestNeighbourRecogniser {
 public:
  static constexpr int kPoints = 64;

  void add_template(const std::string& label, const std::vector<Point2>& stroke);
  // Best template label and its mean point distance; empty label without templates.
  std::pair<std::string, double> recognise(const std::vector<Point2>& stroke) const;
  size_t size() const { return labels_.size(); }

  static std::vector<Point2> normalise(const std::vector<Point2>& stroke);

 private:
  std::vector<std::string> labels_;
  std::vector<std::vector<Point2>> points_;
};

}  // namespace werkbank::perception
