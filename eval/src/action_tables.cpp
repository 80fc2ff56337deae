// The tables of `werkbank eval actions` (action_tables.hpp).
#include "werkbank/eval/action_tables.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/labelled_evaluation.hpp"
#include "werkbank/eval/office_evaluation.hpp"
#include "werkbank/eval/real_actions.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/learned_context.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

Result<GestureModelSet> trajectory_models(const ActionDomain& domain, const std::string& models,
                                          const ActivityTrainingOptions& train,
                                          const Progress& progress) {
  if (!models.empty()) {
    auto m = GestureModelSet::load_file(models);
    if (m && !m->trained())
      return Error{models + " is not trained (werkbank actions train --generated --out FILE)"};
    return m;
  }
  if (domain.generator.empty())
    return Error{"domain " + domain.name +
                 " is taught from recordings: give --models FILE (werkbank actions train "
                 "--examples …)"};
  auto spec = trajectory_spec(domain);
  if (!spec) return spec;
  if (domain.generator == "office") {
    const OfficeTrainingOptions office;
    progress("training " + spec->name + " on " + std::to_string(office.persons) +
             " generated office persons x " + std::to_string(office.repetitions) +
             " repetitions of each action (give --models to use a trained file)");
    return train_office_trajectories(*spec, office);
  }
  progress("training " + spec->name + " on " + std::to_string(train.persons) +
           " generated persons x " + std::to_string(train.sequences_per_person) +
           " sequences (give --models to use a trained file)");
  return train_hand_trajectories(*spec, train);
}

// The trajectory models and Put/Screw from labelled example streams (p. 100).
Result<GestureModelSet> train_from_labelled_files(const ActionDomain& domain,
                                                  const std::vector<std::string>& files,
                                                  const Progress& progress) {
  auto spec = trajectory_spec(domain);
  if (!spec) return spec;
  std::vector<LabelledStream> streams;
  size_t children = 0, found = 0, connects = 0;
  for (const auto& file : files) {
    auto in = core::Input::open(file);
    if (!in) return in.error();
    auto read = read_labelled_stream(in.value().stream(), in.value().name(), domain);
    if (!read) return read.error();
    const size_t labelled = read->children.size();
    auto stream = find_child_segments(std::move(read).value(), domain);
    if (!stream) return stream.error();
    children += stream->children.size();
    found += stream->children.size() - labelled;
    for (const auto& p : stream->parents) connects += !p.connect.empty();
    streams.push_back(std::move(stream).value());
  }
  progress("training " + spec->name + " on " + std::to_string(children) + " child segments (" +
           std::to_string(found) + " found in parent labels) and " + std::to_string(connects) +
           " Connects of " + std::to_string(files.size()) + " labelled streams");
  // The context areas the examples' objects give, saved with the models (the recogniser runs
  // them in place of the domain file's).
  auto learning = learn_context_areas(domain, streams, {});
  if (!learning) return learning.error();
  LearnedContext learned = std::move(learning).value();
  for (const auto& area : learned.areas) progress("context learned: " + describe(area));
  // The F factors by leave-one-recording-out when there are recordings enough to leave one out.
  if (streams.size() >= 3) {
    auto choice = choose_factors(domain, *spec, streams, default_factor_grid(), {}, progress);
    if (!choice) return choice.error();
    learned.domain.factors = choice->chosen;
    std::ostringstream chosen;
    chosen << std::fixed << std::setprecision(2)
           << "F factors chosen by leave-one-recording-out: " << choice->chosen.necessary << "/"
           << choice->chosen.missing;
    progress(chosen.str());
  }
  auto trained = train_from_labelled(*spec, domain, streams);
  if (!trained) return trained;
  GestureModelSet models = std::move(trained).value();
  models.context =
      context_section(learned.domain, std::to_string(files.size()) + " labelled streams");
  return models;
}

