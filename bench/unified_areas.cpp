// Unified context areas per frame (thesis 6.7, perception/unified_areas.hpp): the office
// domain's right-hand recogniser with N = 3000 samples, at 8 frames of a generated office
// sequence (reaches, lifts, typing). BM_UnifiedAreas merges the samples' context areas into
// one area per expected type (O(N) binning, then the few pieces) and rasterises each into a
// 192 x 144 weight mask; the baseline in the same run, BM_NaiveAreas, paints every sample's
// own area into the masks of its type (the same masks). Target: <= 0.5 ms per frame (issue 13).
#include <benchmark/benchmark.h>

#include <memory>

#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

struct Setup {
  ActionDomain domain;
  std::vector<std::unique_ptr<HandActionRecogniser>> frames;  // one per benchmarked frame
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.domain = load_action_domain("office").value();
    out.domain.samples = 3000;
    const auto spec = GestureModelSet::load_file(out.domain.trajectories_file).value();
    eval::OfficeTrainingOptions train;
    train.persons = 2;
    train.repetitions = 4;
    const auto trained = eval::train_office_trajectories(spec, train).value();
    const auto seq = eval::office_sequence(150, 0, 4, 2);
    for (int k = 0; k < 8; ++k) {
      auto hand = std::make_unique<HandActionRecogniser>(
          out.domain, hand_model_set(out.domain, trained, "R").value(), Hand::right);
      // Frame k of 8 through the sequence.
      const int until = 30 + k * (seq.motion.frames() - 40) / 8;
      for (int f = 0; f < until; ++f)
        hand->step(seq.motion.right[static_cast<size_t>(f)],
                   seq.motion.left[static_cast<size_t>(f)],
                   seq.scene.frames[static_cast<size_t>(f)], f / 25.0);
      out.frames.push_back(std::move(hand));
    }
    return out;
  }();
  return s;
}

void BM_UnifiedAreas(benchmark::State& state) {
  const auto& s = setup();
  size_t k = 0;
  for (auto _ : state) {
    const HandActionRecogniser* hand = s.frames[k++ % s.frames.size()].get();
    const auto areas = unify_context_areas(std::span(&hand, 1), s.domain.classifiers, 0.0);
    for (const auto& a : areas.objects) benchmark::DoNotOptimize(rasterise(a, 192, 144));
  }
}
BENCHMARK(BM_UnifiedAreas)->Unit(benchmark::kMicrosecond);

void BM_NaiveAreas(benchmark::State& state) {
  const auto& s = setup();
  size_t k = 0;
  for (auto _ : state) {
    const HandActionRecogniser& hand = *s.frames[k++ % s.frames.size()];
    for (const char* type : {"phone", "cup", "book", "keyboard"})
      benchmark::DoNotOptimize(naive_unified_mask(hand, type, 192, 144, 0.0));
  }
}
BENCHMARK(BM_NaiveAreas)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
