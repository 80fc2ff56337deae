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
  std::vector<P> left, right;          // true positions
  std::vector<double> turn_l, turn_r;  // the hands' turns (via_points only)
  ActivitySequence seq;
  P rest_l, rest_r;

  Builder(const SimPerson& p, std::uint64_t seed) : person(p), rng(seed) {
    rest_l = {96 - 36 * p.amplitude, 62};
    rest_r = {96 + 36 * p.amplitude, 62};
    left.push_back(rest_l);
    right.push_back(rest_r);
    turn_l.push_back(0);
    turn_r.push_back(0);
  }
  bool via() const { return person.motion == SimPerson::Motion::via_points; }
  // Keeps the turns as long as the positions (each hand keeps its last turn).
  void keep_turns() {
    while (turn_l.size() < left.size()) turn_l.push_back(turn_l.back());
    while (turn_r.size() < right.size()) turn_r.push_back(turn_r.back());
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int frames_for(double seconds) {
    return std::max(3, static_cast<int>(std::lround(seconds * 25.0 / person.speed)));
  }
  void hold(int n, bool oscillate_l = false, bool oscillate_r = false, double freq = 0,
            double amp = 0) {
    if (via() && (oscillate_l || oscillate_r)) return screw(n, oscillate_l, oscillate_r, freq, amp);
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
    if (via()) return move_via(tl, tr, n);
    const P l0 = left.back(), r0 = right.back();
    for (int i = 1; i <= n; ++i) {
      const double s = min_jerk(static_cast<double>(i) / n);
      left.push_back(tl ? P{l0[0] + s * ((*tl)[0] - l0[0]), l0[1] + s * ((*tl)[1] - l0[1])} : l0);
      right.push_back(tr ? P{r0[0] + s * ((*tr)[0] - r0[0]), r0[1] + s * ((*tr)[1] - r0[1])} : r0);
    }
    return n;
  }
  // One hand's path of a via_points movement (ViaPath).
  struct ViaPath {
    P from, via, beyond, to;
    double skew = 1, turn_from = 0, turn_to = 0;
    P at(double tau, double share) const {  // share: of the frames before the correction
      if (tau <= share) {
        const double s = min_jerk(std::pow(tau / share, skew));
        const double a = (1 - s) * (1 - s), b = 2 * s * (1 - s), c = s * s;
        return {a * from[0] + b * via[0] + c * beyond[0], a * from[1] + b * via[1] + c * beyond[1]};
      }
      const double s = 0.5 - 0.5 * std::cos(std::numbers::pi * (tau - share) / (1 - share));
      return {beyond[0] + s * (to[0] - beyond[0]), beyond[1] + s * (to[1] - beyond[1])};
    }
  };
  ViaPath via_path(P from, P to) {
    std::normal_distribution<double> z(0, 1);
    const double dx = to[0] - from[0], dy = to[1] - from[1];
    const double len = std::max(1e-6, std::hypot(dx, dy));
    const P side{-dy / len, dx / len};
    const double off = person.curvature * len * z(rng);
    const double over = person.overshoot * len * uniform(0.4, 1.6);
    const double miss = 0.03 * len * z(rng);
    return {from,
            {from[0] + 0.5 * dx + off * side[0], from[1] + 0.5 * dy + off * side[1]},
            {to[0] + over * dx / len + miss * side[0], to[1] + over * dy / len + miss * side[1]},
            to,
            uniform(0.7, 1.4)};
  }
  // A movement through a via-point, beyond the target and back; its duration grows with the
  // distance (about Fitts's law: n frames for 40 px, log2(1 + d / 10) / log2(5) of them).
  int move_via(const P* tl, const P* tr, int n) {
    keep_turns();
    const P l0 = left.back(), r0 = right.back();
    const double d = std::max(tl ? std::hypot((*tl)[0] - l0[0], (*tl)[1] - l0[1]) : 0.0,
                              tr ? std::hypot((*tr)[0] - r0[0], (*tr)[1] - r0[1]) : 0.0);
    const int frames =
        std::max(4, static_cast<int>(std::lround(n * std::log2(1 + d / 10) / std::log2(5.0) *
                                                 uniform(0.85, 1.2))));
    const double share = uniform(0.7, 0.85);
    ViaPath pl = via_path(l0, tl ? *tl : l0), pr = via_path(r0, tr ? *tr : r0);
    const double tl0 = turn_l.back(), tr0 = turn_r.back();
    const double tl1 = tl ? uniform(-0.5, 0.5) : tl0, tr1 = tr ? uniform(-0.5, 0.5) : tr0;
    for (int i = 1; i <= frames; ++i) {
      const double tau = static_cast<double>(i) / frames;
      left.push_back(tl ? pl.at(tau, share) : l0);
      right.push_back(tr ? pr.at(tau, share) : r0);
      const double s = min_jerk(tau);
      turn_l.push_back(tl0 + s * (tl1 - tl0));
      turn_r.push_back(tr0 + s * (tr1 - tr0));
    }
    return frames;
  }
  // Screwing (via_points): each turn of its own rate and amplitude (0.75-1.25 and 0.5-1.5 of
  // the drawn ones), a faster stroke down than up, the wrist turning with it, and a regrasp
  // pause after a third of the turns; `n` frames in all.
  void screw(int n, bool osc_l, bool osc_r, double freq, double amp) {
    keep_turns();
    const P l = left.back(), r = right.back();
    const double tl = turn_l.back(), tr = turn_r.back();
    int done = 0;
    while (done < n) {
      const int period =
          std::max(4, static_cast<int>(std::lround(25.0 / (freq * uniform(0.75, 1.25)))));
      const double a = amp * uniform(0.5, 1.5);
      for (int i = 1; i <= period && done < n; ++i, ++done) {
        const double ph = 2 * std::numbers::pi * i / period;
        const double o = a * (std::sin(ph) + 0.3 * std::sin(2 * ph)) / 1.2;
        const double w = 0.45 * std::sin(ph + std::numbers::pi / 2);
        left.push_back({l[0], l[1] + (osc_l ? o : 0)});
        right.push_back({r[0], r[1] + (osc_r ? o : 0)});
        turn_l.push_back(tl + (osc_l ? w : 0));
        turn_r.push_back(tr + (osc_r ? w : 0));
      }
      if (uniform(0, 1) < 0.33) {
        const int pause = std::min(n - done, static_cast<int>(std::lround(uniform(2, 5))));
        for (int i = 0; i < pause; ++i, ++done) {
          left.push_back(left.back());
          right.push_back(right.back());
          turn_l.push_back(turn_l.back());
          turn_r.push_back(turn_r.back());
        }
      }
    }
  }
  int segment(const std::string& child, const std::string& parent, int start) {
    keep_turns();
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

namespace {

// The fields drawn after the movement's (both kinds of person, in this order, so that adding
// them left every earlier person's movements as they were): handedness, swaps, tremor,
// overshoot and curvature.
void draw_habits(SimPerson& p, std::mt19937_64& rng) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  p.left_handed = u(0.0, 1.0) < 0.15;
  p.swap_rate = u(0.05, 0.15);
  p.tremor = u(0.2, 0.6);
  p.tremor_hz = u(8, 12);
  p.overshoot = u(0.03, 0.12);
  p.curvature = u(0.05, 0.2);
}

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
  draw_habits(p, rng);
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
  draw_habits(p, rng);
  return p;
}

namespace {

// Physiological tremor (via_points): each hand shakes at the person's frequency (0.9-1.1 of
// it per hand) in x and y with their own phases; the turns go into the sequence.
void add_tremor(Builder& b, const SimPerson& person, ActivitySequence& s) {
  b.keep_turns();
  for (auto* hand : {&b.left, &b.right}) {
    const double hz = person.tremor_hz * b.uniform(0.9, 1.1);
    const double px = b.uniform(0, 6.28), py = b.uniform(0, 6.28);
    for (size_t i = 0; i < hand->size(); ++i) {
      const double t = 2 * std::numbers::pi * hz * static_cast<double>(i) / 25.0;
      (*hand)[i][0] += person.tremor * std::sin(t + px);
      (*hand)[i][1] += person.tremor * std::sin(1.07 * t + py);
    }
  }
  s.left_turn = b.turn_l;
  s.right_turn = b.turn_r;
}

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
  if (b.via()) add_tremor(b, person, s);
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
