// The table camera drawn from a generated scene (table_camera.hpp).
#include "werkbank/sim/table_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/core/enum_words.hpp"

namespace werkbank::sim {
namespace {

constexpr core::EnumWords<TableDifficulty, 3> kDifficultyWords{{{
    {TableDifficulty::easy, "easy"},
    {TableDifficulty::medium, "medium"},
    {TableDifficulty::hard, "hard"},
}}};

constexpr double kPi = 3.14159265358979323846;

// Planar sizes of the parts as the camera sees them lying flat, in mm. The catalogue gives
// the hole counts (bars) and thread lengths (bolts, in baufix units of 5 mm: a bar is 2 units
// = 10 mm thick); the rest follows the baufix parts of the SFB 360 scenario.
constexpr double kUnitMm = 5.0;      // one baufix length unit
constexpr double kHolePitch = 25.0;  // distance of two bar holes
constexpr double kBarWidth = 20.0;
constexpr double kHoleRadius = 4.5;
constexpr double kBoltHeadRadius = 10.0;
constexpr double kBoltThreadWidth = 8.0;
constexpr double kCubeSide = 25.0;

// BGR of the catalogue's colour words under the reference light.
cv::Vec3d colour_bgr(std::string_view colour) {
  if (colour == "red") return {40, 40, 195};
  if (colour == "yellow") return {35, 200, 230};
  if (colour == "blue") return {165, 85, 25};
  if (colour == "green") return {60, 150, 35};
  if (colour == "orange") return {25, 120, 240};
  if (colour == "wood") return {115, 175, 220};
  if (colour == "ivory") return {200, 225, 235};
  if (colour == "purple") return {140, 55, 120};
  return {128, 128, 128};
}

// One part's shape in its own frame (mm, x along the part): filled polygons of the body and
// the dark details drawn on it (holes, thread grooves, a head's slot).
struct Shape {
  std::vector<std::vector<cv::Point2d>> body;
  std::vector<std::vector<cv::Point2d>> dark;
};

std::vector<cv::Point2d> circle(cv::Point2d c, double r, int n = 28) {
  std::vector<cv::Point2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return p;
}

std::vector<cv::Point2d> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A rectangle with half-circle ends (a bar).
std::vector<cv::Point2d> stadium(double length, double width) {
  std::vector<cv::Point2d> p;
  const double r = width / 2, h = length / 2 - r;
  for (int i = 0; i <= 14; ++i) {
    const double a = -kPi / 2 + kPi * i / 14;
    p.push_back({h + r * std::cos(a), r * std::sin(a)});
  }
  for (int i = 0; i <= 14; ++i) {
    const double a = kPi / 2 + kPi * i / 14;
    p.push_back({-h + r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

double thread_length_mm(const assembly::PartType& type) { return type.thread_length * kUnitMm; }

// The shape of a lying part; `standing` draws a bolt seen from above when it stands in a hole
// (its head only).
Shape part_shape(const assembly::PartType& type, bool standing = false) {
  Shape s;
  const std::string& n = type.name;
  if (type.function == assembly::PartFunction::bolt) {
    const bool hex = type.head == "hexagon";
    const auto head =
        hex ? circle({0, 0}, kBoltHeadRadius * 1.1, 6) : circle({0, 0}, kBoltHeadRadius);
    s.body.push_back(head);
    if (!standing) {
      const double len = thread_length_mm(type);
      s.body.push_back(rectangle(kBoltHeadRadius * 0.8, -kBoltThreadWidth / 2,
                                 kBoltHeadRadius + len, kBoltThreadWidth / 2));
      for (double x = kBoltHeadRadius + 3; x < kBoltHeadRadius + len - 1; x += 3.5)
        s.dark.push_back(rectangle(x, -kBoltThreadWidth / 2, x + 1.0, kBoltThreadWidth / 2));
    }
    if (hex)
      s.dark.push_back(circle({0, 0}, 3.0, 6));
    else
      s.dark.push_back(rectangle(-6, -1.2, 6, 1.2));  // the slot
  } else if (n.rfind("bar", 0) == 0) {
    const double length = type.holes * kHolePitch;
    s.body.push_back(stadium(length, kBarWidth));
    for (int h = 0; h < type.holes; ++h)
      s.dark.push_back(circle({(h - (type.holes - 1) / 2.0) * kHolePitch, 0}, kHoleRadius));
  } else if (n == "cube") {
    const double a = kCubeSide / 2;
    s.body.push_back(rectangle(-a, -a, a, a));
    s.dark.push_back(circle({0, 0}, 5.0));
  } else if (n == "rhomb-nut") {
    s.body.push_back({{-16, 0}, {0, -10}, {16, 0}, {0, 10}});
    s.dark.push_back(circle({0, 0}, 3.5));
  } else if (n == "ring") {
    s.body.push_back(circle({0, 0}, 10.0));
    s.dark.push_back(circle({0, 0}, 4.5));
  } else if (n == "felly") {
    // An annular sector of 70 degrees: outer radius 46 mm, inner 32 mm, its hole in the middle.
    std::vector<cv::Point2d> p;
    const double r0 = 32, r1 = 46, half = 35 * kPi / 180;
    for (int i = 0; i <= 16; ++i) {
      const double a = -half + 2 * half * i / 16;
      p.push_back({r1 * std::cos(a) - 39, r1 * std::sin(a)});
    }
    for (int i = 16; i >= 0; --i) {
      const double a = -half + 2 * half * i / 16;
      p.push_back({r0 * std::cos(a) - 39, r0 * std::sin(a)});
    }
    s.body.push_back(p);
    s.dark.push_back(circle({0, 0}, kHoleRadius));
  } else {  // socket: a short cylinder lying on its side, its bore seen at the middle
    s.body.push_back(rectangle(-11, -8, 11, 8));
    s.dark.push_back(circle({0, 0}, 4.0));
  }
  return s;
}

struct Pose {
  double u = 0, v = 0, angle = 0;  // image pixels, radians
};

std::vector<cv::Point> to_image(const std::vector<cv::Point2d>& poly, const Pose& pose,
                                double mm_per_pixel) {
  std::vector<cv::Point> out;
  const double c = std::cos(pose.angle), s = std::sin(pose.angle);
  for (const auto& p : poly) {
    const double x = (c * p.x - s * p.y) / mm_per_pixel + pose.u;
    const double y = (s * p.x + c * p.y) / mm_per_pixel + pose.v;
    // 3 fractional bits (fillPoly's shift): sub-pixel outlines.
    out.push_back({static_cast<int>(std::lround(x * 8)), static_cast<int>(std::lround(y * 8))});
  }
  return out;
}

void fill(cv::Mat& img, const std::vector<std::vector<cv::Point2d>>& polys, const Pose& pose,
          double mm_per_pixel, const cv::Scalar& value) {
  std::vector<std::vector<cv::Point>> pts;
  for (const auto& p : polys) pts.push_back(to_image(p, pose, mm_per_pixel));
  for (const auto& p : pts)
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{p}, value, cv::LINE_8, 3);
}

struct Level {
  int min_parts, max_parts;
  double touching;       // probability that a part is placed touching another
  int max_assemblies;    // per scene
  double assembly_rate;  // probability of each assembly slot
  double hand_rate;
  double light_falloff, white_balance, shadow, noise, blur;
  int jpeg_quality;  // 0: none
  bool textured;
};

Level level_of(TableDifficulty d) {
  switch (d) {
    case TableDifficulty::easy:
      return {3, 6, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.5, 0.0, 0, false};
    case TableDifficulty::medium:
      return {5, 10, 0.3, 1, 0.33, 0.0, 0.2, 0.08, 0.35, 3.0, 0.6, 85, true};
    case TableDifficulty::hard:
      return {7, 12, 0.5, 2, 0.6, 0.5, 0.3, 0.15, 0.45, 5.0, 1.0, 60, true};
  }
  return {};
}

class SceneBuilder {
 public:
  SceneBuilder(const TableCameraOptions& o, int index)
      : o_(o),
        level_(level_of(o.difficulty)),
        rng_(o.seed * 7919ULL + static_cast<std::uint64_t>(index) * 104729ULL + 17),
        catalogue_(assembly::Catalogue::standard()) {
    scene_.image = cv::Mat(o.height, o.width, CV_8UC3);
    scene_.labels = cv::Mat::zeros(o.height, o.width, CV_16U);
    occupied_ = cv::Mat::zeros(o.height, o.width, CV_8U);
    const double s = o.mm_per_pixel;
    scene_.calibration.image_to_table = {s, 0, -o.width / 2.0 * s, 0, -s, o.height * s, 0, 0, 1};
  }

  TableScene build_from(const std::vector<TablePartPlacement>& parts, std::array<double, 2> origin,
                        const std::vector<TableArm>& arms) {
    const double s = o_.mm_per_pixel;
    scene_.calibration.image_to_table = {
        s, 0, -o_.width / 2.0 * s + origin[0], 0, -s, o_.height * s + origin[1], 0, 0, 1};
    draw_table();
    for (const auto& p : parts) {
      const auto* type = catalogue_.find_type(p.type);
      if (!type) continue;
      const Pose pose{(p.table_xy[0] - origin[0]) / s + o_.width / 2.0,
                      o_.height - (p.table_xy[1] - origin[1]) / s, p.angle};
      draw_part(*type, p.colour, part_shape(*type, p.standing), pose, -1);
    }
    const auto pixel = [&](std::array<double, 2> xy) {
      return cv::Point2d((xy[0] - origin[0]) / s + o_.width / 2.0,
                         o_.height - (xy[1] - origin[1]) / s);
    };
    for (const auto& arm : arms) draw_arm(pixel(arm.shoulder_xy), pixel(arm.hand_xy));
    finish_truth();
    apply_camera();
    return std::move(scene_);
  }

  TableScene build() {
    draw_table();
    const int n = uniform_int(level_.min_parts, level_.max_parts);
    for (int a = 0; a < level_.max_assemblies; ++a)
      if (uniform() < level_.assembly_rate) place_assembly();
    int tries = 0;
    while (static_cast<int>(placed_.size()) < n && tries++ < 4 * n) place_single();
    if (uniform() < level_.hand_rate) draw_hand();
    finish_truth();
    apply_camera();
    return std::move(scene_);
  }

 private:
  double uniform(double a = 0, double b = 1) {
    return std::uniform_real_distribution<>(a, b)(rng_);
  }
  int uniform_int(int a, int b) { return std::uniform_int_distribution<>(a, b)(rng_); }

  void draw_table() {
    cv::Mat& img = scene_.image;
    const bool wood = level_.textured && uniform() < 0.5;
    const cv::Vec3d base = wood ? cv::Vec3d(55, 80, 115) : cv::Vec3d(105, 104, 110);
    const double phase = uniform(0, 6.28), freq = uniform(0.02, 0.04);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        double f = 1.0;
        if (wood)  // grain along x, wavering
          f = 1.0 + 0.10 * std::sin(freq * 6 * y + 2.0 * std::sin(0.01 * x + phase)) +
              0.05 * std::sin(0.9 * y + 0.3 * std::sin(0.05 * x));
        else if (level_.textured)  // a woven cloth
          f = 1.0 + 0.05 * ((x / 2 + y / 2) % 2 == 0 ? 1 : -1);
        auto& px = img.at<cv::Vec3b>(y, x);
        for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(base[k] * f);
      }
  }

  // The mask of a shape at a pose (CV_8U, 255 inside).
  cv::Mat mask_of(const Shape& shape, const Pose& pose) const {
    cv::Mat m = cv::Mat::zeros(o_.height, o_.width, CV_8U);
    fill(m, shape.body, pose, o_.mm_per_pixel, cv::Scalar(255));
    return m;
  }

  // Draws one part (shadow, shaded body, dark details) and records its ids.
  int draw_part(const assembly::PartType& type, const std::string& colour, const Shape& shape,
                const Pose& pose, int assembly_index) {
    const cv::Mat m = mask_of(shape, pose);
    cv::Mat& img = scene_.image;
    // Everything below happens near the part: its box grown by the shadow's reach.
    const cv::Rect near = (cv::boundingRect(m) + cv::Size(30, 30) - cv::Point(15, 15)) &
                          cv::Rect(0, 0, img.cols, img.rows);
    if (level_.shadow > 0) {
      cv::Mat shadow;
      const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 4, 0, 1, 5);
      cv::warpAffine(m, shadow, shift, m.size());
      cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), 3.0);
      for (int y = near.y; y < near.br().y; ++y)
        for (int x = near.x; x < near.br().x; ++x) {
          const double a = shadow.at<std::uint8_t>(y, x) / 255.0 * level_.shadow;
          if (a <= 0) continue;
          auto& px = img.at<cv::Vec3b>(y, x);
          for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(px[k] * (1 - a));
        }
    }
    const cv::Vec3d c = colour_bgr(colour) * uniform(0.92, 1.05);
    cv::Mat inner;
    cv::erode(m, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    // Light from the upper left: brighter on that side of the part.
    const double lx = -std::cos(0.8), ly = -std::sin(0.8);
    const int id = static_cast<int>(truth_.size()) + 1;
    for (int y = near.y; y < near.br().y; ++y)
      for (int x = near.x; x < near.br().x; ++x) {
        if (!m.at<std::uint8_t>(y, x)) continue;
        double f = 1.0 + 0.08 * (lx * (x - pose.u) + ly * (y - pose.v)) / 30.0;
        if (!inner.at<std::uint8_t>(y, x)) f *= 0.78;  // the rim
        auto& px = img.at<cv::Vec3b>(y, x);
        for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(c[k] * f);
        scene_.labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(id);
      }
    fill(img, shape.dark, pose, o_.mm_per_pixel, cv::Scalar(c[0] * 0.35, c[1] * 0.35, c[2] * 0.35));
    occupied_ |= m;
    TablePartTruth t;
    t.id = id;
    t.type = type.name;
    t.colour = colour;
    t.assembly = assembly_index;
    t.table_xy = scene_.calibration.to_table(pose.u, pose.v);
    truth_.push_back(t);
    full_masks_.push_back(m);
    placed_.push_back(id);
    return id;
  }

  const assembly::PartType& random_type(std::string_view only = {}) {
    const auto& types = catalogue_.types();
    if (!only.empty()) return *catalogue_.find_type(only);
    return types[static_cast<std::size_t>(uniform_int(0, static_cast<int>(types.size()) - 1))];
  }
  std::string random_colour(const assembly::PartType& type) {
    return type.colours[static_cast<std::size_t>(
        uniform_int(0, static_cast<int>(type.colours.size()) - 1))];
  }

  // A pose where the shape's mask does not overlap what lies there (and, when `touch`, lies
  // within 3 pixels of it). Margin: 12 pixels from the image border.
  std::optional<Pose> find_pose(const Shape& shape, bool touch) {
    for (int attempt = 0; attempt < 150; ++attempt) {
      Pose p{uniform(40, o_.width - 40), uniform(40, o_.height - 40), uniform(0, 2 * kPi)};
      const cv::Mat m = mask_of(shape, p);
      const cv::Rect r = cv::boundingRect(m);
      if (r.x < 12 || r.y < 12 || r.br().x > o_.width - 12 || r.br().y > o_.height - 12) continue;
      const int grow = touch ? 3 : 12;
      const cv::Rect roi = (r + cv::Size(2 * grow, 2 * grow) - cv::Point(grow, grow)) &
                           cv::Rect(0, 0, o_.width, o_.height);
      cv::Mat grown;
      cv::dilate(m(roi), grown,
                 cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * grow + 1, 2 * grow + 1)));
      const bool overlaps = cv::countNonZero(m(roi) & occupied_(roi)) > 0;
      const bool near = cv::countNonZero(grown & occupied_(roi)) > 0;
      if (overlaps) continue;
      if (touch ? near : !near) return p;
    }
    return std::nullopt;
  }

