// The commands that are configurations of the Workbench (pipeline/workbench.hpp):
//   `werkbank replay OBS.jsonl|- [--json] [--db FILE] [--record DIR]`: one observation
//     source through the symbolic layer (part memory, two-hand model, action rules) and the
//     fusion of placed assemblies; the demo section replays data/sessions/demo-session.jsonl.
//   `werkbank run [--person SPEC] [--observations FILE…] [--generate SEED] …`: the whole
//     pipeline on the sources given, every event as a JSON line, then the scene.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/scenarios/simulated_session.hpp"
#include "workbench_flags.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::reasoning;
using pipeline::Workbench;
using pipeline::WorkbenchEvent;

struct ReplayOptions {
  std::string file;
  WorkbenchFlags workbench;
  bool json = false;
};

std::string seconds(double t) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << t;
  return out.str();
}

// Prints the Workbench's events as they happen: text (scene changes with the actions they
// caused, reasons and hand states) or JSON lines (the action events). Stored assemblies are
// printed only when a database is attached (`show_stored`).
class ReplayPrinter {
 public:
  ReplayPrinter(std::ostream& out, bool json, bool show_changes, bool show_stored)
      : out_(out), json_(json), show_changes_(show_changes), show_stored_(show_stored) {}

  void operator()(const WorkbenchEvent& e) {
    switch (e.kind) {
      case WorkbenchEvent::Kind::change:
        pending_ = e.change;
        if (show_changes_) flush_change();
        return;
      case WorkbenchEvent::Kind::action:
        if (json_) {
          out_ << to_json_line(e.action) << "\n";
          return;
        }
        flush_change();
        out_ << "    " << describe(e.action) << "\n";
        if (e.action.kind != ActionKind::fusion)
          out_ << "      hands: " << describe(e.action.hands) << "\n";
        return;
      case WorkbenchEvent::Kind::activity:
        if (json_) {
          out_ << to_json_line(e) << "\n";
          return;
        }
        // The model, then what the domain says it means: "Connect (connect Put, p_end 0.29)".
        out_ << "t=" << seconds(e.t) << "  activity: " << e.activity.model << " (";
        if (e.activity.hand) out_ << to_string(*e.activity.hand) << " hand, ";
        if (!e.activity.action.empty()) out_ << e.activity.action << ", ";
        if (!e.activity.connect.empty()) out_ << e.activity.connect << ", ";
        out_ << "p_end " << std::setprecision(3) << e.activity.p_end << std::setprecision(6)
             << ")\n";
        return;
      case WorkbenchEvent::Kind::stored:
        if (!show_stored_) return;
        if (json_) {
          out_ << to_json_line(e) << "\n";
          return;
        }
        out_ << "    Stored " << e.stored.scene_id << " as assembly #" << e.stored.database_id
             << (e.stored.inserted ? " (new)" : " (known)") << ": " << e.stored.canonical_key
             << "\n";
        return;
      case WorkbenchEvent::Kind::reply:
        return;
    }
  }

 private:
  void flush_change() {
    if (!pending_) return;
    out_ << "t=" << seconds(pending_->t) << "  " << to_string(pending_->kind) << ": "
         << pending_->reason << "\n";
    pending_.reset();
  }

  std::ostream& out_;
  bool json_, show_changes_, show_stored_;
  std::optional<SceneChange> pending_;
};

// Runs `workbench` with a printer subscribed and prints the scene at the end.
int replay(Workbench& workbench, bool json, bool show_changes, bool show_stored,
           std::ostream& out) {
  workbench.subscribe(ReplayPrinter(out, json, show_changes, show_stored));
  if (auto s = workbench.run(); !s) {
    std::cerr << "werkbank replay: " << s.error().message << "\n";
    return 1;
  }
  const auto snapshot = workbench.snapshot();
  if (json) {
    out << "{\"scene\":" << to_json(snapshot.scene) << "}\n";
    return 0;
  }
  out << "\nat t=" << seconds(snapshot.scene.t) << ", after " << snapshot.observations
      << " observations:\n"
      << describe(snapshot.scene);
  return 0;
}

int run_replay(const ReplayOptions& options) {
  auto source = pipeline::JsonLinesSource::open(options.file);
  if (!source) {
    std::cerr << "werkbank replay: cannot open observation stream " << options.file << "\n";
    return 1;
  }
  pipeline::WorkbenchOptions wo;
  wo.session_title = "replay " + options.file;
  auto bench = open_workbench(options.workbench, "replay", wo);
  if (!bench) return 1;
  bench->add_source(std::move(source).value());
  return replay(*bench, options.json, options.workbench.changes,
                !options.workbench.database.empty(), std::cout);
}

void setup_replay(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "replay",
      "Replay an observation stream (JSON Lines): inferred actions with reasons, hand states");
  auto options = std::make_shared<ReplayOptions>();
  cmd->add_option("file", options->file,
                  "Observation stream (JSON Lines, docs/streams.md), or - for stdin")
      ->required();
  cmd->add_flag("--json", options->json,
                "Print the event stream as JSON Lines, then {\"scene\":…} with table and hands");
  add_workbench_flags(cmd, options->workbench, "observations.jsonl, events.jsonl");
  on_run(cmd, invocation, [options] { return run_replay(*options); });
}

