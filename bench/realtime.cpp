// Real time (issue 15): both cameras at 25 Hz on one core (cv::setNumThreads(1)) through
// every stage of the Workbench, per stage and per camera, and the real-time factor = the
// frame period (40 ms) / the time per frame (counter `rt_factor`; >= 1 keeps up):
//   person camera, 192x144 generated frames: skin segmentation (pipeline::SkinStage) ->
//     tracking (TrackingStage) -> activity recognition (ActivityStage, models trained here on
//     three generated persons, 1 000 Condensation samples);
//   table camera, 640x480 rendered scenes: the object recogniser (TableObjectStage) -> part
//     memory and the symbolic stages (reasoning::SymbolicSession).
// And the shipped configuration on a scripted session (BM_BothCamerasShipped, below).
// The baseline in the same run: the person camera with the naive skin classification
// (Eq. 4.1/4.11 evaluated per pixel, no lookup table; cv::medianBlur;
// cv::connectedComponentsWithStats) instead of the skin stage's.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/skin/skin_model.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/reasoning/session.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/table_camera.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace {

using namespace werkbank;
constexpr double kPeriod = 1.0 / 25.0;  // both cameras at 25 Hz

struct Setup {
  pipeline::PersonCameraOptions shipped_options;  // the same models with the shipped N = 3500
  std::vector<cv::Mat> person;  // 192x144 frames of a generated person (seed 7, person 101)
  std::vector<pipeline::RegionsFrame> regions;      // their skin stage output
  std::vector<pipeline::ImageHands> hands;          // their tracking stage output
  std::vector<cv::Mat> table;                       // 640x480 scenes (medium, seed 2)
  std::vector<reasoning::Observation> table_lines;  // their object stage output
  pipeline::PersonCameraOptions person_options;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    const auto sequence = sim::generate_construction_sequence(sim::SimPerson::random(101, 2), 7);
    const int frames = std::min(sequence.frames(), 250);
    for (int f = 0; f < frames; ++f)
      out.person.push_back(sim::render_person_frame(sequence, f, {}));
    // Two-hand models trained on generated persons 1-3 (as tests/eval/workbench_activities).
    auto domain = perception::load_domain("construction").value();
    auto spec = perception::GestureModelSet::load_file(domain.models_file).value();
    eval::ActivityTrainingOptions train;
    train.persons = 3;
    train.sequences_per_person = 4;
    auto models = eval::train_construction_models(spec, domain, train).value();
    models.parameters.samples = 1000;
    const auto file =
        std::filesystem::temp_directory_path() / "werkbank_bench_realtime_models.json";
    std::ofstream(file) << models.to_json();
    out.person_options.gesture_models = file;
    models.parameters.samples =
        perception::GestureModelSet::load_file(domain.models_file).value().parameters.samples;
    const auto shipped =
        std::filesystem::temp_directory_path() / "werkbank_bench_realtime_shipped_models.json";
    std::ofstream(shipped) << models.to_json();
    out.shipped_options.gesture_models = shipped;
    auto skin = pipeline::SkinStage::create(out.person_options).value();
    pipeline::TrackingStage tracking(out.person_options);
    for (int f = 0; f < frames; ++f) {
      const double t = f * kPeriod;
      for (auto& r : skin.process({t, out.person[f]}, t)) {
        for (auto& h : tracking.process(r, t)) out.hands.push_back(h);
        out.regions.push_back(std::move(r));
      }
    }
    sim::TableCameraOptions table;
    table.seed = 2;
    auto objects = pipeline::TableObjectStage::create({}).value();
    for (int k = 0; k < 10; ++k) {
      out.table.push_back(sim::render_table_scene(table, k).image);
      for (auto& o :
           objects.process({k * kPeriod, out.table.back(), pipeline::Camera::table}, k * kPeriod))
        out.table_lines.push_back(std::move(o));
    }
    return out;
  }();
  return s;
}

void real_time(benchmark::State& state) {
  // iterations x 40 ms / the measured time: the real-time factor.
  state.counters["rt_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kPeriod, benchmark::Counter::kIsRate);
}

// --- person camera ----------------------------------------------------------------------

void BM_PersonSkin(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  auto skin = pipeline::SkinStage::create(s.person_options).value();
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(f) * kPeriod;
    benchmark::DoNotOptimize(skin.process({t, s.person[f % s.person.size()]}, t));
    ++f;
  }
  real_time(state);
}
BENCHMARK(BM_PersonSkin)->Unit(benchmark::kMillisecond);