  void place_single() {
    const auto& type = random_type();
    const Shape shape = part_shape(type);
    const bool touch = !placed_.empty() && uniform() < level_.touching;
    auto pose = find_pose(shape, touch);
    if (!pose && touch) pose = find_pose(shape, false);
    if (!pose) return;
    draw_part(type, random_colour(type), shape, *pose, -1);
  }

  // "(red-round-bolt#1 blue-cube#2)": the parts in the order bolt, misc, nut.
  std::string notation(const std::vector<int>& ids) const {
    std::string out = "(";
    for (const int id : ids) {
      const auto& t = truth_[static_cast<std::size_t>(id - 1)];
      if (out.size() > 1) out.append(" ");
      out.append(t.colour).append("-").append(t.type).append("#").append(std::to_string(id));
    }
    return out.append(")");
  }

  // A lying bolt with a cube screwed on its thread, or a bolt standing in a bar's hole with a
  // cube under the bar (the cube partly hidden).
  void place_assembly() {
    const int index = static_cast<int>(scene_.assemblies.size());
    const bool bolt_cube = uniform() < 0.5;
    const auto& bolt = random_type(uniform() < 0.5 ? "round-bolt" : "hexagon-bolt");
    const auto& cube = random_type("cube");
    if (bolt_cube) {
      const Shape bs = part_shape(bolt);
      Shape both = bs;
      const double along = kBoltHeadRadius + thread_length_mm(bolt) - 6;
      for (auto p : part_shape(cube).body) {
        for (auto& q : p) q.x += along;
        both.body.push_back(p);
      }
      auto pose = find_pose(both, false);
      if (!pose) return;
      const int b = draw_part(bolt, random_colour(bolt), bs, *pose, index);
      const double c = std::cos(pose->angle), s = std::sin(pose->angle);
      const Pose cp{pose->u + c * along / o_.mm_per_pixel, pose->v + s * along / o_.mm_per_pixel,
                    pose->angle};
      const int k = draw_part(cube, random_colour(cube), part_shape(cube), cp, index);
      scene_.assemblies.push_back({notation({b, k}), {b, k}});
      return;
    }
    const auto& bar = random_type(std::array{"bar3", "bar5", "bar7"}[uniform_int(0, 2)]);
    const Shape bars = part_shape(bar);
    auto pose = find_pose(bars, false);
    if (!pose) return;
    const int hole = uniform_int(0, bar.holes - 1);
    const double hx = (hole - (bar.holes - 1) / 2.0) * kHolePitch;
    const double c = std::cos(pose->angle), s = std::sin(pose->angle);
    const Pose at{pose->u + c * hx / o_.mm_per_pixel, pose->v + s * hx / o_.mm_per_pixel,
                  pose->angle + uniform(0.3, 1.2)};
    const int k = draw_part(cube, random_colour(cube), part_shape(cube), at, index);
    const int w = draw_part(bar, random_colour(bar), bars, *pose, index);
    const int b = draw_part(bolt, random_colour(bolt), part_shape(bolt, true), at, index);
    scene_.assemblies.push_back({notation({b, w, k}), {b, w, k}});
  }

