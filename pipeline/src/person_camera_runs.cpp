// `werkbank skin run`, `werkbank track` and `werkbank gestures recognise`: the Workbench from
// one person-camera stream until another.
#include "werkbank/pipeline/person_camera_runs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <utility>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

namespace {

using perception::RegionsFrame;

// One frame's regions: the regions stream's line, or a readable summary.
void write_frame(std::ostream& out, const RegionsFrame& f, bool jsonl) {
  if (jsonl) {
    out << perception::to_json_line(f) << "\n";
    return;
  }
  out << f.frame << " t=" << std::fixed << std::setprecision(2) << f.t << ": ";
  if (!f.note.empty()) {
    out << f.note << "\n";
    return;
  }
  out << f.regions.size() << " regions";
  for (const auto& r : f.regions)
    out << " (" << std::setprecision(1) << r.cx << ", " << r.cy << " area "
        << static_cast<int>(r.area) << (r.is_face ? " face" : "") << ")";
  if (f.training_pixels > 0) out << ", model updated from " << f.training_pixels << " px";
  out << "\n";
  out.unsetf(std::ios::fixed);
}

constexpr const char* kRegionsHint =
    "; expected {\"t\":…,\"stream\":\"regions\",\"regions\":[{\"cx\":…,\"cy\":…}]}";

}  // namespace

Status segment_skin(const SkinRunOptions& a, std::ostream& out, const LineSink& problem,
                    const std::function<void(int, int)>& advance) {
  WorkbenchOptions options;
  options.stages = {StreamType::image, StreamType::regions, false, false};
  auto& camera = options.person_camera;
  camera.skin_options = a.options;
  camera.skin_model = a.model;
  camera.skin_init = a.init;
  camera.skin_pictures = a.out;
  camera.skin_frame_names = true;
  if (a.moving) {
    camera.motion.mode = perception::MotionMode::restrict;
    camera.skin_adapt = false;
  }
  auto source = VideoSource::open(a.input, Camera::person, a.max_frames, a.fps);
  if (!source) return source.error();
  const int total = source.value()->total();
  camera.skin_init_retries = total != 1;  // a single image has no later frame
  camera.skin_wave_frames =
      std::max(1, static_cast<int>(std::ceil(a.wave_seconds * source.value()->fps())));
  if (total > 0) camera.skin_wave_frames = std::min(camera.skin_wave_frames, total);
  auto bench = Workbench::create(options);
  if (!bench) return bench.error();
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) return Error("cannot create " + a.out + ": " + ec.message());
  }
  const int shown = a.max_frames > 0 && total > 0 ? std::min(a.max_frames, total)
                                                  : (a.max_frames > 0 ? a.max_frames : total);
  int done = 0;
  bool started = false;
  bench.value().tap_streams([&](const Packet& p) {
    if (std::holds_alternative<Image>(p)) ++done;
    const auto* frame = std::get_if<RegionsFrame>(&p);
    if (!frame) return;
    started = started || frame->note.empty();
    write_frame(out, *frame, a.jsonl);
    if (total > 0 && advance) advance(done, shown);
  });
  bench.value().on_problem(problem);
  bench.value().add_source(std::move(source).value());
  if (auto s = bench.value().run(); !s) return s;
  if (!started) return Error("the model was never initialised (" + a.init + ")");
  return ok_status();
}

Status track_hands(const TrackRunOptions& a, std::unique_ptr<Source> regions,
                   const LineSink& problem) {
  auto out = core::Output::open(a.out);
  if (!out) return out.error();
  WorkbenchOptions options;
  options.stages = {StreamType::regions, StreamType::hands, false, false};
  options.person_camera.tracker_gate = a.tracker.gate;
  options.person_camera.tracker_selection = a.tracker.selection;
  options.person_camera.tracker_max_misses = a.tracker.max_misses;
  auto bench = Workbench::create(options).value();  // no stage that can fail
  if (!regions) {
    auto lines = JsonLinesSource::open(a.input, StreamType::regions, {{}, false, kRegionsHint});
    if (!lines) return lines.error();
    regions = std::move(lines).value();
  }
  std::ostream& o = out.value().stream();
  bench.tap_streams([&o](const Packet& p) {
    if (const auto* hands = std::get_if<ImageHands>(&p))
      o << reasoning::to_json_line(hands->t, hands->hands) << "\n";
  });
  bench.on_problem(problem);
  bench.add_source(std::move(regions));
  const Status ran = bench.run();
  o.flush();
  return ran;
}

Status recognise_activities(const ActivityRunOptions& a, const LineSink& problem) {
  WorkbenchOptions options;
  options.stages = {StreamType::hands, StreamType::observations, false, false};
  options.person_camera.domain = a.domain;
  options.person_camera.gesture_models = a.models;
  auto bench = Workbench::create(options);
  if (!bench) return bench.error();
  std::ostream* o = nullptr;
  bool passed = false;  // the packet just delivered was written as its line
  auto in = JsonLinesSource::open(a.input, StreamType::hands,
                                  {[&](const std::string& line) {
                                     *o << line << "\n";
                                     passed = true;
                                   },
                                   true, ""});
  auto out = core::Output::open(a.out);
  if (!in) return in.error();
  if (!out) return out.error();
  o = &out.value().stream();
  bench.value().tap_streams([&](const Packet& p) {
    const auto* made = std::get_if<reasoning::Observation>(&p);
    if (!std::exchange(passed, false) && made) *o << reasoning::to_json_line(*made) << "\n";
  });
  bench.value().on_problem(problem);
  bench.value().add_source(std::move(in).value());
  const Status ran = bench.value().run();
  o->flush();
  return ran;
}

}  // namespace werkbank::pipeline
