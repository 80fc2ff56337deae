#pragma once
// Opening a Workbench from its options and files, and adding its sources (person camera,
// table camera, observation and objects streams, a recording replayed from one stage): what
// `werkbank run`, `werkbank replay` and `werkbank serve` are configured with. Problems go to
// `err` as `werkbank COMMAND: …`.
//
//   auto bench = open_workbench({.options_file = ""}, "run", {}, std::cerr);
//   if (bench && add_sources(sources, *bench, "run", std::cerr) == 0) bench->run();

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

// The Workbench's files: part memory options (or none, `unfiltered`), database, recording.
struct WorkbenchFiles {
  std::string options_file;
  std::string database;
  std::string bench;  // the workbench named in the session's rows; "" = the host name
  std::string record;
  bool unfiltered = false;  // N_rec 1, T_skip 0: every flicker is a change
};

// The Workbench of `options` with the files, reporting problems on `err` as `werkbank
// COMMAND: …` (also the Workbench's own, later); an error has been printed when it returns
// nullopt.
std::optional<Workbench> open_workbench(const WorkbenchFiles& files, const std::string& command,
                                        WorkbenchOptions options, std::ostream& err);

// The sources of `werkbank run` (and `werkbank serve`).
struct SourceOptions {
  std::string person;
  std::string person_stream = "image";
  // The person camera's frame rate (Hz): 0 = a video's own (cv::CAP_PROP_FPS), an image
  // folder's or a camera's 25 Hz (the thesis's camera).
  double fps = 0;
  std::vector<std::string> observations;
  int generate = -1;  // a generated session's seed (scenarios::add_sources adds it)
  std::string models, domain, skin_options, skin_model;
  // The table camera (images whose recognised objects are the table stream) and its model.
  std::string table, table_model;
  // The table stage's recognition: "whole" or "task-based" (TableRecognition), and
  // task-based's whole-image interval.
  std::string table_recognition = "whole";
  int whole_image_every = 10;
  // Action recognition with object context: its trained models and domain, and the objects
  // streams (the scene Θ_t in person-camera pixels).
  std::string action_models, action_domain;
  std::vector<std::string> objects;
  // reasoning::ActionDetectorOptions::connect_at_once.
  bool connect_at_once = false;
  // A recording (`--record DIR`) replayed from one stage's stream (recorded_sources).
  std::string replay, from = "observations";
  bool any() const {
    return !person.empty() || !table.empty() || !observations.empty() || !objects.empty() ||
           generate >= 0 || !replay.empty();
  }
};

// The camera options of `sources` (models, domain, skin options and model; the table model).
// Fails on a table recognition that is neither whole nor task-based.
Status apply_camera_options(const SourceOptions& sources, WorkbenchOptions& options);

// Adds the sources (all but the generated session) to `workbench`; on a failure prints
// `werkbank COMMAND: …` and returns the exit code (1 a file or camera that cannot be opened,
// 2 a bad value), else 0. With `person_failed`, a person camera that cannot be opened beside other
// sources is skipped with a message and `*person_failed` set (the caller exits 1 at the end).
int add_sources(const SourceOptions& sources, Workbench& workbench, const std::string& command,
                std::ostream& err, bool* person_failed = nullptr);

}  // namespace werkbank::pipeline