  // An arm from the person's side (the bottom edge) ending in a hand over the table.
  void draw_hand() {
    const cv::Point2d from(uniform(100, o_.width - 100), o_.height + 40);
    const cv::Point2d to(uniform(150, o_.width - 150), uniform(150, o_.height - 120));
    draw_arm(from, to);
  }

  // An arm from `from` to the hand at `to` (image pixels), with its soft shadow.
  void draw_arm(cv::Point2d from, cv::Point2d to) {
    scene_.hand = true;
    cv::Mat m = cv::Mat::zeros(o_.height, o_.width, CV_8U);
    cv::line(m, from, to, cv::Scalar(255), 70);
    const double a = std::atan2(to.y - from.y, to.x - from.x) * 180 / kPi;
    cv::ellipse(m, to + 25.0 * cv::Point2d(std::cos(a * kPi / 180), std::sin(a * kPi / 180)),
                cv::Size(55, 40), a, 0, 360, cv::Scalar(255), cv::FILLED);
    cv::Mat shadow;
    cv::GaussianBlur(m, shadow, cv::Size(0, 0), 8.0);
    const cv::Vec3d skin(110, 140, 200);
    cv::Mat& img = scene_.image;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        auto& px = img.at<cv::Vec3b>(y, x);
        if (m.at<std::uint8_t>(y, x)) {
          const double f = 0.9 + 0.1 * std::sin(0.02 * x + 0.03 * y);
          for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(skin[k] * f);
          scene_.labels.at<std::uint16_t>(y, x) = 65535;
        } else {
          const double s = 0.4 * shadow.at<std::uint8_t>(y, x) / 255.0;
          for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(px[k] * (1 - s));
        }
      }
  }

  void finish_truth() {
    for (std::size_t i = 0; i < truth_.size(); ++i) {
      auto& t = truth_[i];
      const cv::Mat visible = scene_.labels == t.id;
      const int total = cv::countNonZero(full_masks_[i]);
      t.visible = total > 0 ? cv::countNonZero(visible) / static_cast<double>(total) : 0.0;
      t.box = cv::boundingRect(visible);
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(full_masks_[i].clone(), contours, cv::RETR_EXTERNAL,
                       cv::CHAIN_APPROX_SIMPLE);
      std::size_t best = 0;
      for (std::size_t c = 1; c < contours.size(); ++c)
        if (cv::contourArea(contours[c]) > cv::contourArea(contours[best])) best = c;
      if (!contours.empty()) {
        std::vector<cv::Point> approx;
        cv::approxPolyDP(contours[best], approx, 1.0, true);
        for (const auto& p : approx) t.polygon.emplace_back(p);
      }
    }
    scene_.parts = truth_;
  }

  // Lighting fall-off, white balance, blur, sensor noise and JPEG compression.
  void apply_camera() {
    cv::Mat f;
    scene_.image.convertTo(f, CV_32FC3);
    const cv::Point2d lamp(uniform(0, o_.width), uniform(0, o_.height));
    const double diag = std::hypot(o_.width, o_.height);
    const cv::Vec3d gain(1 + uniform(-1, 1) * level_.white_balance, 1.0,
                         1 + uniform(-1, 1) * level_.white_balance);
    const double brightness = 1 + uniform(-0.5, 0.5) * level_.light_falloff;
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x) {
        const double light =
            brightness * (1 - level_.light_falloff * std::hypot(x - lamp.x, y - lamp.y) / diag);
        auto& px = f.at<cv::Vec3f>(y, x);
        for (int k = 0; k < 3; ++k) px[k] = static_cast<float>(px[k] * light * gain[k]);
      }
    if (level_.blur > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), level_.blur);
    if (level_.noise > 0) {
      cv::Mat n(f.size(), CV_32FC3);
      cv::theRNG().state = rng_();
      cv::randn(n, cv::Scalar::all(0), cv::Scalar::all(level_.noise));
      f += n;
    }
    f.convertTo(scene_.image, CV_8UC3);
    if (level_.jpeg_quality > 0) {
      std::vector<std::uint8_t> buf;
      cv::imencode(".jpg", scene_.image, buf, {cv::IMWRITE_JPEG_QUALITY, level_.jpeg_quality});
      scene_.image = cv::imdecode(buf, cv::IMREAD_COLOR);
    }
  }

  TableCameraOptions o_;
  Level level_;
  std::mt19937_64 rng_;
  const assembly::Catalogue& catalogue_;
  TableScene scene_;
  cv::Mat occupied_;
  std::vector<TablePartTruth> truth_;
  std::vector<cv::Mat> full_masks_;
  std::vector<int> placed_;
};

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string_view to_string(TableDifficulty d) { return kDifficultyWords.word(d); }
std::optional<TableDifficulty> table_difficulty_from_string(std::string_view word) {
  return kDifficultyWords.parse(word);
}

