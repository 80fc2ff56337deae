// Frontal faces with OpenCV's Haar cascade (face_detector.hpp).
#include "werkbank/perception/skin/face_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

namespace werkbank::perception {

struct FaceDetector::Impl {
  cv::CascadeClassifier cascade;
};

FaceDetector::FaceDetector() : impl_(std::make_unique<Impl>()) {}
FaceDetector::~FaceDetector() = default;
FaceDetector::FaceDetector(FaceDetector&&) noexcept = default;
FaceDetector& FaceDetector::operator=(FaceDetector&&) noexcept = default;

std::filesystem::path FaceDetector::default_cascade() {
  return "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
}

Result<FaceDetector> FaceDetector::create(const std::filesystem::path& cascade) {
  FaceDetector d;
  if (!std::filesystem::exists(cascade) || !d.impl_->cascade.load(cascade.string()))
    return Error{"cannot load the face cascade " + cascade.string() +
                 " (Debian package opencv-data)"};
  return d;
}

std::vector<cv::Rect> FaceDetector::detect(const cv::Mat& bgr, int min_size, int max_side) const {
  cv::Mat grey;
  if (bgr.channels() == 3)
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  else
    grey = bgr.clone();
  // Large photos are searched at most max_side pixels wide/high (the cascade's cost grows
  // with the area); the boxes are scaled back.
  double scale = 1.0;
  const int side = std::max(grey.cols, grey.rows);
  if (max_side > 0 && side > max_side) {
    scale = static_cast<double>(max_side) / side;
    cv::resize(grey, grey, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  cv::equalizeHist(grey, grey);
  std::vector<cv::Rect> faces;
  const int min_side = std::max(12, static_cast<int>(std::lround(min_size * scale)));
  impl_->cascade.detectMultiScale(grey, faces, 1.1, 4, 0, cv::Size(min_side, min_side));
  for (auto& f : faces) {
    f = cv::Rect(static_cast<int>(std::lround(f.x / scale)),
                 static_cast<int>(std::lround(f.y / scale)),
                 static_cast<int>(std::lround(f.width / scale)),
                 static_cast<int>(std::lround(f.height / scale)));
  }
  std::sort(faces.begin(), faces.end(),
            [](const cv::Rect& a, const cv::Rect& b) { return a.area() > b.area(); });
  return faces;
}

}  // namespace werkbank::perception
