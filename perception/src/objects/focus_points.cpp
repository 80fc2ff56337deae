// Focus points and the features of the patches around them (focus_points.hpp, thesis p. 37).
#include "focus_points.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace werkbank::perception {
namespace {

constexpr double kFocusPi = 3.14159265358979;

// The connected blob of `colour` through `seed` inside `window` of `classes` (CV_8U mask of the
// window's size; empty when the seed is not of that colour).
cv::Mat focus_blob(const cv::Mat& classes, cv::Rect window, cv::Point seed, int colour) {
  window &= cv::Rect(0, 0, classes.cols, classes.rows);
  const cv::Point local = seed - window.tl();
  if (!window.contains(seed) || classes.at<int>(seed) != colour) return {};
  cv::Mat same = classes(window) == colour;
  cv::Mat blob = cv::Mat::zeros(same.rows + 2, same.cols + 2, CV_8U);
  cv::floodFill(same, blob, local, cv::Scalar(255), nullptr, cv::Scalar(), cv::Scalar(),
                8 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
  return blob(cv::Rect(1, 1, same.cols, same.rows)).clone();
}

}  // namespace

std::vector<FocusPoint> find_focus_points(const cv::Mat& classes, int colour_count,
                                          double min_radius) {
  std::vector<FocusPoint> out;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  for (int c = 0; c < colour_count; ++c) {
    cv::Mat mask = classes == c;
    if (cv::countNonZero(mask) == 0) continue;
    cv::Mat dist, grown;
    cv::distanceTransform(mask, dist, cv::DIST_L2, 3);
    cv::dilate(dist, grown, kernel);
    std::vector<FocusPoint> maxima;
    for (int y = 0; y < dist.rows; ++y) {
      const float* d = dist.ptr<float>(y);
      const float* g = grown.ptr<float>(y);
      for (int x = 0; x < dist.cols; ++x)
        if (d[x] >= min_radius && d[x] >= g[x]) maxima.push_back({{x, y}, c, d[x]});
    }
    std::stable_sort(maxima.begin(), maxima.end(),
                     [](const FocusPoint& a, const FocusPoint& b) { return a.radius > b.radius; });
    const std::size_t first = out.size();
    for (const auto& m : maxima) {
      bool near = false;
      for (std::size_t k = first; k < out.size() && !near; ++k) {
        const double keep = std::max(3.0, 1.5 * out[k].radius);
        near = std::hypot(m.at.x - out[k].at.x, m.at.y - out[k].at.y) < keep;
      }
      if (!near) out.push_back(m);
    }
  }
  return out;
}

std::array<float, kFocusFeatures> focus_features(const cv::Mat& classes, const FocusPoint& point,
                                                 int colour_count) {
  std::array<float, kFocusFeatures> f{};
  constexpr int kRings = 8;
  const int r_max = kFocusPatchRadius;
  std::array<int, kRings> same{}, table{}, total{};
  int other = 0, in_disk = 0;
  std::vector<bool> seen(static_cast<std::size_t>(std::max(1, colour_count)), false);
  for (int dy = -r_max; dy <= r_max; ++dy)
    for (int dx = -r_max; dx <= r_max; ++dx) {
      const int x = point.at.x + dx, y = point.at.y + dy;
      const double r = std::hypot(dx, dy);
      if (r >= r_max || x < 0 || y < 0 || x >= classes.cols || y >= classes.rows) continue;
      const auto ring = static_cast<std::size_t>(r / (r_max / kRings));
      const int c = classes.at<int>(y, x);
      ++total[ring];
      ++in_disk;
      if (c == point.colour)
        ++same[ring];
      else if (c < 0)
        ++table[ring];
      else
        ++other;
      if (c >= 0 && c < colour_count) seen[static_cast<std::size_t>(c)] = true;
    }
  for (std::size_t k = 0; k < kRings; ++k) {
    const double n = std::max(1, total[k]);
    f[k] = static_cast<float>(same[k] / n);
    f[kRings + k] = static_cast<float>(table[k] / n);
  }
  f[16] = static_cast<float>(other / std::max(1.0, static_cast<double>(in_disk)));
  f[17] = static_cast<float>(std::count(seen.begin(), seen.end(), true));
  f[18] = point.radius;
  f[19] = static_cast<float>(point.colour) / static_cast<float>(std::max(1, colour_count));
  const cv::Rect window(point.at.x - r_max, point.at.y - r_max, 2 * r_max + 1, 2 * r_max + 1);
  const cv::Mat blob = focus_blob(classes, window, point.at, point.colour);
  if (!blob.empty()) {
    const cv::Moments m = cv::moments(blob, true);
    if (m.m00 > 0) {
      const double mu20 = m.mu20 / m.m00, mu02 = m.mu02 / m.m00, mu11 = m.mu11 / m.m00;
      const double common = std::sqrt(4 * mu11 * mu11 + (mu20 - mu02) * (mu20 - mu02));
      const double l_max = (mu20 + mu02 + common) / 2, l_min = (mu20 + mu02 - common) / 2;
      f[20] = static_cast<float>(m.m00);
      f[21] = static_cast<float>(l_max > 0 ? std::sqrt(std::max(0.0, l_min) / l_max) : 0);
      f[22] = static_cast<float>(std::sqrt(std::max(0.0, l_max)));
    }
  }
  // Rays to the rim of the point's colour (Fourier components of the rim's radius profile).
  double sum = 0, sum2 = 0;
  double re[3] = {0, 0, 0}, im[3] = {0, 0, 0};
  const int folds[3] = {2, 4, 6};
  constexpr int kRays = 36;
  for (int k = 0; k < kRays; ++k) {
    const double a = k * 2 * kFocusPi / kRays;
    const double dx = std::cos(a), dy = std::sin(a);
    double r = 0;
    while (r < kFocusRayLength) {
      const int x = static_cast<int>(std::lround(point.at.x + (r + 0.5) * dx)),
                y = static_cast<int>(std::lround(point.at.y + (r + 0.5) * dy));
      if (x < 0 || y < 0 || x >= classes.cols || y >= classes.rows ||
          classes.at<int>(y, x) != point.colour)
        break;
      r += 0.5;
    }
    sum += r;
    sum2 += r * r;
    for (int j = 0; j < 3; ++j) {
      re[j] += r * std::cos(folds[j] * a);
      im[j] += r * std::sin(folds[j] * a);
    }
  }
  const double mean = sum / kRays;
  f[23] = static_cast<float>(mean);
  if (mean > 0) {
    f[24] = static_cast<float>(std::sqrt(std::max(0.0, sum2 / kRays - mean * mean)) / mean);
    for (int j = 0; j < 3; ++j) f[25 + j] = static_cast<float>(std::hypot(re[j], im[j]) / sum);
  }
  return f;
}

cv::Rect focus_part_box(const cv::Mat& classes, const FocusPoint& point, int half_size) {
  const cv::Rect window = cv::Rect(point.at.x - half_size, point.at.y - half_size,
                                   2 * half_size + 1, 2 * half_size + 1) &
                          cv::Rect(0, 0, classes.cols, classes.rows);
  const cv::Mat blob = focus_blob(classes, window, point.at, point.colour);
  if (blob.empty() || cv::countNonZero(blob) == 0) return {point.at, cv::Size(1, 1)};
  return cv::boundingRect(blob) + window.tl();
}

}  // namespace werkbank::perception
