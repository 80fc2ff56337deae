// Importing, training and measuring trajectory recognition: `werkbank gestures import|train|
// eval` and `werkbank eval activities`.
#include "werkbank/eval/gesture_runs.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "werkbank/perception/actions/domain.hpp"
#include "werkbank/perception/activities/gesture_training.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

Status import_gestures(const GestureImport& a, std::ostream& out, std::ostream& log) {
  Result<std::vector<TrajectoryExample>> r =
      a.set == "dollar1"
          ? import_dollar1(a.dir)
          : (a.set == "midair" ? import_midair(a.dir)
                               : Result<std::vector<TrajectoryExample>>::failure(
                                     "unknown set '" + a.set + "': expected dollar1 or midair"));
  if (!r) return r.error();
  if (a.out.empty()) {
    for (const auto& e : *r) out << to_json_line(e) << "\n";
  } else if (auto s = write_examples(a.out, *r); !s) {
    return s;
  }
  log << "imported " << r->size() << " examples\n";
  return ok_status();
}

namespace {

Result<GestureModelSet> load_spec(const std::string& spec, const Domain& domain) {
  return GestureModelSet::load_file(spec.empty() ? domain.models_file
                                                 : std::filesystem::path(spec));
}

}  // namespace

Status train_gestures(const GestureTraining& a, std::ostream& log) {
  auto domain = load_domain(a.domain);
  if (!domain) return domain.error();
  auto spec = load_spec(a.spec, *domain);
  if (!spec) return spec.error();
  Result<GestureModelSet> models = Result<GestureModelSet>::failure("no examples");
  if (a.generated) {
    models = train_construction_models(*spec, *domain, {});
  } else {
    auto ex = read_examples(a.examples);
    if (!ex) return ex.error();
    models = train_from_examples(*spec, *ex);
  }
  if (!models) return models.error();
  std::ofstream o(a.out);
  o << models->to_json() << "\n";
  if (!o) return Error("cannot write " + a.out);
  log << "trained " << models->children.size() << " child models, " << models->parents.size()
      << " parent models -> " << a.out << "\n";
  return ok_status();
}

std::vector<std::string> subject_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

Status evaluate_gestures(const IsolatedGestureOptions& o, bool json, std::ostream& out) {
  auto report = evaluate_isolated_gestures(o);
  if (!report) return report.error();
  out << (json ? isolated_report_json(*report) + "\n" : format_isolated_report(*report));
  return ok_status();
}

Status write_activity_table(const ActivityTableRun& a, std::ostream& out) {
  auto domain = load_domain(a.domain);
  if (!domain) return domain.error();
  auto spec = load_spec(a.spec, *domain);
  if (!spec) return spec.error();
  auto table = activity_table(*spec, *domain, a.table);
  if (!table) return table.error();
  out << format_activity_table(*table);
  return ok_status();
}

}  // namespace werkbank::eval
