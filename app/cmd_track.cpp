// `werkbank track`: a regions stream -> Kalman tracks -> the two hands as a `hands` stream
// (DESIGN.md, "Person-camera streams"), thesis p. 97-100.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/scenarios/person_camera.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::perception;

struct TrackArgs {
  std::string input, out;
  int generate = 0;
  TrackerOptions options;
};

int run_track(const TrackArgs& a) {
  if (auto s = a.options.validate(); !s) {
    std::cerr << "werkbank track: " << s.error().message << "\n";
    return 2;
  }
  auto out = core::Output::open(a.out);
  if (!out) {
    std::cerr << "werkbank track: " << out.error().message << "\n";
    return 1;
  }
  std::ostream& o = out.value().stream();
  HandTracker tracker(a.options);
  if (a.generate > 0) {
    for (const auto& frame : scenarios::generated_regions_stream(a.generate))
      o << reasoning::to_json_line(frame.t, hand_observations(tracker.step(frame.regions))) << "\n";
    return 0;
  }
  auto in = core::Input::open(a.input);
  if (!in) {
    std::cerr << "werkbank track: " << in.error().message << "\n";
    return 1;
  }
  core::JsonLinesReader reader(in.value().stream(), in.value().name());
  std::string line;
  while (reader.next(line)) {
    auto parsed = parse_regions_line(line);
    if (!parsed) {
      reader.report(
          parsed.error().message +
          "; expected {\"t\":…,\"stream\":\"regions\",\"regions\":[{\"cx\":…,\"cy\":…}]}");
      for (const auto& p : reader.take_new_problems())
        std::cerr << "werkbank track: " << p.message() << "\n";
      continue;
    }
    if (!*parsed) continue;  // a line of another stream
    const auto& frame = **parsed;
    o << reasoning::to_json_line(frame.t, hand_observations(tracker.step(frame.regions))) << "\n";
  }
  o.flush();
  for (const auto& p : reader.take_new_problems())
    std::cerr << "werkbank track: " << p.message() << "\n";
  if (auto verdict = reader.verdict(); !verdict) {
    std::cerr << "werkbank track: " << verdict.error().message << "\n";
    return 1;
  }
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
