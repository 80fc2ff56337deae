// The commands that are configurations of the Workbench (pipeline/workbench.hpp):
//   `werkbank replay OBS.jsonl|- [--json] [--db FILE] [--record DIR]`: one observation
//     source through the symbolic layer (part memory, two-hand model, action rules) and the
//     fusion of placed assemblies; the demo section replays data/sessions/demo-session.jsonl.
//   `werkbank run [--person SPEC] [--observations FILE…] [--generate SEED] …`: the whole
//     pipeline on the sources given, every event as a JSON line, then the scene.
#include <signal.h>

#include <csignal>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/pipeline/replay.hpp"
#include "werkbank/scenarios/workbench_runs.hpp"
#include "workbench_flags.hpp"

namespace werkbank::app {
namespace {

struct ReplayOptions {
  std::string file;
  WorkbenchFlags workbench;
  bool json = false;
};

int run_replay(const ReplayOptions& o) {
  return pipeline::run_replay({o.file, o.workbench, o.json, o.workbench.changes}, std::cout,
                              std::cerr);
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
  scenarios::RunOptions run;
  WorkbenchFlags workbench;
};

volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int) { interrupted = 1; }

// Ctrl-C (SIGINT) asks the run to stop before its next packet instead of killing it, so the
// events so far, the scene and the recording's end are written. No SA_RESTART: a source
// waiting for standard input ends at once.
int run_workbench(RunOptions o) {
  o.run.files = o.workbench;
  o.run.changes = o.workbench.changes;
  struct sigaction action {};
  action.sa_handler = &on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  o.run.interrupted = [] { return interrupted != 0; };
  return scenarios::run_workbench(o.run, std::cout, std::cerr);
}

void setup_run(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "run", "The whole pipeline on its sources: every event as JSON Lines, then the scene");
  auto o = std::make_shared<RunOptions>();
  add_source_flags(cmd, o->run.sources);
  cmd->add_flag("--sim", o->run.sim,
                "Add a simulated session (as `werkbank serve --sim`): sim/'s generated table "
                "session and a rendered person camera, as fast as the stages go")
      ->group("Sources");
  cmd->add_option("--seed", o->run.seed, "Seed of the --sim session (default 1)")->group("Sources");
  cmd->add_flag("--dialog", o->run.dialog,
                "Answer the text observations (--observations lines {\"t\":…,\"stream\":"
                "\"text\",\"text\":…}) with the dialog on the scene at their time: reply events")
      ->group("Output");
  cmd->add_flag("--summary", o->run.summary_to_out,
                "Print the short summary for a person (actions, table, hands) on standard "
                "output after the JSON lines, not on standard error")
      ->group("Output");
  add_workbench_flags(cmd, o->workbench,
                      "image, regions, hands, observations, events, probabilities, timings");
  on_run(cmd, invocation, [o] { return run_workbench(*o); });
}

void setup(CLI::App& root, Invocation& invocation) {
  setup_replay(root, invocation);
  setup_run(root, invocation);
}

int demo_replay(DemoContext& context) { return pipeline::replay_demo(context.out, context.facts); }

const CommandRegistration registration{30, &setup};
const DemoRegistration demo{30, "Symbolic action detection (part memory, two hands, Fig. 2.12)",
                            &demo_replay};

}  // namespace
}  // namespace werkbank::app
