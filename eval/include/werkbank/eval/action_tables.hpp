#pragma once
// The tables of `werkbank eval actions` (thesis Tables 6.2 and 6.3) and the trajectory models
// they and `werkbank actions …` run on: a trained file, or models trained now on generated
// persons.
//
//   ActionTableOptions o;            // construction, 6 test persons x 6 sequences
//   auto domain = perception::load_action_domain("construction").value();
//   write_action_table(domain, o, std::cout, [](const std::string& line) { std::clog << line; });

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/perception/actions/domain.hpp"

namespace werkbank::eval {

// What an evaluation is doing, one line without newline ("training … on 5 generated persons").
using Progress = std::function<void(const std::string& line)>;

// The one-hand trajectory models of `domain`: the trained `models` file, or ("" ) the domain's
// trajectory spec trained now on generated persons (the office's training set for an office
// domain, `train` otherwise; `progress` says which).
Result<GestureModelSet> trajectory_models(const ActionDomain& domain, const std::string& models,
                                          const ActivityTrainingOptions& train,
                                          const Progress& progress);

// The trajectory models and Put/Screw trained from labelled example streams (files, "-" for
// standard input; perception/actions/action_examples.hpp), `progress` told how many segments,
// with the context areas learned from them in the models' context section (learned_context.hpp).
Result<GestureModelSet> train_from_labelled_files(const ActionDomain& domain,
                                                  const std::vector<std::string>& files,
                                                  const Progress& progress);

struct ActionTableOptions {
  std::string domain = "construction";  // a name under data/domains/ or an actions file
  std::string models;                   // trained trajectory models; "" = train now
  ActivityTrainingOptions train;
  ActionEvaluationOptions evaluation;
  bool sweep = false;          // F_necessary over 1.00 … 2.0 (F_missing mirrored) instead
  bool no_activities = false;  // leave out the Ch. 5 recogniser
  int repetitions = 0;         // office: of each action per person (0: 10)
  bool misses = false;         // office: list the actions not recognised
  // Instead of generated sequences, the real hands and objects of the Something-Else clips
  // in this folder (real_actions.hpp; skipped with a progress line when it has none), their
  // streams written to write_streams/CLIP.jsonl when given, the report as JSON with `json`.
  std::string something_else, write_streams;
  bool json = false;
};

// Table 6.2 (a construction domain, beside the Ch. 5 recogniser and a nearest-object
// baseline) or Table 6.3 (an office domain), each after a line saying what was trained and
// tested; with `sweep` one line per F_necessary, written as it is measured; or (a
// construction domain with something_else) the table of the real clips.
Status write_action_table(const ActionDomain& domain, ActionTableOptions options, std::ostream& out,
                          const Progress& progress);

}  // namespace werkbank::eval
