// `werkbank track`: a regions stream -> Kalman tracks -> the two hands as a `hands` stream
// (docs/streams.md, "Person-camera streams"), thesis p. 97-100: the Workbench's hand tracking.
#include <iostream>
#include <memory>

#include "command_failure.hpp"
#include "registry.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/scenarios/person_camera.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;

constexpr const char* kRegionsHint =
    "; expected {\"t\":…,\"stream\":\"regions\",\"regions\":[{\"cx\":…,\"cy\":…}]}";

struct TrackArgs {
  std::string input, out;
  int generate = 0;
  TrackerOptions options;
};

// The Workbench from the regions until the hands: one hands line per regions frame.
int run_track(const TrackArgs& a) {
  const char* who = "werkbank track: ";
  if (auto s = a.options.validate(); !s) {
    std::cerr << who << s.error().message << "\n";
    return 2;
  }
  auto out = core::Output::open(a.out);
  if (failed(out, who)) return 1;
  pipeline::WorkbenchOptions options;
  options.stages = {pipeline::StreamType::regions, pipeline::StreamType::hands, false, false};
  options.person_camera.tracker_gate = a.options.gate;
  options.person_camera.tracker_max_misses = a.options.max_misses;
  auto bench = pipeline::Workbench::create(options).value();  // no stage that can fail
  std::unique_ptr<pipeline::Source> source;
  if (a.generate > 0) {
    const auto frames = scenarios::generated_regions_stream(a.generate);
    source = pipeline::GeneratorSource::of("generated person", pipeline::StreamType::regions,
                                           {frames.begin(), frames.end()});
  } else {
    auto lines = pipeline::JsonLinesSource::open(a.input, pipeline::StreamType::regions,
                                                 {{}, false, kRegionsHint});
    if (failed(lines, who)) return 1;
    source = std::move(lines).value();
  }
  std::ostream& o = out.value().stream();
  bench.tap_streams([&o](const pipeline::Packet& p) {
    if (const auto* hands = std::get_if<pipeline::ImageHands>(&p))
      o << reasoning::to_json_line(hands->t, hands->hands) << "\n";
  });
  bench.on_problem([who](const std::string& p) { std::cerr << who << p << "\n"; });
  bench.add_source(std::move(source));
  const Status ran = bench.run();
  o.flush();
  if (failed(ran, who)) return 1;
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("track", "A regions stream -> Kalman tracks -> a hands stream");
  auto a = std::make_shared<TrackArgs>();
  cmd->add_option("INPUT", a->input, "Regions stream (JSON Lines; - for standard input)");
  cmd->add_option("--out", a->out, "Write the hands stream here (default: standard output)");
  cmd->add_option("--generate", a->generate, "Track the regions of generated person N instead");
  cmd->add_option("--gate", a->options.gate, "Association gate, pixels");
  cmd->add_option("--max-misses", a->options.max_misses,
                  "Frames without a region before a track ends");
  on_run(cmd, invocation, [a] {
    if (a->input.empty() && a->generate <= 0) {
      std::cerr << "werkbank track: give INPUT (- for standard input) or --generate N\n";
      return 2;
    }
    return run_track(*a);
  });
}

const CommandRegistration registration{70, &setup};

}  // namespace
}  // namespace werkbank::app
