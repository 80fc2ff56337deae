// `werkbank replay OBS.jsonl [--json]`: the symbolic layer (part memory, two-hand model,
// action rules) on a recorded observation stream, and the demo section that replays the
// bundled session data/sessions/demo-session.jsonl.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::reasoning;

struct ReplayOptions {
  std::string file;
  std::string options_file;
  bool json = false;
  bool unfiltered = false;
  bool changes = false;
};

std::string seconds(double t) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << t;
  return out.str();
}

// Replays `stream`, printing either text (reasons and hand states) or JSON lines.
void replay(const ObservationStream& stream, SymbolicSession& session, bool json, bool show_changes,
            std::ostream& out) {
  for (const auto& observation : stream.observations) {
    for (const auto& step : session.process(observation)) {
      if (json) {
        for (const auto& e : step.events) out << to_json_line(e) << "\n";
        continue;
      }
      if (show_changes || !step.events.empty())
        out << "t=" << seconds(step.change.t) << "  " << to_string(step.change.kind) << ": "
            << step.change.reason << "\n";
      for (const auto& e : step.events) {
        out << "    " << describe(e) << "\n";
        if (e.kind != ActionKind::fusion) out << "      hands: " << describe(e.hands) << "\n";
      }
    }
  }
  if (json) {
    out << "{\"scene\":" << to_json(session.scene()) << "}\n";
    return;
  }
  out << "\nat t=" << seconds(session.scene().t) << ", after " << stream.observations.size()
      << " observations:\n"
      << describe(session.scene());
}

int run_replay(const ReplayOptions& options) {
  PartMemoryOptions memory;
  if (options.unfiltered) {
    memory = PartMemoryOptions::unfiltered();
  } else {
    auto loaded = PartMemoryOptions::load_file(options.options_file.empty()
                                                   ? data_file("reasoning/part-memory.json")
                                                   : std::filesystem::path(options.options_file));
    if (!loaded) {
      std::cerr << "werkbank replay: " << loaded.error().message << "\n";
      return 1;
    }
    memory = loaded.value();
  }
  auto stream = load_observations(options.file);
  if (!stream) {
    std::cerr << "werkbank replay: " << stream.error().message << "\n";
    return 1;
  }
  for (const auto& p : stream->problems) std::cerr << "werkbank replay: " << p.message << "\n";
  SymbolicSession session(memory);
  replay(stream.value(), session, options.json, options.changes, std::cout);
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "replay",
      "Replay an observation stream (JSON Lines): inferred actions with reasons, hand states");
  auto options = std::make_shared<ReplayOptions>();
  cmd->add_option("file", options->file, "Observation stream (JSON Lines, DESIGN.md)")->required();
  cmd->add_flag("--json", options->json,
                "Print the event stream as JSON Lines, then {\"scene\":…} with table and hands");
  cmd->add_option("--options", options->options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_flag("--unfiltered", options->unfiltered,
                "No part-memory filtering (N_rec 1, T_skip 0): every flicker is a change");
  cmd->add_flag("--changes", options->changes,
                "Also print the part memory's scene changes that caused no action");
  on_run(cmd, invocation, [options] { return run_replay(*options); });
}

int demo_replay(DemoContext& context) {
  const auto file = data_file("sessions/demo-session.jsonl");
  auto stream = load_observations(file);
  if (!stream) {
    context.out << stream.error().message << "\n";
    return 1;
  }
  context.out << "A recorded construction session (" << file.filename().string() << ", "
              << stream->observations.size()
              << " table images,\n10 per second, with occlusions, label flips, spurious "
                 "detections and dropped images)\nreplayed through the part memory and the "
                 "action rules of Fig. 2.12: each inferred action\nwith its reason and the hand "
                 "states after it (hand 1 = left, hand 2 = right):\n\n";
  for (const auto& p : stream->problems) context.out << "  " << p.message << "\n";
  auto memory = PartMemoryOptions::load_file(data_file("reasoning/part-memory.json"));
  if (!memory) {
    context.out << memory.error().message << "\n";
    return 1;
  }
  SymbolicSession session(memory.value());
  replay(stream.value(), session, false, false, context.out);
  const auto& stats = session.memory().statistics();
  context.out << "\nThe part memory bridged " << stats.bridged_gaps
              << " short occlusions, replaced " << stats.replaced_labels
              << " flipped labels and dropped " << stats.dropped_candidates
              << " spurious detections.\n";
  for (const auto& item : session.scene().table)
    if (item.is_assembly) context.facts["reasoning.assembly"] = item.notation;
  context.facts["reasoning.scene"] = to_json(session.scene());
  return 0;
}

const CommandRegistration registration{30, &setup};
const DemoRegistration demo{30, "Symbolic action detection (part memory, two hands, Fig. 2.12)",
                            &demo_replay};

}  // namespace
}  // namespace werkbank::app
