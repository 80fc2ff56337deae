#pragma once
// Replaying an observation stream through the Workbench's symbolic layer (part memory,
// two-hand model, action rules) and the fusion of placed assemblies, printing its events as
// they happen: `werkbank replay` and its demo section.
//
//   ReplayOptions options;
//   options.file = "data/sessions/demo-session.jsonl";
//   return run_replay(options, std::cout, std::cerr);   // the exit code

#include <iosfwd>
#include <map>
#include <string>

#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/pipeline/workbench_sources.hpp"

namespace werkbank::pipeline {

// How the events are printed: text (scene changes with the actions they caused, reasons and
// hand states) or JSON lines (the action events); scene changes that caused no action too
// (`changes`); stored assemblies (when a database is attached).
struct ReplayPrinting {
  bool json = false;
  bool changes = false;
  bool stored = false;
};

// Runs `workbench` with a printer subscribed and prints the scene at the end; the exit code
// (1 after `werkbank replay: …` on `err` when the run fails).
int replay(Workbench& workbench, const ReplayPrinting& printing, std::ostream& out,
           std::ostream& err);

// `werkbank replay FILE`: one observation source (a JSON Lines file, - for stdin).
struct ReplayOptions {
  std::string file;
  WorkbenchFiles files;
  bool json = false;
  bool changes = false;
};
int run_replay(const ReplayOptions& options, std::ostream& out, std::ostream& err);

// The demo section: data/sessions/demo-session.jsonl replayed with what the part memory
// bridged; `facts` gets reasoning.assembly and reasoning.scene. The exit code.
int replay_demo(std::ostream& out, std::map<std::string, std::string>& facts);

}  // namespace werkbank::pipeline
