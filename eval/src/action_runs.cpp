// Training, generated sequences and the tables of `werkbank actions …` and `werkbank eval
// actions|areas`.
#include "werkbank/eval/action_runs.hpp"

#include <fstream>
#include <ostream>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/actions/action_model.hpp"

namespace werkbank::eval {

using perception::ActionDomain;
using perception::load_action_domain;

Result<GestureModelSet> domain_trajectory_models(const std::string& domain,
                                                 const std::string& models,
                                                 const Progress& progress) {
  auto loaded = load_action_domain(domain);
  if (!loaded) return loaded.error();
  return trajectory_models(*loaded, models, {}, progress);
}

Status train_action_models(const ActionTrainingRun& a, const Progress& progress) {
  if (a.generated == !a.examples.empty())
    return Error("give either --generated or --examples FILE...");
  auto domain = load_action_domain(a.domain);
  if (!domain) return domain.error();
  auto models = a.generated ? trajectory_models(*domain, "", a.train, progress)
                            : train_from_labelled_files(*domain, a.examples, progress);
  if (!models) return models.error();
  std::ofstream file(a.out);
  if (!file || !(file << models->to_json() << "\n")) return Error("cannot write " + a.out);
  progress("trained " + std::to_string(models->children.size()) + " trajectory models and " +
           std::to_string(models->connect.references.size()) + " Put/Screw references -> " + a.out);
  return ok_status();
}

namespace {

// The training sequences of `actions train --generated` as labelled streams, DIR/pP-sK.jsonl.
Status write_training_set(const ActionGenerationRun& a, const ActionDomain& domain,
                          const Progress& progress) {
  auto files = write_training_streams(domain, a.train, a.training);
  if (!files) return files.error();
  progress(std::to_string(*files) + " labelled training streams (persons " +
           std::to_string(a.train.first_person) + "-" +
           std::to_string(a.train.first_person + a.train.persons - 1) + ", seed " +
           std::to_string(a.train.seed) + ") -> " + a.training);
  return ok_status();
}

}  // namespace

Result<std::string> write_generated_actions(const ActionGenerationRun& a,
                                            const Progress& progress) {
  // The domain by name or file; its generator says which world to generate.
  auto domain = load_action_domain(a.domain);
  if (!domain) return domain.error();
  if (domain->generator.empty())
    return Error("domain " + domain->name + " has no generator: it is taught from recordings");
  ActionGenerationRun run = a;
  run.domain = domain->generator;
  if ((run.labelled || !run.training.empty()) && run.domain != "construction")
    return Error("--labelled and --training write construction sequences only");
  if (!run.training.empty()) {
    if (auto written = write_training_set(run, *domain, progress); !written) return written.error();
    return std::string();
  }
  const auto generated = generate_actions(run);
  auto out = core::Output::open(run.out);
  if (!out) return out.error();
  auto text = generated_actions_text(generated, run.labelled ? &*domain : nullptr);
  if (!text) return text.error();
  out.value().stream() << *text << std::flush;
  return truth_lines(generated, run.domain == "office");
}

Status write_action_table(const ActionTableOptions& options, std::ostream& out,
                          const Progress& progress) {
  auto domain = load_action_domain(options.domain);
  if (!domain) return domain.error();
  return write_action_table(*domain, options, out, progress);
}

Status write_area_table(const AreaTableOptions& a, std::ostream& out, const Progress& progress) {
  auto domain = load_action_domain(a.domain);
  if (!domain) return domain.error();
  auto models = trajectory_models(*domain, a.models, {}, progress);
  if (!models) return models.error();
  const auto& o = a.evaluation;
  out << "Unified context areas (" << domain->name << ", " << o.width << " x " << o.height
      << " px), persons " << o.first_person << "-" << o.first_person + o.persons - 1
      << "; the domain's area_min_weight is " << domain->area_min_weight << "\n"
      << format_area_rows(evaluate_areas(*domain, *models, o), a.misses);
  return ok_status();
}

}  // namespace werkbank::eval
