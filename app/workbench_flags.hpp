#pragma once
// The flags of the commands that are configurations of the Workbench (`werkbank replay`,
// `werkbank run`, `werkbank serve`): the Workbench's own (part memory options, database,
// recording) and its sources (person camera, observation streams, a generated session;
// pipeline/workbench_sources.hpp).

#include <CLI/CLI.hpp>
#include <string>

#include "werkbank/pipeline/workbench_sources.hpp"

namespace werkbank::app {

struct WorkbenchFlags : pipeline::WorkbenchFiles {
  bool changes = false;
};

// --options, --unfiltered, --db, --record; and --changes when the command prints events.
void add_workbench_flags(CLI::App* cmd, WorkbenchFlags& flags, const std::string& recorded,
                         bool prints_events = true);

// The sources of `werkbank run` (and `werkbank serve`).
void add_source_flags(CLI::App* cmd, pipeline::SourceOptions& flags);

}  // namespace werkbank::app
