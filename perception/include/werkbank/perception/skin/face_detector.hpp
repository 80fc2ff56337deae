#pragma once
// Face detection for the skin model's initialisation and face update regions (thesis p. 82-83).
//
//   auto detector = FaceDetector::create();          // Debian's opencv-data cascade
//   std::vector<cv::Rect> faces = detector->detect(bgr);   // largest first

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::perception {

// Finds frontal faces with OpenCV's Haar cascade (Debian's opencv-data); the thesis used
// eigenfaces (p. 82). Movable, not copyable.
class FaceDetector {
 public:
  static Result<FaceDetector> create(const std::filesystem::path& cascade = default_cascade());
  static std::filesystem::path default_cascade();
  ~FaceDetector();
  FaceDetector(FaceDetector&&) noexcept;
  FaceDetector& operator=(FaceDetector&&) noexcept;
  // Faces in a BGR image, largest first. min_size: smallest face side in pixels; images
  // larger than max_side are searched downscaled (0 = never).
  std::vector<cv::Rect> detect(const cv::Mat& bgr, int min_size = 24, int max_side = 640) const;

 private:
  FaceDetector();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::perception
