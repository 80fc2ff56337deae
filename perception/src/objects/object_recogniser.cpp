// Object recognition on table images (object_recogniser.hpp, thesis p. 36-38, §7.3).
#include "werkbank/perception/objects/object_recogniser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <opencv2/objdetect.hpp>
#include <set>
#include <tuple>

#include "contour_elements.hpp"
#include "focus_points.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/perception/objects/object_judgement.hpp"

namespace werkbank::perception {
namespace {

constexpr int kLevels = 32;  // colour quantisation per channel (5 bits)
constexpr int kBins = kLevels * kLevels * kLevels;
constexpr int kFeatures = 23;  // shape, head and texture features
// The appearance features: a histogram of oriented gradients (Dalal & Triggs) of the grey
// patch under the area's minimum rectangle, turned so its long side is horizontal and scaled to
// kPatch (cells of 8, blocks of 2 x 2 cells, 9 unsigned orientations: 5 x 2 blocks x 36).
const cv::Size kPatch(48, 24);
constexpr int kAppearanceFeatures = 360;
const char* const kNone = "";  // the classifier's "not an object" class

int bin_of(const cv::Vec3b& p) {
  return (p[0] >> 3) * kLevels * kLevels + (p[1] >> 3) * kLevels + (p[2] >> 3);
}

// 3 x 3 x 3 box smoothing of a histogram (so a colour seen in training covers its neighbours).
std::vector<float> smooth(const std::vector<float>& h) {
  std::vector<float> a(h.size()), b(h.size());
  const int strides[3] = {kLevels * kLevels, kLevels, 1};
  const std::vector<float>* in = &h;
  std::vector<float>* bufs[3] = {&a, &b, &a};
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float>& out = *bufs[axis];
    const int s = strides[axis];
    for (int i = 0; i < kBins; ++i) {
      const int c = (i / s) % kLevels;
      float v = (*in)[static_cast<std::size_t>(i)];
      if (c > 0) v += (*in)[static_cast<std::size_t>(i - s)];
      if (c < kLevels - 1) v += (*in)[static_cast<std::size_t>(i + s)];
      out[static_cast<std::size_t>(i)] = v;
    }
    in = &out;
  }
  return *in;
}

// One elementary or merged area at processing resolution.
struct Area {
  int colour = -1;
  int independent = -1;
  cv::Mat mask;  // CV_8U, bounding-rect sized
  cv::Rect box;  // processing pixels
  int pixels = 0;
};

struct Segmentation {
  cv::Mat classes;      // CV_32S colour class per pixel, -1 table
  cv::Mat independent;  // CV_32S independent area per pixel, 0 table
  std::vector<Area> areas;
};

Area union_of(const Area& a, const Area& b) {
  Area u;
  u.colour = a.colour;
  u.independent = a.independent;
  u.box = a.box | b.box;
  u.mask = cv::Mat::zeros(u.box.size(), CV_8U);
  a.mask.copyTo(u.mask(cv::Rect(a.box.tl() - u.box.tl(), a.box.size())), a.mask);
  b.mask.copyTo(u.mask(cv::Rect(b.box.tl() - u.box.tl(), b.box.size())), b.mask);
  u.pixels = a.pixels + b.pixels;
  return u;
}

// Shape features of an area, the holes found inside it (centres in processing pixels) and
// its convex hull.
struct Described {
  std::array<float, kFeatures> features{};
  std::vector<float> appearance;  // kAppearanceFeatures values, or empty (not asked for)
  std::vector<float> contour;     // kContourFeatures values, or empty (not asked for)
  std::vector<cv::Point2d> holes;
  double hole_radius = 0;
  std::vector<cv::Point> hull;
  cv::Point2d centre;
  cv::Rect box;  // of the described mask
};

// The shape of a head around the thickest point of a mask (the focus point: the centre of its
// largest inscribed circle, holes filled), at the image's own resolution.
struct HeadShape {
  // The distance to the rim along 36 rays that end within 1.5 inscribed radii: the magnitude
  // of their 6-fold Fourier component over their mean. A hexagon gives about 0.03-0.07, a
  // circle about 0.
  double sixfold = 0;
  // The longest of those rays over the shortest: the circumscribed over the inscribed circle
  // (a hexagon 1/cos 30° = 1.15, a circle 1).
  double circum_over_inscribed = 0;
  // The dark mark nearest the focus point within the inscribed circle (a round head's slot, a
  // hexagon head's hexagonal socket): the square root of its second moments' smaller over
  // larger eigenvalue (a slot about 0.2, a hexagon about 1), and its area over the inscribed
  // circle's; 0 without such a mark.
  double inner_aspect = 0, inner_area = 0;
};

HeadShape head_shape(const cv::Mat& padded_mask, const cv::Mat& grey) {
  HeadShape h;
  cv::Mat filled = padded_mask.clone();
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(padded_mask.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(filled, outer, -1, cv::Scalar(255), cv::FILLED);
  cv::Mat dist;
  cv::distanceTransform(filled, dist, cv::DIST_L2, 3);
  double r_in = 0;
  cv::Point c;
  cv::minMaxLoc(dist, nullptr, &r_in, nullptr, &c);
  if (r_in < 3) return h;
  double re = 0, im = 0, sum = 0, r_min = 1e9, r_max = 0;
  int n = 0;
  for (int k = 0; k < 36; ++k) {
    const double a = k * 3.14159265358979 / 18;
    const double dx = std::cos(a), dy = std::sin(a);
    double r = r_in * 0.8;
    while (r < 1.5 * r_in) {
      const int x = static_cast<int>(std::lround(c.x + r * dx)),
                y = static_cast<int>(std::lround(c.y + r * dy));
      if (x < 0 || y < 0 || x >= filled.cols || y >= filled.rows || !filled.at<std::uint8_t>(y, x))
        break;
      r += 0.25;
    }
    if (r >= 1.5 * r_in) continue;  // into the thread or a longer limb
    re += r * std::cos(6 * a);
    im += r * std::sin(6 * a);
    sum += r;
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
    ++n;
  }
  if (n >= 18 && sum > 0) {
    h.sixfold = std::hypot(re, im) / sum;
    h.circum_over_inscribed = r_max / r_min;
  }
  // The dark mark at the head's centre, in the grey image (the renderer and the real parts
  // draw it darker than the body, so the colour mask need not show it as a hole): the pixels
  // within 0.85 inscribed radii of the focus point darker than 0.6 times their median, and of
  // those the connected blob nearest the focus point.
  if (grey.empty()) return h;
  const double r_mark = 0.85 * r_in;
  cv::Mat disk = cv::Mat::zeros(filled.size(), CV_8U);
  cv::circle(disk, c, static_cast<int>(std::lround(r_mark)), cv::Scalar(255), cv::FILLED);
  disk &= filled;
  std::vector<std::uint8_t> values;
  for (int y = 0; y < disk.rows; ++y)
    for (int x = 0; x < disk.cols; ++x)
      if (disk.at<std::uint8_t>(y, x)) values.push_back(grey.at<std::uint8_t>(y, x));
  if (values.size() < 9) return h;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const double median = values[values.size() / 2];
  cv::Mat dark = (grey < 0.6 * median) & disk;
  cv::Mat labels, stats, centroids;
  const int n_blobs = cv::connectedComponentsWithStats(dark, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  double nearest = r_mark;
  for (int i = 1; i < n_blobs; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < 3) continue;
    const double d = std::hypot(centroids.at<double>(i, 0) - c.x, centroids.at<double>(i, 1) - c.y);
    if (d < nearest) {
      nearest = d;
      best = i;
    }
  }
  if (best < 0) return h;
  const cv::Moments m = cv::moments(labels == best, true);
  const double mu20 = m.mu20 / m.m00, mu02 = m.mu02 / m.m00, mu11 = m.mu11 / m.m00;
  const double common = std::sqrt(4 * mu11 * mu11 + (mu20 - mu02) * (mu20 - mu02));
  const double l_max = (mu20 + mu02 + common) / 2, l_min = (mu20 + mu02 - common) / 2;
  h.inner_aspect = l_max > 0 ? std::sqrt(std::max(0.0, l_min) / l_max) : 0;
  h.inner_area = m.m00 / (3.14159265358979 * r_in * r_in);
  return h;
}

// The studs of a toy brick, or any texture whose size is a share of the part's: the grey
// patch scaled so the area's short side is 32 pixels, and there the mean scale-normalised
// Laplacian-of-Gaussian magnitude inside the (eroded) mask at two blob sizes, 0.3 and 0.6 of
// the short side (the stud of a two-wide brick against that of a one-wide one). Independent
// of the camera's distance. Returns {small, large, small / (small + large)}.
std::array<double, 3> texture_scales(const cv::Mat& grey, const cv::Mat& mask, double short_side) {
  std::array<double, 3> out{0, 0, 0};
  if (grey.empty() || short_side < 4) return out;
  const double q = 32.0 / short_side;
  cv::Mat g, m;
  cv::resize(grey, g, cv::Size(), q, q, q < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::resize(mask, m, g.size(), 0, 0, cv::INTER_NEAREST);
  cv::erode(m, m, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  if (cv::countNonZero(m) < 16) return out;
  g.convertTo(g, CV_32F, 1.0 / 255);
  const double diameters[2] = {0.3 * 32, 0.6 * 32};
  for (int k = 0; k < 2; ++k) {
    const double sigma = diameters[k] / (2 * std::sqrt(2.0));
    cv::Mat blurred, lap;
    cv::GaussianBlur(g, blurred, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
    cv::Laplacian(blurred, lap, CV_32F);
    out[static_cast<std::size_t>(k)] = sigma * sigma * cv::mean(cv::abs(lap), m)[0];
  }
  const double sum = out[0] + out[1];
  out[2] = sum > 0 ? out[0] / sum : 0;
  return out;
}

// The appearance of a part whatever its orientation and distance: the grey patch under `rect`
// (in `full`'s pixels) turned and scaled to kPatch with its long side horizontal, and its
// histogram of oriented gradients summed with that of the patch turned by 180 degrees (a
// rectangle's long side has two directions; unsigned orientations keep their bins under the
// half turn, so the sum is the same for either).
std::vector<float> appearance(const cv::Mat& full, const cv::RotatedRect& rect) {
  std::vector<float> out(static_cast<std::size_t>(kAppearanceFeatures), 0.f);
  if (full.empty() || rect.size.width < 2 || rect.size.height < 2) return out;
  cv::Point2f p[4];  // bottom left, top left, top right, bottom right (the rect's own frame)
  rect.points(p);
  const float w = static_cast<float>(kPatch.width), h = static_cast<float>(kPatch.height);
  const cv::Point2f to[3] = {{0, 0}, {w, 0}, {0, h}};
  const cv::Point2f from[3] = {rect.size.width >= rect.size.height ? p[1] : p[0],
                               rect.size.width >= rect.size.height ? p[2] : p[1],
                               rect.size.width >= rect.size.height ? p[0] : p[3]};
  cv::Mat patch, grey;
  cv::warpAffine(full, patch, cv::getAffineTransform(from, to), kPatch, cv::INTER_LINEAR,
                 cv::BORDER_REPLICATE);
  if (patch.channels() == 3)
    cv::cvtColor(patch, grey, cv::COLOR_BGR2GRAY);
  else
    grey = patch;
  static const cv::HOGDescriptor hog(kPatch, cv::Size(16, 16), cv::Size(8, 8), cv::Size(8, 8), 9);
  std::vector<float> a, b;
  hog.compute(grey, a);
  cv::Mat turned;
  cv::rotate(grey, turned, cv::ROTATE_180);
  hog.compute(turned, b);
  for (std::size_t k = 0; k < out.size() && k < a.size() && k < b.size(); ++k) out[k] = a[k] + b[k];
  return out;
}

// `full` is the image the area's box refers to (empty: no grey-level features).
// The contour features (contour_elements.hpp) of an area given in `full`'s pixels: from the grey
// image around its box (4 px more on each side), `main_axis_degrees` its long side's direction.
std::vector<float> contour_cue(const Area& a, const cv::Mat& full, double main_axis_degrees) {
  std::vector<float> out(static_cast<std::size_t>(kContourFeatures), 0.f);
  const cv::Rect around =
      (a.box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, full.cols, full.rows);
  if (around.area() == 0) return out;
  cv::Mat grey, mask = cv::Mat::zeros(around.size(), CV_8U);
  cv::cvtColor(full(around), grey, cv::COLOR_BGR2GRAY);
  a.mask.copyTo(mask(cv::Rect(a.box.tl() - around.tl(), a.box.size())));
  const auto f = contour_features(contour_elements(grey, mask), mask, main_axis_degrees);
  std::copy(f.begin(), f.end(), out.begin());
  return out;
}

Described describe(const Area& a, int colour_count, const cv::Mat& full, bool texture,
                   bool appearance_features, bool contour_features) {
  Described d;
  cv::Mat padded;
  cv::copyMakeBorder(a.mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(padded, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  std::vector<cv::Point> all;
  double perimeter = 0, outer_area = 0, hole_area = 0, largest_hole = 0, largest_hole_aspect = 0;
  const cv::Point offset = a.box.tl() - cv::Point(1, 1);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double area = cv::contourArea(contours[i]);
    if (hierarchy[i][3] < 0) {  // outer
      perimeter += cv::arcLength(contours[i], true);
      outer_area += area;
      for (const auto& p : contours[i]) all.push_back(p + offset);
    } else if (area >= 2) {  // a hole
      hole_area += area;
      if (area > largest_hole) {
        largest_hole = area;
        const cv::RotatedRect hr = cv::minAreaRect(contours[i]);
        largest_hole_aspect = std::min(hr.size.width, hr.size.height) /
                              std::max(1e-6f, std::max(hr.size.width, hr.size.height));
      }
      const cv::Moments m = cv::moments(contours[i]);
      if (m.m00 > 0)
        d.holes.push_back(cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) + cv::Point2d(offset));
      d.hole_radius += std::sqrt(area / 3.14159);
    }
  }
  if (!d.holes.empty()) d.hole_radius /= static_cast<double>(d.holes.size());
  d.box = a.box;
  if (all.size() >= 3) cv::convexHull(all, d.hull);
  const double hull_area = d.hull.size() >= 3 ? cv::contourArea(d.hull) : 1.0;
  const cv::RotatedRect r = all.size() >= 3 ? cv::minAreaRect(all) : cv::RotatedRect();
  const double long_side = std::max(r.size.width, r.size.height);
  const double short_side = std::min(r.size.width, r.size.height);
  const cv::Moments m = cv::moments(a.mask, true);
  double hu[7] = {0};
  cv::HuMoments(m, hu);
  d.centre = m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) + cv::Point2d(a.box.tl())
                       : cv::Point2d(a.box.x + a.box.width / 2.0, a.box.y + a.box.height / 2.0);
  const auto logabs = [](double v) {
    return static_cast<float>(-std::copysign(1.0, v) * std::log10(std::abs(v) + 1e-12));
  };
  auto& f = d.features;
  f[0] = static_cast<float>(a.pixels);
  f[1] = static_cast<float>(perimeter);
  f[2] = static_cast<float>(long_side);
  f[3] = static_cast<float>(short_side);
  f[4] = static_cast<float>(long_side > 0 ? short_side / long_side : 0);
  f[5] = static_cast<float>(r.size.area() > 0 ? a.pixels / r.size.area() : 0);
  f[6] = static_cast<float>(a.pixels / std::max(1.0, hull_area));
  f[7] = static_cast<float>(d.holes.size());
  f[8] = static_cast<float>(hole_area / std::max(1.0, outer_area));
  f[9] = static_cast<float>(perimeter > 0 ? 4 * 3.14159 * outer_area / (perimeter * perimeter) : 0);
  f[10] = logabs(hu[0]);
  f[11] = logabs(hu[1]);
  f[12] = logabs(hu[2]);
  f[13] = static_cast<float>(a.colour) / std::max(1, colour_count);
  f[14] = static_cast<float>(largest_hole_aspect);
  f[15] = static_cast<float>(largest_hole / std::max(1.0, outer_area));
  cv::Mat grey;
  if (!full.empty() && (a.box & cv::Rect(0, 0, full.cols, full.rows)) == a.box) {
    cv::cvtColor(full(a.box), grey, cv::COLOR_BGR2GRAY);
    cv::copyMakeBorder(grey, grey, 1, 1, 1, 1, cv::BORDER_CONSTANT, 255);
  }
  const HeadShape head = head_shape(padded, grey);
  f[16] = static_cast<float>(head.sixfold);
  f[17] = static_cast<float>(head.circum_over_inscribed);
  f[18] = static_cast<float>(head.inner_aspect);
  f[19] = static_cast<float>(head.inner_area);
  if (texture && !grey.empty()) {
    const auto t =
        texture_scales(grey(cv::Rect(1, 1, a.box.width, a.box.height)), a.mask, short_side);
    for (std::size_t k = 0; k < t.size(); ++k) f[20 + k] = static_cast<float>(t[k]);
  }
  if (appearance_features) d.appearance = appearance(full, r);
  if (contour_features) {
    if (!grey.empty())
      d.contour = contour_cue(a, full, r.size.width >= r.size.height ? r.angle : r.angle + 90);
    else
      d.contour.assign(static_cast<std::size_t>(kContourFeatures), 0.f);
  }
  return d;
}

cv::Rect scale_rect(const cv::Rect& r, double s) {
  return cv::Rect(
      cv::Point(static_cast<int>(std::floor(r.x * s)), static_cast<int>(std::floor(r.y * s))),
      cv::Point(static_cast<int>(std::ceil(r.br().x * s)),
                static_cast<int>(std::ceil(r.br().y * s))));
}

}  // namespace

Status ObjectRecogniserOptions::validate() const {
  if (processing_width < 32)
    return Error{"objects.processing_width must be >= 32, got " + std::to_string(processing_width)};
  if (!(colour_posterior > 0 && colour_posterior <= 1))
    return Error{"objects.colour_posterior must be in (0,1], got " +
                 std::to_string(colour_posterior)};
  if (min_area < 1) return Error{"objects.min_area must be >= 1, got " + std::to_string(min_area)};
  if (mean_shift_levels < 0) return Error{"objects.mean_shift_levels must be >= 0"};
  if (forest_trees < 1 || forest_depth < 1)
    return Error{"objects.forest_trees and forest_depth must be >= 1"};
  if (!(judgement_weight >= 0))
    return Error{"objects.judgement_weight must be >= 0, got " + std::to_string(judgement_weight)};
  if (part_weight < 0)
    return Error{"objects.part_weight must be >= 0, got " + std::to_string(part_weight)};
  if (!(part_min_confidence > 0 && part_min_confidence <= 1))
    return Error{"objects.part_min_confidence must be in (0,1], got " +
                 std::to_string(part_min_confidence)};
  if (focus_min_radius < 1)
    return Error{"objects.focus_min_radius must be >= 1, got " + std::to_string(focus_min_radius)};
  return ok_status();
}

Result<std::vector<Expectation>> expectations_from_assembly(std::string_view notation) {
  auto a = assembly::parse_assembly(notation);
  if (!a) return Error{"expectation '" + std::string(notation) + "': " + a.error().message};
  std::vector<Expectation> out;
  for (const auto& p : a->parts()) out.push_back({p.type, p.colour});
  return out;
}

struct ObjectRecogniser::Impl {
  ObjectRecogniserOptions options;
  std::vector<std::string> colours, types;  // types: the forest's classes 0..n-1; n = none
  cv::Mat lut_class;                        // 1 x kBins CV_32S: colour class or -1
  cv::Ptr<cv::ml::RTrees> forest;
  // With the appearance features: a second forest over them alone, a cue of its own; an
  // area's class probabilities are the mean of the two forests' (voting, p. 38).
  cv::Ptr<cv::ml::RTrees> appearance_forest;
  // With the contour features (p. 37, contour_elements.hpp): a forest over them alone, another
  // cue averaged with the others.
  cv::Ptr<cv::ml::RTrees> contour_forest;
  // Baseline: per colour, (type, mean area in processing pixels) seen in training.
  std::vector<std::vector<std::pair<int, double>>> baseline_areas;
  // With the part detector (p. 37): a forest over the patches around focus points
  // (focus_features; classes types..., none) and, per type, the half side of its typical box
  // (the median of the labelled boxes' longer sides over two, processing pixels).
  cv::Ptr<cv::ml::RTrees> part_forest;
  std::vector<int> part_half_sizes;

  // The focus points of one image with the part detector's class probabilities, and whether
  // each lies in an area whose hypothesis survived (then it has voted there).
  struct Parts {
    std::vector<FocusPoint> points;
    std::vector<std::vector<double>> probs;
    std::vector<bool> placed;
  };

  cv::Mat focus_samples(const cv::Mat& classes, const std::vector<FocusPoint>& points) const {
    cv::Mat x(static_cast<int>(points.size()), kFocusFeatures, CV_32F);
    for (int i = 0; i < x.rows; ++i) {
      const auto f = focus_features(classes, points[static_cast<std::size_t>(i)],
                                    static_cast<int>(colours.size()));
      std::copy(f.begin(), f.end(), x.ptr<float>(i));
    }
    return x;
  }

  Parts detect_parts(const cv::Mat& classes) const {
    Parts parts;
    if (!part_forest || (options.part_weight <= 0 && !options.part_objects)) return parts;
    parts.points =
        find_focus_points(classes, static_cast<int>(colours.size()), options.focus_min_radius);
    if (parts.points.empty()) return parts;
    parts.probs.assign(parts.points.size(), std::vector<double>(types.size() + 1, 0.0));
    add_votes(*part_forest, focus_samples(classes, parts.points), 1.0, parts.probs);
    parts.placed.assign(parts.points.size(), false);
    return parts;
  }

  const char* type_name(std::size_t c) const { return c < types.size() ? types[c].c_str() : kNone; }

  // The part hypotheses of the focus points inside `area` (of its colour, on its mask), their
  // class probabilities averaged and weighted by part_weight, as evidences of `h` (after the
  // region classifier's: a tie goes to the hybrid recogniser, p. 38). Returns those points.
  std::vector<std::size_t> add_part_evidences(ObjectHypothesis& h, const Area& area,
                                              const Parts& parts) const {
    std::vector<std::size_t> inside;
    std::vector<double> mean(types.size() + 1, 0.0);
    for (std::size_t k = 0; k < parts.points.size(); ++k) {
      const FocusPoint& p = parts.points[k];
      if (p.colour != area.colour || !area.box.contains(p.at) ||
          !area.mask.at<std::uint8_t>(p.at - area.box.tl()))
        continue;
      inside.push_back(k);
      for (std::size_t c = 0; c < mean.size(); ++c) mean[c] += parts.probs[k][c];
    }
    if (inside.empty() || options.part_weight <= 0) return inside;
    for (std::size_t c = 0; c < mean.size(); ++c)
      if (mean[c] > 0)
        h.evidences.emplace_back(
            type_name(c), options.part_weight * mean[c] / static_cast<double>(inside.size()));
    return inside;
  }

  // Focus points in no area whose hypothesis survived (an area rejected as "none", one too
  // small for the segmentation, a part under the arm) as objects of their own, most probable
  // first: the best part type at least part_min_confidence, its box the point's blob of its
  // colour within the type's typical size, not inside a reported object of its colour.
  void add_part_objects(std::vector<ObjectHypothesis>& out, const Parts& parts,
                        const Segmentation& seg, double scale, cv::Size image) const {
    if (!options.part_objects) return;
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < parts.points.size(); ++k) {
      if (parts.placed[k]) continue;
      const auto& p = parts.probs[k];
      const double best = *std::max_element(p.begin(), p.end() - 1);
      if (best >= options.part_min_confidence && best > p.back()) order.emplace_back(best, k);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [best, k] : order) {
      const FocusPoint& point = parts.points[k];
      const auto& p = parts.probs[k];
      const auto type =
          static_cast<std::size_t>(std::max_element(p.begin(), p.end() - 1) - p.begin());
      const std::string& colour = colours[static_cast<std::size_t>(point.colour)];
      const cv::Point2d at((point.at.x + 0.5) / scale, (point.at.y + 0.5) / scale);
      const bool covered = std::any_of(out.begin(), out.end(), [&](const ObjectHypothesis& o) {
        return o.colour == colour && cv::Rect2d(o.box).contains(at);
      });
      if (covered) continue;
      const int half = type < part_half_sizes.size() ? part_half_sizes[type] : kFocusPatchRadius;
      ObjectHypothesis h;
      h.colour = colour;
      h.box = scale_rect(focus_part_box(seg.classes, point, half), 1.0 / scale) &
              cv::Rect(0, 0, image.width, image.height);
      if (h.box.area() == 0) continue;
      h.centre = cv::Point2d(h.box.x + h.box.width / 2.0, h.box.y + h.box.height / 2.0);
      h.hull = {h.box.tl(), cv::Point(h.box.br().x, h.box.y), h.box.br(),
                cv::Point(h.box.x, h.box.br().y)};
      h.independent_area = seg.independent.at<int>(point.at);
      for (std::size_t c = 0; c < p.size(); ++c)
        if (p[c] > 0) h.evidences.emplace_back(type_name(c), p[c]);
      if (!vote(h) || h.type == kNone || h.confidence < options.min_confidence) continue;
      out.push_back(std::move(h));
    }
  }

  double scale_for(const cv::Mat& bgr) const {
    return bgr.cols > options.processing_width
               ? options.processing_width / static_cast<double>(bgr.cols)
               : 1.0;
  }

  cv::Mat prepare(const cv::Mat& bgr, double scale, bool mean_shift) const {
    cv::Mat small;
    if (scale < 1)
      cv::resize(bgr, small, cv::Size(), scale, scale, cv::INTER_AREA);
    else
      small = bgr.clone();
    if (mean_shift && options.mean_shift_colour > 0) {
      cv::Mat filtered;
      cv::pyrMeanShiftFiltering(small, filtered, options.mean_shift_spatial,
                                options.mean_shift_colour, options.mean_shift_levels);
      return filtered;
    }
    return small;
  }

  cv::Mat classify(const cv::Mat& small) const {
    cv::Mat classes(small.size(), CV_32S);
    const int* lut = lut_class.ptr<int>();
    for (int y = 0; y < small.rows; ++y) {
      const auto* in = small.ptr<cv::Vec3b>(y);
      int* out = classes.ptr<int>(y);
      for (int x = 0; x < small.cols; ++x) out[x] = lut[bin_of(in[x])];
    }
    return classes;
  }

  Segmentation segment(const cv::Mat& small, bool clean) const {
    Segmentation s;
    s.classes = classify(small);
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
    cv::Mat fg = s.classes >= 0;
    if (clean) cv::morphologyEx(fg, fg, cv::MORPH_CLOSE, kernel);
    cv::connectedComponents(fg, s.independent, 8, CV_32S);
    for (int c = 0; c < static_cast<int>(colours.size()); ++c) {
      cv::Mat m = s.classes == c;
      if (clean) cv::morphologyEx(m, m, cv::MORPH_OPEN, kernel);
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
      for (int i = 1; i < n; ++i) {
        const int pixels = stats.at<int>(i, cv::CC_STAT_AREA);
        if (pixels < options.min_area) continue;
        Area a;
        a.colour = c;
        a.pixels = pixels;
        a.box = cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        a.mask = labels(a.box) == i;
        // The independent area: the one at one of its pixels.
        cv::Point at;
        cv::minMaxLoc(a.mask, nullptr, nullptr, nullptr, &at);
        a.independent = s.independent.at<int>(at + a.box.tl());
        s.areas.push_back(std::move(a));
      }
    }
    return s;
  }

  // The area at the image's own resolution: its box's pixels of its colour class (without
  // mean shift) inside its processing mask grown by two pixels. The shape features see the
  // full detail (a bolt's hexagon head, a bar's holes) while segmentation ran small.
  Area refine(const Area& a, const cv::Mat& full, double scale) const {
    if (scale >= 1) return a;
    const cv::Rect r = scale_rect(a.box, 1.0 / scale) & cv::Rect(0, 0, full.cols, full.rows);
    if (r.area() == 0) return a;
    cv::Mat up;
    cv::resize(a.mask, up, r.size(), 0, 0, cv::INTER_NEAREST);
    cv::dilate(up, up, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    cv::Mat crop;
    cv::GaussianBlur(full(r), crop, cv::Size(3, 3), 0);
    cv::Mat m = (classify(crop) == a.colour) & up;
    cv::morphologyEx(m, m, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2, 2)));
    Area out;
    out.colour = a.colour;
    out.independent = a.independent;
    out.pixels = cv::countNonZero(m);
    if (out.pixels == 0) return a;
    const cv::Rect tight = cv::boundingRect(m);
    out.mask = m(tight).clone();
    out.box = tight + r.tl();
    return out;
  }

  Described describe_full(const Area& a, const cv::Mat& full, double scale) const {
    // refine gives the area in `full`'s pixels, or returns it unchanged (at processing
    // resolution: then `full` is only its image when that is the image's own).
    const Area fine = refine(a, full, scale);
    const bool in_full = scale >= 1 || fine.mask.data != a.mask.data;
    return describe(fine, static_cast<int>(colours.size()), in_full ? full : cv::Mat(),
                    options.texture_features, options.appearance_features,
                    options.contour_features);
  }

  // A forest's votes for `samples` (one row per area), as probabilities per class (types...,
  // none), added with `weight` to `out`.
  void add_votes(const cv::ml::RTrees& f, const cv::Mat& samples, double weight,
                 std::vector<std::vector<double>>& out) const {
    cv::Mat votes;
    f.getVotes(samples, votes, 0);
    const int classes = static_cast<int>(types.size()) + 1;
    for (int i = 0; i < samples.rows; ++i) {
      std::vector<double> p(static_cast<std::size_t>(classes), 0.0);
      double total = 0;
      for (int c = 0; c < votes.cols; ++c) {
        const int label = votes.at<int>(0, c);
        const double v = votes.at<int>(i + 1, c);
        if (label >= 0 && label < classes) p[static_cast<std::size_t>(label)] += v;
        total += v;
      }
      auto& o = out[static_cast<std::size_t>(i)];
      for (std::size_t k = 0; k < p.size() && total > 0; ++k) o[k] += weight * p[k] / total;
    }
  }

  // One row per area of the `cols` values that `get` gives (missing values 0).
  template <typename Get>
  static cv::Mat feature_rows(const std::vector<Described>& ds, int cols, Get get) {
    cv::Mat m(static_cast<int>(ds.size()), cols, CV_32F, cv::Scalar(0));
    for (int i = 0; i < m.rows; ++i) {
      const auto& v = get(ds[static_cast<std::size_t>(i)]);
      for (std::size_t k = 0; k < v.size() && k < static_cast<std::size_t>(cols); ++k)
        m.at<float>(i, static_cast<int>(k)) = v[k];
    }
    return m;
  }

  // The votes for areas, as probabilities per class (types..., none): the mean of the forests'
  // the model has (the shape forest's, and the appearance and the contour forest's when
  // trained with them), each a cue of its own.
  std::vector<std::vector<double>> classify_areas(const std::vector<Described>& ds) const {
    if (ds.empty()) return {};
    std::vector<std::vector<double>> out(ds.size(), std::vector<double>(types.size() + 1, 0.0));
    const double w = 1.0 / (1 + (appearance_forest ? 1 : 0) + (contour_forest ? 1 : 0));
    add_votes(*forest,
              feature_rows(
                  ds, kFeatures, [](const Described& d) -> const auto& { return d.features; }),
              w, out);
    if (appearance_forest)
      add_votes(*appearance_forest,
                feature_rows(
                    ds, kAppearanceFeatures,
                    [](const Described& d) -> const auto& { return d.appearance; }),
                w, out);
    if (contour_forest)
      add_votes(
          *contour_forest,
          feature_rows(
              ds, kContourFeatures, [](const Described& d) -> const auto& { return d.contour; }),
          w, out);
    return out;
  }

  // Best object probability less the "none" probability: > 0 for a likely object.
  double object_score(const std::vector<double>& p) const {
    const double none = p.back();
    return *std::max_element(p.begin(), p.end() - 1) - none;
  }

  std::vector<ObjectHypothesis> run(const cv::Mat& bgr, double scale,
                                    const std::vector<Expectation>& expectations) const {
    const cv::Mat small = prepare(bgr, scale, true);
    Segmentation seg = segment(small, true);
    std::vector<Area>& areas = seg.areas;
    std::vector<Described> ds;
    for (const auto& a : areas) ds.push_back(describe_full(a, bgr, scale));
    auto probs = classify_areas(ds);
    // Higher level of the hierarchy: same-coloured elementary areas of one independent area
    // as one object, when the whole is a better object than its parts (greedy by gain).
    std::vector<bool> alive(areas.size(), true);
    for (bool merged = true; merged;) {
      merged = false;
      double best_gain = 0;
      std::size_t bi = 0, bj = 0;
      Area best_union;
      Described best_desc;
      std::vector<double> best_p;
      for (std::size_t i = 0; i < areas.size(); ++i)
        for (std::size_t j = i + 1; j < areas.size(); ++j) {
          if (!alive[i] || !alive[j] || areas[i].colour != areas[j].colour ||
              areas[i].independent != areas[j].independent)
            continue;
          Area u = union_of(areas[i], areas[j]);
          Described d = describe_full(u, bgr, scale);
          auto p = classify_areas({d}).front();
          const double gain = object_score(p) - std::max(0.0, object_score(probs[i])) -
                              std::max(0.0, object_score(probs[j]));
          if (gain > best_gain) {
            best_gain = gain;
            bi = i;
            bj = j;
            best_union = std::move(u);
            best_desc = std::move(d);
            best_p = std::move(p);
          }
        }
      if (best_gain > 0) {
        areas[bi] = std::move(best_union);
        ds[bi] = std::move(best_desc);
        probs[bi] = std::move(best_p);
        alive[bj] = false;
        merged = true;
      }
    }
    Parts parts = detect_parts(seg.classes);
    std::vector<ObjectHypothesis> out;
    for (std::size_t i = 0; i < areas.size(); ++i) {
      if (!alive[i]) continue;
      ObjectHypothesis h;
      h.colour = colours[static_cast<std::size_t>(areas[i].colour)];
      h.box = ds[i].box;
      h.centre = ds[i].centre;
      h.hull = ds[i].hull;
      h.holes = ds[i].holes;
      h.hole_radius = ds[i].hole_radius;
      h.independent_area = areas[i].independent;
      // Evidences of the region classifier, most probable first; "none" is a vote too.
      std::vector<std::pair<double, int>> ranked;
      for (std::size_t c = 0; c < probs[i].size(); ++c)
        if (probs[i][c] > 0) ranked.emplace_back(probs[i][c], static_cast<int>(c));
      std::sort(ranked.rbegin(), ranked.rend());
      for (const auto& [p, c] : ranked)
        h.evidences.emplace_back(
            c < static_cast<int>(types.size()) ? types[static_cast<std::size_t>(c)] : kNone, p);
      const auto voted = add_part_evidences(h, areas[i], parts);
      if (!expectations.empty()) add_expectations(h, expectations, options.expectation_weight);
      if (!vote(h) || h.type == kNone || h.confidence < options.min_confidence) continue;
      for (const std::size_t k : voted) parts.placed[k] = true;
      out.push_back(std::move(h));
    }
    add_part_objects(out, parts, seg, scale, bgr.size());
    apply_geometry_rules(out);
    out.erase(std::remove_if(out.begin(), out.end(), [](const auto& h) { return h.type == kNone; }),
              out.end());
    if (options.judgement) {  // p. 38: competing interpretations (object_judgement.hpp)
      JudgementOptions judging;
      judging.weight = options.judgement_weight;
      judging.hidden_bolts = options.judgement_hidden_bolts;
      judge_interpretations(out, assembly::Catalogue::standard(), judging);
    }
    return out;
  }
};

ObjectRecogniser::ObjectRecogniser(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectRecogniser::ObjectRecogniser(ObjectRecogniser&&) noexcept = default;
ObjectRecogniser& ObjectRecogniser::operator=(ObjectRecogniser&&) noexcept = default;
ObjectRecogniser::~ObjectRecogniser() = default;

const std::vector<std::string>& ObjectRecogniser::colours() const { return impl_->colours; }
const std::vector<std::string>& ObjectRecogniser::types() const { return impl_->types; }
bool ObjectRecogniser::has_part_detector() const { return !impl_->part_forest.empty(); }

Result<ObjectRecogniser> ObjectRecogniser::train(const std::vector<LabelledImage>& images,
                                                 const ObjectRecogniserOptions& options,
                                                 const Progress& progress) {
  if (auto ok = options.validate(); !ok) return ok.error();
  // The forests draw from OpenCV's thread-wide generator: started afresh (at its default state,
  // so the first training of a process is what it always was), a model depends on its images
  // and options only, not on what was trained before it in the same run (a cross-validation's
  // earlier folds).
  cv::theRNG() = cv::RNG();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  std::set<std::string> colour_set, type_set;
  for (const auto& li : images)
    for (const auto& o : li.objects) {
      colour_set.insert(o.colour);
      type_set.insert(o.type);
    }
  if (colour_set.empty()) return Error{"no labelled objects in the training images"};
  impl->colours.assign(colour_set.begin(), colour_set.end());
  impl->types.assign(type_set.begin(), type_set.end());
  const auto index_of = [](const std::vector<std::string>& v, const std::string& s) {
    return static_cast<int>(std::find(v.begin(), v.end(), s) - v.begin());
  };
  const int total = static_cast<int>(images.size());
  // Pass 1: the colour model from the mean-shifted pixels: the table outside every box, each
  // colour inside its boxes.
  std::vector<std::vector<float>> hist(impl->colours.size() + 1, std::vector<float>(kBins, 0.f));
  std::vector<cv::Mat> filtered(images.size());
  std::vector<double> scales(images.size());
  for (std::size_t n = 0; n < images.size(); ++n) {
    const cv::Mat bgr = read_image_as_stored(images[n].image);
    if (bgr.empty()) return Error{"cannot read image " + images[n].image.string()};
    scales[n] = impl->scale_for(bgr);
    filtered[n] = impl->prepare(bgr, scales[n], true);
    cv::Mat owner(filtered[n].size(), CV_32S, cv::Scalar(-1));
    cv::Mat any = cv::Mat::zeros(filtered[n].size(), CV_8U);
    for (const auto& o : images[n].objects) {
      const cv::Rect r = scale_rect(o.box, scales[n]) & cv::Rect(0, 0, owner.cols, owner.rows);
      any(r).setTo(1);
      if (!o.difficult) owner(r).setTo(index_of(impl->colours, o.colour));
    }
    for (int y = 0; y < owner.rows; ++y)
      for (int x = 0; x < owner.cols; ++x) {
        const int b = bin_of(filtered[n].at<cv::Vec3b>(y, x));
        if (!any.at<std::uint8_t>(y, x))
          hist.back()[static_cast<std::size_t>(b)] += 1;
        else if (const int c = owner.at<int>(y, x); c >= 0)
          hist[static_cast<std::size_t>(c)][static_cast<std::size_t>(b)] += 1;
      }
    if (progress) progress(static_cast<int>(n) + 1, 2 * total);
  }
  for (auto& h : hist) h = smooth(h);
  impl->lut_class = cv::Mat(1, kBins, CV_32S, cv::Scalar(-1));
  for (int b = 0; b < kBins; ++b) {
    double sum = 0, best = 0;
    int arg = -1;
    for (std::size_t c = 0; c < hist.size(); ++c) {
      const double v = hist[c][static_cast<std::size_t>(b)];
      sum += v;
      if (c + 1 < hist.size() && v > best) {
        best = v;
        arg = static_cast<int>(c);
      }
    }
    if (arg >= 0 && sum > 0 && best / sum >= options.colour_posterior)
      impl->lut_class.at<int>(0, b) = arg;
  }
  // Pass 2: the regions the segmentation finds (and same-coloured pairs of an independent
  // area), each labelled with the type of the box it matches (IoU >= 0.5, same colour) or none.
  cv::Mat samples, looks, contour_rows, responses, part_samples, part_responses;
  std::vector<std::vector<double>> half_sides(impl->types.size());
  std::map<std::pair<int, int>, std::pair<double, int>> area_sums;  // (colour, type) -> sum, n
  const int none = static_cast<int>(impl->types.size());
  for (std::size_t n = 0; n < images.size(); ++n) {
    const cv::Mat full = read_image_as_stored(images[n].image);
    Segmentation seg = impl->segment(filtered[n], true);
    if (options.part_detector) {
      // A focus point inside a labelled box of its colour is that part (the smallest such
      // box: a part lying on another of its colour), else none; hidden ("difficult") parts
      // count, they are what the detector is for.
      const auto points = find_focus_points(seg.classes, static_cast<int>(impl->colours.size()),
                                            options.focus_min_radius);
      for (const auto& p : points) {
        int label = none, smallest = std::numeric_limits<int>::max();
        for (const auto& o : images[n].objects) {
          const cv::Rect r = scale_rect(o.box, scales[n]);
          if (o.colour == impl->colours[static_cast<std::size_t>(p.colour)] && r.contains(p.at) &&
              r.area() < smallest) {
            smallest = r.area();
            label = index_of(impl->types, o.type);
          }
        }
        part_responses.push_back(label);
      }
      if (!points.empty()) part_samples.push_back(impl->focus_samples(seg.classes, points));
      for (const auto& o : images[n].objects)
        if (!o.difficult)
          half_sides[static_cast<std::size_t>(index_of(impl->types, o.type))].push_back(
              std::max(o.box.width, o.box.height) * scales[n] / 2);
    }
    std::vector<Area> candidates = seg.areas;
    for (std::size_t i = 0; i < seg.areas.size(); ++i)
      for (std::size_t j = i + 1; j < seg.areas.size(); ++j)
        if (seg.areas[i].colour == seg.areas[j].colour &&
            seg.areas[i].independent == seg.areas[j].independent)
          candidates.push_back(union_of(seg.areas[i], seg.areas[j]));
    for (const auto& a : candidates) {
      const Described d = impl->describe_full(a, full, scales[n]);
      int label = none;
      double best = 0.5;
      for (const auto& o : images[n].objects) {
        if (o.colour != impl->colours[static_cast<std::size_t>(a.colour)]) continue;
        const double v = box_iou(o.box, d.box);
        if (v >= best) {
          best = v;
          label = index_of(impl->types, o.type);
        }
      }
      samples.push_back(
          cv::Mat(1, kFeatures, CV_32F, const_cast<float*>(d.features.data())).clone());
      if (options.appearance_features)
        looks.push_back(
            cv::Mat(1, kAppearanceFeatures, CV_32F, const_cast<float*>(d.appearance.data()))
                .clone());
      if (options.contour_features)
        contour_rows.push_back(
            cv::Mat(1, kContourFeatures, CV_32F, const_cast<float*>(d.contour.data())).clone());
      responses.push_back(label);
      if (label != none) {
        auto& s = area_sums[{a.colour, label}];
        s.first += a.pixels;
        s.second += 1;
      }
    }
    if (progress) progress(total + static_cast<int>(n) + 1, 2 * total);
  }
  if (samples.rows < 2) return Error{"the training images gave fewer than two regions"};
  const auto grow = [&](const cv::Mat& x, const cv::Mat& y, int tried) {
    auto f = cv::ml::RTrees::create();
    f->setMaxDepth(options.forest_depth);
    f->setMinSampleCount(3);
    f->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.forest_trees, 0));
    f->setActiveVarCount(tried);
    f->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));
    return f;
  };
  impl->forest = grow(samples, responses, 4);
  // The appearance forest tries the usual square root of its features per split (0: OpenCV's
  // default).
  if (options.appearance_features) impl->appearance_forest = grow(looks, responses, 0);
  if (options.contour_features) impl->contour_forest = grow(contour_rows, responses, 0);
  if (options.part_detector) {
    if (part_samples.rows < 2) return Error{"the training images gave fewer than two focus points"};
    impl->part_forest = grow(part_samples, part_responses, 0);
    for (auto& h : half_sides) {
      std::sort(h.begin(), h.end());
      impl->part_half_sizes.push_back(h.empty() ? kFocusPatchRadius
                                                : static_cast<int>(std::lround(h[h.size() / 2])));
    }
  }
  impl->baseline_areas.assign(impl->colours.size(), {});
  for (const auto& [key, s] : area_sums)
    impl->baseline_areas[static_cast<std::size_t>(key.first)].emplace_back(key.second,
                                                                           s.first / s.second);
  return ObjectRecogniser(std::move(impl));
}

