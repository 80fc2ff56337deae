// Contour elements and closed-contour grouping (contour_elements.hpp, thesis p. 37).
#include "contour_elements.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace werkbank::perception {
namespace {

constexpr double kPi = 3.14159265358979;

// The mean distance of `points` from `e`'s outline, approximated by the radial distance in the
// ellipse's own frame scaled by its smaller half axis.
double ellipse_residual(const std::vector<cv::Point>& points, const cv::RotatedRect& e) {
  const double a = e.size.width / 2.0, b = e.size.height / 2.0;
  if (!(a > 0.5 && b > 0.5) || points.empty()) return 1e9;
  const double t = e.angle * kPi / 180, c = std::cos(t), s = std::sin(t);
  double sum = 0;
  for (const auto& p : points) {
    const double dx = p.x - e.center.x, dy = p.y - e.center.y;
    const double u = (c * dx + s * dy) / a, v = (-s * dx + c * dy) / b;
    sum += std::abs(std::sqrt(u * u + v * v) - 1) * std::min(a, b);
  }
  return sum / static_cast<double>(points.size());
}

cv::Mat filled(const cv::Mat& mask) {
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(mask.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(out, outer, -1, cv::Scalar(255), cv::FILLED);
  return out;
}

// The smaller angle between two directions (degrees, modulo 180), 0..90.
double axis_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), 180.0);
  return d > 90 ? 180 - d : d;
}

}  // namespace

ContourElements contour_elements(const cv::Mat& grey, const cv::Mat& mask) {
  ContourElements e;
  if (grey.empty() || grey.size() != mask.size()) return e;
  cv::Mat smooth, dx, dy;
  cv::GaussianBlur(grey, smooth, cv::Size(3, 3), 0);
  cv::Sobel(smooth, dx, CV_16S, 1, 0, 3);
  cv::Sobel(smooth, dy, CV_16S, 0, 1, 3);
  cv::Canny(dx, dy, e.edges, 40, 120, true);
  cv::Mat near;
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  e.edges &= near;
  // Chains: straight segments, or one elliptical arc when the chain is curved and an ellipse
  // fits it.
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(e.edges.clone(), chains, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  for (const auto& chain : chains) {
    if (chain.size() < 6) continue;
    std::vector<cv::Point> poly;
    cv::approxPolyDP(chain, poly, 1.5, true);
    if (chain.size() >= 12 && poly.size() >= 5) {
      const cv::RotatedRect fit = cv::fitEllipse(chain);
      if (ellipse_residual(chain, fit) < 1.0 &&
          std::max(fit.size.width, fit.size.height) < 2.0 * std::hypot(grey.cols, grey.rows)) {
        e.arcs.push_back(fit);
        e.arc_length += static_cast<double>(chain.size());
        continue;
      }
    }
    e.straight_length += static_cast<double>(chain.size());
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const cv::Point2f a = poly[i], b = poly[(i + 1) % poly.size()];
      if (cv::norm(a - b) >= 4) e.segments.push_back({a, b});
    }
  }
  // Closed contours: the regions that the edges, joined across gaps of up to 2 px, enclose.
  cv::Mat joined, open, labels, stats, centroids;
  cv::dilate(e.edges, joined, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::bitwise_not(joined, open);
  const int n = cv::connectedComponentsWithStats(open, labels, stats, centroids, 4);
  for (int k = 1; k < n; ++k) {
    const int x = stats.at<int>(k, cv::CC_STAT_LEFT), y = stats.at<int>(k, cv::CC_STAT_TOP);
    const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area < 12 || x == 0 || y == 0 || x + w == grey.cols || y + h == grey.rows) continue;
    // The region grown back by 2 px over the joined edges around it (the edge pixel and the
    // joining dilation): the contour's own extent.
    const cv::Rect box =
        cv::Rect(x - 2, y - 2, w + 4, h + 4) & cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat region;
    cv::dilate(labels(box) == k, region, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    std::vector<std::vector<cv::Point>> outline;
    cv::findContours(region.clone(), outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (outline.empty() || outline.front().size() < 5) continue;
    region.setTo(0);  // the surface inside the outline, holes and all
    cv::drawContours(region, outline, 0, cv::Scalar(255), cv::FILLED);
    ClosedContour c;
    c.area = cv::countNonZero(region);
    c.ellipse = cv::fitEllipse(outline.front());
    cv::Mat drawn = cv::Mat::zeros(box.size(), CV_8U);  // the outline's frame is the box's
    cv::ellipse(drawn, c.ellipse, cv::Scalar(255), cv::FILLED);
    const double inside = cv::countNonZero(drawn & region);
    const double ellipse_area = kPi * c.ellipse.size.width * c.ellipse.size.height / 4;
    c.elliptical = inside / std::max(1.0, c.area + ellipse_area - inside) >= 0.85;
    c.ellipse.center += cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y));
    e.closed.push_back(c);
  }
  return e;
}

