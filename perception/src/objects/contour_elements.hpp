#pragma once
// Contour-based perceptual grouping as a cue of the table-object recogniser (thesis p. 37):
// "contours are extracted from the results of a standard Sobel operator by approximating edge
// elements with straight line segments and elliptical arcs. Then these elements are grouped …
// hypotheses for closed contours are generated based on collinearity, curvilinearity and
// proximity and are used as hypotheses for object surfaces".
//
// Private to perception: object_recogniser.cpp computes contour_features for every area (from
// the grey image around its box, at the image's own resolution) and, when the model was trained
// with ObjectRecogniserOptions::contour_features, lets a forest over them vote.
//
// The elements, from a grey patch and the area's mask on it (same size):
//  - edges: Canny hysteresis (40/120, L2) on the 3x3 Sobel gradient of the patch smoothed with
//    a 3x3 Gaussian, kept within 3 px of the area;
//  - edge chains (8-connected) approximated by straight segments (cv::approxPolyDP, 1.5 px);
//    a chain of >= 12 points whose polygon has >= 5 corners and whose fitted ellipse
//    (cv::fitEllipse) lies within a mean 1 px of its points is an elliptical arc instead;
//  - closed contours by proximity: edge ends within 2 px of each other are joined (the edge map
//    dilated by 3x3), and every region of non-edge pixels that the joined edges enclose (not
//    reaching the patch's border) is a closed contour, a hypothesis for a surface: the region
//    grown back by 2 px over the joining edges, inside its outer outline. It is
//    elliptical when the ellipse fitted to its outline covers it with IoU >= 0.85 (a bolt head,
//    a ring, a hole).
//
//   const auto e = contour_elements(grey, mask);
//   const auto f = contour_features(e, mask, main_axis_degrees);

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace werkbank::perception {

constexpr int kContourFeatures = 12;

struct ClosedContour {
  cv::RotatedRect ellipse;  // fitted to its outline
  double area = 0;          // pixels inside its outline
  bool elliptical = false;  // the ellipse covers it with IoU >= 0.85
};

struct ContourElements {
  cv::Mat edges;                                     // CV_8U, 255 on an edge pixel
  std::vector<std::array<cv::Point2f, 2>> segments;  // straight segments, >= 4 px long
  std::vector<cv::RotatedRect> arcs;                 // ellipses of the curved chains
  double straight_length = 0, arc_length = 0;        // edge chain pixels in each
  std::vector<ClosedContour> closed;                 // enclosed regions >= 12 px
};

// `grey` CV_8U, `mask` CV_8U of the same size (non-zero: the area).
ContourElements contour_elements(const cv::Mat& grey, const cv::Mat& mask);

// The area's fixed-length contour features, `main_axis_degrees` the direction of its long side:
//  0 the share of the area's outline with an edge within 2 px;
//  1 edge pixels strictly inside the area (2 px from its outline) over its area;
//  2 straight segments over the square root of the area;
//  3, 4 the share of straight length within 15 degrees of the main axis, of its normal;
//  5 the share of chain length in elliptical arcs;
//  6 closed contours whose centre lies in the area (holes filled);
//  7 of them elliptical;
//  8 the largest elliptical one smaller than half the area (a hole, a bolt head, a socket): its
//    fitted ellipse's area over the area's (holes filled); 9 its minor over major axis; 10 its
//    centre's distance from the area's centroid over the square root of the area;
//  11 elliptical closed contours smaller than half the area.
std::array<float, kContourFeatures> contour_features(const ContourElements& e, const cv::Mat& mask,
                                                     double main_axis_degrees);

}  // namespace werkbank::perception
