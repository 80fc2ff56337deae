#pragma once
// The Workbench configurations that may add generated sources: `werkbank run` (its sources,
// a generated session, a simulated one) and the rounds of `werkbank serve` (the sources
// given, or one simulated session after another, guided along their plans). Problems go to
// `err` as `werkbank COMMAND: …`.
//
//   RunOptions run;
//   run.sim = true;
//   return run_workbench(run, std::cout, std::cerr);   // the exit code

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include "werkbank/assembly/store.hpp"
#include "werkbank/pipeline/workbench_sources.hpp"

namespace werkbank::scenarios {

// pipeline::add_sources, then the generated session of `sources.generate` (when ≥ 0).
int add_sources(const pipeline::SourceOptions& sources, pipeline::Workbench& workbench,
                const std::string& command, std::ostream& err, bool* person_failed = nullptr);

// `werkbank run`: every event as a JSON line (scene changes that caused no action only with
// `changes`), then {"scene":…}, then a short summary for a person on `err` (on `out` with
// `summary_to_out`):
//
//   werkbank run: 24.0 s of session, 11 actions (5 pick, 2 put, 2 screw, 2 place), 2 replies
//   werkbank run: the table: 3 parts, 1 assembly; left: empty | right: green-cube#5
//
// No source at all is a usage error (exit 2). When `interrupted` says so before a packet
// (Ctrl-C), the run stops there: the events so far, the scene and the recording's
// timings.json and scene.json are written, the summary says it was interrupted; exit 130.
struct RunOptions {
  pipeline::SourceOptions sources;
  pipeline::WorkbenchFiles files;
  bool changes = false;
  bool sim = false;  // `werkbank serve --sim`'s session, as fast as the stages go
  int seed = 1;
  bool dialog = false;  // answer the text observations on the live scene
  bool summary_to_out = false;
  std::function<bool()> interrupted;
};
int run_workbench(const RunOptions& options, std::ostream& out, std::ostream& err);

// The sources of `werkbank serve`: those given, or simulated sessions (`sim`) from `seed`,
// one after another (`loop`), guided along their plans (`guided`).
struct ServeSources {
  pipeline::SourceOptions sources;
  pipeline::WorkbenchFiles files;
  bool sim = false;
  int seed = 1;
  bool loop = false;
  bool guided = false;
  // `--camera browser`: the person camera is the page's webcam (web::BrowserCamera, added to
  // each round by web::serve), a source of its own: not with --sim or --person.
  bool browser_camera = false;
  // The flags that go together and stream files that can be read, each with a valid line; 0
  // when they do, else the exit code (2 flags, 1 a file; the message printed on `err`). No
  // source at all means `sim` (said on `err`).
  int check(std::ostream& err);
  // What the page says it serves: the simulated session, the page's webcam or the sources
  // given, and that activity recognition is off when a person camera runs without models.
  std::string description() const;
};

// Round r's Workbench: one person at every round (rendered once), a new table session each.
std::function<Result<pipeline::Workbench>(int round)> serve_rounds(const ServeSources& serve,
                                                                   std::ostream& err);

// --guided: round r's assembly is "model r" with the session's plan, added to `plans`; the
// person asks to be guided through it ("let's build the model r") as its first step is due.
struct GuidedOpening {
  double t = 0;
  std::string text;
};
std::optional<GuidedOpening> guided_round(int seed, int round,
                                          assembly::InMemoryAssemblyStore& plans,
                                          std::ostream& err);

}  // namespace werkbank::scenarios
