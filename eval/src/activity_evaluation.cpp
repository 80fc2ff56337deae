// Training on generated persons and the Table 5.1 evaluation (activity_evaluation.hpp).
#include "werkbank/eval/activity_evaluation.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

std::vector<FeatureExample> segment_examples(const sim::ActivitySequence& s) {
  const auto frames = two_hand_features(s.left, s.right);
  std::vector<FeatureExample> out;
  for (const auto& seg : s.segments) {
    FeatureExample e;
    e.label = seg.child;
    e.subject = std::to_string(s.person);
    e.subject.insert(0, 1, 'p');
    for (int f = seg.start; f < seg.end && f < static_cast<int>(frames.size()); ++f)
      e.frames.push_back(frames[f]);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ConnectExample> connect_examples(const sim::ActivitySequence& s) {
  const auto frames = two_hand_features(s.left, s.right);
  std::vector<ConnectExample> out;
  for (const auto& a : s.activities) {
    if (a.connect_type.empty() || a.segments.size() < 2) continue;
    // From the end of the Approach (when it is recognised) to the end of the Move away.
    const int from = s.segments[a.segments.front()].end, to = s.segments[a.segments.back()].end;
    std::vector<double> l, r;
    for (int f = from; f < to; ++f) {
      l.push_back(frames[f][1]);
      r.push_back(frames[f][3]);
    }
    out.push_back({a.connect_type, connect_features(l, r, s.frame_rate)});
  }
  return out;
}

std::vector<sim::ActivitySequence> training_sequences(const ActivityTrainingOptions& o) {
  std::vector<sim::ActivitySequence> out;
  for (int p = o.first_person; p < o.first_person + o.persons; ++p) {
    auto person = sim::SimPerson::random(p, o.seed);
    if (o.via_points) person.motion = sim::SimPerson::Motion::via_points;
    for (int k = 0; k < o.sequences_per_person; ++k) {
      static const char* kinds[] = {"Screw L", "Screw R", "Screw LR"};
      out.push_back(sim::generate_construction_sequence(
          person, o.seed * 100 + static_cast<std::uint64_t>(k), kinds[(p + k) % 3]));
    }
  }
  return out;
}

Result<GestureModelSet> train_construction_models(const GestureModelSet& spec, const Domain& domain,
                                                  const ActivityTrainingOptions& o) {
  std::vector<FeatureExample> examples;
  std::vector<ConnectExample> connects;
  for (const auto& seq : training_sequences(o)) {
    for (auto& e : segment_examples(seq)) examples.push_back(std::move(e));
    for (auto& c : connect_examples(seq)) connects.push_back(c);
  }
  auto trained = train_models(spec, examples);
  if (!trained) return trained;
  GestureModelSet out = std::move(trained).value();
  if (domain.put_screw && !domain.put_screw_parent().empty())
    out.connect = train_connect_classifier(connects, domain.put_screw->reject_factor);
  return out;
}

double ActivityReport::parent_rate() const {
  int t = 0, r = 0;
  for (const auto& p : parents) {
    t += p.total;
    r += p.recognised;
  }
  return t ? static_cast<double>(r) / t : 0.0;
}

ActivityReport evaluate_activities(const GestureModelSet& models, const Domain& domain,
                                   const ActivityEvaluationOptions& o) {
  ActivityReport report;
  report.persons = o.persons;
  for (const auto& c : models.children) report.children.push_back({c.name, 0, 0});
  for (const auto& p : models.parents) report.parents.push_back({p.name, 0, 0});
  ActivityRecogniser recogniser(models, domain);
  for (int p = o.first_person; p < o.first_person + o.persons; ++p) {
    auto person = o.outside_range ? sim::SimPerson::outside_range(p, o.seed)
                                  : sim::SimPerson::random(p, o.seed);
    if (o.via_points) person.motion = sim::SimPerson::Motion::via_points;
    for (int k = 0; k < o.sequences_per_person; ++k) {
      const auto seq = sim::generate_construction_sequence(
          person, o.seed * 100 + static_cast<std::uint64_t>(k), "", o.script);
      ++report.sequences;
      recogniser.reset();
      std::vector<ActivityEvent> events;
      for (int f = 0; f < seq.frames(); ++f)
        for (auto& e : recogniser.step(seq.left[f], seq.right[f], f / seq.frame_rate))
          events.push_back(std::move(e));
      std::vector<bool> used(events.size(), false);
      auto match = [&](bool parent, const std::string& name, int from, int to) -> int {
        for (size_t i = 0; i < events.size(); ++i) {
          const auto& r = events[i].recognition;
          if (!used[i] && r.is_parent == parent && r.name == name && r.frame >= from &&
              r.frame <= to) {
            used[i] = true;
            return static_cast<int>(i);
          }
        }
        return -1;
      };
      for (const auto& seg : seq.segments) {
        const int c = models.child_index(seg.child);
        if (c < 0) continue;
        ++report.children[c].total;
        if (match(false, seg.child, seg.start + (seg.end - seg.start) / 2,
                  seg.end + o.late_frames) >= 0)
          ++report.children[c].recognised;
      }
      for (const auto& a : seq.activities) {
        const int v = models.parent_index(a.parent);
        if (v < 0) continue;
        ++report.parents[v].total;
        const int from = seq.segments[a.segments.back()].start;
        const int i = match(true, a.parent, from, a.end + o.late_frames);
        if (i < 0) continue;
        ++report.parents[v].recognised;
        if (!a.connect_type.empty()) {
          ++report.connects;
          ++report.connects_recognised;
          const auto& got = events[static_cast<size_t>(i)].connect_type;
          if (got.empty()) {
            ++report.connect_rejected;
            report.connect_confusions.push_back(a.connect_type + " -> rejected");
          } else {
            const bool put_truth = a.connect_type == "Put", put_got = got == "Put";
            if (put_truth == put_got) ++report.connect_correct;
            if (got != a.connect_type)
              report.connect_confusions.push_back(a.connect_type + " -> " + got);
          }
        }
      }
      for (const auto& a : seq.activities)
        if (!a.connect_type.empty() && models.parent_index(a.parent) < 0) ++report.connects;
      for (size_t i = 0; i < events.size(); ++i)
        if (events[i].recognition.is_parent && !used[i]) ++report.false_parent_recognitions;
    }
  }
  return report;
}

std::string format_report(const ActivityReport& r) {
  std::ostringstream out;
  out << "Activity recognition on " << r.sequences << " generated sequences of " << r.persons
      << " persons not used in training (cf. thesis Table 5.1)\n\n";
  auto rows = [&](const char* title, const std::vector<ModelCount>& v) {
    out << std::left << std::setw(16) << title << std::right << std::setw(7) << "total"
        << std::setw(12) << "recognised" << std::setw(8) << "%"
        << "\n";
    int t = 0, g = 0;
    for (const auto& c : v) {
      out << std::left << std::setw(16) << c.name << std::right << std::setw(7) << c.total
          << std::setw(12) << c.recognised << std::setw(8) << std::fixed << std::setprecision(1)
          << (c.total ? 100.0 * c.recognised / c.total : 0.0) << "\n";
      t += c.total;
      g += c.recognised;
    }
    out << std::left << std::setw(16) << "all" << std::right << std::setw(7) << t << std::setw(12)
        << g << std::setw(8) << std::fixed << std::setprecision(1) << (t ? 100.0 * g / t : 0.0)
        << "\n\n";
  };
  rows("child model", r.children);
  rows("parent model", r.parents);
  out << "parent recognitions matching no activity: " << r.false_parent_recognitions << "\n";
  out << "Put/Screw: " << r.connect_correct << " of " << r.connects_recognised
      << " recognised Connects told apart correctly (" << r.connect_rejected << " rejected)";
  if (!r.connect_confusions.empty()) {
    out << "; type confusions:";
    for (const auto& c : r.connect_confusions) out << " [" << c << "]";
  }
  out << "\n";
  return out.str();
}

Result<ActivityTable> activity_table(const GestureModelSet& spec, const Domain& domain,
                                     const ActivityTableOptions& o) {
  auto models = train_construction_models(spec, domain, o.train);
  if (!models) return models.error();
  if (o.samples > 0) models.value().parameters.samples = o.samples;
  ActivityTable t;
  t.train = o.train;
  t.samples = models->parameters.samples;
  t.window = models->parameters.window;
  t.threshold = models->recognition_threshold();
  t.report = evaluate_activities(*models, domain, o.evaluation);
  if (o.outside) {
    auto outside = o.evaluation;
    outside.first_person = o.outside_first_person;
    outside.outside_range = true;
    t.outside = evaluate_activities(*models, domain, outside);
    outside.script = sim::Script::screw_first;
    t.outside_reordered = evaluate_activities(*models, domain, outside);
  }
  return t;
}

std::string format_activity_table(const ActivityTable& t) {
  std::ostringstream out;
  out << "trained on " << t.train.persons << " generated persons x " << t.train.sequences_per_person
      << " sequences; N = " << t.samples << ", w = " << t.window << ", D_rec = " << t.threshold
      << "\n";
  out << format_report(t.report);
  auto more = [&](const std::optional<ActivityReport>& r, const char* what) {
    if (!r) return;
    out << "\n--- persons outside the training range (speed 0.6-0.8 or 1.25-1.5, amplitude "
           "0.7-0.85 or 1.15-1.3, pauses 0.3-0.6 or 1.5-2.5, jitter 0.6-1 px), "
        << what << ":\n"
        << format_report(*r) << "outside-range parent models recognised: " << std::fixed
        << std::setprecision(3) << r->parent_rate() << "\n";
  };
  more(t.outside, "the thesis's script");
  more(t.outside_reordered,
       "another script order (pick bolt R, pick cube L, screw, pick bar L, Put, place R)");
  out << "\nparent models recognised: " << std::fixed << std::setprecision(3)
      << t.report.parent_rate() << "\n";
  return out.str();
}

}  // namespace werkbank::eval
