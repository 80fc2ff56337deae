// The person camera drawn from a generated sequence, and lighting ramps (person_camera.hpp).
#include "werkbank/sim/person_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <random>

namespace werkbank::sim {
namespace {

// Paints a shaded ellipse: full skin colour at the centre, (1 - shading) at the rim.
void paint_ellipse(cv::Mat& img, std::array<double, 2> c, double rx, double ry,
                   const PersonCameraOptions& o) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c[0] - rx)));
  const int x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(c[0] + rx)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c[1] - ry)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(c[1] + ry)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x - c[0]) / rx, dy = (y - c[1]) / ry;
      const double d2 = dx * dx + dy * dy;
      if (d2 > 1.0) continue;
      const double light = 1.0 - o.shading * d2;
      auto& px = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(o.skin[k] * light);
    }
}

}  // namespace

cv::Mat render_person_frame(const ActivitySequence& seq, int f, const PersonCameraOptions& o) {
  CV_Assert(f >= 0 && f < seq.frames());
  cv::Mat img(o.height, o.width, CV_8UC3, o.background);
  // Darker towards the bottom: the table under a lamp above the person.
  for (int y = 0; y < img.rows; ++y) {
    const double shade = 1.0 - 0.15 * y / std::max(1, img.rows - 1);
    for (int x = 0; x < img.cols; ++x) {
      auto& px = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(o.background[k] * shade);
    }
  }
  paint_ellipse(img, seq.face[f], o.face_radius_x, o.face_radius_y, o);
  paint_ellipse(img, seq.left[f], o.hand_radius, o.hand_radius, o);
  paint_ellipse(img, seq.right[f], o.hand_radius, o.hand_radius, o);
  if (o.noise > 0) {
    std::mt19937_64 rng(o.seed * 1000003ULL + static_cast<std::uint64_t>(f));
    std::normal_distribution<double> n(0.0, o.noise);
    for (auto it = img.begin<cv::Vec3b>(); it != img.end<cv::Vec3b>(); ++it)
      for (int k = 0; k < 3; ++k) (*it)[k] = cv::saturate_cast<std::uint8_t>((*it)[k] + n(rng));
  }
  return img;
}

Result<int> write_person_frames(const ActivitySequence& seq, const PersonCameraOptions& o,
                                const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir.string() + ": " + ec.message()};
  for (int f = 0; f < seq.frames(); ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame%04d.png", f);
    const auto path = dir / name;
    if (!cv::imwrite(path.string(), render_person_frame(seq, f, o)))
      return Error{"cannot write " + path.string()};
  }
  return seq.frames();
}

cv::Mat lighting_ramp_frame(const cv::Mat& bgr, double s) {
  CV_Assert(bgr.type() == CV_8UC3);
  s = std::clamp(s, 0.0, 1.0);
  const double brightness = 1.0 - 0.45 * s;
  const cv::Scalar gain((1.0 - 0.5 * s) * brightness, (1.0 - 0.25 * s) * brightness, brightness);
  cv::Mat out;
  cv::multiply(bgr, gain, out);  // saturating per channel
  return out;
}

}  // namespace werkbank::sim