// The naive skin classification, the baseline: the same model (the global mixture) per pixel.
struct NaiveSkin {
  perception::SkinModel model =
      perception::SkinModel::load_file(data_file("skin/global-model.json")).value();
  cv::Mat mask, smooth, labels, stats, centroids;
  pipeline::RegionsFrame process(const cv::Mat& bgr, double t) {
    mask.create(bgr.size(), CV_8U);
    for (int y = 0; y < bgr.rows; ++y) {
      const auto* p = bgr.ptr<cv::Vec3b>(y);
      auto* m = mask.ptr<unsigned char>(y);
      for (int x = 0; x < bgr.cols; ++x) {
        const double sum = double(p[x][0]) + p[x][1] + p[x][2];
        m[x] =
            sum >= 30 && model.probability(p[x][2] / sum, p[x][1] / sum) >= model.s_class ? 255 : 0;
      }
    }
    cv::medianBlur(mask, smooth, 5);
    const int n = cv::connectedComponentsWithStats(smooth, labels, stats, centroids, 8, CV_32S);
    pipeline::RegionsFrame out;
    out.t = t;
    for (int i = 1; i < n; ++i) {
      if (stats.at<int>(i, cv::CC_STAT_AREA) < 50) continue;
      perception::TrackerRegion r;
      r.cx = centroids.at<double>(i, 0);
      r.cy = centroids.at<double>(i, 1);
      r.area = stats.at<int>(i, cv::CC_STAT_AREA);
      r.x = stats.at<int>(i, cv::CC_STAT_LEFT);
      r.y = stats.at<int>(i, cv::CC_STAT_TOP);
      r.width = stats.at<int>(i, cv::CC_STAT_WIDTH);
      r.height = stats.at<int>(i, cv::CC_STAT_HEIGHT);
      out.regions.push_back(r);
    }
    return out;
  }
};

void BM_PersonSkinNaive(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  NaiveSkin naive;
  std::size_t f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(naive.process(s.person[f % s.person.size()], f * kPeriod));
    ++f;
  }
  real_time(state);
}
BENCHMARK(BM_PersonSkinNaive)->Unit(benchmark::kMillisecond);

void BM_PersonTracking(benchmark::State& state) {
  const auto& s = setup();
  pipeline::TrackingStage tracking(s.person_options);
  std::size_t f = 0;
  for (auto _ : state) {
    const auto& r = s.regions[f % s.regions.size()];
    if (f % s.regions.size() == 0) tracking = pipeline::TrackingStage(s.person_options);
    benchmark::DoNotOptimize(tracking.process(r, r.t));
    ++f;
  }
  real_time(state);
}
BENCHMARK(BM_PersonTracking)->Unit(benchmark::kMicrosecond);

void BM_PersonActivity(benchmark::State& state) {
  const auto& s = setup();
  auto activity = pipeline::ActivityStage::create(s.person_options).value();
  std::size_t f = 0;
  for (auto _ : state) {
    const auto& h = s.hands[f % s.hands.size()];
    // One pass of the sequence, again from the start, with times going on.
    const double t = static_cast<double>(f) * kPeriod;
    benchmark::DoNotOptimize(activity.process(h, t));
    ++f;
  }
  real_time(state);
}
BENCHMARK(BM_PersonActivity)->Unit(benchmark::kMillisecond);

// The whole person camera: skin (the stage's, or the naive baseline) -> tracking -> activities.
struct PersonChain {
  explicit PersonChain(const Setup& s) : PersonChain(s.person_options) {}
  explicit PersonChain(const pipeline::PersonCameraOptions& o)
      : skin(pipeline::SkinStage::create(o).value()),
        tracking(o),
        activity(pipeline::ActivityStage::create(o).value()) {}
  std::vector<reasoning::Observation> step(const cv::Mat& frame, double t, bool naive_skin) {
    std::vector<pipeline::RegionsFrame> regions;
    if (naive_skin)
      regions.push_back(naive.process(frame, t));
    else
      regions = skin.process({t, frame}, t);
    std::vector<reasoning::Observation> out;
    for (const auto& r : regions)
      for (const auto& h : tracking.process(r, t))
        for (auto& a : activity.process(h, t)) out.push_back(std::move(a));
    return out;
  }
  pipeline::SkinStage skin;
  NaiveSkin naive;
  pipeline::TrackingStage tracking;
  pipeline::ActivityStage activity;
};

template <bool kNaive>
void person_camera(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  PersonChain chain(s);
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(f) * kPeriod;
    benchmark::DoNotOptimize(chain.step(s.person[f % s.person.size()], t, kNaive));
    ++f;
  }
  real_time(state);
}
void BM_PersonCamera(benchmark::State& state) { person_camera<false>(state); }
void BM_PersonCameraNaiveSkin(benchmark::State& state) { person_camera<true>(state); }
BENCHMARK(BM_PersonCamera)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PersonCameraNaiveSkin)->Unit(benchmark::kMillisecond);

// --- table camera -----------------------------------------------------------------------

