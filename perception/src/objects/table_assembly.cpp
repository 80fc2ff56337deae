// Syntactic assembly recognition on table images: the 2.5D mapping (table_assembly.hpp).
#include "werkbank/perception/objects/table_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"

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

namespace {

std::vector<cv::Point2f> hull_points(const ObjectHypothesis& h) {
  std::vector<cv::Point2f> out;
  if (h.hull.size() >= 3) {
    for (const auto& p : h.hull) out.emplace_back(p);
    return out;
  }
  const cv::Rect& b = h.box;
  return {cv::Point2f(b.x, b.y), cv::Point2f(b.br().x, b.y), cv::Point2f(b.br().x, b.br().y),
          cv::Point2f(b.x, b.br().y)};
}

// Whether two hulls overlap or lie within `gap` pixels of each other (a part covered by
// another is seen only up to the other's edge: a bar's hull ends at the head of the bolt
// standing in its end hole).
bool hulls_meet(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, double gap) {
  std::vector<cv::Point2f> both;
  if (cv::intersectConvexConvex(a, b, both) > 0) return true;
  for (const auto& p : a)
    if (cv::pointPolygonTest(b, p, true) >= -gap) return true;
  for (const auto& p : b)
    if (cv::pointPolygonTest(a, p, true) >= -gap) return true;
  return false;
}

}  // namespace

std::vector<std::vector<int>> overlapping_objects(const std::vector<ObjectHypothesis>& objects) {
  constexpr int kGap = 3;  // pixels (2.4 mm at the table camera's 0.8 mm per pixel)
  const int n = static_cast<int>(objects.size());
  std::vector<std::vector<cv::Point2f>> hulls;
  for (const auto& o : objects) hulls.push_back(hull_points(o));
  std::vector<int> root(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) root[static_cast<size_t>(i)] = i;
  const auto find = [&](int i) {
    while (root[static_cast<size_t>(i)] != i) i = root[static_cast<size_t>(i)];
    return i;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (((objects[static_cast<size_t>(i)].box + cv::Size(2 * kGap, 2 * kGap) -
            cv::Point(kGap, kGap)) &
           objects[static_cast<size_t>(j)].box)
                  .area() > 0 &&
          hulls_meet(hulls[static_cast<size_t>(i)], hulls[static_cast<size_t>(j)], kGap))
        root[static_cast<size_t>(find(j))] = find(i);
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    if (group_of[static_cast<size_t>(r)] < 0) {
      group_of[static_cast<size_t>(r)] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<size_t>(group_of[static_cast<size_t>(r)])].push_back(i);
  }
  std::erase_if(groups, [](const std::vector<int>& g) { return g.size() < 2; });
  return groups;
}

reasoning::TableFrame table_frame_with_assemblies(const std::vector<ObjectHypothesis>& objects,
                                                  double t, cv::Size size,
                                                  const TableAssemblyOptions& options) {
  const reasoning::TableFrame parts = table_frame(objects, t, size, options.mm_per_pixel);
  std::vector<bool> in_assembly(objects.size(), false);
  reasoning::TableFrame out;
  out.t = t;
  for (const auto& group : overlapping_objects(objects)) {
    std::vector<ObjectHypothesis> region;
    for (const int i : group) region.push_back(objects[static_cast<size_t>(i)]);
    const auto seen = recognise_table_assembly(region, options);
    if (!seen || !seen->recognition.structure || !seen->recognition.unexplained.empty() ||
        seen->cluster.parts.size() != region.size())
      continue;
    reasoning::TableObject a;
    a.assembly = assembly::print_notation(*seen->recognition.structure);
    for (const int i : group) {
      const auto& p = parts.objects[static_cast<size_t>(i)];
      a.position.x += p.position.x / static_cast<double>(group.size());
      a.position.y += p.position.y / static_cast<double>(group.size());
      a.confidence = std::min(a.confidence, p.confidence);
      in_assembly[static_cast<size_t>(i)] = true;
    }
    out.objects.push_back(a);
  }
  for (size_t i = 0; i < objects.size(); ++i)
    if (!in_assembly[i]) out.objects.push_back(parts.objects[i]);
  return out;
}

}  // namespace werkbank::perception
