// One step of one hand's integrated action recogniser with object context (thesis Ch. 6.4,
// Algorithm 1): HandActionRecogniser of the construction domain (6 child models, Pick(X) /
// Place(X) / Connect), the right hand of a generated person with 20 objects in the scene per
// frame, at N = 1 000, 3 000, 10 000, 100 000 samples. The baseline in the same run is the
// same Condensation engine on the same one-hand models and velocities without a context
// (BM_HandStepNoContext): the context may cost at most 1.5x (issue 12).
#include <benchmark/benchmark.h>

#include <random>

#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/sim/action_scene.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

struct Setup {
  ActionDomain domain;
  GestureModelSet right;  // hand_model_set(…, "R")
  sim::ActivitySequence sequence;
  std::vector<std::vector<reasoning::SceneObject>> objects;  // 20 per frame
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.domain = load_action_domain("construction").value();
    const auto spec = GestureModelSet::load_file(out.domain.trajectories_file).value();
    const auto trained = eval::train_hand_trajectories(spec, {}).value();
    out.right = hand_model_set(out.domain, trained, "R").value();
    out.sequence = sim::generate_construction_sequence(sim::SimPerson::random(150, 4), /*seed=*/4);
    const auto scene = sim::generate_action_scene(out.sequence, {}, 4);
    // Fill every frame up to 20 objects with parts elsewhere on the table (fixed per id).
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> x(0, 320), y(120, 240);
    const char* types[] = {"cube", "bar3", "round-bolt", "hexagon-bolt", "rhomb-nut"};
    std::vector<reasoning::SceneObject> extra;
    for (int i = 0; i < 20; ++i) {
      std::string id = "x";
      id += static_cast<char>('a' + i);
      extra.push_back({id, types[i % 5], "red", {x(rng), y(rng)}});
    }
    for (const auto& frame : scene.frames) {
      auto objects = frame;
      for (size_t i = 0; objects.size() < 20; ++i) objects.push_back(extra[i]);
      objects.resize(20);
      out.objects.push_back(std::move(objects));
    }
    return out;
  }();
  return s;
}

void rate(benchmark::State& state) {
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_HandActionStep(benchmark::State& state) {
  const auto& s = setup();
  ActionDomain domain = s.domain;
  domain.samples = static_cast<int>(state.range(0));
  GestureModelSet models = s.right;
  models.parameters.samples = domain.samples;
  HandActionRecogniser rec(domain, models, reasoning::Hand::right);
  const auto& seq = s.sequence;
  int f = 0;
  for (auto _ : state) {
    auto r = rec.step(seq.right[f], seq.left[f], s.objects[static_cast<size_t>(f)], f / 25.0);
    benchmark::DoNotOptimize(r);
    if (++f == seq.frames()) {
      f = 0;
      rec.reset();
    }
  }
  rate(state);
}
BENCHMARK(BM_HandActionStep)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

void BM_HandStepNoContext(benchmark::State& state) {
  const auto& s = setup();
  GestureModelSet models = s.right;
  models.parameters.samples = static_cast<int>(state.range(0));
  CondensationRecogniser rec(models);
  const auto& seq = s.sequence;
  int f = 0;
  for (auto _ : state) {
    const auto& now = seq.right[f];
    const auto& before = seq.right[f > 0 ? f - 1 : 0];
    const double z[2] = {now[0] - before[0], now[1] - before[1]};
    auto r = rec.step(std::span<const double>(z, 2), f / 25.0);
    benchmark::DoNotOptimize(r);
    if (++f == seq.frames()) {
      f = 0;
      rec.reset();
    }
  }
  rate(state);
}
BENCHMARK(BM_HandStepNoContext)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
