// Table-image object recognition per 640x480 frame (perception/object_recogniser.hpp) against
// the baseline of running the mean-shift segmentation alone on the whole image at the scale the
// recogniser segments it (processing_width), in the same run; plus task-based recognition inside
// one context area (§6.7) and the colour-threshold baseline, the recogniser without the judgement
// of competing interpretations, and the model with the part detector around focus points (p. 37,
// data/objects/baufix/model-parts.yml.gz). One thread (cv::setNumThreads(1)). Targets: <= 40 ms
// per frame, <= 10 ms task-based.
#include <benchmark/benchmark.h>

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/objects/object_recogniser.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace {

using namespace werkbank;

// The shipped model with the default options, or without the judgement of competing
// interpretations (p. 38) to show what it costs.
const perception::ObjectRecogniser& recogniser(bool judgement = true) {
  static const auto load = [](bool judge) {
    perception::ObjectRecogniserOptions o;
    o.judgement = judge;
    auto r = perception::ObjectRecogniser::load(data_file("objects/baufix/model.yml.gz"), o);
    if (!r) std::abort();
    return std::move(r).value();
  };
  static const auto with = load(true), without = load(false);
  return judgement ? with : without;
}

// A typical medium-level frame (test seed 2, image 5: nine parts, an assembly).
const sim::TableScene& frame() {
  static const auto s = [] {
    sim::TableCameraOptions o;
    o.seed = 2;
    return sim::render_table_scene(o, 5);
  }();
  return s;
}

void BM_Recognise(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& r = recogniser();
  for (auto _ : state) benchmark::DoNotOptimize(r.recognise(frame().image));
}
BENCHMARK(BM_Recognise)->Unit(benchmark::kMillisecond);

void BM_RecogniseWithoutJudgement(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& r = recogniser(false);
  for (auto _ : state) benchmark::DoNotOptimize(r.recognise(frame().image));
}
BENCHMARK(BM_RecogniseWithoutJudgement)->Unit(benchmark::kMillisecond);

// The model trained with the part detector (objects train --part-detector): what the focus
// points, their patches and the third forest cost per frame against BM_Recognise.
void BM_RecogniseWithPartDetector(benchmark::State& state) {
  cv::setNumThreads(1);
  static const auto r =
      perception::ObjectRecogniser::load(data_file("objects/baufix/model-parts.yml.gz"));
  if (!r) std::abort();
  for (auto _ : state) benchmark::DoNotOptimize(r->recognise(frame().image));
}
BENCHMARK(BM_RecogniseWithPartDetector)->Unit(benchmark::kMillisecond);

void BM_RecogniseInContextArea(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& r = recogniser();
  const auto& p = frame().parts.front();
  const cv::Rect area = (p.box + cv::Size(60, 60) - cv::Point(30, 30)) & cv::Rect(0, 0, 640, 480);
  for (auto _ : state) benchmark::DoNotOptimize(r.recognise_in(frame().image, area));
}
BENCHMARK(BM_RecogniseInContextArea)->Unit(benchmark::kMillisecond);

// The mean-shift segmentation alone, at the scale and with the radii the recogniser uses
// (ObjectRecogniserOptions: the image scaled to processing_width first), so that the two
// compare the same work: what the recogniser adds is classification, regions and the judgement.
void BM_BaselineMeanShiftWholeImage(benchmark::State& state) {
  cv::setNumThreads(1);
  const perception::ObjectRecogniserOptions o;
  cv::Mat small, out;
  for (auto _ : state) {
    const double scale =
        std::min(1.0, o.processing_width / static_cast<double>(frame().image.cols));
    cv::resize(frame().image, small, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::pyrMeanShiftFiltering(small, out, o.mean_shift_spatial, o.mean_shift_colour,
                              o.mean_shift_levels);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_BaselineMeanShiftWholeImage)->Unit(benchmark::kMillisecond);

void BM_BaselineColourComponents(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& r = recogniser();
  for (auto _ : state) benchmark::DoNotOptimize(r.recognise_baseline(frame().image));
}
BENCHMARK(BM_BaselineColourComponents)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