Status ObjectRecogniser::save(const std::filesystem::path& path) const {
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Error{"cannot write " + path.string()};
    fs << "format"
       << "werkbank-objects/2";
    fs << "texture_features" << (impl_->options.texture_features ? 1 : 0);
    fs << "appearance_features" << (impl_->options.appearance_features ? 1 : 0);
    fs << "contour_features" << (impl_->options.contour_features ? 1 : 0);
    fs << "colours" << impl_->colours;
    fs << "types" << impl_->types;
    cv::Mat lut8;
    impl_->lut_class.convertTo(lut8, CV_8S);
    fs << "colour_lut" << lut8;
    fs << "baseline"
       << "[";
    for (std::size_t c = 0; c < impl_->baseline_areas.size(); ++c)
      for (const auto& [t, a] : impl_->baseline_areas[c])
        fs << "{"
           << "colour" << static_cast<int>(c) << "type" << t << "area" << a << "}";
    fs << "]";
    fs << "forest"
       << "{";
    impl_->forest->write(fs);
    fs << "}";
    for (const auto& [name, f] : {std::pair{"appearance_forest", impl_->appearance_forest},
                                  std::pair{"contour_forest", impl_->contour_forest}}) {
      if (!f) continue;
      fs << name << "{";
      f->write(fs);
      fs << "}";
    }
    if (impl_->part_forest) {
      fs << "part_half_sizes" << impl_->part_half_sizes;
      fs << "part_detector"
         << "{";
      impl_->part_forest->write(fs);
      fs << "}";
    }
  } catch (const cv::Exception& e) {
    return Error{"cannot write " + path.string() + ": " + e.what()};
  }
  return ok_status();
}

