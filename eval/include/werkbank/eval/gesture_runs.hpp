#pragma once
// What `werkbank gestures import|train|eval` and `werkbank eval activities` do (thesis
// Ch. 5.3-5.4): convert a shared trajectory set, train the child models, measure isolated
// gestures beside the $1 and 1-NN baselines, and write Table 5.1 on generated persons. Each
// returns its failure; results go to `out`, what was done ("imported N examples") to `log`.
//
//   GestureImport run{"dollar1", "shared/dollar1", "dollar1.jsonl"};
//   if (auto s = import_gestures(run, std::cout, std::cerr); !s) std::cerr << s.error().message;

#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/gesture_evaluation.hpp"

namespace werkbank::eval {

struct GestureImport {
  std::string set;  // dollar1 or midair
  std::string dir;  // the set's folder
  std::string out;  // the trajectory file ("" = the lines on `out`)
};
Status import_gestures(const GestureImport& run, std::ostream& out, std::ostream& log);

struct GestureTraining {
  std::string examples;  // a trajectory file (JSON Lines), unless `generated`
  std::string spec;      // "" = the domain's models file
  std::string domain = "construction";
  std::string out;         // the model file written
  bool generated = false;  // the construction models trained on generated persons instead
};
Status train_gestures(const GestureTraining& run, std::ostream& log);

// The subjects of a comma-separated list ("a,b"; empty items left out).
std::vector<std::string> subject_list(const std::string& list);

// The isolated-gesture report (or with `json` one JSON object) on `out`.
Status evaluate_gestures(const IsolatedGestureOptions& options, bool json, std::ostream& out);

struct ActivityTableRun {
  ActivityTableOptions table;
  std::string spec;  // "" = the domain's models file
  std::string domain = "construction";
};
Status write_activity_table(const ActivityTableRun& run, std::ostream& out);

}  // namespace werkbank::eval
