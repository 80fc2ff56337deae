// Generated construction sequences of simulated persons (thesis p. 101, 105-107).
#include "werkbank/sim/activity_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "min_jerk.hpp"

namespace werkbank::sim {
namespace {

using P = std::array<double, 2>;

struct Builder {
  const SimPerson& person;
  std::mt19937_64 rng;
  std::vector<P> left, right;  // true positions
  ActivitySequence seq;
  P rest_l, rest_r;

  Builder(const SimPerson& p, std::uint64_t seed) : person(p), rng(seed) {
    rest_l = {96 - 36 * p.amplitude, 62};
    rest_r = {96 + 36 * p.amplitude, 62};
    left.push_back(rest_l);
    right.push_back(rest_r);
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int frames_for(double seconds) {
    return std::max(3, static_cast<int>(std::lround(seconds * 25.0 / person.speed)));
  }
  void hold(int n, bool oscillate_l = false, bool oscillate_r = false, double freq = 0,
            double amp = 0) {
    const P l = left.back(), r = right.back();
    for (int i = 1; i <= n; ++i) {
      const double o = amp * std::sin(2 * std::numbers::pi * freq * i / 25.0);
      left.push_back({l[0], l[1] + (oscillate_l ? o : 0)});
      right.push_back({r[0], r[1] + (oscillate_r ? o : 0)});
    }
  }
  void pause() { hold(static_cast<int>(std::lround(uniform(5, 15) * person.pause))); }
  // Moves the hands to the targets (nullptr: stays) with a minimum-jerk profile.
  int move(const P* tl, const P* tr, int n) {
    const P l0 = left.back(), r0 = right.back();
    for (int i = 1; i <= n; ++i) {
      const double s = min_jerk(static_cast<double>(i) / n);
      left.push_back(tl ? P{l0[0] + s * ((*tl)[0] - l0[0]), l0[1] + s * ((*tl)[1] - l0[1])} : l0);
      right.push_back(tr ? P{r0[0] + s * ((*tr)[0] - r0[0]), r0[1] + s * ((*tr)[1] - r0[1])} : r0);
    }
    return n;
  }
  int segment(const std::string& child, const std::string& parent, int start) {
    seq.segments.push_back({child, parent, start, static_cast<int>(left.size())});
    return static_cast<int>(seq.segments.size()) - 1;
  }
  void pick_place(bool is_left) {
    const std::string side = is_left ? "L" : "R";
    const std::string parent = is_left ? kPickPlaceL : kPickPlaceR;
    const P rest = is_left ? rest_l : rest_r;
    const double toward = is_left ? 1 : -1;
    const P table{rest[0] + toward * (4 + 12 * person.skew) * person.amplitude + uniform(-2, 2),
                  rest[1] + 44 * person.amplitude + uniform(-3, 3)};
    ActivityInstance a{parent, static_cast<int>(left.size()), 0, "", {}};
    const int s0 = static_cast<int>(left.size());
    move(is_left ? &table : nullptr, is_left ? nullptr : &table, frames_for(uniform(0.75, 0.9)));
    a.segments.push_back(segment("Hand down " + side, parent, s0));
    const int grasp = static_cast<int>(std::lround(uniform(3, 6) * person.pause));
    a.contact = static_cast<int>(left.size()) + grasp / 2;
    hold(grasp);
    const int s1 = static_cast<int>(left.size());
    move(is_left ? &rest : nullptr, is_left ? nullptr : &rest, frames_for(uniform(0.75, 0.9)));
    a.segments.push_back(segment("Hand up " + side, parent, s1));
    a.end = static_cast<int>(left.size());
    seq.activities.push_back(a);
  }
  void connect(const std::string& type) {
    ActivityInstance a{kConnect, static_cast<int>(left.size()), 0, type, {}};
    const double gap = 7 * person.amplitude;
    const double y = 58 + uniform(-3, 3);
    const P ml{96 - gap, y}, mr{96 + gap, y};
    const int s0 = static_cast<int>(left.size());
    move(&ml, &mr, frames_for(uniform(0.8, 0.95)));
    a.segments.push_back(segment("Approach", kConnect, s0));
    if (type == "Put") {
      hold(static_cast<int>(std::lround(uniform(4, 8))));
    } else {
      // Screwing: the active hand(s) move up and down while regrasping every half turn.
      const bool l = type == "Screw L" || type == "Screw LR";
      const bool r = type == "Screw R" || type == "Screw LR";
      hold(static_cast<int>(std::lround(uniform(1.6, 2.8) * 25)), l, r, uniform(1.6, 2.4),
           uniform(2.5, 4.0) * person.amplitude);
    }
    const int s1 = static_cast<int>(left.size());
    a.contact = s1;
    move(&rest_l, &rest_r, frames_for(uniform(0.8, 0.95)));
    a.segments.push_back(segment("Move away", kConnect, s1));
    a.end = static_cast<int>(left.size());
    seq.activities.push_back(a);
  }
};

}  // namespace

SimPerson SimPerson::random(int id, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(id));
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  SimPerson p;
  p.id = id;
  p.speed = u(0.8, 1.25);
  p.amplitude = u(0.85, 1.15);
  p.skew = u(0.0, 1.0);
  p.jitter = u(0.2, 0.6);
  p.pause = u(0.6, 1.5);
  p.left_handed = u(0.0, 1.0) < 0.15;
  p.swap_rate = u(0.05, 0.15);
  return p;
}

SimPerson SimPerson::outside_range(int id, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000033ULL + static_cast<std::uint64_t>(id));
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto below_or_above = [&](double a, double b, double c, double d) {
    return u(0, 1) < 0.5 ? u(a, b) : u(c, d);
  };
  SimPerson p;
  p.id = id;
  p.speed = below_or_above(0.6, 0.8, 1.25, 1.5);
  p.amplitude = below_or_above(0.7, 0.85, 1.15, 1.3);
  p.skew = u(0.0, 1.0);
  p.jitter = u(0.6, 1.0);
  p.pause = below_or_above(0.3, 0.6, 1.5, 2.5);
  p.left_handed = u(0.0, 1.0) < 0.15;
  p.swap_rate = u(0.05, 0.15);
  return p;
}

