// Canonical liaison-graph key and isomorphism test for assemblies of 5, 20 and 50 parts,
// against Boost.Graph's isomorphism() on the same graphs as the baseline.
//   build/bench/werkbank_bench_assembly_canonical
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>

#include "tests/assembly/random_assemblies.hpp"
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

BENCHMARK(CanonicalKey)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(IsomorphicByCanonicalKeys)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(IsomorphicByBoost)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
