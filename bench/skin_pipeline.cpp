// The whole skin pipeline per frame (classification through the chromaticity lookup table,
// 5x5 median, connected components, region features, mixture update from a face and a moving
// hand) against a straightforward OpenCV baseline in the same run: convertTo, split, r-g by
// division, the M = 3 mixture by Mat arithmetic and exp, threshold, medianBlur,
// connectedComponentsWithStats. One thread (cv::setNumThreads(1)).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace {

using namespace werkbank::perception;

// A person-camera frame: a textured grey-brown background, a face and two hands; the right
// hand moves with k.
cv::Mat scene(cv::Size size, int k) {
  cv::Mat img(size, CV_8UC3);
  cv::theRNG().state = 1234;
  cv::randu(img, cv::Scalar(60, 70, 80), cv::Scalar(140, 130, 120));
  cv::GaussianBlur(img, img, cv::Size(7, 7), 0);
  const double s = size.width / 640.0;
  auto pt = [s](double x, double y) {
    return cv::Point(static_cast<int>(x * s), static_cast<int>(y * s));
  };
  cv::ellipse(img, pt(320, 140), cv::Size(int(55 * s), int(72 * s)), 0, 0, 360,
              cv::Scalar(120, 150, 205), -1);
  cv::ellipse(img, pt(150, 360), cv::Size(int(35 * s), int(45 * s)), 20, 0, 360,
              cv::Scalar(110, 145, 200), -1);
  cv::ellipse(img, pt(460 + 3 * (k % 20), 350), cv::Size(int(35 * s), int(45 * s)), -20, 0, 360,
              cv::Scalar(115, 148, 206), -1);
  cv::Mat noise(size, CV_8UC3);
  cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(12));
  img += noise;
  return img;
}

SkinSegmenter make_segmenter(const cv::Mat& first, cv::Size size) {
  SkinOptions o;  // the documented defaults (= data/skin/options.json)
  auto seg = SkinSegmenter::create(o, SkinLocus::thesis());
  const double s = size.width / 640.0;
  const cv::Rect face(int(265 * s), int(68 * s), int(110 * s), int(144 * s));
  if (!seg || !seg.value().initialise_face(first, face)) std::abort();
  return std::move(seg).value();
}

void BM_SkinPipeline(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Size size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 20; ++k) frames.push_back(scene(size, k));
  SkinSegmenter seg = make_segmenter(frames[0], size);
  const double s = size.width / 640.0;
  const std::vector<cv::Rect> face{cv::Rect(int(265 * s), int(68 * s), int(110 * s), int(144 * s))};
  long k = 0, regions = 0, updates = 0;
  for (auto _ : state) {
    const SkinFrame f = seg.process(frames[k % frames.size()], k / 25.0, face);
    regions += static_cast<long>(f.regions.size());
    updates += f.training_pixels > 0 ? 1 : 0;
    benchmark::DoNotOptimize(f.mask.data);
    ++k;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
  state.counters["regions"] = static_cast<double>(regions) / std::max(1L, k);
  state.counters["updates"] = static_cast<double>(updates) / std::max(1L, k);
}

void BM_OpenCvBaseline(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Size size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 20; ++k) frames.push_back(scene(size, k));
  // The same model the pipeline starts from.
  const SkinModel model = make_segmenter(frames[0], size).model();
  long k = 0;
  cv::Mat f32, sum, r, g, p, term, dr, dg, mask, smooth, labels, stats, centroids;
  std::vector<cv::Mat> ch;
  for (auto _ : state) {
    frames[k % frames.size()].convertTo(f32, CV_32FC3);
    cv::split(f32, ch);
    sum = ch[0] + ch[1] + ch[2] + 1e-6f;
    cv::divide(ch[2], sum, r);
    cv::divide(ch[1], sum, g);
    p = cv::Mat::zeros(size, CV_32F);
    for (const auto& c : model.components) {
      const auto& G = c.gaussian;
      const double det = G.determinant();
      cv::subtract(r, G.mean_r, dr);
      cv::subtract(g, G.mean_g, dg);
      // -1/2 d^T Sigma^-1 d, Eq. 4.2
      term = (dr.mul(dr) * G.var_gg - 2.0 * G.var_rg * dr.mul(dg) + dg.mul(dg) * G.var_rr) *
             (-0.5 / det);
      cv::exp(term, term);
      p += term * (c.weight * G.peak());
    }
    cv::compare(p, model.s_class, mask, cv::CMP_GE);
    cv::medianBlur(mask, smooth, 5);
    const int n = cv::connectedComponentsWithStats(smooth, labels, stats, centroids, 8, CV_32S);
    benchmark::DoNotOptimize(n);
    ++k;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}

// The stages one by one on the first frame's data (one thread): 0 classification through the
// lookup table, 1 cv::medianBlur 5x5 (the former median), 2 the binary box-count median now
// used, 3 connected components and region features, 4 the model fit and lookup-table rebuild
// of an update (train_skin_model + ChromaticityLut::build on the face pixels).
void BM_SkinStage(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Size size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const int stage = static_cast<int>(state.range(2));
  const cv::Mat frame = scene(size, 0);
  SkinSegmenter seg = make_segmenter(frame, size);
  ChromaticityLut lut;
  SkinOptions o;
  lut.build(seg.model(), o.min_intensity, &seg.locus());
  cv::Mat mask, smooth;
  lut.classify(frame, mask);
  binary_median(mask, smooth, 5);
  const double s = size.width / 640.0;
  const cv::Rect face(int(265 * s), int(68 * s), int(110 * s), int(144 * s));
  cv::Mat region = cv::Mat::zeros(size, CV_8U);
  cv::fillPoly(region, std::vector<std::vector<cv::Point>>{face_ellipse(face, 0.4)}, 255);
  const auto pixels = skin_like_pixels(frame, region, seg.locus(), o.min_intensity, 4000);
  for (auto _ : state) {
    switch (stage) {
      case 0:
        lut.classify(frame, mask);
        benchmark::DoNotOptimize(mask.data);
        break;
      case 1: {
        cv::Mat out;
        cv::medianBlur(mask, out, 5);
        benchmark::DoNotOptimize(out.data);
        break;
      }
      case 2: {
        cv::Mat out;
        binary_median(mask, out, 5);
        benchmark::DoNotOptimize(out.data);
        break;
      }
      case 3: {
        auto regions = extract_regions(smooth, o.min_region_area);
        benchmark::DoNotOptimize(regions.data());
        break;
      }
      default: {
        auto m = train_skin_model(pixels, o.model);
        lut.build(*m, o.min_intensity, &seg.locus());
        benchmark::DoNotOptimize(lut.entries_evaluated());
        break;
      }
    }
  }
}

BENCHMARK(BM_SkinStage)
    ->ArgsProduct({{640}, {480}, {0, 1, 2, 3, 4}})
    ->ArgsProduct({{1280}, {720}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinPipeline)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCvBaseline)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