Result<ObjectRecogniser> ObjectRecogniser::load(const std::filesystem::path& path,
                                                const ObjectRecogniserOptions& options) {
  if (auto ok = options.validate(); !ok) return ok.error();
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  if (!std::filesystem::exists(path)) return Error{"no object model at " + path.string()};
  try {
    cv::FileStorage fs(path.string(), cv::FileStorage::READ);
    if (!fs.isOpened()) return Error{"cannot read object model " + path.string()};
    if (static_cast<std::string>(fs["format"]) != "werkbank-objects/2")
      return Error{
          path.string() +
          ": not a werkbank object model (format werkbank-objects/2; retrain older models)"};
    impl->options.texture_features = static_cast<int>(fs["texture_features"]) != 0;
    impl->options.appearance_features = static_cast<int>(fs["appearance_features"]) != 0;
    fs["colours"] >> impl->colours;
    fs["types"] >> impl->types;
    cv::Mat lut8;
    fs["colour_lut"] >> lut8;
    if (lut8.total() != static_cast<std::size_t>(kBins))
      return Error{path.string() + ": colour_lut must have " + std::to_string(kBins) + " entries"};
    lut8.convertTo(impl->lut_class, CV_32S);
    impl->baseline_areas.assign(impl->colours.size(), {});
    for (const auto& node : fs["baseline"]) {
      const int c = static_cast<int>(node["colour"]);
      if (c < 0 || c >= static_cast<int>(impl->colours.size()))
        return Error{path.string() + ": baseline colour index out of range"};
      impl->baseline_areas[static_cast<std::size_t>(c)].emplace_back(
          static_cast<int>(node["type"]), static_cast<double>(node["area"]));
    }
    impl->forest = cv::ml::RTrees::create();
    impl->forest->read(fs["forest"]);
    if (!impl->forest->isTrained()) return Error{path.string() + ": the forest is not trained"};
    if (impl->forest->getVarCount() != kFeatures)
      return Error{path.string() + ": the forest reads " +
                   std::to_string(impl->forest->getVarCount()) + " features, this build " +
                   std::to_string(kFeatures)};
    // Models written before the contour cue have no flag: 0.
    impl->options.contour_features = static_cast<int>(fs["contour_features"]) != 0;
    for (const auto& [on, flag, what, count, into] :
         {std::tuple{impl->options.appearance_features, "appearance_features", "appearance",
                     kAppearanceFeatures, &impl->appearance_forest},
          std::tuple{impl->options.contour_features, "contour_features", "contour",
                     kContourFeatures, &impl->contour_forest}}) {
      if (!on) continue;
      const cv::FileNode node = fs[std::string(what) + "_forest"];
      *into = cv::ml::RTrees::create();
      if (!node.empty()) (*into)->read(node);
      if (node.empty() || !(*into)->isTrained() || (*into)->getVarCount() != count)
        return Error{path.string() + ": " + flag + " is 1 but the " + what + " forest is " +
                     "missing or does not read " + std::to_string(count) + " features"};
    }
    impl->options.part_detector = !fs["part_detector"].empty();
    if (impl->options.part_detector) {
      impl->part_forest = cv::ml::RTrees::create();
      impl->part_forest->read(fs["part_detector"]);
      fs["part_half_sizes"] >> impl->part_half_sizes;
      if (!impl->part_forest->isTrained() || impl->part_forest->getVarCount() != kFocusFeatures ||
          impl->part_half_sizes.size() != impl->types.size())
        return Error{path.string() + ": the part detector must read " +
                     std::to_string(kFocusFeatures) + " features and part_half_sizes give one " +
                     "size per type"};
    }
  } catch (const cv::Exception& e) {
    return Error{"cannot read object model " + path.string() + ": " + e.what()};
  }
  return ObjectRecogniser(std::move(impl));
}

