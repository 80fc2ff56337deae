// Generated construction sessions with noise (session_generator.hpp).
#include "werkbank/sim/session_generator.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::sim {

using namespace werkbank::reasoning;

namespace {

using assembly::Assembly;
using assembly::Catalogue;
using assembly::Part;
using assembly::PartFunction;

struct Thing {
  std::string colour, type;
  double x = 0, y = 0;
  double appears = 0;      // visible from
  double disappears = -1;  // visible until (< 0: to the end)
};

template <typename T>
const T& pick_one(std::mt19937& rng, const std::vector<T>& from) {
  return from[std::uniform_int_distribution<size_t>(0, from.size() - 1)(rng)];
}

Part random_part(std::mt19937& rng, PartFunction function, const std::string& only_type = "") {
  const auto& catalogue = Catalogue::standard();
  std::vector<const assembly::PartType*> types;
  for (const auto& t : catalogue.types())
    if (t.function == function && (only_type.empty() || t.name == only_type)) types.push_back(&t);
  const auto* type = pick_one(rng, types);
  return Part{pick_one(rng, type->colours), type->name, ""};
}

// The label a misread reports for a `colour` `type` part: another colour of its type (with
// probability colour_share) or another type of its colour; the other kind when one has none.
std::pair<std::string, std::string> misread_label(std::mt19937& rng, const std::string& colour,
                                                  const std::string& type, double colour_share) {
  const auto& catalogue = Catalogue::standard();
  std::vector<std::string> colours, types;
  for (const auto& t : catalogue.types()) {
    if (t.name == type)
      for (const auto& c : t.colours)
        if (c != colour) colours.push_back(c);
    if (t.name != type && catalogue.offers(colour, t.name)) types.push_back(t.name);
  }
  const bool colour_error = std::uniform_real_distribution<double>(0, 1)(rng) < colour_share
                                ? !colours.empty()
                                : types.empty();
  if (colour_error && !colours.empty()) return {pick_one(rng, colours), type};
  if (!types.empty()) return {colour, pick_one(rng, types)};
  return {colour, type};
}

// The memory of the noise (NoiseOptions' misreads, long occlusions and merges).
struct NoiseMemory {
  std::vector<double> misread_until;
  std::vector<std::pair<std::string, std::string>> misread_as;  // colour, type
  std::vector<std::vector<double>> merged_until;                // [i][j], i < j
  explicit NoiseMemory(size_t things)
      : misread_until(things, -1),
        misread_as(things),
        merged_until(things, std::vector<double>(things, -1)) {}
};

// Merges the visible things (`shown[k]` is frame.objects[k]'s thing) closer than
// merge_distance whose merge has started: the later one's detection is dropped, the earlier
// one moves to their middle.
void merge_touching(TableFrame& frame, std::vector<int>& shown, NoiseMemory& memory,
                    const NoiseOptions& n, double t, double dt, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<bool> drop(shown.size(), false);
  for (size_t a = 0; a < shown.size(); ++a)
    for (size_t b = a + 1; b < shown.size(); ++b) {
      if (drop[a] || drop[b]) continue;
      auto& oa = frame.objects[a];
      const auto& ob = frame.objects[b];
      if (std::hypot(oa.position.x - ob.position.x, oa.position.y - ob.position.y) >=
          n.merge_distance)
        continue;
      const auto i = static_cast<size_t>(std::min(shown[a], shown[b]));
      const auto j = static_cast<size_t>(std::max(shown[a], shown[b]));
      double& until = memory.merged_until[i][j];
      if (t >= until && unit(rng) < n.merge_rate * dt)
        until = t + n.merge_min + unit(rng) * std::max(0.0, n.merge_max - n.merge_min);
      if (t >= until) continue;
      oa.position = {(oa.position.x + ob.position.x) / 2, (oa.position.y + ob.position.y) / 2};
      drop[b] = true;
    }
  for (size_t k = shown.size(); k-- > 0;)
    if (drop[k]) {
      frame.objects.erase(frame.objects.begin() + static_cast<std::ptrdiff_t>(k));
      shown.erase(shown.begin() + static_cast<std::ptrdiff_t>(k));
    }
}

}  // namespace

NoiseOptions NoiseOptions::with_memory() {
  NoiseOptions n;
  n.misread_rate = 0.02;
  n.long_occlusion_rate = 0.01;
  n.merge_rate = 0.1;
  return n;
}

NoiseOptions NoiseOptions::scaled(double level) const {
  NoiseOptions n = *this;
  n.occlusion_rate *= level;
  n.misread_rate *= level;
  n.long_occlusion_rate *= level;
  n.merge_rate *= level;
  n.label_flip_probability = std::min(1.0, n.label_flip_probability * level);
  n.spurious_probability = std::min(1.0, n.spurious_probability * level);
  n.dropped_frame_probability = std::min(0.9, n.dropped_frame_probability * level);
  n.position_sigma *= level;
  return n;
}

