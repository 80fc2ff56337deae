#pragma once
// What `werkbank actions train|generate` and `werkbank eval actions|areas` do (thesis
// Ch. 6): train the one-hand trajectory models, write a generated test sequence or the
// training set as streams, and write the tables of action recognition with object context.
// Each says what it is doing through `progress`, one line at a time.
//
//   ActionTrainingRun run;
//   run.out = "trajectories.json";
//   run.generated = true;
//   auto trained = train_action_models(run, [](const std::string& l) { std::cerr << l << "\n"; });

#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/eval/action_demos.hpp"
#include "werkbank/eval/action_tables.hpp"
#include "werkbank/eval/area_evaluation.hpp"

namespace werkbank::eval {

// The domain's trajectory models: the trained `models` file, or trained now (trajectory_models).
Result<GestureModelSet> domain_trajectory_models(const std::string& domain,
                                                 const std::string& models,
                                                 const Progress& progress);

struct ActionTrainingRun {
  std::string domain = "construction", out;  // the model file written
  ActivityTrainingOptions train;
  bool generated = false;             // train on generated persons, or
  std::vector<std::string> examples;  // on these labelled example streams (exactly one of both)
};
// Trains and writes the models of `run`; the last progress line says what was written.
Status train_action_models(const ActionTrainingRun& run, const Progress& progress);

struct ActionGenerationRun : ActionSequenceChoice {
  std::string out;        // "" = standard output
  bool labelled = false;  // also the label lines (perception/actions/action_examples.hpp)
  std::string training;   // instead: the training set of `train`, one file per sequence here
  ActivityTrainingOptions train;
};
// Writes the sequence of `run` as hands + objects lines (or the training set); the truth lines
// of the sequence ("" for a training set).
Result<std::string> write_generated_actions(const ActionGenerationRun& run,
                                            const Progress& progress);

// `werkbank eval actions`: the domain of `options` loaded, its table on `out`.
Status write_action_table(const ActionTableOptions& options, std::ostream& out,
                          const Progress& progress);

struct AreaTableOptions {
  std::string domain = "office", models;
  AreaEvaluationOptions evaluation;
  bool misses = false;  // list every object outside its area
};
// `werkbank eval areas`: a line naming domain and persons, then one row per min_weight.
Status write_area_table(const AreaTableOptions& options, std::ostream& out,
                        const Progress& progress);

}  // namespace werkbank::eval
