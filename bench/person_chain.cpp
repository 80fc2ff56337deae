// The person camera's chain per real 427x240 frame, one thread (issue 29, item 5: <= 5 ms CPU):
// the current chain of `werkbank run` (SkinStage: the global model adapting every frame as
// data/skin/options.json says, then TrackingStage's HandTracker) against the chain `werkbank eval
// hands` validated (the global model static, moving skin of consecutive frames, the tracker),
// in the same run, on the consecutive frames of a shared Something-Else clip at 427x240 (clip 2,
// 48 frames, cycled). Skipped with what is missing when the shared data is absent.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/skin/moving_skin.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"

namespace {

using namespace werkbank::perception;
namespace fs = std::filesystem;

std::vector<cv::Mat> clip_frames(benchmark::State& state) {
  cv::setNumThreads(1);
  const fs::path dir = werkbank::shared_data_directory() / "person/something-else/videos/2";
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".jpg") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<cv::Mat> frames;
  for (const auto& f : files) frames.push_back(cv::imread(f.string(), cv::IMREAD_COLOR));
  if (frames.empty()) state.SkipWithError((dir.string() + " is missing (shared data)").c_str());
  return frames;
}

SkinSegmenter segmenter(bool adapt) {
  auto options = SkinOptions::load_file(werkbank::data_file("skin/options.json"));
  auto model = SkinModel::load_file(werkbank::data_file("skin/global-model.json"));
  if (!options || !model) std::abort();
  if (!adapt) options.value().adapt = false;
  auto seg = SkinSegmenter::create(options.value());
  if (!seg) std::abort();
  seg.value().initialise_model(model.value());
  return std::move(seg).value();
}

std::vector<TrackerRegion> tracker_regions(const SkinFrame& f,
                                           const std::vector<SkinRegion>& regions) {
  SkinFrame frame = f;
  frame.regions = regions;
  return regions_frame(frame).regions;
}

// `werkbank run`'s chain: skin (the options' model update) -> tracker.
void BM_CurrentChain(benchmark::State& state) {
  const auto frames = clip_frames(state);
  if (frames.empty()) return;
  SkinSegmenter seg = segmenter(true);
  HandTracker tracker;
  long k = 0, regions = 0;
  for (auto _ : state) {
    const SkinFrame f = seg.process(frames[k % frames.size()], k / 12.0);
    tracker.step(regions_frame(f).regions);
    regions += static_cast<long>(f.regions.size());
    ++k;
  }
  state.counters["width"] = frames[0].cols;
  state.counters["regions"] = static_cast<double>(regions) / std::max(1L, k);
}

// `eval hands`' validated chain: skin (static model) -> moving skin -> tracker.
void BM_ValidatedChain(benchmark::State& state) {
  const auto frames = clip_frames(state);
  if (frames.empty()) return;
  SkinSegmenter seg = segmenter(false);
  MovingSkin motion;  // restrict, difference 25, dilate 9
  HandTracker tracker;
  long k = 0, regions = 0;
  for (auto _ : state) {
    const cv::Mat& bgr = frames[k % frames.size()];
    const SkinFrame f = seg.process(bgr, k / 12.0);
    const auto moving = motion.regions(bgr, f.mask);
    tracker.step(tracker_regions(f, moving));
    regions += static_cast<long>(moving.size());
    ++k;
  }
  state.counters["width"] = frames[0].cols;
  state.counters["regions"] = static_cast<double>(regions) / std::max(1L, k);
}

BENCHMARK(BM_CurrentChain)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_ValidatedChain)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
