#pragma once
// What `werkbank objects detect` writes for each image: the table stream's line, and on
// request the image with the recogniser's boxes and labels drawn (in each part's colour) or
// the same boxes as an SVG drawing of the image's size without its pixels (for a photo that
// may not be copied). `objects eval --draw` draws the same pictures.
//
//   DetectionOutput o;  o.draw = "boxes";
//   recognise_frames(recogniser, source, o, std::cout);  // a table line per frame; boxes/*.png

#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/perception/video/frame_source.hpp"

namespace werkbank::eval {

// The boxes and types over a copy of `frame` (larger photos get thicker lines and letters).
cv::Mat draw_detections(const cv::Mat& frame,
                        const std::vector<perception::ObjectHypothesis>& found);
// The boxes and "type colour" labels as an SVG document of `size`.
std::string detections_svg(cv::Size size, const std::vector<perception::ObjectHypothesis>& found);

struct DetectionOutput {
  std::vector<perception::Expectation> expected;  // parts just placed (§7.3), may be empty
  double mm_per_pixel = 0.8;                      // the table camera's scale
  std::string draw;                               // folder for NAME.png with boxes, or ""
  std::string svg;                                // folder for NAME.svg, or ""
};

// Recognises every frame of `source` and writes its table-stream line to `out`, the pictures
// asked for to their folders.
void recognise_frames(const perception::ObjectRecogniser& recogniser,
                      perception::FrameSource& source, const DetectionOutput& output,
                      std::ostream& out);

}  // namespace werkbank::eval
