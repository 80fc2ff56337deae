// The person camera drawn from a generated sequence, and lighting ramps (person_camera.hpp).
#include "werkbank/sim/person_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "werkbank/sim/table_camera.hpp"

namespace werkbank::sim {
namespace {

// A smooth skin pattern in [-1, 1] (pores and veins at camera resolution), fixed to the image.
double skin_pattern(int x, int y) {
  return 0.5 * std::sin(0.9 * x + 1.7 * std::sin(0.31 * y)) * std::sin(1.3 * y + 0.4 * x) +
         0.5 * std::sin(0.23 * x - 0.37 * y);
}

using Point = std::array<double, 2>;

// Paints a shaded skin ellipse: full skin colour at the centre, (1 - shading) at the rim; with
// `top_light` the upper half falls off less (0.6 of it), and `texture` scales the skin pattern.
void paint_skin_ellipse(cv::Mat& img, Point c, double rx, double ry, const cv::Scalar& skin,
                        double shading, bool top_light = false, double texture = 0) {
  const int x0 = std::max(0, static_cast<int>(std::floor(c[0] - rx)));
  const int x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(c[0] + rx)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c[1] - ry)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(c[1] + ry)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x - c[0]) / rx, dy = (y - c[1]) / ry;
      const double d2 = dx * dx + dy * dy;
      if (d2 > 1.0) continue;
      const double fall = top_light && dy <= 0 ? 0.6 : 1.0;
      const double light =
          (1.0 - shading * d2 * fall) * (1.0 + (texture > 0 ? texture * skin_pattern(x, y) : 0));
      auto& px = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(skin[k] * light);
    }
}

// The session's person camera (PersonSceneLook): background, person, hands, held parts, drift.
class SceneRenderer {
 public:
  SceneRenderer(const PersonCameraOptions& o, double scale) : o_(o), look_(o.look), s_(scale) {}

  cv::Mat render(const ActivitySequence& seq, int f, const HeldColours& held) {
    cv::Mat img(o_.height, o_.width, CV_8UC3);
    background(img);
    const Point face{seq.face[f][0] * s_, seq.face[f][1] * s_};
    body(img, face);
    const Point hands[2] = {{seq.left[f][0] * s_, seq.left[f][1] * s_},
                            {seq.right[f][0] * s_, seq.right[f][1] * s_}};
    for (int h = 0; h < 2; ++h) forearm(img, hands[h], h == 0);
    for (int h = 0; h < 2; ++h) {
      skin_ellipse(img, hands[h], o_.hand_radius * s_, o_.hand_radius * s_);
      held_parts(img, hands[h], held[static_cast<size_t>(h)], h == 0);
    }
    drift(img, f / seq.frame_rate);
    return img;
  }

 private:
  double table_edge() const { return 0.36 * o_.height; }

  void background(cv::Mat& img) const {
    std::mt19937_64 rng(look_.seed * 2654435761ULL + 17);
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    const int edge = static_cast<int>(table_edge());
    img.rowRange(0, edge).setTo(look_.wall);
    // The shelf behind the person: boxes, books and tools of random colours.
    for (int i = 0; i < look_.clutter; ++i) {
      const double w = u(6, 22) * s_, h = u(5, 18) * s_;
      const double x = u(0, o_.width - w), y = u(0, std::max(1.0, edge - h));
      const cv::Scalar c(u(40, 220), u(40, 220), u(40, 220));
      cv::rectangle(img,
                    cv::Rect(static_cast<int>(x), static_cast<int>(y), static_cast<int>(w),
                             static_cast<int>(h)),
                    c, cv::FILLED);
    }
    // The wooden table: grain stripes along x, darker towards the camera (the lamp above).
    const double phase = u(0, 6.28);
    for (int y = edge; y < img.rows; ++y) {
      const double shade = 1.0 - 0.12 * (y - edge) / std::max(1, img.rows - edge);
      for (int x = 0; x < img.cols; ++x) {
        const double grain =
            1.0 + look_.wood_grain * std::sin(y * 0.9 / s_ + 2.0 * std::sin(x * 0.05 / s_ + phase));
        auto& px = img.at<cv::Vec3b>(y, x);
        for (int k = 0; k < 3; ++k)
          px[k] = cv::saturate_cast<std::uint8_t>(look_.wood[k] * shade * grain);
      }
    }
  }