namespace {

// Performs `script` (a pause first and after each activity) and measures the hands.
ActivitySequence perform(Builder& b, const SimPerson& person,
                         const std::vector<ScriptedActivity>& script) {
  b.pause();
  for (const auto& activity : script) {
    if (activity.connect)
      b.connect(activity.connect_type);
    else
      b.pick_place(activity.left);
    b.pause();
  }
  ActivitySequence& s = b.seq;
  s.person = person.id;
  std::normal_distribution<double> jitter(0.0, person.jitter);
  const size_t n = b.left.size();
  for (size_t i = 0; i < n; ++i) {
    s.left.push_back({b.left[i][0] + jitter(b.rng), b.left[i][1] + jitter(b.rng)});
    s.right.push_back({b.right[i][0] + jitter(b.rng), b.right[i][1] + jitter(b.rng)});
    // The face moves slightly (p. 99: tracked by a third filter).
    s.face.push_back({96 + 3 * std::sin(i / 40.0), 18 + 2 * std::sin(i / 27.0)});
  }
  return s;
}

std::uint64_t builder_seed(const SimPerson& person, std::uint64_t seed) {
  return seed * 7919ULL + static_cast<std::uint64_t>(person.id);
}

}  // namespace

ActivitySequence generate_construction_sequence(const SimPerson& person, std::uint64_t seed,
                                                const std::string& screw_type, Script script) {
  Builder b(person, builder_seed(person, seed));
  std::string screw = screw_type;
  if (screw.empty()) {
    static const char* kinds[] = {"Screw L", "Screw R", "Screw LR"};
    screw = kinds[std::uniform_int_distribution<int>(0, 2)(b.rng)];
  }
  const ScriptedActivity bolt{false, false, ""}, left_part{false, true, ""},
      put{true, false, "Put"}, screw_on{true, false, screw};
  std::vector<ScriptedActivity> steps{bolt};  // pick the bolt (right)
  if (script == Script::thesis) {
    steps.insert(steps.end(), {left_part, put});  // pick the bar (left), put it onto the bolt
  }
  steps.insert(steps.end(), {left_part, screw_on});  // pick the cube (left), screw it on
  if (script == Script::screw_first) steps.insert(steps.end(), {left_part, put});
  steps.push_back(bolt);  // place the assembly (right)
  return perform(b, person, steps);
}

