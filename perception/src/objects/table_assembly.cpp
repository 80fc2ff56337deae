// Syntactic assembly recognition on table images: the 2.5D mapping (table_assembly.hpp).
#include "werkbank/perception/objects/table_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/text.hpp"

namespace werkbank::perception {
namespace {

// The shape of an object's hull: centroid, main axis, elongation and area (image pixels).
struct HullShape {
  cv::Point2d centroid;
  cv::Point2d axis{1, 0};
  double elongation = 1, area = 0;
};

HullShape hull_shape(const ObjectHypothesis& h) {
  HullShape s;
  s.centroid = h.centre;
  if (h.hull.size() < 3) {
    s.area = h.box.area();
    s.elongation = std::max(h.box.width, h.box.height) /
                   std::max(1.0, static_cast<double>(std::min(h.box.width, h.box.height)));
    if (h.box.height > h.box.width) s.axis = {0, 1};
    return s;
  }
  const cv::Moments m = cv::moments(h.hull);
  if (m.m00 <= 0) return s;
  s.area = m.m00;
  s.centroid = {m.m10 / m.m00, m.m01 / m.m00};
  const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
  const double mid = (a + c) / 2, spread = std::sqrt((a - c) * (a - c) / 4 + b * b);
  s.elongation = std::sqrt((mid + spread) / std::max(1e-9, mid - spread));
  const double angle = 0.5 * std::atan2(2 * b, a - c);
  s.axis = {std::cos(angle), std::sin(angle)};
  return s;
}

// A lying bolt's head end: the hull's extreme point along the axis at the end where the hull
// is wider; returns that point and the axis pointing from it to the tip.
std::pair<cv::Point2d, cv::Point2d> head_end(const ObjectHypothesis& h, const HullShape& s) {
  double lo = 1e300, hi = -1e300;
  for (const auto& p : h.hull) {
    const double along = (cv::Point2d(p) - s.centroid).dot(s.axis);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  const cv::Point2d normal(-s.axis.y, s.axis.x);
  const double quarter = (hi - lo) / 4;
  double width_lo = 0, width_hi = 0;
  for (const auto& p : h.hull) {
    const cv::Point2d d = cv::Point2d(p) - s.centroid;
    const double along = d.dot(s.axis), off = std::abs(d.dot(normal));
    if (along <= lo + quarter) width_lo = std::max(width_lo, off);
    if (along >= hi - quarter) width_hi = std::max(width_hi, off);
  }
  if (width_lo >= width_hi) return {s.centroid + lo * s.axis, s.axis};
  return {s.centroid + hi * s.axis, -s.axis};
}

// The offset along the axis of a bar's hole `k` from its centre.
double hole_offset(int k, int holes, double pitch) { return (k - (holes - 1) / 2.0) * pitch; }

// A bar's centre moved along its axis so that the holes found lie on its hole grid.
cv::Point2d bar_centre_on_grid(const ObjectHypothesis& h, const HullShape& s, int holes,
                               double pitch) {
  if (h.holes.empty() || holes < 1) return s.centroid;
  double shift = 0;
  for (const auto& hole : h.holes) {
    const double along = (hole - s.centroid).dot(s.axis);
    const int k =
        std::clamp(static_cast<int>(std::lround(along / pitch + (holes - 1) / 2.0)), 0, holes - 1);
    shift += along - hole_offset(k, holes, pitch);
  }
  return s.centroid + (shift / static_cast<double>(h.holes.size())) * s.axis;
}

}  // namespace

Status TableAssemblyOptions::validate() const {
  if (!(mm_per_pixel > 0))
    return Status::failure("table_assembly.mm_per_pixel must be > 0, got " +
                           core::format_number(mm_per_pixel));
  if (!(standing_max_elongation >= 1))
    return Status::failure("table_assembly.standing_max_elongation must be >= 1, got " +
                           core::format_number(standing_max_elongation));
  return recognition().validate();
}

assembly::RecognitionOptions TableAssemblyOptions::recognition() const {
  assembly::RecognitionOptions o;
  o.hole_pitch = hole_pitch_mm / mm_per_pixel;
  o.axis_tolerance = axis_tolerance_mm / mm_per_pixel;
  o.bolt_reach = bolt_reach_mm / mm_per_pixel;
  return o;
}

Result<TableAssemblyRecognition> table_assembly_cluster(
    const std::vector<ObjectHypothesis>& objects, const TableAssemblyOptions& options) {
  if (auto s = options.validate(); !s)
    return Result<TableAssemblyRecognition>::failure(s.error().message);
  const assembly::RecognitionOptions px = options.recognition();
  TableAssemblyRecognition out;
  std::vector<HullShape> shapes;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectHypothesis& h = objects[i];
    assembly::RecognisedPart r;
    r.part = {h.colour, h.type, ""};
    const assembly::PartType* type = assembly::type_of(r.part);
    if (type == nullptr) {
      out.report.push_back("object " + std::to_string(i) + " (" + h.type +
                           ") is no catalogue part and is left out");
      continue;
    }
    const HullShape s = hull_shape(h);
    r.confidence = h.confidence;
    r.x = s.centroid.x;
    r.y = s.centroid.y;
    r.axis_x = s.axis.x;
    r.axis_y = s.axis.y;
    if (type->function == assembly::PartFunction::bolt) {
      if (s.elongation < options.standing_max_elongation) {
        r.standing = true;
        out.report.push_back("object " + std::to_string(i) + " (" + h.type +
                             ") stands: elongation " + core::format_number(s.elongation));
      } else {
        const auto [head, axis] = head_end(h, s);
        out.report.push_back("object " + std::to_string(i) + " (" + h.type + ") lies: elongation " +
                             core::format_number(s.elongation));
        r.x = head.x;
        r.y = head.y;
        r.axis_x = axis.x;
        r.axis_y = axis.y;
      }
    } else if (type->function == assembly::PartFunction::misc && type->holes > 1) {
      const cv::Point2d c = bar_centre_on_grid(h, s, type->holes, px.hole_pitch);
      r.x = c.x;
      r.y = c.y;
    }
    out.cluster.parts.push_back(std::move(r));
    out.from.push_back(static_cast<int>(i));
    shapes.push_back(s);
  }
  // The parts under each standing bolt: at its head, nut parts last, larger seen areas first.
  const int n = static_cast<int>(out.cluster.parts.size());
  std::vector<bool> moved(n, false);
  for (int b = 0; b < n; ++b) {
    const assembly::RecognisedPart bolt = out.cluster.parts[b];
    if (!bolt.standing) continue;
    const cv::Point2d head(bolt.x, bolt.y);
    std::vector<int> under;
    for (int p = 0; p < n; ++p) {
      if (p == b ||
          assembly::function_of(out.cluster.parts[p].part) == assembly::PartFunction::bolt)
        continue;
      const auto& hull = objects[out.from[p]].hull;
      const double inside = hull.size() >= 3 ? cv::pointPolygonTest(hull, head, true)
                                             : -cv::norm(shapes[p].centroid - head);
      if (inside >= -px.axis_tolerance) under.push_back(p);
    }
    std::stable_sort(under.begin(), under.end(), [&](int x, int y) {
      const bool nx =
          assembly::function_of(out.cluster.parts[x].part) == assembly::PartFunction::nut;
      const bool ny =
          assembly::function_of(out.cluster.parts[y].part) == assembly::PartFunction::nut;
      if (nx != ny) return ny;
      return shapes[x].area > shapes[y].area;
    });
    for (std::size_t k = 0; k < under.size(); ++k) {
      assembly::RecognisedPart& r = out.cluster.parts[under[k]];
      r.layer = static_cast<int>(k);
      const assembly::PartType* type = assembly::type_of(r.part);
      if (!moved[under[k]]) {
        if (type->function == assembly::PartFunction::misc && type->holes > 1) {
          // The bar's hole nearest the head goes under it.
          const cv::Point2d axis(r.axis_x, r.axis_y);
          const double along = (head - cv::Point2d(r.x, r.y)).dot(axis);
          const int hole = std::clamp(
              static_cast<int>(std::lround(along / px.hole_pitch + (type->holes - 1) / 2.0)), 0,
              type->holes - 1);
          const cv::Point2d c = head - hole_offset(hole, type->holes, px.hole_pitch) * axis;
          r.x = c.x;
          r.y = c.y;
        } else {
          r.x = head.x;
          r.y = head.y;
        }
        moved[under[k]] = true;
      }
      out.report.push_back("object " + std::to_string(out.from[under[k]]) + " (" + r.part.type +
                           ") lies under standing bolt object " + std::to_string(out.from[b]) +
                           ", layer " + std::to_string(k));
    }
  }
  return out;
}

Result<TableAssemblyRecognition> recognise_table_assembly(
    const std::vector<ObjectHypothesis>& objects, const TableAssemblyOptions& options) {
  auto out = table_assembly_cluster(objects, options);
  if (!out) return out;
  auto r = assembly::recognise(out->cluster, options.recognition());
  if (!r) return Result<TableAssemblyRecognition>::failure(r.error().message);
  out.value().recognition = std::move(r).value();
  return out;
}

}  // namespace werkbank::perception
