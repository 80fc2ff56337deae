// Canonical liaison-graph key and isomorphism test for assemblies of 5, 20 and 50 parts,
// against Boost.Graph's isomorphism() on the same graphs as the baseline; and the canonical
// key of the symmetric graphs of issue 33 against the search before it
// (canonical_key_by_complete_search, given at most 5 000 nodes: it runs for minutes on
// most of them, so it reports that it ran out instead).
//   build/bench/werkbank_bench_assembly_canonical
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>

#include "tests/assembly/random_assemblies.hpp"
#include "tests/assembly/symmetric_graphs.hpp"
#include "werkbank/assembly/canonical_form.hpp"
#include "werkbank/assembly/liaison.hpp"

namespace {

using namespace werkbank::assembly;

// Random assemblies of exactly `parts` parts (seeded), each paired with a copy whose
// identities and line order are shuffled (isomorphic, different text).
struct Case {
  std::vector<LiaisonGraph> graphs, shuffled;
};

const Case& cases(int parts) {
  static std::map<int, Case> all;
  auto it = all.find(parts);
  if (it != all.end()) return it->second;
  Case c;
  testing_support::RandomAssemblies random(static_cast<unsigned>(parts) * 7919u, false);
  for (int attempt = 0; attempt < 20000 && c.graphs.size() < 16; ++attempt) {
    Assembly a = random.grown(parts);
    if (static_cast<int>(a.size()) != parts) continue;
    LiaisonGraph g = LiaisonGraph::from_assembly(a);
    auto lines = g.line_texts();
    std::shuffle(lines.begin(), lines.end(), random.rng());
    std::string text;
    for (const auto& l : lines) text += l + "\n";
    c.graphs.push_back(g);
    c.shuffled.push_back(*LiaisonGraph::parse(text));
  }
  return all.emplace(parts, std::move(c)).first->second;
}

void CanonicalKey(benchmark::State& state) {
  const Case& c = cases(static_cast<int>(state.range(0)));
  if (c.graphs.empty()) return state.SkipWithError("no assembly of that size");
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.graphs[i++ % c.graphs.size()].canonical_key());
  }
  state.counters["parts"] = static_cast<double>(c.graphs[0].size());
}

void IsomorphicByCanonicalKeys(benchmark::State& state) {
  const Case& c = cases(static_cast<int>(state.range(0)));
  if (c.graphs.empty()) return state.SkipWithError("no assembly of that size");
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % c.graphs.size();
    if (!isomorphic(c.graphs[k], c.shuffled[k])) state.SkipWithError("not isomorphic");
  }
}

void IsomorphicByBoost(benchmark::State& state) {
  const Case& c = cases(static_cast<int>(state.range(0)));
  if (c.graphs.empty()) return state.SkipWithError("no assembly of that size");
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % c.graphs.size();
    if (!isomorphic_by_boost(c.graphs[k], c.shuffled[k])) state.SkipWithError("not isomorphic");
  }
}

// The symmetric graphs: 0 = 20 separate bar7 with 7 bolts each (the probe's 4 KB), 1 = 200 of
// them (44 KB), 2 = a chain of 160 bar7 with 5 free bolts on each, 3 = the same of 200 bars,
// 4 = a ring of 160 bar3 with a middle bolt each.
const LiaisonGraph& symmetric(int which) {
  static const std::vector<LiaisonGraph> graphs = [] {
    std::vector<LiaisonGraph> g;
    for (const std::string& text :
         {symmetric_graphs::separate_bars(20, 7), symmetric_graphs::separate_bars(200, 7),
          symmetric_graphs::bar_chain(160, 5), symmetric_graphs::bar_chain(200, 5),
          symmetric_graphs::bar_ring(160)})
      g.push_back(*LiaisonGraph::parse(text));
    return g;
  }();
  return graphs.at(static_cast<std::size_t>(which));
}

void SymmetricCanonicalKey(benchmark::State& state) {
  const LiaisonGraph& g = symmetric(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(g.canonical_key());
  state.counters["parts"] = static_cast<double>(g.size());
}

void SymmetricCanonicalKeyBefore(benchmark::State& state) {
  const LiaisonGraph& g = symmetric(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    if (!canonical_key_by_complete_search(g, 5000))
      return state.SkipWithError("the search before needs more than 5000 nodes");
  }
  state.counters["parts"] = static_cast<double>(g.size());
}

BENCHMARK(SymmetricCanonicalKey)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(SymmetricCanonicalKeyBefore)
    ->DenseRange(0, 4)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(CanonicalKey)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(IsomorphicByCanonicalKeys)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(IsomorphicByBoost)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
