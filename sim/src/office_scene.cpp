// The generated office of thesis Ch. 6.6 (office_scene.hpp).
#include "werkbank/sim/office_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "min_jerk.hpp"

namespace werkbank::sim {
namespace {

using Point = std::array<double, 2>;

const char* const kOfficeTypes[] = {"cup", "phone", "keyboard", "mouse", "book"};  // Eq. 6.20

std::string object_id(int n) {
  std::string id = std::to_string(n);
  id.insert(0, 1, 'o');
  return id;
}

struct Generator {
  const SimPerson& person;
  std::mt19937_64 rng;
  OfficeSequence out;
  Point hand{0, 0};
  std::vector<Point> truth_right;  // before jitter
  // Per frame: which object the hand holds (-1 none), for the scene.
  std::vector<int> held;
  int holding = -1;

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int frames(double seconds) {
    return std::max(3, static_cast<int>(std::lround(seconds * uniform(0.88, 1.12) / person.speed *
                                                    out.motion.frame_rate)));
  }
  void push(Point p) {
    truth_right.push_back(p);
    held.push_back(holding);
  }
  // A minimum-jerk movement to `to` with a small sideways arc; `child` names the segment.
  void move(Point to, double seconds, const std::string& child, const std::string& parent) {
    const int n = frames(seconds);
    const Point from = hand;
    const double dx = to[0] - from[0], dy = to[1] - from[1];
    const double len = std::max(1e-9, std::hypot(dx, dy));
    const double bulge = uniform(-0.12, 0.12) * len;
    const int start = static_cast<int>(truth_right.size());
    for (int i = 1; i <= n; ++i) {
      const double s = min_jerk(static_cast<double>(i) / n);
      const double arc = bulge * std::sin(std::numbers::pi * static_cast<double>(i) / n);
      push({from[0] + s * dx - arc * dy / len, from[1] + s * dy + arc * dx / len});
    }
    hand = to;
    if (!child.empty())
      out.motion.segments.push_back({child, parent, start, static_cast<int>(truth_right.size())});
  }
  // Holding still (with the person's jitter added later).
  void rest(double seconds) {
    const int n = frames(seconds);
    for (int i = 0; i < n; ++i) push(hand);
  }
  // Small motions around the current position (sips, page flips, typing, head motions):
  // `count` excursions of `size` px in direction `angle` (degrees), each `seconds` long.
  void fidget(int count, double size, double angle, double seconds, double gap) {
    const Point home = hand;
    for (int k = 0; k < count; ++k) {
      const double a = (angle + uniform(-25, 25)) * std::numbers::pi / 180.0;
      const double d = size * person.amplitude * uniform(0.7, 1.3);
      move({home[0] + d * std::cos(a), home[1] + d * std::sin(a)}, seconds / 2, "", "");
      move(home, seconds / 2, "", "");
      rest(gap);
    }
  }
  Point jittered(Point p, double r) { return {p[0] + uniform(-r, r), p[1] + uniform(-r, r)}; }
};

}  // namespace

std::vector<std::string> office_children(const std::string& action) {
  if (action == "pick up phone") return {"reach left", "lift left"};
  if (action == "hang up phone") return {"place down left", "back from left"};
  if (action == "take cup") return {"reach middle", "lift middle"};
  if (action == "stop drinking") return {"place down middle", "back from middle"};
  if (action == "pick book") return {"reach right", "pick right"};
  if (action == "stop reading") return {"place right", "back from right"};
  if (action == "type on keyboard") return {"reach front", "back from front"};
  return {};
}

OfficeSequence generate_office_sequence(const SimPerson& person, std::uint64_t seed,
                                        const OfficeOptions& o) {
  Generator g{person,
              std::mt19937_64(seed * 6364136223846793005ULL +
                              static_cast<std::uint64_t>(person.id) * 131 + 17),
              {},
              {0, 0},
              {},
              {},
              -1};
  auto& motion = g.out.motion;
  motion.person = person.id;
  // The desk of Fig. 6.5, placed a little differently per sequence.
  OfficeDesk& desk = g.out.desk;
  desk.rest = g.jittered({116, 114}, 4);
  desk.phone = g.jittered({40, 96}, 5);
  desk.cup = g.jittered({94, 90}, 5);
  desk.book = g.jittered({156, 92}, 5);
  desk.keyboard = g.jittered({90, 126}, 3);
  desk.mouse = g.jittered({146, 128}, 3);
  desk.ear = g.jittered({72, 40}, 3);
  desk.mouth = g.jittered({96, 46}, 3);
  desk.reading = g.jittered({122, 70}, 4);
  // Object ids in a random order: the id says nothing about the type.
  std::array<int, 5> ids{1, 2, 3, 4, 5};
  std::shuffle(ids.begin(), ids.end(), g.rng);
  const Point places[5] = {desk.cup, desk.phone, desk.keyboard, desk.mouse, desk.book};
  std::vector<Point> where(places, places + 5);
  enum { kCup = 0, kPhone = 1, kKeyboard = 2, kMouse = 3, kBook = 4 };

  // Each behaviour `repetitions` times in random order.
  std::vector<int> order;
  for (int r = 0; r < o.repetitions; ++r)
    for (int b = 0; b < 4; ++b) order.push_back(b);
  std::shuffle(order.begin(), order.end(), g.rng);

  g.hand = desk.rest;
  g.rest(0.8 * person.pause);
  const double amp = person.amplitude;
  auto lifted = [&](Point from, Point to) {  // the lift's height scales with the amplitude
    return Point{from[0] + amp * (to[0] - from[0]), from[1] + amp * (to[1] - from[1])};
  };
  auto action = [&](const std::string& parent, int object, const std::string& kind,
                    const std::vector<std::pair<Point, double>>& legs) {
    ActivityInstance a;
    a.parent = parent;
    a.start = static_cast<int>(g.truth_right.size());
    const auto children = office_children(parent);
    for (size_t k = 0; k < children.size(); ++k) {
      if (kind == "pick" && k == 1) g.holding = object;  // taken at the end of the reach
      g.move(legs[k].first, legs[k].second, children[k], parent);
      a.segments.push_back(static_cast<int>(motion.segments.size()) - 1);
      if (kind == "place" && k == 0) {
        g.holding = -1;  // put down at the end of the first child
        where[static_cast<size_t>(object)] = g.hand;
      }
    }
    a.end = static_cast<int>(g.truth_right.size());
    motion.activities.push_back(a);
    ActionTruth t;
    t.activity = static_cast<int>(motion.activities.size()) - 1;
    t.action = kind;
    t.hand = reasoning::Hand::right;
    t.object = object_id(ids[static_cast<size_t>(object)]);
    t.type = kOfficeTypes[object];
    if (kind == "pick") t.position = legs[0].first;  // the reach ends at the object
    g.out.scene.truth.push_back(t);
  };
  for (int b : order) {
    switch (b) {
      case 0:
      case 1:
      case 2: {
        // Phoning with small head motions, drinking with small sips, reading with page
        // flips: pick, hold (the ambiguities of p. 130), put back.
        struct Use {
          const char* pick;
          const char* place;
          int object;
          Point to;
          double reach, lift, hold_min, hold_max, size, angle, fidget, gap_min, gap_max;
        };
        const Use uses[3] = {{"pick up phone", "hang up phone", kPhone, desk.ear, 1.1, 1.0, 0.6,
                              1.2, 3.0, g.uniform(0, 360), 1.0, 0.4, 1.0},
                             {"take cup", "stop drinking", kCup, desk.mouth, 0.8, 0.8, 0.4, 0.8,
                              9.0, 90, 0.8, 0.3, 0.8},
                             {"pick book", "stop reading", kBook, desk.reading, 0.9, 0.9, 0.6, 1.2,
                              11.0, 30, 0.7, 0.5, 1.2}};
        const Use& u = uses[b];
        const Point at = where[static_cast<size_t>(u.object)];
        action(u.pick, u.object, "pick", {{at, u.reach}, {lifted(at, u.to), u.lift}});
        g.rest(g.uniform(u.hold_min, u.hold_max));
        g.fidget(std::uniform_int_distribution<int>(1, 3)(g.rng), u.size, u.angle, u.fidget,
                 g.uniform(u.gap_min, u.gap_max));
        action(u.place, u.object, "place", {{g.jittered(at, 3), u.lift}, {desk.rest, u.reach}});
        break;
      }
      default: {  // typing: a short reach, small key strokes, a short way back
        const Point key = g.jittered(where[kKeyboard], 4);
        ActivityInstance a;
        a.parent = "type on keyboard";
        a.start = static_cast<int>(g.truth_right.size());
        g.move(key, 0.5, "reach front", a.parent);
        a.segments.push_back(static_cast<int>(motion.segments.size()) - 1);
        const int strokes = std::uniform_int_distribution<int>(4, 10)(g.rng);
        for (int s = 0; s < strokes; ++s) {
          g.move(g.jittered(key, 3.0 * amp), 0.25, "", "");
          if (g.uniform(0, 1) < 0.3) g.rest(0.2);
        }
        g.move(key, 0.2, "", "");
        g.move(desk.rest, 0.5, "back from front", a.parent);
        // The activity spans the whole typing, from the reach to the end of the way back.
        a.segments.push_back(static_cast<int>(motion.segments.size()) - 1);
        a.end = static_cast<int>(g.truth_right.size());
        motion.activities.push_back(a);
        ActionTruth t;
        t.activity = static_cast<int>(motion.activities.size()) - 1;
        t.action = "touch";
        t.hand = reasoning::Hand::right;
        t.object = object_id(ids[kKeyboard]);
        t.type = "keyboard";
        g.out.scene.truth.push_back(t);
      }
    }
    g.rest(g.uniform(0.7, 1.5) * person.pause);
  }

  // The measured hands: the person's jitter; the left hand rests, the face sits still.
  std::normal_distribution<double> jitter(0.0, person.jitter);
  const Point left_rest = g.jittered({62, 116}, 3), face = g.jittered({96, 24}, 3);
  for (const auto& p : g.truth_right) {
    motion.right.push_back({p[0] + jitter(g.rng), p[1] + jitter(g.rng)});
    motion.left.push_back({left_rest[0] + jitter(g.rng), left_rest[1] + jitter(g.rng)});
    motion.face.push_back(face);
  }

  // The symbolic scene per frame.
  auto& scene = g.out.scene;
  for (int k = 0; k < 5; ++k) {
    reasoning::SceneObject obj;
    obj.id = object_id(ids[static_cast<size_t>(k)]);
    obj.type = kOfficeTypes[k];
    obj.position = {places[k][0], places[k][1]};
    scene.parts.push_back(obj);
  }
  std::vector<Point> lying(places, places + 5);
  const auto& n = o.noise;
  for (size_t f = 0; f < g.truth_right.size(); ++f) {
    // A put-down object lies where the hand left it.
    if (f > 0 && g.held[f - 1] >= 0 && g.held[f] != g.held[f - 1])
      lying[static_cast<size_t>(g.held[f - 1])] = g.truth_right[f];
    std::vector<reasoning::SceneObject> objects;
    for (int k = 0; k < 5; ++k) {
      Point at = lying[static_cast<size_t>(k)];
      if (g.held[f] == k) {
        if (g.uniform(0, 1) >= o.seen_held) continue;  // mostly hidden by the hand
        at = {g.truth_right[f][0] + g.uniform(-4, 4), g.truth_right[f][1] + g.uniform(-4, 4)};
      }
      if (g.uniform(0, 1) < n.missed) continue;
      reasoning::SceneObject obj = scene.parts[static_cast<size_t>(k)];
      if (g.uniform(0, 1) < n.wrong_type) {
        int other = std::uniform_int_distribution<int>(0, 3)(g.rng);
        if (other >= k) ++other;
        obj.type = kOfficeTypes[other];
      }
      obj.position = {at[0] + g.uniform(-n.position, n.position),
                      at[1] + g.uniform(-n.position, n.position)};
      objects.push_back(std::move(obj));
    }
    scene.frames.push_back(std::move(objects));
  }
  return std::move(g.out);
}

}  // namespace werkbank::sim
