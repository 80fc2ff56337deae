// The person camera drawn from a generated sequence, and lighting ramps (person_camera.hpp).
#include "werkbank/sim/person_camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "werkbank/core/data_files.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::sim {
namespace {

// A smooth skin pattern in [-1, 1] (pores and veins at camera resolution), fixed to the image.
double skin_pattern(int x, int y) {
  return 0.5 * std::sin(0.9 * x + 1.7 * std::sin(0.31 * y)) * std::sin(1.3 * y + 0.4 * x) +
         0.5 * std::sin(0.23 * x - 0.37 * y);
}

using Point = std::array<double, 2>;

// A fixed pseudo-random value in [-1, 1] per pixel, channel and seed (a skin's blotches).
double pixel_hash(int x, int y, int k, std::uint64_t seed) {
  std::uint64_t h = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(x) * 73856093ULL +
                    static_cast<std::uint64_t>(y) * 19349663ULL + static_cast<std::uint64_t>(k);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return static_cast<double>(h % 20001) / 10000.0 - 1.0;
}

// How a skin ellipse is painted: full colour at the centre, (1 - shading) at the rim; with
// `top_light` the upper half falls off less (0.6 of it), `texture` scales the skin pattern,
// `variation` the per-pixel blotches (σ per channel); `angle` turns the ellipse.
struct SkinPaint {
  cv::Scalar skin;
  double shading = 0;
  bool top_light = false;
  double texture = 0;
  cv::Scalar variation{0, 0, 0};
  std::uint64_t seed = 0;
};

void paint_skin_ellipse(cv::Mat& img, Point c, double rx, double ry, const SkinPaint& p,
                        double angle = 0) {
  const double reach = angle == 0 ? 0 : std::max(rx, ry);
  const double ex = angle == 0 ? rx : reach, ey = angle == 0 ? ry : reach;
  const int x0 = std::max(0, static_cast<int>(std::floor(c[0] - ex)));
  const int x1 = std::min(img.cols - 1, static_cast<int>(std::ceil(c[0] + ex)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c[1] - ey)));
  const int y1 = std::min(img.rows - 1, static_cast<int>(std::ceil(c[1] + ey)));
  const double ca = std::cos(angle), sa = std::sin(angle);
  const bool varies = p.variation[0] > 0 || p.variation[1] > 0 || p.variation[2] > 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double ux = x - c[0], uy = y - c[1];
      const double dx = angle == 0 ? ux / rx : (ux * ca + uy * sa) / rx;
      const double dy = angle == 0 ? uy / ry : (-ux * sa + uy * ca) / ry;
      const double d2 = dx * dx + dy * dy;
      if (d2 > 1.0) continue;
      const double fall = p.top_light && dy <= 0 ? 0.6 : 1.0;
      const double light = (1.0 - p.shading * d2 * fall) *
                           (1.0 + (p.texture > 0 ? p.texture * skin_pattern(x, y) : 0));
      auto& px = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) {
        // 1.73: a uniform value in [-1, 1] has σ 1/sqrt(3).
        const double blotch = varies ? 1.73 * p.variation[k] * pixel_hash(x, y, k, p.seed) : 0;
        px[k] = cv::saturate_cast<std::uint8_t>(p.skin[k] * light + blotch);
      }
    }
}

// Where the forearm comes from (the elbow beside the torso) in a 192 x 144 image.
Point elbow_of(bool left) { return {left ? 50.0 : 142.0, 40.0}; }

// A hand at `c` (192 x 144 coordinates times `s`): a disc, or a palm with four fingers and a
// thumb pointing away from the elbow, turned by `turn`.
void paint_hand(cv::Mat& img, Point c, bool left, double turn, double radius, double s,
                HandShape shape, const SkinPaint& p) {
  if (shape == HandShape::disc) {
    paint_skin_ellipse(img, c, radius * s, radius * s, p);
    return;
  }
  const Point elbow = elbow_of(left);
  const double a = std::atan2(c[1] - elbow[1] * s, c[0] - elbow[0] * s) + turn;
  const double ca = std::cos(a), sa = std::sin(a);
  auto at = [&](double along, double across) {
    return Point{c[0] + (along * ca - across * sa) * radius * s / 9.0,
                 c[1] + (along * sa + across * ca) * radius * s / 9.0};
  };
  const double r = radius * s / 9.0;  // the shapes below are for a 9 px hand
  paint_skin_ellipse(img, at(-1.5, 0), 7.0 * r, 6.0 * r, p, a);
  for (int k = 0; k < 4; ++k) {
    const double across = -4.2 + 2.8 * k;
    const double length = k == 0 || k == 3 ? 3.2 : 4.0;
    paint_skin_ellipse(img, at(5.0 + length, across), length * r, 1.45 * r, p,
                       a + 0.08 * (k - 1.5));
  }
  const double thumb_side = left ? 1.0 : -1.0;  // the thumb toward the body's middle
  paint_skin_ellipse(img, at(1.0, thumb_side * 6.5), 3.5 * r, 1.5 * r, p, a + thumb_side * 0.9);
}