Result<TableDifficulty> table_difficulty_option(std::string_view word) {
  if (auto level = kDifficultyWords.parse(word)) return *level;
  return Error{"--level must be easy, medium or hard, got '" + std::string(word) + "'"};
}

std::array<double, 2> TableCalibration::to_table(double u, double v) const {
  const auto& m = image_to_table;
  const double w = m[6] * u + m[7] * v + m[8];
  return {(m[0] * u + m[1] * v + m[2]) / w, (m[3] * u + m[4] * v + m[5]) / w};
}

TableScene render_table_scene(const TableCameraOptions& options, int index) {
  return SceneBuilder(options, index).build();
}

cv::Vec3d part_colour_bgr(std::string_view colour) { return colour_bgr(colour); }

TableScene render_table_parts(const TableCameraOptions& options,
                              const std::vector<TablePartPlacement>& parts,
                              std::array<double, 2> origin, const std::vector<TableArm>& arms) {
  return SceneBuilder(options, 0).build_from(parts, origin, arms);
}

std::string table_scene_voc_xml(const TableScene& scene, const std::string& image_name) {
  std::ostringstream x;
  x << "<annotation>\n\t<folder>werkbank-sim-table</folder>\n\t<filename>" << xml_escape(image_name)
    << "</filename>\n\t<size>\n\t\t<width>" << scene.image.cols << "</width>\n\t\t<height>"
    << scene.image.rows << "</height>\n\t\t<depth>3</depth>\n\t</size>\n";
  for (const auto& p : scene.parts) {
    if (p.box.area() == 0) continue;  // wholly hidden
    x << "\t<object>\n\t\t<name>" << p.type << " " << p.colour << "</name>\n\t\t<difficult>"
      << (p.visible < 0.25 ? 1 : 0) << "</difficult>\n\t\t<bndbox>\n\t\t\t<xmin>" << p.box.x
      << "</xmin>\n\t\t\t<ymin>" << p.box.y << "</ymin>\n\t\t\t<xmax>" << p.box.br().x - 1
      << "</xmax>\n\t\t\t<ymax>" << p.box.br().y - 1 << "</ymax>\n\t\t</bndbox>\n\t</object>\n";
  }
  x << "</annotation>\n";
  return x.str();
}