ActivitySequence generate_scripted_sequence(const SimPerson& person, std::uint64_t seed,
                                            const std::vector<ScriptedActivity>& script) {
  Builder b(person, builder_seed(person, seed));
  return perform(b, person, script);
}

std::vector<std::vector<SimRegion>> render_regions(const ActivitySequence& seq,
                                                   const RegionOptions& options,
                                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<SimRegion>> out;
  int occluded[2] = {0, 0};
  for (int f = 0; f < seq.frames(); ++f) {
    struct Disc {
      P c;
      double r;
      int bit;
    };
    std::vector<Disc> discs;
    for (int h = 0; h < 2; ++h) {
      if (occluded[h] > 0) {
        --occluded[h];
      } else if (unit(rng) < options.occlusion_rate) {
        occluded[h] = options.occlusion_frames;
      }
      if (occluded[h] == 0)
        discs.push_back({h == 0 ? seq.left[f] : seq.right[f], options.hand_radius, 1 << h});
    }
    discs.push_back({seq.face[f], options.face_radius, 4});
    // Union-find of overlapping discs.
    std::vector<int> group(discs.size());
    for (size_t i = 0; i < discs.size(); ++i) group[i] = static_cast<int>(i);
    for (size_t i = 0; i < discs.size(); ++i)
      for (size_t j = i + 1; j < discs.size(); ++j)
        if (std::hypot(discs[i].c[0] - discs[j].c[0], discs[i].c[1] - discs[j].c[1]) <
            discs[i].r + discs[j].r) {
          const int gi = group[i], gj = group[j];
          for (auto& g : group)
            if (g == gj) g = gi;
        }
    std::vector<SimRegion> regions;
    for (size_t g = 0; g < discs.size(); ++g) {
      SimRegion r;
      int minx = options.width, maxx = -1, miny = options.height, maxy = -1;
      int bx0 = options.width, bx1 = -1, by0 = options.height, by1 = -1;
      for (size_t i = 0; i < discs.size(); ++i)
        if (group[i] == static_cast<int>(g)) {
          bx0 = std::min(bx0, static_cast<int>(std::floor(discs[i].c[0] - discs[i].r)));
          bx1 = std::max(bx1, static_cast<int>(std::ceil(discs[i].c[0] + discs[i].r)));
          by0 = std::min(by0, static_cast<int>(std::floor(discs[i].c[1] - discs[i].r)));
          by1 = std::max(by1, static_cast<int>(std::ceil(discs[i].c[1] + discs[i].r)));
        }
      bx0 = std::max(bx0, 0);
      by0 = std::max(by0, 0);
      bx1 = std::min(bx1, options.width - 1);
      by1 = std::min(by1, options.height - 1);
      for (int y = by0; y <= by1; ++y)
        for (int x = bx0; x <= bx1; ++x) {
          bool in = false;
          for (size_t i = 0; i < discs.size() && !in; ++i)
            if (group[i] == static_cast<int>(g) &&
                std::hypot(x - discs[i].c[0], y - discs[i].c[1]) <= discs[i].r)
              in = true;
          if (!in) continue;
          r.pixels.emplace_back(x, y);
          minx = std::min(minx, x);
          maxx = std::max(maxx, x);
          miny = std::min(miny, y);
          maxy = std::max(maxy, y);
        }
      if (r.pixels.empty()) continue;
      for (size_t i = 0; i < discs.size(); ++i)
        if (group[i] == static_cast<int>(g)) r.sources |= discs[i].bit;
      double sx = 0, sy = 0;
      for (const auto& [x, y] : r.pixels) {
        sx += x;
        sy += y;
      }
      r.cx = sx / r.pixels.size();
      r.cy = sy / r.pixels.size();
      r.x = minx;
      r.y = miny;
      r.width = maxx - minx + 1;
      r.height = maxy - miny + 1;
      r.is_face = (r.sources & 4) != 0;
      regions.push_back(std::move(r));
    }
    out.push_back(std::move(regions));
  }
  return out;
}

}  // namespace werkbank::sim