std::array<float, kContourFeatures> contour_features(const ContourElements& e, const cv::Mat& mask,
                                                     double main_axis_degrees) {
  std::array<float, kContourFeatures> f{};
  if (e.edges.empty() || e.edges.size() != mask.size()) return f;
  const cv::Mat whole = filled(mask);
  const double area = cv::countNonZero(whole);
  if (area < 1) return f;
  const double root = std::sqrt(area);
  const auto k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat inner, rim, near_edge, deep;
  cv::erode(whole, inner, k3);
  rim = whole & ~inner;
  cv::dilate(e.edges, near_edge, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  const double rim_pixels = cv::countNonZero(rim);
  f[0] = static_cast<float>(rim_pixels > 0 ? cv::countNonZero(rim & near_edge) / rim_pixels : 0);
  cv::erode(whole, deep, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  f[1] = static_cast<float>(cv::countNonZero(e.edges & deep) / area);
  f[2] = static_cast<float>(static_cast<double>(e.segments.size()) / root);
  double along = 0, across = 0, total = 0;
  for (const auto& s : e.segments) {
    const cv::Point2f d = s[1] - s[0];
    const double len = std::hypot(d.x, d.y);
    const double diff = axis_difference(std::atan2(d.y, d.x) * 180 / kPi, main_axis_degrees);
    total += len;
    if (diff <= 15) along += len;
    if (diff >= 75) across += len;
  }
  f[3] = static_cast<float>(total > 0 ? along / total : 0);
  f[4] = static_cast<float>(total > 0 ? across / total : 0);
  const double chains = e.straight_length + e.arc_length;
  f[5] = static_cast<float>(chains > 0 ? e.arc_length / chains : 0);
  const cv::Moments m = cv::moments(whole, true);
  const cv::Point2d centroid(m.m10 / m.m00, m.m01 / m.m00);
  const ClosedContour* largest = nullptr;
  int closed = 0, elliptical = 0, small = 0;
  for (const auto& c : e.closed) {
    const cv::Point p(static_cast<int>(c.ellipse.center.x), static_cast<int>(c.ellipse.center.y));
    if (p.x < 0 || p.y < 0 || p.x >= whole.cols || p.y >= whole.rows || !whole.at<uchar>(p))
      continue;
    ++closed;
    if (!c.elliptical) continue;
    ++elliptical;
    if (c.area >= 0.5 * area) continue;
    ++small;
    if (!largest || c.area > largest->area) largest = &c;
  }
  f[6] = static_cast<float>(closed);
  f[7] = static_cast<float>(elliptical);
  if (largest) {
    const auto& s = largest->ellipse.size;
    f[8] = static_cast<float>(kPi * s.width * s.height / 4 / area);  // the fitted ellipse's
    f[9] = std::min(s.width, s.height) / std::max(1e-6f, std::max(s.width, s.height));
    f[10] = static_cast<float>(
        cv::norm(cv::Point2d(largest->ellipse.center.x, largest->ellipse.center.y) - centroid) /
        root);
  }
  f[11] = static_cast<float>(small);
  return f;
}

}  // namespace werkbank::perception
