// The integrated recogniser on the Something-Else clips (real_actions.hpp).
#include "werkbank/eval/real_actions.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "werkbank/perception/actions/action_recogniser.hpp"

namespace werkbank::eval {
namespace {

// "object 0" -> "o0"; other ids keep their words joined by '-'.
std::string object_id(const std::string& annotation) {
  const std::string prefix = "object ";
  if (annotation.rfind(prefix, 0) == 0) return "o" + annotation.substr(prefix.size());
  std::string id = annotation;
  std::replace(id.begin(), id.end(), ' ', '-');
  return id;
}

std::string with_name(const std::string& id, const std::map<std::string, std::string>& names) {
  const auto it = names.find(id);
  return it == names.end() ? id : id + " (" + it->second + ")";
}

}  // namespace

Result<ClipStreams> clip_streams(const HandClip& clip, const RealActionOptions& o) {
  std::vector<std::pair<double, std::array<double, 2>>> hand;  // (clip time, centre)
  for (size_t f = 0; f < clip.hand.size(); ++f)
    if (clip.hand[f])
      hand.push_back({static_cast<double>(f) / o.clip_fps,
                      {clip.hand[f]->cx() * o.scale, clip.hand[f]->cy() * o.scale}});
  if (hand.empty()) return Error{"clip " + clip.name + " has no hand box"};
  ClipStreams s;
  s.clip = clip.name;
  const double duration = static_cast<double>(clip.frames.size() - 1) / o.clip_fps;
  for (int j = 0; j / o.frame_rate <= duration + 1e-9; ++j) {
    const double t = j / o.frame_rate;
    // The hand: linear between the annotated frames around t, held outside them.
    const auto after = std::lower_bound(hand.begin(), hand.end(), t,
                                        [](const auto& h, double x) { return h.first < x; });
    std::array<double, 2> at;
    if (after == hand.begin()) {
      at = hand.front().second;
    } else if (after == hand.end()) {
      at = hand.back().second;
    } else {
      const auto& [t0, p0] = *(after - 1);
      const auto& [t1, p1] = *after;
      const double w = (t - t0) / (t1 - t0);
      at = {p0[0] + w * (p1[0] - p0[0]), p0[1] + w * (p1[1] - p0[1])};
    }
    const auto nearest =
        std::min(clip.objects.size() - 1, static_cast<size_t>(std::lround(t * o.clip_fps)));
    std::vector<reasoning::SceneObject> objects;
    for (const auto& c : clip.objects[nearest])
      objects.push_back(
          {object_id(c.id), c.category, "", {c.box.cx() * o.scale, c.box.cy() * o.scale}});
    s.t.push_back(t);
    s.left.push_back(o.rest);
    s.right.push_back(at);
    s.objects.push_back(std::move(objects));
  }
  return s;
}

std::string to_json_lines(const ClipStreams& s) {
  std::string out;
  for (size_t f = 0; f < s.t.size(); ++f) {
    out += reasoning::to_json_line(s.t[f], s.objects[f]) + "\n";
    out += reasoning::to_json_line(s.t[f],
                                   std::vector<reasoning::HandObservation>{
                                       {reasoning::Hand::left, {s.left[f][0], s.left[f][1]}},
                                       {reasoning::Hand::right, {s.right[f][0], s.right[f][1]}}}) +
           "\n";
  }
  return out;
}

RealActionReport evaluate_real_actions(const std::vector<HandClip>& clips_in,
                                       const perception::ActionDomain& domain_in,
                                       const perception::GestureModelSet& trajectories,
                                       const RealActionOptions& o) {
  perception::ActionDomain domain = domain_in;
  if (o.samples > 0) domain.samples = o.samples;
  RealActionReport report;
  auto created = perception::ActionRecogniser::create(domain, trajectories);
  if (!created) return report;
  perception::ActionRecogniser recogniser = std::move(created).value();
  // The first child of the pick parent (the construction domain's Pick down).
  int pick_child = -1;
  for (const auto& p : domain.parents)
    if (p.action == "pick" && !p.children.empty() && pick_child < 0)
      pick_child = domain.child_index(p.children.front());
  const auto validation = select_clips(clips_in, ClipSet::validation);
  for (const auto& clip : select_clips(clips_in, ClipSet::all)) {
    RealActionRow row;
    row.clip = clip.name;
    row.set = std::any_of(validation.begin(), validation.end(),
                          [&](const HandClip& v) { return v.name == clip.name; })
                  ? "validation"
                  : "test";
    row.hand_frames = clip.annotated();
    // Truth: the object whose centre moved farthest from its first annotated position; the
    // baseline: the one nearest the hand's centre on average over the hand frames.
    std::map<std::string, std::string> names;
    std::map<std::string, std::array<double, 2>> first;
    std::map<std::string, double> moved, distance;
    std::map<std::string, int> seen_with_hand;
    for (size_t f = 0; f < clip.objects.size(); ++f)
      for (const auto& c : clip.objects[f]) {
        const auto id = object_id(c.id);
        names[id] = c.category;
        const auto start = first.try_emplace(id, std::array<double, 2>{c.box.cx(), c.box.cy()});
        moved[id] = std::max(moved[id], std::hypot(c.box.cx() - start.first->second[0],
                                                   c.box.cy() - start.first->second[1]));
        if (clip.hand[f]) {
          distance[id] +=
              std::hypot(c.box.cx() - clip.hand[f]->cx(), c.box.cy() - clip.hand[f]->cy());
          ++seen_with_hand[id];
        }
      }
    row.objects = static_cast<int>(names.size());
    auto streams = clip_streams(clip, o);
    if (!streams) row.skipped = streams.error().message;
    if (row.skipped.empty() && names.empty()) row.skipped = "no object box";
    if (!row.skipped.empty()) {
      if (o.progress) o.progress(clip.name + ": skipped (" + row.skipped + ")");
      report.rows.push_back(std::move(row));
      continue;
    }
    row.moved = std::max_element(moved.begin(), moved.end(), [](const auto& a, const auto& b) {
                  return a.second < b.second;
                })->first;
    double best = 1e300;
    for (const auto& [id, sum] : distance)
      if (sum / seen_with_hand[id] < best) {
        best = sum / seen_with_hand[id];
        row.baseline = id;
      }
    recogniser.reset();
    std::ostringstream events;
    events << std::fixed;
    for (size_t f = 0; f < streams->t.size(); ++f) {
      const auto recognised =
          recogniser.step(streams->left[f], streams->right[f], streams->objects[f], streams->t[f]);
      if (pick_child >= 0) {
        const auto& hand = recogniser.hand(reasoning::Hand::right);
        const double end = hand.filter().child_end_probabilities()[static_cast<size_t>(pick_child)];
        if (end > row.pick_end) {
          row.pick_end = end;
          const auto evidence = hand.object_evidence(pick_child);
          row.context_object = evidence.empty() ? "" : evidence.front().object;
        }
      }
      for (const auto& e : recognised) {
        if (events.tellp() > 0) events << "; ";
        events << e.action << " " << (e.hand ? reasoning::to_string(*e.hand) : "-");
        if (!e.object.empty()) events << " " << e.object;
        events << std::setprecision(2) << " " << e.p << " @" << e.t << " s";
        if (row.first.empty() && !e.object.empty() && e.hand == reasoning::Hand::right)
          row.first = e.object;
      }
    }
    row.events = events.str();
    auto& totals = row.set == "validation" ? report.validation : report.test;
    ++totals.clips;
    totals.with_action += !row.first.empty();
    totals.recogniser_right += row.first == row.moved;
    totals.baseline_right += row.baseline == row.moved;
    totals.context_right += row.context_object == row.moved;
    if (o.progress)
      o.progress(clip.name + ": moved " + with_name(row.moved, names) + ", recognised " +
                 (row.first.empty() ? "none" : with_name(row.first, names)) + ", baseline " +
                 with_name(row.baseline, names) + ", context " +
                 (row.context_object.empty() ? "none" : with_name(row.context_object, names)));
    row.moved = with_name(row.moved, names);
    row.baseline = with_name(row.baseline, names);
    if (!row.first.empty()) row.first = with_name(row.first, names);
    if (!row.context_object.empty()) row.context_object = with_name(row.context_object, names);
    report.rows.push_back(std::move(row));
  }
  return report;
}

std::string format_real_action_report(const RealActionReport& r) {
  std::ostringstream s;
  s << "Integrated action recognition (construction domain, right hand) on real hands and "
       "objects: the Something-Else clips\n"
    << "(truth: the object whose box moved farthest; baseline: the object nearest the hand on "
       "average; no action labels in the data, so the actions are listed, not scored)\n\n";
  s << std::left << std::setw(8) << "clip" << std::setw(12) << "set" << std::setw(7) << "hand"
    << std::setw(8) << "objects" << std::setw(24) << "moved (truth)" << std::setw(24)
    << "recognised"
    << "baseline\n";
  for (const auto& row : r.rows) {
    s << std::setw(8) << row.clip << std::setw(12) << row.set << std::setw(7) << row.hand_frames
      << std::setw(8) << row.objects;
    if (!row.skipped.empty()) {
      s << "skipped: " << row.skipped << "\n";
      continue;
    }
    s << std::setw(24) << row.moved << std::setw(24) << (row.first.empty() ? "-" : row.first)
      << row.baseline << "\n";
    s << "        actions: " << (row.events.empty() ? "none" : row.events)
      << "; Pick down's highest end probability " << std::setprecision(3) << row.pick_end
      << ", its samples' object there: "
      << (row.context_object.empty() ? "none" : row.context_object) << "\n";
  }
  s << std::right << "\n";
  for (const auto& [name, t] : {std::pair{"validation", r.validation}, std::pair{"test", r.test}})
    s << name << ": " << t.clips << " clips scored; an action with an object in " << t.with_action
      << "; the moved object: recogniser " << t.recogniser_right << ", baseline "
      << t.baseline_right << ", Pick down's samples (unrecognised) " << t.context_right << "\n";
  return s.str();
}

std::string real_action_report_json(const RealActionReport& r) {
  nlohmann::ordered_json j;
  auto& rows = j["clips"] = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) {
    nlohmann::ordered_json c{{"clip", row.clip},
                             {"set", row.set},
                             {"hand_frames", row.hand_frames},
                             {"objects", row.objects}};
    if (!row.skipped.empty()) {
      c["skipped"] = row.skipped;
    } else {
      c["moved"] = row.moved;
      c["recognised"] = row.first;
      c["baseline"] = row.baseline;
      c["actions"] = row.events;
      c["pick_end"] = row.pick_end;
      c["context_object"] = row.context_object;
    }
    rows.push_back(c);
  }
  for (const auto& [name, t] : {std::pair{"validation", r.validation}, std::pair{"test", r.test}})
    j[name] = {{"clips", t.clips},
               {"with_action", t.with_action},
               {"recogniser_right", t.recogniser_right},
               {"baseline_right", t.baseline_right},
               {"context_right", t.context_right}};
  return j.dump(2);
}

}  // namespace werkbank::eval
