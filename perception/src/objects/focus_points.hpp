#pragma once
// The holistic detection of object parts around focus points (thesis p. 37, Fig. 2.7(d)):
// "selecting interesting points based on symmetry and color homogeneity. The image areas around
// these so-called focus points are classified … to obtain hypotheses for object parts".
//
// Private to perception: object_recogniser.cpp trains the patch classifier (an OpenCV random
// forest over focus_features) and lets its hypotheses vote in the area that contains a focus
// point, or become objects of their own where no area's hypothesis survived.
//
// Focus points: in the colour-classified image (after mean shift, one colour class per pixel,
// -1 the table) each colour class's mask is distance-transformed; a local maximum of the
// distance is the centre of a locally largest inscribed circle: a point around which the colour
// is homogeneous (every pixel within the radius has the class) and the rim is radially
// symmetric as far as the mask allows. A part half hidden under another keeps such a point in
// its visible half (a cube's corner under a bar), though its area as a whole no longer looks
// like a cube.
//
//   for (const auto& p : find_focus_points(classes, colours.size(), 2.0))
//     focus_features(classes, p, colours.size());   // rings, rays, the local blob's shape

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace werkbank::perception {

struct FocusPoint {
  cv::Point at;      // processing pixels
  int colour = -1;   // colour class
  float radius = 0;  // the inscribed circle's radius (distance transform), processing pixels
};

// The focus points of `classes` (CV_32S, colour class per pixel, -1 table): per colour class,
// the local maxima (3 x 3) of its mask's distance transform with radius >= `min_radius`,
// thinned greedily by radius so that no two of one colour lie closer than max(3, 1.5 r) of the
// stronger one. Ordered by colour, then radius (largest first).
std::vector<FocusPoint> find_focus_points(const cv::Mat& classes, int colour_count,
                                          double min_radius);

// The patch around a focus point, orientation-free, in the colour classes (radius
// kFocusPatchRadius processing pixels):
//   [0, 16)  8 rings of 2 pixels: the share of the point's colour and of the table in each;
//   16       the share of other colours in the disk;  17 the number of colour classes in it;
//   18       the inscribed radius;  19 the colour class over the class count;
//   [20, 23) the point's connected blob of its colour inside the disk: its pixels, the square
//            root of its second moments' smaller over larger eigenvalue, and of the larger;
//   [23, 28) 36 rays to the blob's rim (at most kFocusRayLength): their mean, their spread over
//            the mean, and their 2-, 4- and 6-fold Fourier magnitudes over the mean (a bar, a
//            cube, a hexagon head).
constexpr int kFocusFeatures = 28;
constexpr int kFocusPatchRadius = 16;
constexpr int kFocusRayLength = 24;
std::array<float, kFocusFeatures> focus_features(const cv::Mat& classes, const FocusPoint& point,
                                                 int colour_count);

// The box (processing pixels) of a part found at a focus point: the bounding box of the
// point's connected blob of its colour inside the square of half side `half_size` around it
// (the part's visible pixels, no larger than the part's typical size).
cv::Rect focus_part_box(const cv::Mat& classes, const FocusPoint& point, int half_size);

}  // namespace werkbank::perception
