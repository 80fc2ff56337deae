// Starting a skin segmentation by word, and its pictures (skin_initialisation.hpp).
#include "werkbank/perception/skin/skin_initialisation.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace werkbank::perception {

Status initialise_by_word(SkinSegmenter& seg, const std::string& init, const cv::Mat& first,
                          const FaceDetector* detector, const SkinModel& global) {
  if (init == "global") {
    seg.initialise_model(global);
    return ok_status();
  }
  if (init == "face") {
    if (detector == nullptr) return Error{"no face detector"};
    return seg.initialise_face(first, *detector, &global);  // faces where the model sees skin
  }
  if (init.rfind("patch:", 0) == 0) {
    int x, y, w, h;
    char tail;
    if (std::sscanf(init.c_str() + 6, "%d,%d,%d,%d%c", &x, &y, &w, &h, &tail) != 4 || w <= 0 ||
        h <= 0)
      return Error{"--init patch:X,Y,W,H needs four integers with W, H > 0, got '" + init + "'"};
    return seg.initialise_patch(first, cv::Rect(x, y, w, h));
  }
  return Error{"--init must be face, patch:X,Y,W,H, wave or global, got '" + init + "'"};
}

cv::Mat skin_overlay(const cv::Mat& bgr, const SkinFrame& f) {
  cv::Mat out = bgr.clone();
  cv::Mat tint(bgr.size(), CV_8UC3, cv::Scalar(255, 0, 255));
  cv::Mat blended;
  cv::addWeighted(bgr, 0.5, tint, 0.5, 0, blended);
  blended.copyTo(out, f.mask);
  for (const auto& r : f.regions) {
    cv::polylines(out, r.polygon, true, r.face ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 255, 255),
                  2);
    cv::circle(out, cv::Point(static_cast<int>(r.x), static_cast<int>(r.y)), 3,
               cv::Scalar(0, 255, 0), -1);
  }
  return out;
}

Status write_skin_pictures(const std::filesystem::path& dir, const std::string& name,
                           const cv::Mat& bgr, const SkinFrame& frame) {
  const auto overlay = dir / (name + "-overlay.png");
  if (!cv::imwrite(overlay.string(), skin_overlay(bgr, frame)))
    return Status::failure("cannot write " + overlay.string());
  const auto label = dir / (name + "-label.png");
  if (!cv::imwrite(label.string(), frame.mask))
    return Status::failure("cannot write " + label.string());
  return ok_status();
}

}  // namespace werkbank::perception
