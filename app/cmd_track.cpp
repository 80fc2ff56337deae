// `werkbank track`: a regions stream -> Kalman tracks -> the two hands as a `hands` stream
// (docs/streams.md, "Person-camera streams"), thesis p. 97-100: the Workbench's hand tracking.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/pipeline/person_camera_runs.hpp"
#include "werkbank/scenarios/person_camera.hpp"

namespace werkbank::app {
namespace {

// The Workbench from the regions (of INPUT or of a generated person) until the hands.
int run_track(const pipeline::TrackRunOptions& a, int generate) {
  const char* who = "werkbank track: ";
  if (auto s = a.tracker.validate(); !s) return fail("track", s.error().message, 2);
  std::unique_ptr<pipeline::Source> generated;
  if (generate > 0) generated = scenarios::generated_regions_source(generate);
  const Status ran = pipeline::track_hands(a, std::move(generated), lines_to_stderr(who));
  return failed(ran, who) ? 1 : 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("track", "A regions stream -> Kalman tracks -> a hands stream");
  auto a = std::make_shared<pipeline::TrackRunOptions>();
  auto generate = std::make_shared<int>(0);
  cmd->add_option("INPUT", a->input, "Regions stream (JSON Lines; - for standard input)");
  cmd->add_option("--out", a->out, "Write the hands stream here (default: standard output)");
  cmd->add_option("--generate", *generate, "Track the regions of generated person N instead");
  cmd->add_option("--gate", a->tracker.gate, "Association gate, pixels");
  cmd->add_option("--selection", a->tracker.selection,
                  "The two hands: travel (p. 100, default) or area (the largest regions)");
  cmd->add_option("--max-misses", a->tracker.max_misses, "Missed frames before a track ends");
  on_run(cmd, invocation, [a, generate] {
    if (a->input.empty() && *generate <= 0) {
      std::cerr << "werkbank track: give INPUT (- for standard input) or --generate N\n";
      return 2;
    }
    return run_track(*a, *generate);
  });
}

const CommandRegistration registration{70, &setup};

}  // namespace
}  // namespace werkbank::app
