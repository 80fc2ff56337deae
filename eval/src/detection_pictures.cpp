// Drawn and SVG detections, and the detect loop (detection_pictures.hpp).
#include "werkbank/eval/detection_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>

#include "werkbank/assembly/assembly_svg.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::eval {
namespace {

cv::Scalar draw_colour(const std::string& colour) {
  if (colour == "red") return {0, 0, 255};
  if (colour == "blue") return {255, 128, 0};
  if (colour == "green") return {0, 200, 0};
  if (colour == "yellow") return {0, 255, 255};
  return {255, 255, 255};
}

}  // namespace

cv::Mat draw_detections(const cv::Mat& frame,
                        const std::vector<perception::ObjectHypothesis>& found) {
  cv::Mat shown = frame.clone();
  // Photos of several thousand pixels get thicker lines and larger letters.
  const double scale = std::max(1.0, frame.cols / 640.0);
  const int thick = static_cast<int>(std::lround(2 * scale));
  for (const auto& h : found) {
    const auto label = h.type + (frame.cols > 640 ? " " + h.colour : "");
    const cv::Point at = h.box.tl() + cv::Point(2, static_cast<int>(-4 * scale));
    cv::rectangle(shown, h.box, draw_colour(h.colour), thick);
    cv::putText(shown, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45 * scale, cv::Scalar(0, 0, 0),
                thick + 1);
    cv::putText(shown, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.45 * scale, draw_colour(h.colour),
                std::max(1, thick / 2));
  }
  return shown;
}

std::string detections_svg(cv::Size size, const std::vector<perception::ObjectHypothesis>& found) {
  const auto hex = [](const cv::Scalar& bgr) {
    char out[8];
    std::snprintf(out, sizeof out, "#%02x%02x%02x", static_cast<int>(bgr[2]),
                  static_cast<int>(bgr[1]), static_cast<int>(bgr[0]));
    return std::string(out);
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size.width << "\" height=\""
      << size.height << "\" viewBox=\"0 0 " << size.width << " " << size.height << "\">\n"
      << "  <rect width=\"" << size.width << "\" height=\"" << size.height
      << "\" fill=\"#f4f4f4\" stroke=\"#999\"/>\n";
  for (const auto& h : found) {
    const std::string c = h.colour == "white" || draw_colour(h.colour) == cv::Scalar(255, 255, 255)
                              ? "#555555"
                              : hex(draw_colour(h.colour));
    svg << "  <rect x=\"" << h.box.x << "\" y=\"" << h.box.y << "\" width=\"" << h.box.width
        << "\" height=\"" << h.box.height << "\" fill=\"none\" stroke=\"" << c
        << "\" stroke-width=\"2\"/>\n"
        << "  <text x=\"" << h.box.x + 2 << "\" y=\"" << std::max(10, h.box.y - 3)
        << "\" font-family=\"sans-serif\" font-size=\"10\" fill=\"" << c << "\">"
        << assembly::xml_escape(h.type + " " + h.colour) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

void recognise_frames(const perception::ObjectRecogniser& recogniser,
                      perception::FrameSource& source, const DetectionOutput& output,
                      std::ostream& out) {
  if (!output.draw.empty()) std::filesystem::create_directories(output.draw);
  if (!output.svg.empty()) std::filesystem::create_directories(output.svg);
  cv::Mat frame;
  double t = 0;
  std::string name;
  while (source.next(frame, t, name)) {
    const auto found = recogniser.recognise(frame, output.expected);
    const auto tf = perception::table_frame(found, t, frame.size(), output.mm_per_pixel);
    out << reasoning::to_json_line(tf) << "\n";
    if (!output.draw.empty())
      cv::imwrite((std::filesystem::path(output.draw) / (name + ".png")).string(),
                  draw_detections(frame, found));
    if (!output.svg.empty())
      std::ofstream(std::filesystem::path(output.svg) / (name + ".svg"))
          << detections_svg(frame.size(), found);
  }
}

}  // namespace werkbank::eval