  // Shirt (shoulders and torso behind the table edge), neck, face with hair, eyes and mouth.
  void body(cv::Mat& img, Point face) {
    const double edge = table_edge();
    std::vector<cv::Point> torso{
        {static_cast<int>(face[0] - 46 * s_), static_cast<int>(edge)},
        {static_cast<int>(face[0] - 38 * s_), static_cast<int>(face[1] + 16 * s_)},
        {static_cast<int>(face[0] + 38 * s_), static_cast<int>(face[1] + 16 * s_)},
        {static_cast<int>(face[0] + 46 * s_), static_cast<int>(edge)}};
    cv::fillConvexPoly(img, torso, look_.clothing);
    skin_ellipse(img, {face[0], face[1] + 12 * s_}, 5 * s_, 5 * s_);  // neck
    skin_ellipse(img, face, o_.face_radius_x * s_, o_.face_radius_y * s_);
    const cv::Scalar hair(30, 45, 70);
    cv::ellipse(img, cv::Point(static_cast<int>(face[0]), static_cast<int>(face[1] - 6 * s_)),
                cv::Size(static_cast<int>(o_.face_radius_x * s_ + 1),
                         static_cast<int>(o_.face_radius_y * 0.6 * s_)),
                0, 180, 360, hair, cv::FILLED);
    const cv::Scalar eye(40, 30, 30);
    for (double dx : {-4.0, 4.0})
      cv::circle(img, cv::Point(static_cast<int>(face[0] + dx * s_), static_cast<int>(face[1])),
                 std::max(1, static_cast<int>(1.2 * s_)), eye, cv::FILLED);
    cv::line(img, cv::Point(static_cast<int>(face[0] - 3 * s_), static_cast<int>(face[1] + 7 * s_)),
             cv::Point(static_cast<int>(face[0] + 3 * s_), static_cast<int>(face[1] + 7 * s_)),
             cv::Scalar(60, 60, 150), std::max(1, static_cast<int>(s_)));
  }

  // The forearm from the elbow (at the torso's side) to the wrist: sleeve, then skin.
  void forearm(cv::Mat& img, Point hand, bool left) {
    const Point elbow{(left ? 50.0 : 142.0) * s_, 40 * s_};
    const Point sleeve_end{elbow[0] + look_.sleeve * (hand[0] - elbow[0]),
                           elbow[1] + look_.sleeve * (hand[1] - elbow[1])};
    const int width = std::max(1, static_cast<int>(look_.forearm_width * s_));
    auto pt = [](Point p) { return cv::Point(static_cast<int>(p[0]), static_cast<int>(p[1])); };
    // Skin from the sleeve to the wrist, shaded like the hand.
    const double len = std::hypot(hand[0] - sleeve_end[0], hand[1] - sleeve_end[1]);
    const int steps = std::max(1, static_cast<int>(len));
    for (int i = 0; i <= steps; ++i) {
      const double a = static_cast<double>(i) / steps;
      skin_ellipse(img,
                   {sleeve_end[0] + a * (hand[0] - sleeve_end[0]),
                    sleeve_end[1] + a * (hand[1] - sleeve_end[1])},
                   width / 2.0, width / 2.0);
    }
    cv::line(img, pt(elbow), pt(sleeve_end), look_.clothing * 0.85, width + 2);
  }

  // A shaded, textured skin ellipse (the hands, the face, the forearms' skin), lit from above.
  void skin_ellipse(cv::Mat& img, Point c, double rx, double ry) const {
    paint_skin_ellipse(img, c, rx, ry, o_.skin, o_.shading, true, look_.skin_texture);
  }