void BM_TableObjects(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  auto objects = pipeline::TableObjectStage::create({}).value();
  std::size_t k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k) * kPeriod;
    benchmark::DoNotOptimize(
        objects.process({t, s.table[k % s.table.size()], pipeline::Camera::table}, t));
    ++k;
  }
  real_time(state);
}
BENCHMARK(BM_TableObjects)->Unit(benchmark::kMillisecond);

void BM_TableSymbolic(benchmark::State& state) {
  const auto& s = setup();
  reasoning::SymbolicSession session;
  std::size_t k = 0;
  for (auto _ : state) {
    auto o = s.table_lines[k % s.table_lines.size()];
    o.t = static_cast<double>(k) * kPeriod;
    o.table.t = o.t;
    benchmark::DoNotOptimize(session.process(o));
    ++k;
  }
  real_time(state);
}
BENCHMARK(BM_TableSymbolic)->Unit(benchmark::kMicrosecond);

// The whole table camera: the object recogniser -> part memory and the symbolic stages.
struct TableChain {
  pipeline::TableObjectStage objects = pipeline::TableObjectStage::create({}).value();
  reasoning::SymbolicSession session;
  void step(const cv::Mat& frame, double t) {
    for (const auto& o : objects.process({t, frame, pipeline::Camera::table}, t))
      benchmark::DoNotOptimize(session.process(o));
  }
};

void BM_TableCamera(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  TableChain chain;
  std::size_t k = 0;
  for (auto _ : state) {
    chain.step(s.table[k % s.table.size()], static_cast<double>(k) * kPeriod);
    ++k;
  }
  real_time(state);
}
BENCHMARK(BM_TableCamera)->Unit(benchmark::kMillisecond);

// --- both cameras: one frame of each per 40 ms --------------------------------------------

void BM_BothCameras(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  PersonChain person(s);
  TableChain table;
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(f) * kPeriod;
    for (const auto& a : person.step(s.person[f % s.person.size()], t, false))
      benchmark::DoNotOptimize(table.session.process(a));
    table.step(s.table[f % s.table.size()], t);
    ++f;
  }
  real_time(state);
}
BENCHMARK(BM_BothCameras)->Unit(benchmark::kMillisecond);

// --- the shipped configuration on a scripted session ----------------------------------------
// Both cameras of a scripted two-camera session (sim/two_camera_session.hpp: the plan
// demo-propeller, person 301, seed 7, medium level; the person camera's textured 192x144 frames,
// the table camera's 640x480 frames with sensor noise of σ 2 grey levels added to every frame,
// as a real camera's frames are never equal), the activity models with the shipped N = 3500,
// the table camera recognising the whole image (arg 0) or only where it changed (arg 1,
// TableRecognition::changed). The first 10 s (250 frames).
struct SessionFrames {
  std::vector<cv::Mat> person, table;
};

const SessionFrames& session_frames() {
  static const SessionFrames s = [] {
    SessionFrames out;
    std::ifstream in(data_file("plans/demo-propeller.plan"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto plan = assembly::parse_plan(text, "demo-propeller.plan");
    if (!plan) std::abort();
    auto session =
        sim::script_two_camera_session(*plan, sim::SimPerson::random(301, 1), 7, {}).value();
    const int frames = std::min(session.frame_count(), 250);
    for (int f = 0; f < frames; ++f) {
      out.person.push_back(sim::render_session_person_frame(session, f));
      cv::Mat table = sim::render_session_table_frame(session, f), noisy,
              noise(table.size(), CV_16SC3);
      cv::theRNG().state = 1000 + static_cast<std::uint64_t>(f);
      cv::randn(noise, 0, 2);
      table.convertTo(noisy, CV_16SC3);
      noisy += noise;
      noisy.convertTo(table, CV_8UC3);
      out.table.push_back(table);
    }
    return out;
  }();
  return s;
}

void BM_BothCamerasShipped(benchmark::State& state) {
  cv::setNumThreads(1);
  const auto& s = setup();
  const auto& frames = session_frames();
  PersonChain person(s.shipped_options);
  pipeline::TableCameraOptions table_options;
  if (state.range(0) == 1) table_options.recognition = pipeline::TableRecognition::changed;
  TableChain table{pipeline::TableObjectStage::create(table_options).value(),
                   reasoning::SymbolicSession()};
  std::size_t f = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(f) * kPeriod;
    const std::size_t k = f % frames.person.size();
    if (k == 0 && f > 0) {  // the session again from its start
      person = PersonChain(s.shipped_options);
      table = TableChain{pipeline::TableObjectStage::create(table_options).value(),
                         reasoning::SymbolicSession()};
    }
    for (const auto& a : person.step(frames.person[k], t, false))
      benchmark::DoNotOptimize(table.session.process(a));
    table.step(frames.table[k], t);
    ++f;
  }
  real_time(state);
  state.counters["table_pixel_share"] =
      table.objects.looked().pixel_share / std::max(1, table.objects.looked().images);
}
BENCHMARK(BM_BothCamerasShipped)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
