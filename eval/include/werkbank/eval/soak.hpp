#pragma once
// The soak run (`werkbank soak`, docs/results.md, "Soak"): a generated session of a given length of
// stream time through every stage of the Workbench at once — person-camera frames of sim/'s
// generated persons (skin segmentation, tracking, activity recognition with trained
// models), the table stream of generated construction sessions (part memory, action rules,
// fusion into a database, the session log), and utterances answered by the dialog. Per
// window of stream time it reports the resident memory and the wall time per person-camera
// frame, so a leak or a slow-down over an hour shows as a curve.
//
//   SoakOptions options;                       // one hour, windows of 60 s
//   auto report = run_soak(options, [](const SoakWindow& w) { print(w); });
//   report->memory_growth();                   // RSS at the end / after the first window - 1

#include <functional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::eval {

struct SoakOptions {
  double seconds = 3600;     // stream time in all
  double window = 60;        // stream time per reported window
  std::uint64_t seed = 1;    // of the persons, the sessions and the camera noise
  std::string database;      // the database file; "" = a temporary one, removed at the end
  std::string models;        // trained gesture models; "" = trained here on generated persons
  int training_persons = 3;  // when training here (eval/activity_evaluation.hpp)
  int training_sequences = 4;
  // The scene's history and activities kept (ActionDetectorOptions::history_limit); 0 = its
  // default. A small one reaches the cap within minutes, so a short run shows what grows
  // besides the history.
  std::size_t history_limit = 0;
};

struct SoakWindow {
  double t_end = 0;             // stream time at the end of the window, seconds
  long frames = 0;              // person-camera frames in the window
  double ms_per_frame = 0;      // wall time per frame through every stage, milliseconds
  double cpu_ms_per_frame = 0;  // the same in CPU time of this thread (a shared machine)
  double rss_mb = 0;            // resident memory at the end of the window
  double rss_anon_mb = 0;       // of which anonymous (heap, stacks; /proc/self/status RssAnon)
  double rss_file_mb = 0;       // of which mapped files (libraries, database pages; RssFile)
  double heap_mb = 0;           // allocated and not freed (glibc's mallinfo2), megabytes
  long activities = 0, actions = 0, stored = 0, replies = 0;  // in the window
};

struct SoakReport {
  std::vector<SoakWindow> windows;
  double training_seconds = 0;        // wall time of training the models (0 when given)
  std::vector<std::string> problems;  // the Workbench's, the first few
  long problem_count = 0;
  // RSS at the end relative to RSS after the first window, minus 1 (0.03: 3 % more).
  double memory_growth() const;
  // CPU time per frame of the last window relative to the first, minus 1.
  double time_growth() const;
  long total(long SoakWindow::*count) const;
};

// Runs the soak; `progress` is told each window as it ends.
Result<SoakReport> run_soak(const SoakOptions& options,
                            const std::function<void(const SoakWindow&)>& progress = {});

}  // namespace werkbank::eval