  // The parts a hand holds: small blocks of their colours between the fingers, towards the
  // other hand (where the parts are joined).
  void held_parts(cv::Mat& img, Point hand, const std::vector<std::string>& colours,
                  bool left) const {
    const double toward = left ? 1.0 : -1.0;
    const int n = static_cast<int>(colours.size());
    for (int i = 0; i < n; ++i) {
      const cv::Vec3d c = part_colour_bgr(colours[static_cast<size_t>(i)]);
      const double x = hand[0] + toward * (o_.hand_radius * 0.6 + 2.5 * i) * s_;
      const double y = hand[1] + (2.0 - 1.5 * i) * s_;
      const cv::Point a(static_cast<int>(x - 2.5 * s_), static_cast<int>(y - 2 * s_));
      const cv::Point b(static_cast<int>(x + 2.5 * s_), static_cast<int>(y + 3 * s_));
      cv::rectangle(img, a, b, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
  }

  // The room's light: brightness and colour temperature drift slowly (period 20 s).
  void drift(cv::Mat& img, double t) const {
    const double phase = static_cast<double>(look_.seed % 628) / 100.0;
    const double a = look_.lighting_drift * std::sin(2 * std::numbers::pi * t / 20.0 + phase);
    const cv::Scalar gain(1.0 - 0.5 * a, 1.0 + 0.2 * a, 1.0 + a);
    cv::multiply(img, gain, img);
  }

  const PersonCameraOptions& o_;
  const PersonSceneLook& look_;
  double s_;
};

}  // namespace

PersonSceneLook PersonSceneLook::at(std::string_view level, std::uint64_t seed) {
  PersonSceneLook look;
  look.enabled = true;
  look.seed = seed;
  std::mt19937_64 rng(seed * 40503ULL + 3);
  const cv::Scalar shirts[] = {{140, 80, 40}, {60, 110, 60}, {50, 50, 150}, {90, 90, 90}};
  look.clothing = shirts[rng() % 4];
  if (level == "easy") {
    look.wood = {150, 125, 95};
    look.wood_grain = 0.04;
    look.clutter = 4;
    look.sleeve = 0.85;
    look.lighting_drift = 0.03;
  } else if (level == "medium") {
    // A grey-blue stained table (the wood's grain, not its colour); the skin-coloured wood is
    // on the shelf behind the person (its light boxes) and the hard level's table.
    look.wood = {155, 140, 125};
    look.wood_grain = 0.06;
  } else if (level == "hard") {
    look.wood = {110, 150, 195};
    look.wood_grain = 0.12;
    look.clutter = 18;
    look.sleeve = 0.45;
    look.lighting_drift = 0.12;
  }
  return look;
}

cv::Mat render_person_frame(const ActivitySequence& seq, int f, const PersonCameraOptions& o,
                            const HeldColours& held) {
  CV_Assert(f >= 0 && f < seq.frames());
  if (o.look.enabled) {
    cv::Mat img = SceneRenderer(o, o.width / 192.0).render(seq, f, held);
    if (o.noise > 0) {
      cv::Mat noise(img.size(), CV_16SC3);
      cv::RNG rng(o.seed * 1000003ULL + static_cast<std::uint64_t>(f) + 1);
      rng.fill(noise, cv::RNG::NORMAL, 0, o.noise);
      cv::Mat sum;
      img.convertTo(sum, CV_16SC3);
      sum += noise;
      sum.convertTo(img, CV_8UC3);
    }
    return img;
  }
  cv::Mat img(o.height, o.width, CV_8UC3, o.background);
  // Darker towards the bottom: the table under a lamp above the person.
  for (int y = 0; y < img.rows; ++y) {
    const double shade = 1.0 - 0.15 * y / std::max(1, img.rows - 1);
    for (int x = 0; x < img.cols; ++x) {
      auto& px = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<std::uint8_t>(o.background[k] * shade);
    }
  }
  paint_skin_ellipse(img, seq.face[f], o.face_radius_x, o.face_radius_y, o.skin, o.shading);
  paint_skin_ellipse(img, seq.left[f], o.hand_radius, o.hand_radius, o.skin, o.shading);
  paint_skin_ellipse(img, seq.right[f], o.hand_radius, o.hand_radius, o.skin, o.shading);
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
