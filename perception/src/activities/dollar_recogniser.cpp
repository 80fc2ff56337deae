// The $1 unistroke recogniser (Wobbrock et al. 2007), following the paper's pseudocode.
#include "werkbank/perception/activities/dollar_recogniser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace werkbank::perception {
namespace {

Point2 centroid(const std::vector<Point2>& p) {
  Point2 c{0, 0};
  for (const auto& q : p) {
    c[0] += q[0] / p.size();
    c[1] += q[1] / p.size();
  }
  return c;
}

std::vector<Point2> rotate_by(const std::vector<Point2>& p, double angle) {
  const Point2 c = centroid(p);
  const double cs = std::cos(angle), sn = std::sin(angle);
  std::vector<Point2> out;
  out.reserve(p.size());
  for (const auto& q : p)
    out.push_back({(q[0] - c[0]) * cs - (q[1] - c[1]) * sn + c[0],
                   (q[0] - c[0]) * sn + (q[1] - c[1]) * cs + c[1]});
  return out;
}

double path_distance(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  double d = 0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) d += std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1]);
  return n ? d / n : std::numeric_limits<double>::infinity();
}

double distance_at_best_angle(const std::vector<Point2>& p, const std::vector<Point2>& t) {
  const double phi = 0.5 * (-1.0 + std::sqrt(5.0));
  const double theta = 2.0 * std::numbers::pi / 180.0;
  double a = -std::numbers::pi / 4, b = std::numbers::pi / 4;
  double x1 = phi * a + (1 - phi) * b, x2 = (1 - phi) * a + phi * b;
  double f1 = path_distance(rotate_by(p, x1), t), f2 = path_distance(rotate_by(p, x2), t);
  while (std::fabs(b - a) > theta) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = phi * a + (1 - phi) * b;
      f1 = path_distance(rotate_by(p, x1), t);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = (1 - phi) * a + phi * b;
      f2 = path_distance(rotate_by(p, x2), t);
    }
  }
  return std::min(f1, f2);
}

}  // namespace

double DollarRecogniser::path_length(const std::vector<Point2>& s) {
  double d = 0;
  for (size_t i = 1; i < s.size(); ++i)
    d += std::hypot(s[i][0] - s[i - 1][0], s[i][1] - s[i - 1][1]);
  return d;
}

std::vector<Point2> DollarRecogniser::resample(const std::vector<Point2>& stroke, int n) {
  std::vector<Point2> out;
  if (stroke.empty() || n <= 0) return out;
  const double interval = path_length(stroke) / (n - 1);
  if (!(interval > 0)) return std::vector<Point2>(static_cast<size_t>(n), stroke.front());
  std::vector<Point2> pts = stroke;
  double acc = 0;
  out.push_back(pts[0]);
  for (size_t i = 1; i < pts.size(); ++i) {
    const double d = std::hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
    if (acc + d >= interval && d > 0) {
      const double f = (interval - acc) / d;
      const Point2 q{pts[i - 1][0] + f * (pts[i][0] - pts[i - 1][0]),
                     pts[i - 1][1] + f * (pts[i][1] - pts[i - 1][1])};
      out.push_back(q);
      pts.insert(pts.begin() + static_cast<std::ptrdiff_t>(i), q);
      acc = 0;
    } else {
      acc += d;
    }
  }
  while (static_cast<int>(out.size()) < n) out.push_back(stroke.back());
  out.resize(static_cast<size_t>(n));
  return out;
}

Point2 DollarRecogniser::extent(const std::vector<Point2>& stroke) {
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const auto& q : stroke) {
    minx = std::min(minx, q[0]);
    maxx = std::max(maxx, q[0]);
    miny = std::min(miny, q[1]);
    maxy = std::max(maxy, q[1]);
  }
  return {std::max(maxx - minx, 1e-9), std::max(maxy - miny, 1e-9)};
}

std::vector<Point2> DollarRecogniser::normalise(const std::vector<Point2>& stroke) {
  auto p = resample(stroke, kPoints);
  if (p.empty()) return p;
  const Point2 c = centroid(p);
  p = rotate_by(p, -std::atan2(c[1] - p[0][1], c[0] - p[0][0]));  // indicative angle to 0
  const auto [w, h] = extent(p);
  for (auto& q : p) {
    q[0] *= kSquare / w;
    q[1] *= kSquare / h;
  }
  const Point2 c2 = centroid(p);
  for (auto& q : p) {
    q[0] -= c2[0];
    q[1] -= c2[1];
  }
  return p;
}

void DollarRecogniser::add_template(const std::string& label, const std::vector<Point2>& stroke) {
  if (stroke.size() < 2) return;
  templates_.push_back({label, normalise(stroke)});
}

std::pair<std::string, double> DollarRecogniser::recognise(
    const std::vector<Point2>& stroke) const {
  if (templates_.empty() || stroke.size() < 2) return {"", 0.0};
  const auto p = normalise(stroke);
  double best = std::numeric_limits<double>::infinity();
  const Template* found = nullptr;
  for (const auto& t : templates_) {
    const double d = distance_at_best_angle(p, t.points);
    if (d < best) {
      best = d;
      found = &t;
    }
  }
  const double half_diagonal = 0.5 * std::sqrt(2.0 * kSquare * kSquare);
  return {found->label, 1.0 - best / half_diagonal};
}

std::vector<Point2> NearestNeighbourRecogniser::normalise(const std::vector<Point2>& stroke) {
  auto p = DollarRecogniser::resample(stroke, kPoints);
  if (p.empty()) return p;
  const Point2 c = centroid(p);
  const auto [w, h] = DollarRecogniser::extent(p);
  const double s = 1.0 / std::max(w, h);
  for (auto& q : p) q = {(q[0] - c[0]) * s, (q[1] - c[1]) * s};
  return p;
}

void NearestNeighbourRecogniser::add_template(const std::string& label,
                                              const std::vector<Point2>& stroke) {
  if (stroke.size() < 2) return;
  labels_.push_back(label);
  points_.push_back(normalise(stroke));
}

std::pair<std::string, double> NearestNeighbourRecogniser::recognise(
    const std::vector<Point2>& stroke) const {
  if (labels_.empty() || stroke.size() < 2) return {"", 0.0};
  const auto p = normalise(stroke);
  double best = std::numeric_limits<double>::infinity();
  size_t found = 0;
  for (size_t i = 0; i < points_.size(); ++i) {
    const double d = path_distance(p, points_[i]);
    if (d < best) {
      best = d;
      found = i;
    }
  }
  return {labels_[found], best};
}

}  // namespace werkbank::perception