// Skin-coloured things at the image's sides (PersonCameraOptions::skin_things).
void paint_skin_things(cv::Mat& img, const PersonCameraOptions& o) {
  std::mt19937_64 rng(o.seed * 6364136223846793005ULL + 11);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const double s = img.cols / 192.0;
  for (size_t i = 0; i < o.skin_things.size(); ++i) {
    const double w = u(8, 16) * s, h = u(10, 22) * s;
    const double x = i % 2 == 0 ? u(1, 26) * s : img.cols - u(1, 26) * s - w;
    const double y = u(0, 130) * s;
    const SkinPaint paint{o.skin_things[i], 0.2, true, 0, {0, 0, 0}, 0};
    paint_skin_ellipse(img, {x + w / 2, std::min(y + h / 2, img.rows - h / 2)}, w / 2, h / 2,
                       paint);
  }
}

double turn_at(const std::vector<double>& turns, int f) {
  return f < static_cast<int>(turns.size()) ? turns[static_cast<size_t>(f)] : 0.0;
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
      paint_hand(img, hands[h], h == 0, turn_at(h == 0 ? seq.left_turn : seq.right_turn, f),
                 o_.hand_radius, s_, o_.hand_shape, paint());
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
    paint_skin_things(img, o_);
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
    const Point elbow{elbow_of(left)[0] * s_, elbow_of(left)[1] * s_};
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
    paint_skin_ellipse(img, c, rx, ry, paint());
  }
  SkinPaint paint() const {
    return {o_.skin, o_.shading, true, look_.skin_texture, o_.skin_variation, o_.seed};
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
    if (o_.white_balance != cv::Scalar(1, 1, 1)) cv::multiply(img, o_.white_balance, img);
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
  paint_skin_things(img, o);
  const SkinPaint paint{o.skin, o.shading, false, 0, o.skin_variation, o.seed};
  paint_skin_ellipse(img, seq.face[f], o.face_radius_x, o.face_radius_y, paint);
  paint_hand(img, seq.left[f], true, turn_at(seq.left_turn, f), o.hand_radius, 1.0, o.hand_shape,
             paint);
  paint_hand(img, seq.right[f], false, turn_at(seq.right_turn, f), o.hand_radius, 1.0, o.hand_shape,
             paint);
  if (o.white_balance != cv::Scalar(1, 1, 1)) cv::multiply(img, o.white_balance, img);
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

Result<std::vector<SkinTone>> load_skin_tones(const std::filesystem::path& given) {
  const auto path = given.empty() ? data_file("skin/skin-tones.json") : given;
  std::ifstream in(path);
  if (!in) return Error{"cannot read " + path.string()};
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("tones") || !j["tones"].is_array())
    return Error{path.string() + ":1: not a skin-tone table (an object with \"tones\": [...])"};
  std::vector<SkinTone> tones;
  for (const auto& t : j["tones"]) {
    const auto& bgr = t.value("bgr", nlohmann::json());
    const auto& sigma = t.value("sigma", nlohmann::json());
    if (!bgr.is_array() || bgr.size() != 3 || !sigma.is_array() || sigma.size() != 3 ||
        !t.value("share", nlohmann::json()).is_number())
      return Error{path.string() + ": tone " + std::to_string(tones.size() + 1) +
                   " needs bgr [3], sigma [3] and share"};
    tones.push_back(
        {cv::Scalar(bgr[0].get<double>(), bgr[1].get<double>(), bgr[2].get<double>()),
         cv::Scalar(sigma[0].get<double>(), sigma[1].get<double>(), sigma[2].get<double>()),
         t["share"].get<double>()});
  }
  if (tones.empty()) return Error{path.string() + ": no tones"};
  return tones;
}

PersonCameraOptions PersonCameraOptions::of_person(const std::vector<SkinTone>& tones, int person,
                                                   std::uint64_t seed) {
  PersonCameraOptions o;
  o.seed = seed;
  o.hand_shape = HandShape::palm_fingers;
  if (tones.empty()) return o;
  std::mt19937_64 rng(seed * 2862933555777941757ULL + static_cast<std::uint64_t>(person) * 97 + 5);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::normal_distribution<double> z(0, 1);
  std::vector<double> shares;
  for (const auto& t : tones) shares.push_back(t.share);
  std::discrete_distribution<size_t> which(shares.begin(), shares.end());
  const size_t own = which(rng);
  for (int k = 0; k < 3; ++k) {
    o.skin[k] = std::clamp(tones[own].bgr[k] + 0.5 * tones[own].sigma[k] * z(rng), 20.0, 250.0);
    o.skin_variation[k] = 0.5 * tones[own].sigma[k];
  }
  const double warm = u(-1, 1);  // -1 cool daylight .. 1 warm tungsten
  o.white_balance = cv::Scalar(0.975 - 0.175 * warm, 0.99 - 0.04 * warm, 1.0 + 0.1 * warm);
  const int things = std::uniform_int_distribution<int>(2, 4)(rng);
  for (int i = 0; i < things; ++i) o.skin_things.push_back(tones[which(rng)].bgr);
  return o;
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
