#pragma once
// The flags of the commands that are configurations of the Workbench (`werkbank replay`,
// `werkbank run`, `werkbank serve`): the Workbench's own (part memory options, database,
// recording) and its sources (person camera, observation streams, a generated session).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::app {

struct WorkbenchFlags {
  std::string options_file;
  std::string database;
  std::string record;
  bool unfiltered = false;
  bool changes = false;
};

// --options, --unfiltered, --db, --record; and --changes when the command prints events.
void add_workbench_flags(CLI::App* cmd, WorkbenchFlags& flags, const std::string& recorded,
                         bool prints_events = true);

// The Workbench of the flags, reporting problems on stderr as `werkbank COMMAND: …`; an
// error has been printed when it returns nullopt.
std::optional<pipeline::Workbench> open_workbench(const WorkbenchFlags& flags,
                                                  const std::string& command,
                                                  pipeline::WorkbenchOptions options);

// The sources of `werkbank run` (and `werkbank serve`).
struct SourceFlags {
  std::string person;
  std::string person_stream = "image";
  std::vector<std::string> observations;
  int generate = -1;
  std::string models, domain, skin_options, skin_model;
  // The table camera (images whose recognised objects are the table stream) and its model.
  std::string table, table_model;
  // The table stage's recognition: "whole" or "task-based" (pipeline::TableRecognition), and
  // task-based's whole-image interval.
  std::string table_recognition = "whole";
  int whole_image_every = 10;
  // Action recognition with object context: its trained models and domain, and the objects
  // streams (the scene Θ_t in person-camera pixels).
  std::string action_models, action_domain;
  std::vector<std::string> objects;
  // reasoning::ActionDetectorOptions::connect_at_once.
  bool connect_at_once = false;
  // A recording (`--record DIR`) replayed from one stage's stream (pipeline::recorded_sources).
  std::string replay, from = "observations";
  bool any() const {
    return !person.empty() || !table.empty() || !observations.empty() || !objects.empty() ||
           generate >= 0 || !replay.empty();
  }
};

void add_source_flags(CLI::App* cmd, SourceFlags& flags);
// The camera options of the flags (models, domain, skin options and model; the table model).
// Fails on a --table-recognition that is neither whole nor task-based.
Status apply_person_camera_flags(const SourceFlags& flags, pipeline::WorkbenchOptions& options);
// Adds the sources of the flags to `workbench`; on a failure prints `werkbank COMMAND: …`
// and returns the exit code (1 a file that cannot be opened, 2 a bad flag value), else 0.
// With `person_failed`, a person camera that cannot be opened beside other sources is
// skipped with a message and `*person_failed` set (the caller exits 1 at the end).
int add_sources(const SourceFlags& flags, pipeline::Workbench& workbench,
                const std::string& command, bool* person_failed = nullptr);

}  // namespace werkbank::app
