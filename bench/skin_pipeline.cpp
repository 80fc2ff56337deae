// The whole skin pipeline per frame (classification through the chromaticity lookup table,
// 5x5 median, connected components, region features, mixture update from a face and a moving
// hand) against a straightforward OpenCV baseline in the same run: convertTo, split, r-g by
// division, the M = 3 mixture by Mat arithmetic and exp, threshold, medianBlur,
// connectedComponentsWithStats. One thread (cv::setNumThreads(1)).
//
// And the comparison an OpenCV user would make (BM_SkinOnFrames against BM_OpenCvLutBaseline):
// the same skin model as a quantised (r, g) table through cv::calcBackProject on chromaticity
// images made by cv::divide, the same 5x5 median (cv::medianBlur) and cv::connectedComponents-
// WithStats, on real frames (the shared Pratheepan face photos at 640x480 and the shared
// Something-Else clips at their 427x240) and on the hard level's generated person frames
// (640x480). Both start from the global model (data/skin/global-model.json) and do not adapt,
// so the work is the same; the "mask_differs" counter is the share of pixels whose skin label
// differs before the median (the quantisation of r = R/(R+G+B)).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/skin/chromaticity_lut.hpp"
#include "werkbank/perception/skin/skin_segmenter.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"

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

// The frames of one set (0 Pratheepan face photos, 1 Something-Else clips, 2 hard-level
// generated frames); empty with `missing` set when the shared data is absent.
std::vector<cv::Mat> frame_set(int set, std::string* missing) {
  namespace fs = std::filesystem;
  std::vector<cv::Mat> frames;
  if (set == 2) {
    const auto seq =
        werkbank::sim::generate_construction_sequence(werkbank::sim::SimPerson::random(150, 4), 4);
    werkbank::sim::PersonCameraOptions o;
    o.look = werkbank::sim::PersonSceneLook::at("hard", 7);
    o.width = 640;
    o.height = 480;
    for (int f = 0; f < seq.frames() && frames.size() < 40; f += 5)
      frames.push_back(werkbank::sim::render_person_frame(seq, f, o));
    return frames;
  }
  const fs::path root =
      werkbank::shared_data_directory() /
      (set == 0 ? "skin/pratheepan/images/face_photo" : "person/something-else/videos");
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    *missing = root.string() + " is missing (shared data)";
    return frames;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root, ec))
    if (e.is_regular_file() && e.path().extension() == ".jpg") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const std::size_t stride = set == 0 ? 1 : 8;  // the clips: every 8th frame, 40-odd frames
  for (std::size_t i = 0; i < files.size(); i += stride) {
    cv::Mat img = cv::imread(files[i].string(), cv::IMREAD_COLOR);
    if (img.empty()) continue;
    if (set == 0) cv::resize(img, img, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
    frames.push_back(img);
  }
  return frames;
}

const SkinModel& global_model() {
  static const SkinModel m = [] {
    auto loaded = SkinModel::load_file(werkbank::data_file("skin/global-model.json"));
    if (!loaded) std::abort();
    return loaded.value();
  }();
  return m;
}

// The frames of the set state.range(0) names (one thread); none, and the benchmark skipped
// with what is missing, when the shared data is absent.
std::vector<cv::Mat> frames_or_skip(benchmark::State& state) {
  cv::setNumThreads(1);
  std::string missing;
  auto frames = frame_set(static_cast<int>(state.range(0)), &missing);
  if (frames.empty()) state.SkipWithError(missing.c_str());
  return frames;
}

// werkbank's pipeline on the set: classification, median, regions with their features.
void BM_SkinOnFrames(benchmark::State& state) {
  const auto frames = frames_or_skip(state);
  if (frames.empty()) return;
  SkinOptions o;
  o.adapt = false;
  auto seg = SkinSegmenter::create(o, SkinLocus::thesis());
  if (!seg) std::abort();
  seg.value().initialise_model(global_model());
  long k = 0, regions = 0;
  for (auto _ : state) {
    const SkinFrame f = seg.value().process(frames[k % frames.size()], k / 25.0);
    regions += static_cast<long>(f.regions.size());
    benchmark::DoNotOptimize(f.mask.data);
    ++k;
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["regions"] = static_cast<double>(regions) / std::max(1L, k);
}

// What an OpenCV user writes with the same model: the (r, g) labels as a 256 x 256 histogram,
// r = 255 R / (R+G+B) and g by cv::divide, cv::calcBackProject, the intensity floor as a mask,
// cv::medianBlur 5x5, cv::connectedComponentsWithStats.
void BM_OpenCvLutBaseline(benchmark::State& state) {
  const auto frames = frames_or_skip(state);
  if (frames.empty()) return;
  const SkinOptions o;
  const SkinLocus locus = SkinLocus::thesis();
  ChromaticityLut lut;
  lut.build(global_model(), o.min_intensity, &locus);
  cv::Mat table(ChromaticityLut::bins, ChromaticityLut::bins, CV_32F);
  for (int r = 0; r < ChromaticityLut::bins; ++r)
    for (int g = 0; g < ChromaticityLut::bins; ++g) table.at<float>(r, g) = lut.label(r, g);
  const int channels[] = {0, 1};
  const float range[] = {0, 256};
  const float* ranges[] = {range, range};
  std::vector<cv::Mat> bgr;
  cv::Mat sum, r, g, rg, mask, bright, smooth, labels, stats, centroids, ours;
  double differs = 0, pixels = 0;
  long k = 0;
  for (auto _ : state) {
    const cv::Mat& frame = frames[k % frames.size()];
    cv::split(frame, bgr);
    cv::add(bgr[0], bgr[1], sum, cv::noArray(), CV_16U);
    cv::add(sum, bgr[2], sum, cv::noArray(), CV_16U);
    cv::divide(bgr[2], sum, r, 255.0, CV_8U);
    cv::divide(bgr[1], sum, g, 255.0, CV_8U);
    cv::merge(std::vector<cv::Mat>{r, g}, rg);
    cv::calcBackProject(&rg, 1, channels, table, mask, ranges);
    cv::compare(sum, o.min_intensity, bright, cv::CMP_GE);
    cv::bitwise_and(mask, bright, mask);
    cv::medianBlur(mask, smooth, 5);
    const int n = cv::connectedComponentsWithStats(smooth, labels, stats, centroids, 8, CV_32S);
    benchmark::DoNotOptimize(n);
    if (static_cast<std::size_t>(k) < frames.size()) {
      state.PauseTiming();
      lut.classify(frame, ours);
      differs += cv::countNonZero(ours != mask);
      pixels += static_cast<double>(frame.total());
      state.ResumeTiming();
    }
    ++k;
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["mask_differs"] = pixels > 0 ? differs / pixels : 0;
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
// 0 Pratheepan face photos (640x480), 1 Something-Else clips (427x240), 2 hard level (640x480).
BENCHMARK(BM_SkinOnFrames)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCvLutBaseline)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