GeneratedSession generate_session(std::mt19937& rng, const GeneratorOptions& options) {
  std::mt19937 noise_rng(static_cast<unsigned>(rng()));
  GeneratedSession session;
  session.start = options.start;
  std::vector<Thing> things;
  // Which table things each plan step removes (pick) or adds (place/new).
  std::vector<std::vector<int>> step_removes, step_adds;
  std::vector<int> assembly_things_a;  // things of the first placed assembly

  auto grid = [](int slot) {
    return std::pair<double, double>{100.0 + 120.0 * (slot % 5), 100.0 + 120.0 * (slot / 5)};
  };
  int slot = 0;
  auto add_thing = [&](const Part& p) {
    auto [x, y] = grid(slot++);
    things.push_back({p.colour, p.type, x, y, 0, -1});
    return static_cast<int>(things.size()) - 1;
  };
  auto step = [&](assembly::StepKind kind, std::string argument, std::vector<int> removes = {},
                  std::vector<int> adds = {}) {
    session.plan.steps.push_back({kind, std::move(argument), 0});
    step_removes.push_back(std::move(removes));
    step_adds.push_back(std::move(adds));
  };

  if (std::bernoulli_distribution(options.new_part_probability)(rng)) {
    Part p = random_part(
        rng, pick_one(rng, std::vector<PartFunction>{PartFunction::misc, PartFunction::nut}));
    int thing = add_thing(p);
    step(assembly::StepKind::new_part, p.kind(), {}, {thing});
  }

  // Assembly A: a bolt, one to three misc parts, a nut.
  Part bolt = random_part(rng, PartFunction::bolt);
  auto a = Assembly::of(bolt).value();
  std::vector<int> a_parts{add_thing(bolt)};
  step(assembly::StepKind::pick, bolt.kind(), {a_parts.back()});
  const int misc_count = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int i = 0; i < misc_count; ++i) {
    Part misc = random_part(rng, PartFunction::misc);
    auto next = assembly::put(a, Assembly::of(misc).value());
    // Keep thread for the nut (a rhomb nut needs 1 unit).
    if (!next || next->free_ports().bolt_thread < 1) continue;
    a = next.value();
    a_parts.push_back(add_thing(misc));
    step(assembly::StepKind::pick, misc.kind(), {a_parts.back()});
    step(assembly::StepKind::put, "");
  }
  if (a.is_part()) {  // no misc part fitted (cannot happen with the shipped catalogue)
    Part misc = random_part(rng, PartFunction::misc, "bar3");
    a = assembly::put(a, Assembly::of(misc).value()).value();
    a_parts.push_back(add_thing(misc));
    step(assembly::StepKind::pick, misc.kind(), {a_parts.back()});
    step(assembly::StepKind::put, "");
  }
  Part nut = random_part(rng, PartFunction::nut);
  auto tightened = assembly::screw(a, Assembly::of(nut).value());
  if (!tightened) {
    nut = random_part(rng, PartFunction::nut, "cube");
    tightened = assembly::screw(a, Assembly::of(nut).value());
  }
  assert(tightened.ok() && "a bolt with thread left takes a cube");
  a = tightened.value();
  a_parts.push_back(add_thing(nut));
  step(assembly::StepKind::pick, nut.kind(), {a_parts.back()});
  step(assembly::StepKind::screw, "");
  // Placed in a row of its own, 30 mm apart.
  auto place_row = [&](const Assembly& placed, int row) {
    std::vector<int> added;
    double x = 120 + 300.0 * row;
    for (const auto& p : placed.parts()) {
      things.push_back({p.colour, p.type, x, 760, -1, -1});
      added.push_back(static_cast<int>(things.size()) - 1);
      x += 30;
    }
    return added;
  };
  auto a_placed = place_row(a, 0);
  step(assembly::StepKind::place, "A", {}, a_placed);

  // Assembly B (Fig. 2.13): a bolt and a misc part, then A as its nut (or misc part).
  if (std::bernoulli_distribution(options.second_assembly_probability)(rng)) {
    Part bolt2 = random_part(rng, PartFunction::bolt);
    Part misc2 = random_part(rng, PartFunction::misc);
    auto partial = assembly::put(Assembly::of(bolt2).value(), Assembly::of(misc2).value());
    if (partial) {
      auto as_nut = assembly::screw(*partial, a);
      auto as_misc = assembly::put(*partial, a);
      std::optional<Assembly> b;
      int b1 = add_thing(bolt2);
      int b2 = add_thing(misc2);
      step(assembly::StepKind::pick, bolt2.kind(), {b1});
      step(assembly::StepKind::pick, misc2.kind(), {b2});
      step(assembly::StepKind::put, "");
      if (as_nut) {
        step(assembly::StepKind::pick, "A", a_placed);
        step(assembly::StepKind::screw, "");
        b = as_nut.value();
      } else if (as_misc) {
        step(assembly::StepKind::pick, "A", a_placed);
        step(assembly::StepKind::put, "");
        Part nut2 = random_part(rng, PartFunction::nut);
        auto done = assembly::screw(*as_misc, Assembly::of(nut2).value());
        if (done) {
          int n2 = add_thing(nut2);
          step(assembly::StepKind::pick, nut2.kind(), {n2});
          step(assembly::StepKind::screw, "");
          b = done.value();
        }
      }
      if (b) {
        step(assembly::StepKind::place, "B", {}, place_row(*b, 1));
      } else {
        // Undo: B cannot be finished; drop its steps and things (keeps the plan valid).
        while (session.plan.steps.size() > 0 &&
               session.plan.steps.back().kind != assembly::StepKind::place) {
          session.plan.steps.pop_back();
          step_removes.pop_back();
          step_adds.pop_back();
        }
        things.resize(static_cast<size_t>(b1));
      }
    }
  }

  // Ground truth: the plan run on the two-hand model.
  auto run = run_plan(session.plan);
  assert(run.ok() && "generated plan must be valid");
  for (const auto& e : run.steps) {
    TruthAction truth = comparable(e);
    session.truth.push_back(truth);
  }

  // Timeline: things a step adds appear, things it removes disappear, at its start.
  for (size_t i = 0; i < session.plan.steps.size(); ++i) {
    const double t = options.start + options.step_duration * static_cast<double>(i);
    for (int r : step_removes[i]) things[static_cast<size_t>(r)].disappears = t;
    for (int add : step_adds[i]) things[static_cast<size_t>(add)].appears = t;
  }
  // Things added by `new` are not on the table before their step.
  const double end =
      options.start + options.step_duration * static_cast<double>(session.plan.steps.size()) + 2.0;

  // The noisy table stream.
  const NoiseOptions& n = options.noise;
  const double dt = 1.0 / options.frame_rate;
  std::vector<double> occluded_until(things.size(), -1);
  struct Spurious {
    TableObject object;
    int frames_left;
  };
  std::vector<Spurious> spurious;
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> jitter(0, 1);
  const auto& catalogue = Catalogue::standard();
  NoiseMemory memory(things.size());
  for (int k = 0;; ++k) {
    const double t = k * dt;
    if (t > end) break;
    TableFrame frame;
    frame.t = std::round(t * 1000) / 1000;
    std::vector<int> shown;  // the thing of each of frame.objects
    for (size_t i = 0; i < things.size(); ++i) {
      const Thing& th = things[i];
      if (th.appears < 0 || t < th.appears || (th.disappears >= 0 && t >= th.disappears)) continue;
      if (t < occluded_until[i]) continue;
      if (unit(noise_rng) < n.occlusion_rate * dt) {
        occluded_until[i] = t + 0.1 + unit(noise_rng) * std::max(0.0, n.occlusion_max - 0.1);
        continue;
      }
      if (n.long_occlusion_rate > 0 && unit(noise_rng) < n.long_occlusion_rate * dt) {
        occluded_until[i] =
            t + n.long_occlusion_min +
            unit(noise_rng) * std::max(0.0, n.long_occlusion_max - n.long_occlusion_min);
        continue;
      }
      TableObject o;
      o.colour = th.colour;
      o.type = th.type;
      if (n.misread_rate > 0 && t >= memory.misread_until[i] &&
          unit(noise_rng) < n.misread_rate * dt) {
        memory.misread_until[i] =
            t + n.misread_min + unit(noise_rng) * std::max(0.0, n.misread_max - n.misread_min);
        memory.misread_as[i] = misread_label(noise_rng, th.colour, th.type, n.misread_colour_share);
      }
      if (t < memory.misread_until[i]) std::tie(o.colour, o.type) = memory.misread_as[i];
      if (unit(noise_rng) < n.label_flip_probability) {
        std::vector<std::string> others;
        for (const auto& type : catalogue.types())
          if (type.name != o.type && catalogue.offers(o.colour, type.name))
            others.push_back(type.name);
        if (!others.empty()) o.type = pick_one(noise_rng, others);
      }
      o.position = {th.x + n.position_sigma * jitter(noise_rng),
                    th.y + n.position_sigma * jitter(noise_rng)};
      frame.objects.push_back(o);
      shown.push_back(static_cast<int>(i));
    }
    if (n.merge_rate > 0) merge_touching(frame, shown, memory, n, t, dt, noise_rng);
    if (unit(noise_rng) < n.spurious_probability) {
      const auto& type = pick_one(noise_rng, catalogue.types());
      TableObject o;
      o.type = type.name;
      o.colour = pick_one(noise_rng, type.colours);
      o.position = {unit(noise_rng) * 800, unit(noise_rng) * 900};
      spurious.push_back({o, std::uniform_int_distribution<int>(
                                 1, std::max(1, n.spurious_max_frames))(noise_rng)});
    }
    for (auto& s : spurious) {
      if (s.frames_left-- > 0) frame.objects.push_back(s.object);
    }
    std::erase_if(spurious, [](const Spurious& s) { return s.frames_left <= 0; });
    if (unit(noise_rng) < n.dropped_frame_probability) continue;
    session.frames.push_back(std::move(frame));
  }
  return session;
}

}  // namespace werkbank::sim