struct RunOptions {
  SourceFlags sources;
  WorkbenchFlags workbench;
  bool sim = false;  // `werkbank serve --sim`'s session, as fast as the stages go
  int seed = 1;
  bool dialog = false;  // answer the text observations on the live scene
};

int run_workbench(const RunOptions& o) {
  pipeline::WorkbenchOptions wo;
  if (auto s = apply_person_camera_flags(o.sources, wo); !s) {
    std::cerr << "werkbank run: " << s.error().message << "\n";
    return 2;
  }
  wo.session_title = "werkbank run";
  auto bench = open_workbench(o.workbench, "run", wo);
  if (!bench) return 1;
  bool person_failed = false;
  if (int code = add_sources(o.sources, *bench, "run", &person_failed); code != 0) return code;
  if (o.sim)
    for (auto& source : scenarios::simulated_session_sources(static_cast<unsigned>(o.seed)))
      bench->add_source(std::move(source));
  // The dialog reads the Workbench's scene when a text observation arrives; names given
  // in the run are kept in memory for the run.
  assembly::InMemoryAssemblyStore names;
  dialog::Dialog dialog(&names);
  if (o.dialog) pipeline::attach_dialog(*bench, dialog);
  bench->subscribe([&o](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::change || o.workbench.changes)
      std::cout << pipeline::to_json_line(e) << "\n";
  });
  if (auto s = bench->run(); !s) {
    std::cerr << "werkbank run: " << s.error().message << "\n";
    return 1;
  }
  std::cout << "{\"scene\":" << to_json(bench->scene()) << "}\n";
  return person_failed ? 1 : 0;
}

void setup_run(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "run", "The whole pipeline on its sources: every event as JSON Lines, then the scene");
  auto o = std::make_shared<RunOptions>();
  add_source_flags(cmd, o->sources);
  cmd->add_flag("--sim", o->sim,
                "Add a simulated session (as `werkbank serve --sim`): sim/'s generated table "
                "session and a rendered person camera, as fast as the stages go");
  cmd->add_option("--seed", o->seed, "Seed of the --sim session (default 1)");
  cmd->add_flag("--dialog", o->dialog,
                "Answer the text observations (--observations lines {\"t\":…,\"stream\":"
                "\"text\",\"text\":…}) with the dialog on the scene at their time: reply events");
  add_workbench_flags(cmd, o->workbench,
                      "image, regions, hands, observations, events, probabilities, timings");
  on_run(cmd, invocation, [o] { return run_workbench(*o); });
}

void setup(CLI::App& root, Invocation& invocation) {
  setup_replay(root, invocation);
  setup_run(root, invocation);
}

int demo_replay(DemoContext& context) {
  const auto file = data_file("sessions/demo-session.jsonl");
  auto source = pipeline::JsonLinesSource::open(file.string());
  auto memory = pipeline::load_part_memory_options("");
  if (!source || !memory) {
    context.out << (source ? memory.error().message : source.error().message) << "\n";
    return 1;
  }
  pipeline::WorkbenchOptions wo;
  wo.memory = memory.value();
  auto workbench = Workbench::create(wo);
  if (!workbench) {
    context.out << workbench.error().message << "\n";
    return 1;
  }
  auto& bench = workbench.value();
  bench.on_problem([&context](const std::string& p) { context.out << "  " << p << "\n"; });
  bench.add_source(std::move(source).value());
  // The introduction names the number of table images, so count them first.
  int images = 0;
  if (auto counted = pipeline::JsonLinesSource::open(file.string())) {
    while (auto packet = counted.value()->next()) ++images;
  }
  context.out << "A recorded construction session (" << file.filename().string() << ", " << images
              << " table images,\n10 per second, with occlusions, label flips, spurious "
                 "detections and dropped images)\nreplayed through the part memory and the "
                 "action rules of Fig. 2.12: each inferred action\nwith its reason and the hand "
                 "states after it (hand 1 = left, hand 2 = right):\n\n";
  if (int code = replay(bench, false, false, false, context.out); code != 0) return code;
  const auto& stats = bench.session().memory().statistics();
  context.out << "\nThe part memory bridged " << stats.bridged_gaps
              << " short occlusions, replaced " << stats.replaced_labels
              << " flipped labels and dropped " << stats.dropped_candidates
              << " spurious detections.\n";
  for (const auto& item : bench.scene().table)
    if (item.is_assembly) context.facts["reasoning.assembly"] = item.notation;
  context.facts["reasoning.scene"] = to_json(bench.scene());
  return 0;
}

const CommandRegistration registration{30, &setup};
const DemoRegistration demo{30, "Symbolic action detection (part memory, two hands, Fig. 2.12)",
                            &demo_replay};

}  // namespace
}  // namespace werkbank::app
