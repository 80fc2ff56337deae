#pragma once
// Skin regions of a classified frame (thesis p. 85-89): the 5x5 median, connected components
// and their features (centre, area, box, contour, compactness, eccentricity, orientation),
// the update regions the model adapts from (moving regions stretched to twice their area, face
// ellipses), and the skin-like pixels of an update region (Eq. 4.9).
//
//   binary_median(mask, smoothed, 5);
//   for (const SkinRegion& r : extract_regions(smoothed, 50)) …

#include <opencv2/core.hpp>
#include <vector>

#include "werkbank/perception/skin/chromaticity.hpp"
#include "werkbank/perception/skin/skin_locus.hpp"

namespace werkbank::perception {

// A connected skin-coloured region and its features (p. 85).
struct SkinRegion {
  int area = 0;                    // pixels
  double x = 0.0, y = 0.0;         // centre of mass
  cv::Rect box;                    // bounding box
  std::vector<cv::Point> polygon;  // outer contour, simplified
  double compactness = 0.0;        // 4 pi area / perimeter^2 (1 for a disc)
  double eccentricity = 0.0;       // of the second-moment ellipse, 0 = circle .. 1 = line
  double orientation = 0.0;        // major axis angle (radians, image coordinates)
  bool moving = false;             // centre of mass moved > motion_threshold since last frame
  bool face = false;               // overlaps a detected face
};

// An update region: a filled polygon (moving region stretched to twice its area) or a
// face ellipse.
struct UpdateRegion {
  std::vector<cv::Point> polygon;
  bool face = false;
};

// Scales `polygon` about `centre` by sqrt(factor): the area grows by `factor` (p. 87).
std::vector<cv::Point> stretch_polygon(const std::vector<cv::Point>& polygon, cv::Point2d centre,
                                       double factor);
// The face ellipse (p. 83) for a detected face box, as a polygon.
std::vector<cv::Point> face_ellipse(const cv::Rect& face, double scale);

// The k x k median (p. 85; k odd, 1..15) of a binary CV_8U mask (every pixel 0 or 255) with
// replicated borders, equal to cv::medianBlur(mask, out, k): for 0/255 values the median is
// 255 exactly when at least (k*k+1)/2 of the k*k pixels are 255, so a box count (column
// sums, then row sums) replaces the sort. `out` must not share data with `mask`.
void binary_median(const cv::Mat& mask, cv::Mat& out, int k);

// Median (p. 85), connected components and region features of a binary mask.
std::vector<SkinRegion> extract_regions(const cv::Mat& mask, int min_area);

// Chromaticities of the pixels of `bgr` under `region_mask` (!= 0) that lie in the locus
// (Eq. 4.9) and are not darker than min_intensity; thinned evenly to `max_pixels`.
std::vector<Chromaticity> skin_like_pixels(const cv::Mat& bgr, const cv::Mat& region_mask,
                                           const SkinLocus& locus, int min_intensity,
                                           int max_pixels);

}  // namespace werkbank::perception
