// One Condensation step (select, predict, update; thesis Fig. 5.4) with the 6 construction
// child models, at N = 1 000, 3 500, 10 000, 100 000 samples; the baseline in the same run is the
// same filter written the obvious way: multinomial selection by binary search in the cumulative
// weights (O(N log N), so the ratio does not grow with N), Eq. 5.9 with one exp per feature and
// the model interpolated per window term, at N = 1 000, 3 500 and 10 000.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"
#include "werkbank/sim/activity_generator.hpp"

using namespace werkbank::perception;
using namespace werkbank::eval;

namespace {

const GestureModelSet& models() {
  static const GestureModelSet m = [] {
    auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/construction.json"));
    auto t = train_construction_models(spec.value(), load_domain("construction").value(), {});
    return t.value();
  }();
  return m;
}

const std::vector<std::vector<double>>& observations() {
  static const auto z = [] {
    const auto seq =
        werkbank::sim::generate_construction_sequence(werkbank::sim::SimPerson::random(150, 4), 4);
    return two_hand_features(seq.left, seq.right);
  }();
  return z;
}

void BM_CondensationStep(benchmark::State& state) {
  auto m = models();
  m.parameters.samples = static_cast<int>(state.range(0));
  CondensationRecogniser rec(m);
  const auto& z = observations();
  size_t f = 0;
  for (auto _ : state) {
    auto r = rec.step(z[f], 0.04 * f);
    benchmark::DoNotOptimize(r);
    if (++f == z.size()) {
      f = 0;
      rec.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CondensationStep)
    ->Arg(1000)
    ->Arg(3500)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

// Baseline: the same filter written the obvious way (binary-search selection).
struct BaselineFilter {
  const GestureModelSet& m;
  std::mt19937_64 rng{1};
  CondensationRecogniser helper;  // for initial_sample / predict only
  std::vector<Sample> s;
  std::vector<double> w;
  std::vector<std::vector<double>> hist;
  explicit BaselineFilter(const GestureModelSet& models, int n) : m(models), helper(models) {
    for (int i = 0; i < n; ++i) s.push_back(helper.initial_sample());
    w.assign(n, 1.0 / n);
  }
  void step(const std::vector<double>& z) {
    hist.push_back(z);
    const size_t n = s.size();
    std::vector<Sample> next;
    std::vector<double> cumulative(n);
    std::partial_sum(w.begin(), w.end(), cumulative.begin());
    std::uniform_real_distribution<double> u(0, 1);
    for (size_t k = 0; k < n; ++k) {
      if (k >= 0.9 * n) {
        next.push_back(helper.initial_sample());
        continue;
      }
      const double r = u(rng) * cumulative.back();
      const size_t i = std::min<size_t>(
          n - 1, std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
      Sample x = s[i];
      if (!helper.predict(x)) x = helper.initial_sample();
      next.push_back(x);
    }
    s = next;
    double total = 0;
    const int win = m.parameters.window;
    for (size_t i = 0; i < n; ++i) {
      double p = 1;
      const auto& child = m.children[s[i].child];
      for (int j = 0; j < m.feature_count(); ++j) {
        double e = 0;
        int used = 0;
        for (int u2 = 0; u2 < win && u2 < static_cast<int>(hist.size()); ++u2) {
          const double pos = s[i].phi - s[i].rho * u2;
          if (pos < 0) break;
          const double d = hist[hist.size() - 1 - u2][j] -
                           s[i].alpha * CondensationRecogniser::interpolate(child, pos, j);
          e += std::pow(d, 2);
          ++used;
        }
        const double sg = child.sigma[j];
        p *= std::exp(-e / (2 * sg * sg * std::max(used - 1, 1))) /
             (std::sqrt(2 * std::numbers::pi) * sg);
      }
      w[i] = p;
      total += p;
    }
    for (auto& x : w) x = total > 0 ? x / total : 1.0 / n;
  }
};

void BM_BaselineStep(benchmark::State& state) {
  BaselineFilter f(models(), static_cast<int>(state.range(0)));
  const auto& z = observations();
  size_t k = 0;
  for (auto _ : state) {
    f.step(z[k]);
    if (++k == z.size()) k = 0;
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BaselineStep)->Arg(1000)->Arg(3500)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
