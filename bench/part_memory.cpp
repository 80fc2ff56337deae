// Part memory throughput (issue 4: >= 1 million recognised parts per second on one core):
// 20 parts per table image with jitter and label flips, through PartMemory, against a
// straightforward baseline in the same run that keeps labels as strings in maps and
// rebuilds every label per detection.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "werkbank/reasoning/part_memory.hpp"

namespace {

using namespace werkbank::reasoning;

std::vector<TableFrame> make_frames(int parts, int count) {
  const char* types[][2] = {{"red", "round-bolt"},   {"wood", "bar3"},   {"wood", "bar5"},
                            {"yellow", "cube"},      {"purple", "ring"}, {"blue", "hexagon-bolt"},
                            {"orange", "rhomb-nut"}, {"red", "felly"}};
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter(0, 2);
  std::bernoulli_distribution flip(0.05);
  std::vector<TableFrame> frames(static_cast<size_t>(count));
  for (auto& f : frames)
    for (int i = 0; i < parts; ++i) {
      TableObject o;
      const auto& ty = types[i % 8];
      o.colour = ty[0];
      o.type = flip(rng) && std::string(ty[0]) == "wood" ? "bar7" : ty[1];
      o.position = {60.0 * (i % 5) + jitter(rng), 60.0 * (i / 5) + jitter(rng)};
      f.objects.push_back(o);
    }
  return frames;
}

// The baseline: the same rules (N_rec voting, T_skip, label replacement) written plainly.
class NaivePartMemory {
 public:
  explicit NaivePartMemory(PartMemoryOptions o) : o_(o) {}
  size_t process(const TableFrame& frame) {
    std::vector<bool> matched(tracks_.size(), false);
    size_t changes = 0;
    for (const auto& d : frame.objects) {
      const std::string label = d.colour + "-" + d.type;
      int best = -1;
      double best_d = o_.position_tolerance;
      for (size_t i = 0; i < tracks_.size(); ++i) {
        if (matched[i] || tracks_[i].colour != d.colour) continue;
        const double dist = std::hypot(tracks_[i].x - d.position.x, tracks_[i].y - d.position.y);
        if (dist <= best_d) {
          best_d = dist;
          best = static_cast<int>(i);
        }
      }
      if (best < 0) {
        tracks_.push_back({d.colour, label, d.position.x, d.position.y, frame.t, 1, false, {}});
        tracks_.back().votes[label] = 1;
        matched.push_back(true);
        continue;
      }
      auto& t = tracks_[static_cast<size_t>(best)];
      matched[static_cast<size_t>(best)] = true;
      t.last_seen = frame.t;
      t.x += o_.position_smoothing * (d.position.x - t.x);
      t.y += o_.position_smoothing * (d.position.y - t.y);
      if (t.stable) continue;
      ++t.votes[label];
      if (++t.recognitions >= o_.n_rec) {
        int most = 0;
        for (const auto& [l, n] : t.votes)
          if (n > most) most = n, t.label = l;
        t.stable = true;
        ++changes;
      }
    }
    for (size_t i = 0; i < tracks_.size();) {
      if (!matched[i] && frame.t - tracks_[i].last_seen > o_.t_skip) {
        tracks_.erase(tracks_.begin() + static_cast<long>(i));
        matched.erase(matched.begin() + static_cast<long>(i));
        ++changes;
      } else {
        ++i;
      }
    }
    return changes;
  }

 private:
  struct Track {
    std::string colour, label;
    double x, y, last_seen;
    int recognitions;
    bool stable;
    std::map<std::string, int> votes;
  };
  PartMemoryOptions o_;
  std::vector<Track> tracks_;
};

template <typename Memory>
void run(benchmark::State& state, Memory& memory, std::vector<TableFrame>& frames) {
  double t = 0;
  size_t i = 0;
  for (auto _ : state) {
    auto& f = frames[i++ % frames.size()];
    f.t = (t += 0.02);
    benchmark::DoNotOptimize(memory.process(f));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(frames[0].objects.size()));
}

void BM_PartMemory(benchmark::State& state) {
  auto frames = make_frames(static_cast<int>(state.range(0)), 1000);
  PartMemory memory;
  run(state, memory, frames);
  state.counters["replaced_labels"] = static_cast<double>(memory.statistics().replaced_labels);
}

void BM_NaivePartMemory_Baseline(benchmark::State& state) {
  auto frames = make_frames(static_cast<int>(state.range(0)), 1000);
  NaivePartMemory memory{PartMemoryOptions{}};
  run(state, memory, frames);
}

BENCHMARK(BM_PartMemory)->Arg(20)->Arg(50);
BENCHMARK(BM_NaivePartMemory_Baseline)->Arg(20)->Arg(50);

}  // namespace

BENCHMARK_MAIN();
