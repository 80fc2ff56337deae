#pragma once
// `werkbank report RUN_DIR --out report.html [--truth EVENTS.jsonl]`: a recorded run
// (`werkbank run --record DIR`, pipeline/workbench.hpp) as one self-contained HTML page with
// inline SVG, nothing fetched from elsewhere and no script:
//   - the timeline of recognised actions (events.jsonl) against the truth, when there is one
//     (--truth, else DIR/truth-events.jsonl: action event lines in the events stream's
//     format), with precision and recall (same action, same hand when both name one, within
//     kMatchSeconds, one to one in time order);
//   - what each hand holds and what lies on the table over time (the action events' hand
//     states; the table from New/Pick/Place);
//   - every assembly of the run (each Put/Screw/Connect result, the final scene's, the stored
//     ones) as a picture of its parts on their bolts (assembly::assembly_svg) and as its
//     liaison graph (parts as nodes, each bolt's line as a path through them);
//   - the hand trajectories (hands.jsonl) over a recorded person-camera frame
//     (person-frame.ppm) or a plain canvas of the image's size;
//   - the parent models' end probabilities over time (probabilities.jsonl, thesis Fig. 5.6)
//     with the activities taken;
//   - the dialog transcript (the reply events) and the stage timings (timings.json).
// A section whose stream the run did not record says so. A malformed line is a problem
// "FILE:LINE: reason - skipped" (ReportResult::problems), and the rest goes on.
//
//   auto report = make_report({.run_dir = "/tmp/run"}).value();
//   std::ofstream("report.html") << report.html;

#include <filesystem>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::web {

// A recognised action matches a true one of the same kind within this many seconds (fixed,
// not chosen on any data: the generated sessions' table stream runs at 10 Hz and the part
// memory needs N_rec frames, so a right action comes some tenths of a second late).
inline constexpr double kMatchSeconds = 1.0;

struct ReportOptions {
  std::filesystem::path run_dir;
  std::filesystem::path truth;  // "" = run_dir/truth-events.jsonl when it exists
  std::string title;            // "" = "werkbank run RUN_DIR"
};

struct ReportResult {
  std::string html;
  std::vector<std::string> problems;  // skipped lines, missing streams
  int actions = 0;                    // recognised actions (New … Place; no errors, fusions)
  int truth_actions = 0;              // -1 when there is no truth
  int matched = 0;
  int assemblies = 0;  // assemblies drawn
  int hand_frames = 0;
  bool events = true;  // the recording has an events.jsonl (a run without events has none)
};

// Fails when run_dir is not a folder with the files of a recording (events.jsonl,
// observations.jsonl, timings.json, …; a run that inferred nothing has no events.jsonl), or
// the truth file given cannot be read.
Result<ReportResult> make_report(const ReportOptions& options);

}  // namespace werkbank::web