namespace {

// The F factors of `eval actions --sweep` (p. 115: their range must be found empirically):
// F_necessary over these values, F_missing mirrored.
constexpr double kSweptNecessary[] = {1.00, 1.02, 1.05, 1.10, 1.30, 2.0};
ContextFactors swept_factors(ContextFactors factors, double necessary) {
  factors.necessary = necessary;
  factors.missing = 2.0 - necessary > 0.05 ? 2.0 - necessary : 1.0 / necessary;
  return factors;
}

// Table 6.3: the office domain on generated test persons (the same recogniser as baufix).
Status write_office_table(const ActionDomain& domain, const ActionTableOptions& a,
                          std::ostream& out, const Progress& progress) {
  auto models = trajectory_models(domain, a.models, a.train, progress);
  if (!models) return models.error();
  OfficeEvaluationOptions o;
  o.first_person = a.evaluation.first_person;
  o.persons = a.evaluation.persons;
  o.samples = a.evaluation.samples;
  if (a.repetitions > 0) o.repetitions = a.repetitions;
  const OfficeTrainingOptions train;
  out << "trained on " << train.persons << " generated office persons (persons "
      << train.first_person << "-" << train.first_person + train.persons - 1 << ") x "
      << train.repetitions << " repetitions; tested on persons " << o.first_person << "-"
      << o.first_person + o.persons - 1 << "\n";
  if (!a.sweep) {
    const auto report = evaluate_office(domain, *models, o);
    out << format_office_report(report, o.samples > 0 ? o.samples : domain.samples, a.misses);
    return ok_status();
  }
  out << "F_necessary  F_missing  recognised %  object right  events matching no action\n";
  for (double f : kSweptNecessary) {
    ActionDomain swept = domain;
    swept.factors = swept_factors(domain.factors, f);
    const auto r = evaluate_office(swept, *models, o);
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << std::setw(11) << f << std::setw(11)
         << swept.factors.missing << std::setprecision(1) << std::setw(14)
         << (r.total() ? 100.0 * r.recognised() / r.total() : 0.0) << std::setw(8)
         << r.object_right() << " of " << r.recognised() << std::setw(27) << r.false_events << "\n";
    out << line.str() << std::flush;
  }
  return ok_status();
}

// The recogniser on the real hands and objects of the Something-Else clips (real_actions.hpp).
Status write_real_action_table(const ActionDomain& domain, const ActionTableOptions& a,
                               std::ostream& out, const Progress& progress) {
  const std::filesystem::path dir = a.something_else;
  if (!std::filesystem::exists(dir / "annotations.json")) {
    progress("skipped: no Something-Else clips in " + dir.string() +
             " (annotations.json is missing; see ../shared/data/README.md)");
    return ok_status();
  }
  auto clips = load_something_else(dir);
  if (!clips) return clips.error();
  auto models = trajectory_models(domain, a.models, a.train, progress);
  if (!models) return models.error();
  RealActionOptions options;
  options.samples = a.evaluation.samples;
  options.progress = progress;
  if (!a.write_streams.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.write_streams, ec);
    for (const auto& clip : *clips) {
      auto streams = clip_streams(clip, options);
      if (!streams) continue;
      const auto path = std::filesystem::path(a.write_streams) / (clip.name + ".jsonl");
      std::ofstream file(path);
      if (!file || !(file << to_json_lines(*streams)))
        return Error{"cannot write " + path.string()};
    }
  }
  const auto report = evaluate_real_actions(*clips, domain, *models, options);
  out << (a.json ? real_action_report_json(report) + "\n" : format_real_action_report(report));
  return ok_status();
}

}  // namespace

Status write_action_table(const ActionDomain& domain_, ActionTableOptions a, std::ostream& out,
                          const Progress& progress) {
  if (domain_.generator == "office") return write_office_table(domain_, a, out, progress);
  if (!a.something_else.empty()) return write_real_action_table(domain_, a, out, progress);
  const ActionDomain* domain = &domain_;
  a.evaluation.compare_activities = !a.no_activities && !a.sweep;
  // The Ch. 5 recogniser's domain: the same name (or the folder of the actions file).
  Domain activity_domain;
  if (a.evaluation.compare_activities) {
    auto loaded = load_domain(std::filesystem::is_regular_file(a.domain)
                                  ? std::filesystem::path(a.domain).parent_path().string()
                                  : a.domain);
    if (!loaded) return loaded.error();
    activity_domain = std::move(loaded).value();
  }
  auto models = trajectory_models(*domain, a.models, a.train, progress);
  if (!models) return models.error();
  GestureModelSet activity_models;
  if (a.evaluation.compare_activities) {
    auto spec = GestureModelSet::load_file(activity_domain.models_file);
    if (!spec) return spec.error();
    auto trained = train_construction_models(*spec, activity_domain, a.train);
    if (!trained) return trained.error();
    activity_models = std::move(trained).value();
  }
  const int samples = a.evaluation.samples > 0 ? a.evaluation.samples : domain->samples;
  out << "trained on " << a.train.persons << " generated persons x " << a.train.sequences_per_person
      << " sequences (persons " << a.train.first_person << "-"
      << a.train.first_person + a.train.persons - 1 << "); tested on persons "
      << a.evaluation.first_person << "-" << a.evaluation.first_person + a.evaluation.persons - 1
      << "\n";
  if (!a.sweep) {
    const auto report =
        evaluate_actions(*domain, *models, activity_models, activity_domain, a.evaluation);
    out << format_action_report(report, a.evaluation.factors.value_or(domain->factors), samples);
    return ok_status();
  }
  out << "F_necessary  F_missing  parents %  Pick/Place %  object %  baseline %  "
         "distinct bound objects\n";
  for (double f : kSweptNecessary) {
    const ContextFactors factors = swept_factors(domain->factors, f);
    a.evaluation.factors = factors;
    const auto r =
        evaluate_actions(*domain, *models, activity_models, activity_domain, a.evaluation);
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << std::setw(11) << f << std::setw(11)
         << factors.missing << std::setprecision(1) << std::setw(11) << 100 * r.parent_rate()
         << std::setw(14) << 100 * r.pick_place_rate() << std::setw(10)
         << (r.picks ? 100.0 * r.picks_object / r.picks : 0.0) << std::setw(12)
         << (r.picks ? 100.0 * r.baseline_object / r.picks : 0.0) << std::setprecision(2)
         << std::setw(24) << r.mean_distinct_objects << "\n";
    out << line.str() << std::flush;
  }
  return ok_status();
}

}  // namespace werkbank::eval
