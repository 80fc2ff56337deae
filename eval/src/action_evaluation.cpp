// Training and the Table 6.2 evaluation of integrated action recognition (action_evaluation.hpp).
#include "werkbank/eval/action_evaluation.hpp"

#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"

namespace werkbank::eval {

using namespace werkbank::perception;

std::vector<FeatureExample> hand_examples(const sim::ActivitySequence& s) {
  const auto left = one_hand_features(s.left, 0), right = one_hand_features(s.right, 0);
  std::vector<FeatureExample> out;
  auto add = [&](const std::string& label, const std::vector<std::vector<double>>& frames,
                 const sim::ActivitySegment& seg) {
    FeatureExample e;
    e.label = label;
    e.subject = std::to_string(s.person);
    e.subject.insert(0, 1, 'p');
    for (int f = seg.start; f < seg.end && f < static_cast<int>(frames.size()); ++f)
      e.frames.push_back(frames[static_cast<size_t>(f)]);
    out.push_back(std::move(e));
  };
  for (const auto& seg : s.segments) {
    const char last = seg.child.back();
    if (seg.child.size() > 2 && seg.child[seg.child.size() - 2] == ' ' &&
        (last == 'L' || last == 'R')) {
      add(seg.child, last == 'L' ? left : right, seg);
    } else {  // a two-hand child model (Approach, Move away): one example per hand
      add(seg.child + " L", left, seg);
      add(seg.child + " R", right, seg);
    }
  }
  return out;
}

Result<GestureModelSet> train_hand_trajectories(const GestureModelSet& spec,
                                                const ActivityTrainingOptions& o,
                                                double reject_factor) {
  std::vector<FeatureExample> examples;
  std::vector<ConnectExample> connects;
  for (const auto& seq : training_sequences(o)) {
    for (auto& e : hand_examples(seq)) examples.push_back(std::move(e));
    for (auto& c : connect_examples(seq)) connects.push_back(c);
  }
  auto trained = train_models(spec, examples);
  if (!trained) return trained;
  GestureModelSet out = std::move(trained).value();
  out.connect = train_connect_classifier(connects, reject_factor);
  return out;
}

Result<std::string> labelled_stream_text(const sim::ActivitySequence& s,
                                         const sim::ActionScene& scene,
                                         const ActionDomain& domain) {
  // The label lines by the frame they start at.
  std::vector<std::vector<std::string>> labels(static_cast<size_t>(s.frames()) + 1);
  const auto time = [&](int frame) { return frame / s.frame_rate; };
  for (size_t a = 0; a < s.activities.size() && a < scene.truth.size(); ++a) {
    const auto& act = s.activities[a];
    const auto& truth = scene.truth[a];
    const ActionParentModel* parent = nullptr;
    for (const auto& p : domain.parents)
      if (p.action == truth.action) {
        parent = &p;
        break;
      }
    if (!parent)
      return Error{"the domain " + domain.name + " has no parent model for a " + truth.action};
    LabelledSegment whole;
    whole.start = time(act.start);
    whole.end = time(act.end);
    whole.hand = truth.hand ? std::string(reasoning::to_string(*truth.hand)) : "both";
    whole.parent = parent->name;
    whole.connect = act.connect_type;
    whole.object = truth.object;
    labels[static_cast<size_t>(act.start)].push_back(to_label_line(whole));
    for (int index : act.segments) {
      const auto& seg = s.segments[static_cast<size_t>(index)];
      LabelledSegment child = whole;
      child.connect.clear();
      child.start = time(seg.start);
      child.end = time(seg.end);
      std::string trajectory = seg.child;
      const char last = trajectory.back();
      if (trajectory.size() > 2 && trajectory[trajectory.size() - 2] == ' ' &&
          (last == 'L' || last == 'R')) {
        child.hand = last == 'L' ? "left" : "right";
        trajectory.resize(trajectory.size() - 2);
      } else {
        child.hand = "both";
      }
      for (const auto& name : parent->children) {
        const int c = domain.child_index(name);
        if (c >= 0 && domain.children[static_cast<size_t>(c)].trajectory == trajectory)
          child.child = name;
      }
      if (child.child.empty())
        return Error{"the parent " + parent->name + " of the domain " + domain.name +
                     " has no child with the trajectory \"" + trajectory + "\""};
      labels[static_cast<size_t>(seg.start)].push_back(to_label_line(child));
    }
  }
  std::string out;
  for (int f = 0; f < s.frames(); ++f) {
    const auto fi = static_cast<size_t>(f);
    out += reasoning::to_json_line(time(f), scene.frames[fi]) + "\n";
    for (const auto& l : labels[fi]) out += l + "\n";
    out += reasoning::to_json_line(time(f),
                                   std::vector<reasoning::HandObservation>{
                                       {Hand::left, {s.left[fi][0], s.left[fi][1]}},
                                       {Hand::right, {s.right[fi][0], s.right[fi][1]}}}) +
           "\n";
  }
  return out;
}

std::vector<GeneratedTraining> generated_training(const ActivityTrainingOptions& o) {
  std::vector<GeneratedTraining> out;
  int index = 0;
  for (auto& seq : training_sequences(o)) {
    const int k = index++ % o.sequences_per_person;
    auto scene = sim::generate_action_scene(seq, {}, o.seed * 100 + static_cast<std::uint64_t>(k));
    const int person = seq.person;
    out.push_back({std::move(seq), std::move(scene), person, k});
  }
  return out;
}

double ActionReport::parent_rate() const {
  int t = 0, r = 0;
  for (const auto& p : parents) {
    t += p.total;
    r += p.recognised;
  }
  return t ? static_cast<double>(r) / t : 0.0;
}

double ActionReport::pick_place_rate() const {
  return pick_place ? static_cast<double>(pick_place_correct) / pick_place : 0.0;
}

namespace {

struct Event {
  int frame;
  RecognisedAction action;
  bool used = false;
};

const char* const kChildRows[] = {"Hand down L", "Hand up L",  "Hand down R", "Hand up R",
                                  "Approach L",  "Approach R", "Move away L", "Move away R"};
const char* const kParentRows[] = {"Pick L", "Place L", "Pick R", "Place R", "Connect"};

int row_of(const char* const* rows, int n, const std::string& name) {
  for (int i = 0; i < n; ++i)
    if (name == rows[i]) return i;
  return -1;
}

}  // namespace

ActionReport evaluate_actions(const ActionDomain& domain_in, const GestureModelSet& trajectories,
                              const GestureModelSet& activity_models,
                              const perception::Domain& activity_domain,
                              const ActionEvaluationOptions& o) {
  ActionDomain domain = domain_in;
  if (o.factors) domain.factors = *o.factors;
  if (o.samples > 0) domain.samples = o.samples;
  ActionReport report;
  report.persons = o.persons;
  for (const char* r : kChildRows)
    report.children.push_back({r, 0, 0, o.compare_activities ? 0 : -1});
  for (const char* r : kParentRows)
    report.parents.push_back({r, 0, 0, o.compare_activities ? 0 : -1});
  auto created = ActionRecogniser::create(domain, trajectories);
  if (!created) return report;
  ActionRecogniser recogniser = std::move(created).value();
  std::optional<ActivityRecogniser> activities;
  if (o.compare_activities) activities.emplace(activity_models, activity_domain);
  double distinct_sum = 0;
  int distinct_count = 0;
  for (int p = o.first_person; p < o.first_person + o.persons; ++p) {
    const auto person = sim::SimPerson::random(p, o.seed);
    for (int k = 0; k < o.sequences_per_person; ++k) {
      const auto seq =
          sim::generate_construction_sequence(person, o.seed * 100 + static_cast<std::uint64_t>(k));
      const auto scene = sim::generate_action_scene(seq, o.noise, o.seed * 100 + k);
      ++report.sequences;
      recogniser.reset();
      std::vector<Event> events;
      // Child recognitions per hand: (frame, trajectory row).
      std::vector<std::pair<int, int>> child_events;
      std::vector<std::array<HandContents, 2>> contents;
      for (int f = 0; f < seq.frames(); ++f) {
        const auto& objects = scene.frames[static_cast<size_t>(f)];
        for (auto& a : recogniser.step(seq.left[f], seq.right[f], objects, f / seq.frame_rate)) {
          if (a.action == "pick" && a.hand) {
            std::set<int> distinct;
            const auto& filter = recogniser.hand(*a.hand).filter();
            for (const auto& s : filter.samples())
              if (s.psi.object > 1) distinct.insert(s.psi.object);
            distinct_sum += static_cast<double>(distinct.size());
            ++distinct_count;
          }
          events.push_back({f, std::move(a)});
        }
        for (Hand h : {Hand::left, Hand::right})
          for (const auto& r : recogniser.last_recognitions(h)) {
            if (r.is_parent) continue;
            const std::string row = domain.children[static_cast<size_t>(r.index)].trajectory +
                                    (h == Hand::left ? " L" : " R");
            child_events.push_back({f, row_of(kChildRows, 8, row)});
          }
        contents.push_back({recogniser.contents(Hand::left), recogniser.contents(Hand::right)});
      }
      // Children.
      std::vector<bool> child_used(child_events.size(), false);
      for (const auto& seg : seq.segments) {
        std::vector<std::string> rows;
        const char last = seg.child.back();
        if (last == 'L' || last == 'R')
          rows.push_back(seg.child);
        else
          rows = {seg.child + " L", seg.child + " R"};
        for (const auto& name : rows) {
          const int row = row_of(kChildRows, 8, name);
          if (row < 0) continue;
          ++report.children[static_cast<size_t>(row)].total;
          for (size_t i = 0; i < child_events.size(); ++i)
            if (!child_used[i] && child_events[i].second == row &&
                child_events[i].first >= seg.start + (seg.end - seg.start) / 2 &&
                child_events[i].first <= seg.end + o.late_frames) {
              child_used[i] = true;
              ++report.children[static_cast<size_t>(row)].recognised;
              break;
            }
        }
      }
      // Parents, Pick vs Place, the object.
      for (size_t ai = 0; ai < seq.activities.size(); ++ai) {
        const auto& act = seq.activities[ai];
        const auto& truth = scene.truth[ai];
        const int from = seq.segments[static_cast<size_t>(act.segments.back())].start;
        const int to = act.end + o.late_frames;
        std::string row_name = truth.action == "connect"
                                   ? "Connect"
                                   : std::string(truth.action == "pick" ? "Pick " : "Place ") +
                                         (truth.hand == Hand::left ? "L" : "R");
        auto& row = report.parents[static_cast<size_t>(row_of(kParentRows, 5, row_name))];
        ++row.total;
        Event* match = nullptr;
        for (auto& e : events)
          if (!e.used && e.frame >= from && e.frame <= to &&
              (truth.action == "connect"
                   ? e.action.action == "connect"
                   : e.action.action != "connect" && e.action.hand == truth.hand)) {
            match = &e;
            break;
          }
        if (truth.action == "pick") {
          ++report.picks;
          // Baseline: the nearest reported object of the right type where the reach ends, in
          // each of the reach's last k frames, and the majority of those (a tie: the later).
          const auto& down = seq.segments[static_cast<size_t>(act.segments.front())];
          const auto& track = truth.hand == Hand::left ? seq.left : seq.right;
          const auto end = track[static_cast<size_t>(down.end - 1)];
          std::map<std::string, int> votes;
          std::string nearest;
          int nearest_votes = 0;
          for (int f = down.end - 1; f >= std::max(0, down.end - o.baseline_frames); --f) {
            std::string in_frame;
            double best = 1e300;
            for (const auto& obj : scene.frames[static_cast<size_t>(f)]) {
              if (obj.type != truth.type) continue;
              const double d = std::hypot(obj.position.x - end[0], obj.position.y - end[1]);
              if (d < best) {
                best = d;
                in_frame = obj.id;
              }
            }
            if (in_frame.empty()) continue;
            if (const int n = ++votes[in_frame]; n > nearest_votes) {
              nearest_votes = n;
              nearest = in_frame;
            }
          }
          if (nearest == truth.object) ++report.baseline_object;
        }
        if (!match) continue;
        match->used = true;
        if (truth.action != "connect") {
          ++report.pick_place;
          if (match->action.action == truth.action) ++report.pick_place_correct;
        }
        if (match->action.action != truth.action) continue;
        ++row.recognised;
        if (truth.action == "pick" && match->action.object == truth.object) {
          ++report.picks_object;
          ++report.picks_recognised_object;
        }
        // The GHCs after a Connect, resolved by this action (p. 111).
        if (truth.action != "connect" && ai > 0 && scene.truth[ai - 1].action == "connect") {
          ++report.contents_after_connect;
          const auto& c = contents[static_cast<size_t>(std::min(match->frame, seq.frames() - 1))];
          if (c[0].state != HoldingState::unknown && c[1].state != HoldingState::unknown)
            ++report.contents_resolved;
        }
      }
      for (const auto& e : events)
        if (!e.used) ++report.false_actions;
      // The Ch. 5 recogniser on the same sequence.
      if (activities) {
        activities->reset();
        std::vector<ActivityEvent> ev;
        for (int f = 0; f < seq.frames(); ++f)
          for (auto& e : activities->step(seq.left[f], seq.right[f], f / seq.frame_rate))
            ev.push_back(std::move(e));
        std::vector<bool> used(ev.size(), false);
        auto match = [&](bool parent, const std::string& name, int from, int to) {
          for (size_t i = 0; i < ev.size(); ++i) {
            const auto& r = ev[i].recognition;
            if (!used[i] && r.is_parent == parent && r.name == name && r.frame >= from &&
                r.frame <= to) {
              used[i] = true;
              return true;
            }
          }
          return false;
        };
        for (const auto& seg : seq.segments) {
          const char last = seg.child.back();
          const bool one_hand = last == 'L' || last == 'R';
          const bool got = match(false, seg.child, seg.start + (seg.end - seg.start) / 2,
                                 seg.end + o.late_frames);
          for (const std::string& name :
               one_hand ? std::vector<std::string>{seg.child}
                        : std::vector<std::string>{seg.child + " L", seg.child + " R"}) {
            const int row = row_of(kChildRows, 8, name);
            if (row >= 0 && got) ++report.children[static_cast<size_t>(row)].activity_recognised;
          }
        }
        for (size_t ai = 0; ai < seq.activities.size(); ++ai) {
          const auto& act = seq.activities[ai];
          const auto& truth = scene.truth[ai];
          const int from = seq.segments[static_cast<size_t>(act.segments.back())].start;
          // The Ch. 5 recogniser names Pick/Place L, not which of the two (p. 110).
          if (!match(true, act.parent, from, act.end + o.late_frames)) continue;
          const std::string row_name =
              truth.action == "connect" ? "Connect"
                                        : std::string(truth.action == "pick" ? "Pick " : "Place ") +
                                              (truth.hand == Hand::left ? "L" : "R");
          ++report.parents[static_cast<size_t>(row_of(kParentRows, 5, row_name))]
                .activity_recognised;
        }
      }
    }
  }
  report.mean_distinct_objects = distinct_count ? distinct_sum / distinct_count : 0.0;
  return report;
}

std::string format_action_report(const ActionReport& r, const ContextFactors& f, int samples) {
  std::ostringstream out;
  out << "Action recognition with object context on " << r.sequences << " generated sequences of "
      << r.persons << " persons not used in training (cf. thesis Table 6.2)\n";
  out << "N = " << samples << " per hand; F_necessary = " << f.necessary
      << ", F_optional = " << f.optional << ", F_missing = " << f.missing
      << ", F_nocontext = " << f.nocontext << "\n\n";
  const bool compare = !r.parents.empty() && r.parents[0].activity_recognised >= 0;
  auto rows = [&](const char* title, const std::vector<ActionRow>& v) {
    out << std::left << std::setw(14) << title << std::right << std::setw(7) << "total"
        << std::setw(12) << "recognised" << std::setw(8) << "%";
    if (compare) out << std::setw(14) << "Ch.5 activity";
    out << "\n";
    int t = 0, g = 0, a = 0;
    for (const auto& c : v) {
      out << std::left << std::setw(14) << c.name << std::right << std::setw(7) << c.total
          << std::setw(12) << c.recognised << std::setw(8) << std::fixed << std::setprecision(1)
          << (c.total ? 100.0 * c.recognised / c.total : 0.0);
      if (compare)
        out << std::setw(14) << std::fixed << std::setprecision(1)
            << (c.total ? 100.0 * c.activity_recognised / c.total : 0.0);
      out << "\n";
      t += c.total;
      g += c.recognised;
      a += std::max(0, c.activity_recognised);
    }
    out << std::left << std::setw(14) << "all" << std::right << std::setw(7) << t << std::setw(12)
        << g << std::setw(8) << std::fixed << std::setprecision(1) << (t ? 100.0 * g / t : 0.0);
    if (compare) out << std::setw(14) << (t ? 100.0 * a / t : 0.0);
    out << "\n\n";
  };
  rows("child model", r.children);
  rows("parent model", r.parents);
  if (compare)
    out << "(the Ch. 5 column counts a Pick/Place L or R activity for both Pick and Place: it "
           "cannot tell them apart)\n";
  auto pct = [](int a, int b) { return b ? 100.0 * a / b : 0.0; };
  out << std::fixed << std::setprecision(1);
  out << "Pick told from Place: " << r.pick_place_correct << " of " << r.pick_place << " ("
      << pct(r.pick_place_correct, r.pick_place) << " %)\n";
  out << "manipulated object (Eq. 6.9): " << r.picks_object << " of " << r.picks << " picks ("
      << pct(r.picks_object, r.picks) << " %); nearest object of the right type at the end of "
      << "the reach (baseline): " << r.baseline_object << " (" << pct(r.baseline_object, r.picks)
      << " %)\n";
  out << "hand contents after a Connect resolved by the next action: " << r.contents_resolved
      << " of " << r.contents_after_connect << "\n";
  out << "actions matching no activity: " << r.false_actions << "\n";
  out << std::setprecision(2)
      << "distinct objects bound in the sample set at a pick: " << r.mean_distinct_objects << "\n";
  return out.str();
}

}  // namespace werkbank::eval
