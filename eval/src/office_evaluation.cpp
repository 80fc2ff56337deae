// Training and the Table 6.3 evaluation of the office domain (office_evaluation.hpp).
#include "werkbank/eval/office_evaluation.hpp"

#include <iomanip>
#include <sstream>

#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

namespace {

// Table 6.3's rows.
const char* const kActions[] = {"take cup",  "stop drinking", "pick up phone",   "hang up phone",
                                "pick book", "stop reading",  "type on keyboard"};

}  // namespace

std::vector<FeatureExample> office_examples(const sim::OfficeSequence& s) {
  const auto right = one_hand_features(s.motion.right, 0);
  std::vector<FeatureExample> out;
  for (const auto& seg : s.motion.segments) {
    FeatureExample e;
    e.label = seg.child;
    e.label += " R";
    e.subject = std::to_string(s.motion.person);
    e.subject.insert(0, 1, 'p');
    for (int f = seg.start; f < seg.end && f < static_cast<int>(right.size()); ++f)
      e.frames.push_back(right[static_cast<size_t>(f)]);
    out.push_back(std::move(e));
  }
  return out;
}

sim::OfficeSequence office_sequence(int person, int sequence, std::uint64_t seed, int repetitions) {
  sim::OfficeOptions options;
  options.repetitions = repetitions;
  return sim::generate_office_sequence(sim::SimPerson::random(person, seed),
                                       seed * 100 + static_cast<std::uint64_t>(sequence), options);
}

Result<GestureModelSet> train_office_trajectories(const GestureModelSet& spec,
                                                  const OfficeTrainingOptions& o) {
  std::vector<FeatureExample> examples;
  for (int p = o.first_person; p < o.first_person + o.persons; ++p)
    for (int k = 0; k < o.sequences_per_person; ++k)
      for (auto& e : office_examples(office_sequence(p, k, o.seed, o.repetitions)))
        examples.push_back(std::move(e));
  return train_models(spec, examples);
}

int OfficeReport::total() const {
  int n = 0;
  for (const auto& r : rows) n += r.total;
  return n;
}
int OfficeReport::recognised() const {
  int n = 0;
  for (const auto& r : rows) n += r.recognised;
  return n;
}
int OfficeReport::object_right() const {
  int n = 0;
  for (const auto& r : rows) n += r.object_right;
  return n;
}

OfficeReport evaluate_office(const ActionDomain& domain_in, const GestureModelSet& trajectories,
                             const OfficeEvaluationOptions& o) {
  ActionDomain domain = domain_in;
  if (o.samples > 0) domain.samples = o.samples;
  OfficeReport report;
  report.persons = o.persons;
  for (const char* a : kActions) report.rows.push_back({a, 0, 0, 0});
  auto created = ActionRecogniser::create(domain, trajectories);
  if (!created) return report;
  ActionRecogniser recogniser = std::move(created).value();
  for (int p = o.first_person; p < o.first_person + o.persons; ++p) {
    const auto seq = office_sequence(p, 0, o.seed, o.repetitions);
    recogniser.reset();
    struct Event {
      int frame;
      RecognisedAction action;
      bool used = false;
    };
    std::vector<Event> events;
    for (int f = 0; f < seq.motion.frames(); ++f) {
      const double t = f / seq.motion.frame_rate;
      for (auto& e : recogniser.step(seq.motion.left[static_cast<size_t>(f)],
                                     seq.motion.right[static_cast<size_t>(f)],
                                     seq.scene.frames[static_cast<size_t>(f)], t))
        events.push_back({f, std::move(e)});
    }
    // An action is recognised by the first unused event of its parent from its start to
    // late_frames after its end.
    for (size_t a = 0; a < seq.motion.activities.size(); ++a) {
      const auto& act = seq.motion.activities[a];
      const auto& truth = seq.scene.truth[a];
      OfficeRow* row = nullptr;
      for (auto& r : report.rows)
        if (r.action == act.parent) row = &r;
      if (!row) continue;
      ++row->total;
      bool found = false;
      for (auto& e : events) {
        if (e.used || e.action.name != act.parent) continue;
        if (e.frame < act.start || e.frame > act.end + o.late_frames) continue;
        e.used = true;
        found = true;
        ++row->recognised;
        if (e.action.object == truth.object) ++row->object_right;
        break;
      }
      if (found) continue;
      const double rate = seq.motion.frame_rate;
      std::ostringstream miss;
      miss << std::fixed << std::setprecision(2) << "person " << p << " " << act.parent << " "
           << act.start / rate << "-" << act.end / rate << " s:";
      int listed = 0;
      for (const auto& e : events) {
        if (e.frame < act.start || e.frame > act.end + o.late_frames) continue;
        miss << (listed++ ? ";" : "") << " " << e.action.name << " at " << e.frame / rate << " s";
        if (!e.action.object.empty()) miss << " (object " << e.action.object << ")";
      }
      if (!listed) miss << " no event";
      report.misses.push_back(miss.str());
    }
    for (const auto& e : events)
      if (!e.used) ++report.false_events;
  }
  return report;
}

std::string format_office_report(const OfficeReport& r, int samples, bool misses) {
  std::ostringstream o;
  o << "Table 6.3 (office, right hand, N = " << samples << "): " << r.persons
    << " test persons, each action " << (r.persons ? r.rows[0].total / r.persons : 0) << " times\n";
  o << std::left << std::setw(18) << "action" << std::right << std::setw(7) << "total"
    << std::setw(12) << "recognised" << std::setw(8) << "%" << std::setw(14) << "object right"
    << "\n";
  auto line = [&](const std::string& name, int total, int rec, int obj) {
    o << std::left << std::setw(18) << name << std::right << std::setw(7) << total << std::setw(12)
      << rec << std::setw(8) << std::fixed << std::setprecision(1)
      << (total ? 100.0 * rec / total : 0.0) << std::setw(9) << obj << " of " << rec << "\n";
  };
  for (const auto& row : r.rows) line(row.action, row.total, row.recognised, row.object_right);
  line("all", r.total(), r.recognised(), r.object_right());
  o << "events matching no action: " << r.false_events << "\n";
  if (misses)
    for (const auto& m : r.misses) o << "  not recognised: " << m << "\n";
  return o.str();
}

}  // namespace werkbank::eval