std::vector<ObjectHypothesis> ObjectRecogniser::recognise(
    const cv::Mat& bgr, const std::vector<Expectation>& expectations) const {
  if (bgr.empty()) return {};
  return impl_->run(bgr, impl_->scale_for(bgr), expectations);
}

std::vector<ObjectHypothesis> ObjectRecogniser::recognise_in(const cv::Mat& bgr,
                                                             cv::Rect area) const {
  area &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (area.area() == 0) return {};
  auto out = impl_->run(bgr(area), impl_->scale_for(bgr), {});
  const cv::Point2d shift(area.tl());
  for (auto& h : out) {
    h.box += area.tl();
    h.centre += shift;
    for (auto& p : h.hull) p += area.tl();
    for (auto& p : h.holes) p += shift;
  }
  return out;
}

std::vector<ObjectHypothesis> ObjectRecogniser::recognise_baseline(const cv::Mat& bgr) const {
  std::vector<ObjectHypothesis> out;
  if (bgr.empty()) return out;
  const double scale = impl_->scale_for(bgr);
  const cv::Mat small = impl_->prepare(bgr, scale, false);
  const Segmentation seg = impl_->segment(small, false);
  for (const auto& a : seg.areas) {
    const auto& known = impl_->baseline_areas[static_cast<std::size_t>(a.colour)];
    if (known.empty()) continue;
    const auto nearest =
        std::min_element(known.begin(), known.end(), [&](const auto& x, const auto& y) {
          return std::abs(x.second - a.pixels) < std::abs(y.second - a.pixels);
        });
    ObjectHypothesis h;
    h.type = impl_->types[static_cast<std::size_t>(nearest->first)];
    h.colour = impl_->colours[static_cast<std::size_t>(a.colour)];
    h.confidence = 1.0;
    h.box = scale_rect(a.box, 1.0 / scale) & cv::Rect(0, 0, bgr.cols, bgr.rows);
    h.centre = cv::Point2d(h.box.x + h.box.width / 2.0, h.box.y + h.box.height / 2.0);
    out.push_back(std::move(h));
  }
  return out;
}

cv::Mat ObjectRecogniser::colour_classes(const cv::Mat& bgr, bool mean_shift) const {
  return impl_->classify(impl_->prepare(bgr, impl_->scale_for(bgr), mean_shift));
}

reasoning::TableFrame table_frame(const std::vector<ObjectHypothesis>& hypotheses, double t,
                                  cv::Size size, double mm_per_pixel) {
  reasoning::TableFrame frame;
  frame.t = t;
  for (const auto& h : hypotheses) {
    reasoning::TableObject o;
    o.type = h.type;
    o.colour = h.colour;
    o.position = {(h.centre.x - size.width / 2.0) * mm_per_pixel,
                  (size.height - h.centre.y) * mm_per_pixel};
    o.confidence = h.confidence;
    frame.objects.push_back(o);
  }
  return frame;
}

}  // namespace werkbank::perception