std::string table_scene_truth_json(const TableScene& scene, const std::string& image_name) {
  nlohmann::json j;
  j["image"] = image_name;
  j["width"] = scene.image.cols;
  j["height"] = scene.image.rows;
  j["hand"] = scene.hand;
  j["calibration"] = {{"image_to_table", scene.calibration.image_to_table}};
  j["parts"] = nlohmann::json::array();
  for (const auto& p : scene.parts) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& q : p.polygon) poly.push_back({q.x, q.y});
    j["parts"].push_back({{"id", p.id},
                          {"type", p.type},
                          {"colour", p.colour},
                          {"box", {p.box.x, p.box.y, p.box.width, p.box.height}},
                          {"visible", std::round(p.visible * 1000) / 1000},
                          {"x", std::round(p.table_xy[0] * 10) / 10},
                          {"y", std::round(p.table_xy[1] * 10) / 10},
                          {"assembly", p.assembly},
                          {"polygon", poly}});
  }
  j["assemblies"] = nlohmann::json::array();
  for (const auto& a : scene.assemblies)
    j["assemblies"].push_back({{"notation", a.notation}, {"parts", a.parts}});
  return j.dump() + "\n";
}

Result<int> write_table_scenes(const TableCameraOptions& options, int first, int count,
                               const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir.string() + ": " + ec.message()};
  int parts = 0;
  for (int i = first; i < first + count; ++i) {
    const TableScene scene = render_table_scene(options, i);
    char base[32];
    std::snprintf(base, sizeof base, "%04d", i);
    const std::string png = std::string(base) + ".png";
    if (!cv::imwrite((dir / png).string(), scene.image))
      return Error{"cannot write " + (dir / png).string()};
    for (const auto& [ext, text] : {std::pair{".xml", table_scene_voc_xml(scene, png)},
                                    std::pair{".json", table_scene_truth_json(scene, png)}}) {
      std::ofstream out(dir / (std::string(base) + ext));
      out << text;
      if (!out) return Error{"cannot write " + (dir / (std::string(base) + ext)).string()};
    }
    parts += static_cast<int>(scene.parts.size());
  }
  return parts;
}

}  // namespace werkbank::sim
