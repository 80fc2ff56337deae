// Generated two-camera sessions through the whole Workbench (session_evaluation.hpp).
#include "werkbank/eval/session_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/part.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/sim/session_generator.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::eval {
namespace {

using Clock = std::chrono::steady_clock;
using reasoning::ActionKind;
using reasoning::HandContent;

double share(long long a, long long b) { return b == 0 ? 0.0 : static_cast<double>(a) / b; }

// The sorted part kinds ("red-round-bolt", …) of what a hand holds; empty for an empty hand.
std::vector<std::string> kinds_held(const HandContent& hand) {
  std::vector<std::string> out;
  if (hand.empty()) return out;
  std::string token;
  auto flush = [&] {
    if (auto part = assembly::parse_part(token)) out.push_back(part->colour + "-" + part->type);
    token.clear();
  };
  for (char c : hand.notation + " ") {
    if (c == '(' || c == ')' || c == '[' || c == ']' || c == ' ')
      flush();
    else
      token += c;
  }
  if (out.empty()) out.push_back("?");  // held, but nothing nameable
  std::sort(out.begin(), out.end());
  return out;
}

std::string timeline(const std::vector<reasoning::ActionEvent>& events) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  for (const auto& e : events) {
    const auto c = sim::comparable(e);
    out << (out.tellp() > 0 ? ", " : "") << reasoning::to_string(e.kind)
        << (c.subject.empty() ? "" : " " + c.subject) << " " << e.t << " s";
  }
  return out.str();
}

bool is_action(ActionKind kind) { return kind != ActionKind::fusion; }

bool same_structure(const std::string& truth_notation, const std::vector<std::string>& lines) {
  auto truth = assembly::parse_assembly(truth_notation);
  if (!truth) return false;
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  auto stored = assembly::LiaisonGraph::parse(text);
  if (!stored) return false;
  return assembly::isomorphic(assembly::LiaisonGraph::from_assembly(*truth), *stored);
}

// Wall-clock time per stage from the Workbench's stream tap: the time from one packet's
// entry to the next (or to the end of the push) belongs to the stage the packet entered.
class StageClock {
 public:
  void tap(const pipeline::Packet& packet) {
    const auto now = Clock::now();
    close(now);
    current_ = stage_of(packet);
    since_ = now;
  }
  void end_push() { close(Clock::now()); }
  void add(const std::string& stage, double seconds) {
    auto& s = stages_[stage];
    s.seconds += seconds;
    ++s.packets;
  }
  std::map<std::string, StageTime>& stages() { return stages_; }

 private:
  static std::string stage_of(const pipeline::Packet& packet) {
    if (const auto* image = std::get_if<pipeline::Image>(&packet))
      return image->camera == pipeline::Camera::table ? "objects" : "skin";
    if (std::holds_alternative<pipeline::RegionsFrame>(packet)) return "tracking";
    if (std::holds_alternative<pipeline::ImageHands>(packet)) return "activities";
    return "symbolic + dialog";
  }
  void close(Clock::time_point now) {
    if (current_.empty()) return;
    add(current_, std::chrono::duration<double>(now - since_).count());
    current_.clear();
  }
  std::string current_;
  Clock::time_point since_;
  std::map<std::string, StageTime> stages_;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

nlohmann::json latencies_json(const std::vector<SessionOutcome::HandLatency>& latencies) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& l : latencies)
    out.push_back({{"kind", reasoning::to_string(l.kind)}, {"seconds", l.seconds}});
  return out;
}

// Recognised parts against the true ones of one frame: each true part takes the nearest
// unmatched recognised one of its type and colour within `within` mm.
// The table objects as parts: a recognised assembly as each of its parts at its position,
// with `reach` (mm) as well as the match distance (a part's centre in an assembly drawn
// assembled lies up to 75 mm from the bolt: a seven-hole bar on its end hole).
struct SeenPart {
  reasoning::TableObject part;
  double reach = 0;
};
std::vector<SeenPart> seen_parts(const std::vector<reasoning::TableObject>& found) {
  std::vector<SeenPart> out;
  for (const auto& f : found) {
    if (!f.is_assembly()) {
      out.push_back({f, 0});
      continue;
    }
    if (auto a = assembly::parse_assembly(f.assembly))
      for (const auto& p : a->parts()) {
        reasoning::TableObject o = f;
        o.assembly.clear();
        o.type = p.type;
        o.colour = p.colour;
        out.push_back({o, 75});
      }
  }
  return out;
}

int match_table(const std::vector<SeenPart>& found,
                const std::vector<sim::TablePartPlacement>& truth, double within) {
  std::vector<bool> used(found.size(), false);
  int matched = 0;
  for (const auto& t : truth) {
    int best = -1;
    double best_d = 1e300;
    for (size_t i = 0; i < found.size(); ++i) {
      const auto& f = found[i].part;
      if (used[i] || f.type != t.type || f.colour != t.colour) continue;
      const double d = std::hypot(f.position.x - t.table_xy[0], f.position.y - t.table_xy[1]);
      if (d <= within + found[i].reach && d < best_d) best = static_cast<int>(i), best_d = d;
    }
    if (best >= 0) used[static_cast<size_t>(best)] = true, ++matched;
  }
  return matched;
}

// Σ part / Σ whole over the sessions.
template <typename A, typename B>
double summed_share(const std::vector<SessionOutcome>& sessions, A SessionOutcome::*part,
                    B SessionOutcome::*whole) {
  long long p = 0, w = 0;
  for (const auto& s : sessions) p += s.*part, w += s.*whole;
  return share(p, w);
}

}  // namespace

int match_session_events(const std::vector<reasoning::ActionEvent>& truth,
                         const std::vector<reasoning::ActionEvent>& detected, double window,
                         bool with_hand) {
  auto key = [with_hand](const reasoning::ActionEvent& e) {
    auto c = sim::comparable(e);
    if (!with_hand) c.hand.reset();
    return c;
  };
  std::vector<bool> used(detected.size(), false);
  int matched = 0;
  for (const auto& t : truth) {
    const auto want = key(t);
    for (size_t i = 0; i < detected.size(); ++i) {
      if (used[i] || std::abs(detected[i].t - t.t) > window) continue;
      if (!(key(detected[i]) == want)) continue;
      used[i] = true;
      ++matched;
      break;
    }
  }
  return matched;
}

double SessionEvaluationReport::table_precision() const {
  return summed_share(sessions, &SessionOutcome::table_matched, &SessionOutcome::table_found);
}
double SessionEvaluationReport::table_recall() const {
  return summed_share(sessions, &SessionOutcome::table_matched, &SessionOutcome::table_truth);
}
std::pair<long long, long long> SessionEvaluationReport::table_changes() const {
  long long in_areas = 0, all = 0;
  for (const auto& s : sessions) in_areas += s.table_changes_in_areas, all += s.table_changes;
  return {in_areas, all};
}
pipeline::TableObjectStage::Looked SessionEvaluationReport::table_looked() const {
  pipeline::TableObjectStage::Looked sum;
  for (const auto& s : sessions) {
    sum.images += s.table_looked.images;
    sum.whole_images += s.table_looked.whole_images;
    sum.pixel_share += s.table_looked.pixel_share;
    sum.cpu_seconds += s.table_looked.cpu_seconds;
  }
  return sum;
}

double SessionEvaluationReport::precision() const {
  return summed_share(sessions, &SessionOutcome::matched_events, &SessionOutcome::detected_events);
}
double SessionEvaluationReport::recall() const {
  return summed_share(sessions, &SessionOutcome::matched_events, &SessionOutcome::truth_events);
}
double SessionEvaluationReport::assemblies_right(bool SessionOutcome::*which) const {
  long long r = 0;
  for (const auto& s : sessions) r += s.*which;
  return share(r, static_cast<long long>(sessions.size()));
}
double SessionEvaluationReport::hand_contents_right() const {
  return summed_share(sessions, &SessionOutcome::seconds_right, &SessionOutcome::seconds);
}
double SessionEvaluationReport::hands_found() const {
  return summed_share(sessions, &SessionOutcome::hands_found, &SessionOutcome::hand_frames);
}
SessionEvaluationReport::LatencySummary SessionEvaluationReport::hand_latency(
    ActionKind kind) const {
  const auto group = [](ActionKind k) { return k == ActionKind::screw ? ActionKind::put : k; };
  LatencySummary out;
  std::vector<double> reached;
  for (const auto& s : sessions)
    for (const auto& l : s.hand_latencies) {
      if (group(l.kind) != group(kind)) continue;
      ++out.events;
      if (l.seconds >= 0) reached.push_back(l.seconds);
    }
  out.reached = static_cast<int>(reached.size());
  if (!reached.empty()) {
    std::nth_element(reached.begin(), reached.begin() + reached.size() / 2, reached.end());
    out.median = reached[reached.size() / 2];
  }
  return out;
}
double SessionEvaluationReport::dialog_right() const {
  return summed_share(sessions, &SessionOutcome::answers_right, &SessionOutcome::questions);
}

Result<SessionEvaluationReport> evaluate_sessions(const SessionEvaluationOptions& o) {
  if (o.persons.empty()) return Error{"no persons to evaluate"};
  SessionEvaluationReport report;
  report.level = std::string(sim::to_string(o.level));
  report.persons = o.persons;
  report.table_recognition = std::string(pipeline::to_string(o.table_camera.recognition));
  const bool reuse = o.reuse_identical_table_frames &&
                     o.table_camera.recognition == pipeline::TableRecognition::whole;
  StageClock clock;
  std::mt19937 plan_rng(static_cast<unsigned>(o.seed));
  sim::GeneratorOptions plans;  // the plans of `werkbank eval symbolic`'s sessions
  std::optional<assembly::Plan> fixed;
  if (!o.plan.empty()) {
    auto parsed = assembly::parse_plan(o.plan, "plan");
    if (!parsed) return parsed.error();
    fixed = *parsed;
  }
  for (int k = 0; k < o.sessions; ++k) {
    const auto generated = sim::generate_session(plan_rng, plans);
    const int person_id = o.persons[static_cast<size_t>(k) % o.persons.size()];
    const std::uint64_t seed = o.seed * 1000 + static_cast<std::uint64_t>(k);
    sim::TwoCameraSessionOptions so = o.world;
    so.level = o.level;
    auto scripted = sim::script_two_camera_session(
        fixed ? *fixed : generated.plan, sim::SimPerson::random(person_id, o.seed), seed, so);
    if (!scripted) return Error{"session " + std::to_string(k) + ": " + scripted.error().message};
    const auto& session = *scripted;

    pipeline::WorkbenchOptions wo;
    auto memory = pipeline::load_part_memory_options("");
    if (!memory) return memory.error();
    wo.memory = *memory;
    wo.person_camera.gesture_models = o.gesture_models;
    wo.actions.models = o.action_models;
    wo.detector.connect_at_once = o.connect_at_once;
    wo.detector.use_hand_positions = o.hand_positions;
    wo.table_camera = o.table_camera;
    wo.stages.table_camera = true;  // every frame's table image is recognised
    std::optional<sim::ActionScene> objects;
    if (!o.action_models.empty()) objects = sim::session_action_scene(session);
    wo.session_started_at = "2026-01-01T00:00:00Z";
    // Declared before the Workbench, so that they outlive it (its callbacks use them).
    dialog::Dialog talk;
    SessionOutcome outcome;
    outcome.person = person_id;
    std::vector<reasoning::ActionEvent> detected;
    pipeline::StoredAssembly stored;       // the last one
    std::vector<HandContent> asked_truth;  // the true content of the hand asked, in order
    std::vector<reasoning::Hand> asked_hand;
    size_t answered = 0;
    const sim::SessionFrameTruth* current = nullptr;  // the frame being pushed
    auto created = pipeline::Workbench::create(wo);
    if (!created) return created.error();
    auto& bench = created.value();
    bench.subscribe([&](const pipeline::WorkbenchEvent& e) {
      if (e.kind == pipeline::WorkbenchEvent::Kind::action && is_action(e.action.kind) &&
          e.t > o.initial_scene)
        detected.push_back(e.action);
      if (e.kind == pipeline::WorkbenchEvent::Kind::stored) stored = e.stored;
    });
    pipeline::attach_dialog(bench, talk, [&](const dialog::Reply& reply) {
      if (answered >= asked_truth.size()) return;
      const auto& truth = asked_truth[answered];
      const auto hand = asked_hand[answered++];
      bool right = false;
      if (truth.empty()) {
        right = reply.text.find("is empty") != std::string::npos;
      } else if (!reply.referents.empty()) {
        const auto& held = bench.scene().hand(hand);
        right = held.id == reply.referents.front() && kinds_held(held) == kinds_held(truth);
      }
      outcome.answers_right += right;
    });
    // The last table image's recognition (reuse_identical_table_frames).
    std::optional<reasoning::Observation> last_table;
    bench.tap_streams([&](const pipeline::Packet& p) {
      clock.tap(p);
      if (const auto* seen = std::get_if<reasoning::Observation>(&p);
          seen != nullptr && seen->stream == reasoning::StreamKind::table)
        last_table = *seen;
      const auto* hands = std::get_if<pipeline::ImageHands>(&p);
      if (hands == nullptr || current == nullptr) return;
      for (const auto& h : hands->hands) {
        const auto& want = h.hand == reasoning::Hand::left ? current->left : current->right;
        outcome.hands_found +=
            std::hypot(h.position.x - want[0], h.position.y - want[1]) <= o.hand_radius;
      }
    });

    // The true event whose hand state is awaited (hand_latencies), and when it happened.
    size_t next_truth = 0;
    long awaited = -1;  // an index into session.events, -1 none
    auto hands_right = [&](const sim::SessionFrameTruth& truth) {
      const auto& scene = bench.scene();
      return kinds_held(scene.hand(reasoning::Hand::left)) == kinds_held(truth.hands[0]) &&
             kinds_held(scene.hand(reasoning::Hand::right)) == kinds_held(truth.hands[1]);
    };
    // Where the table changed (a part taken or put down: its table-image pixel, its frame) and
    // the boxes the areas opened in each frame, for the share of changes inside an area.
    std::vector<std::pair<int, cv::Point2d>> changes;
    std::vector<std::vector<std::array<int, 4>>> boxes(static_cast<size_t>(session.frame_count()));
    auto record_changes = [&](int f, const std::vector<sim::TablePartPlacement>& before,
                              const std::vector<sim::TablePartPlacement>& after) {
      auto missing = [&](const std::vector<sim::TablePartPlacement>& from,
                         const std::vector<sim::TablePartPlacement>& in) {
        for (const auto& p : from)
          if (std::none_of(in.begin(), in.end(), [&](const auto& q) {
                return q.table_xy == p.table_xy && q.type == p.type && q.colour == p.colour;
              }))
            changes.push_back({f,
                               {p.table_xy[0] / o.table_camera.mm_per_pixel + 320,
                                480 - p.table_xy[1] / o.table_camera.mm_per_pixel}});
      };
      missing(before, after);
      missing(after, before);
    };
    bool table_changed = true;
    double next_question = o.question_period;
    int next_second = 1;
    const int frames = session.frame_count();
    int drawn = -1;  // the frame whose table image is table_image
    cv::Mat table_image;
    for (int f = 0; f < frames; ++f) {
      const auto& truth = session.frames[static_cast<size_t>(f)];
      const double t = truth.t;
      current = &truth;
      outcome.hand_frames += 2;
      auto start = Clock::now();
      pipeline::Image person{t, sim::render_session_person_frame(session, f),
                             pipeline::Camera::person};
      clock.add("render person", seconds_since(start));
      start = Clock::now();
      // The table image changes only with the table and the arms over it (its noise is the
      // scene's).
      if (drawn < 0 || !sim::same_table_image(session, drawn, f)) {
        if (drawn >= 0)
          record_changes(f, session.frames[static_cast<size_t>(drawn)].table, truth.table);
        table_image = sim::render_session_table_frame(session, f);
        drawn = f;
        table_changed = true;
      }
      clock.add("render table", seconds_since(start));
      if (objects) {
        reasoning::Observation seen;
        seen.t = t;
        seen.stream = reasoning::StreamKind::objects;
        seen.objects = objects->frames[static_cast<size_t>(f)];
        if (auto s = bench.push(seen); !s) return s.error();
        clock.end_push();
      }
      if (auto s = bench.push(person); !s) return s.error();
      clock.end_push();
      if (reuse && !table_changed && last_table) {
        reasoning::Observation again = *last_table;
        again.t = t;
        again.table.t = t;
        if (auto s = bench.push(again); !s) return s.error();
      } else {
        last_table.reset();
        if (auto s = bench.push(pipeline::Image{t, table_image, pipeline::Camera::table}); !s)
          return s.error();
      }
      clock.end_push();
      table_changed = false;
      if (objects)
        if (const auto areas = bench.snapshot().areas)
          boxes[static_cast<size_t>(f)] =
              pipeline::TableObjectStage::boxes_of(areas->areas, o.table_camera, 640, 480);
      if (last_table) {
        outcome.table_truth += static_cast<long long>(truth.table.size());
        const auto seen = seen_parts(last_table->table.objects);
        outcome.table_found += static_cast<long long>(seen.size());
        outcome.table_matched += match_table(seen, truth.table, o.table_match_mm);
      }
      // Hand-state latency: a true event starts the wait; the first frame whose hands are
      // right ends it; the next true event ends it unreached.
      while (next_truth < session.events.size() && session.events[next_truth].t <= t + 1e-9) {
        const auto kind = session.events[next_truth].kind;
        if (kind != ActionKind::new_part && kind != ActionKind::fusion &&
            kind != ActionKind::error) {
          if (awaited >= 0)
            outcome.hand_latencies.push_back(
                {session.events[static_cast<size_t>(awaited)].kind, -1});
          awaited = static_cast<long>(next_truth);
        }
        ++next_truth;
      }
      if (awaited >= 0 && hands_right(truth)) {
        const auto& e = session.events[static_cast<size_t>(awaited)];
        outcome.hand_latencies.push_back({e.kind, t - e.t});
        awaited = -1;
      }
      if (t + 1e-9 >= next_second) {
        ++outcome.seconds;
        outcome.seconds_right += hands_right(truth);
        ++next_second;
      }
      if (t + 1e-9 >= next_question) {
        for (auto hand : {reasoning::Hand::left, reasoning::Hand::right}) {
          asked_truth.push_back(truth.hands[static_cast<size_t>(hand)]);
          asked_hand.push_back(hand);
          ++outcome.questions;
          reasoning::Observation q;
          q.t = t;
          q.stream = reasoning::StreamKind::text;
          q.text =
              std::string("what is in my ") + std::string(reasoning::to_string(hand)) + " hand?";
          if (auto s = bench.push(q); !s) return s.error();
          clock.end_push();
        }
        next_question += o.question_period;
      }
    }
    if (awaited >= 0)
      outcome.hand_latencies.push_back({session.events[static_cast<size_t>(awaited)].kind, -1});
    outcome.truth_events = static_cast<int>(session.events.size());
    outcome.detected_events = static_cast<int>(detected.size());
    outcome.matched_events = match_session_events(session.events, detected, o.match_window);
    outcome.matched_ignoring_hand =
        match_session_events(session.events, detected, o.match_window, false);
    outcome.truth_timeline = timeline(session.events);
    outcome.detected_timeline = timeline(detected);
    if (!session.placed.empty()) {
      outcome.true_assembly = session.placed.back();
      outcome.assembly_right = same_structure(session.placed.back(), stored.liaison_lines);
      outcome.camera_assembly_right = !stored.visual_lines.empty() &&
                                      same_structure(session.placed.back(), stored.visual_lines);
      outcome.process_assembly_right = same_structure(session.placed.back(), stored.process_lines);
    }
    for (const auto& l : stored.liaison_lines) outcome.stored_assembly += l + "; ";
    for (const auto& l : stored.visual_lines) outcome.visual_assembly += l + "; ";
    if (const auto looked = bench.snapshot().table_looked) outcome.table_looked = *looked;
    for (const auto& [f, pixel] : changes) {
      ++outcome.table_changes;
      bool inside = false;
      for (int g = std::max(0, f - o.change_window); g <= std::min(frames - 1, f + o.change_window);
           ++g)
        for (const auto& b : boxes[static_cast<size_t>(g)])
          inside = inside || (pixel.x >= b[0] && pixel.x < b[0] + b[2] && pixel.y >= b[1] &&
                              pixel.y < b[1] + b[3]);
      outcome.table_changes_in_areas += inside;
    }
    report.frames += frames;
    report.session_seconds += frames / session.sequence.frame_rate;
    report.sessions.push_back(outcome);
    if (o.progress) o.progress(k + 1, o.sessions);
  }
  for (const char* name : {"render person", "render table", "skin", "tracking", "activities",
                           "objects", "symbolic + dialog"}) {
    StageTime s = clock.stages()[name];
    s.stage = name;
    report.stages.push_back(s);
  }
  return report;
}

std::string format_session_report(const SessionEvaluationReport& r) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "End to end on generated two-camera sessions: level " << r.level << ", "
      << r.sessions.size() << " sessions (" << std::setprecision(0) << r.session_seconds << " s, "
      << r.frames << " frames per camera) of persons";
  for (int p : r.persons) out << " " << p;
  long long truth = 0, detected = 0, matched = 0, seconds = 0, questions = 0;
  for (const auto& s : r.sessions) {
    truth += s.truth_events;
    detected += s.detected_events;
    matched += s.matched_events;
    seconds += s.seconds;
    questions += s.questions;
  }
  out << "\n\n" << std::setprecision(3);
  out << "  measure                                   value   count\n";
  out << "  action precision                          " << r.precision() << "   " << matched
      << " of " << detected << " detected\n";
  out << "  action recall                             " << r.recall() << "   " << matched << " of "
      << truth << " true\n";
  long long unhanded = 0;
  for (const auto& s : r.sessions) unhanded += s.matched_ignoring_hand;
  out << "  (ignoring the hand: precision, recall)    " << share(unhanded, detected) << "   "
      << share(unhanded, truth) << " (" << unhanded << " matched)\n";
  out << "  final assembly exactly right              " << r.assemblies_right() << "   of "
      << r.sessions.size() << " sessions (fused)\n";
  out << "    from the table camera alone             "
      << r.assemblies_right(&SessionOutcome::camera_assembly_right)
      << "   (the visual liaison graph)\n";
  out << "    from the process alone                  "
      << r.assemblies_right(&SessionOutcome::process_assembly_right)
      << "   (the hands' process structure)\n";
  out << "  hand contents right (per second)          " << r.hand_contents_right() << "   of "
      << seconds << " s\n";
  out << "  dialog: \"what is in my left/right hand?\"  " << r.dialog_right() << "   of "
      << questions << " questions\n";
  const auto looked = r.table_looked();
  out << "  table contents precision (per frame)      " << r.table_precision() << "   ("
      << r.table_recognition << " recognition)\n";
  out << "  table contents recall (per frame)         " << r.table_recall() << "   "
      << looked.images << " images recognised, " << looked.whole_images << " whole, "
      << std::setprecision(2)
      << (looked.images > 0 ? 1000.0 * looked.cpu_seconds / looked.images : 0.0) << " ms CPU each\n"
      << std::setprecision(3);
  const auto [in_areas, changes] = r.table_changes();
  out << "  (table changes inside an area's box)        " << share(in_areas, changes) << "   "
      << in_areas << " of " << changes << "\n";
  out << "  (person camera: tracked hands on the hand)  " << r.hands_found() << "   of "
      << 2 * r.frames << " hand-frames\n";
  out << "  (hands right after a true event: median seconds, reached before the next event)\n";
  for (auto kind : {ActionKind::pick, ActionKind::place, ActionKind::put}) {
    const auto l = r.hand_latency(kind);
    out << "    " << std::left << std::setw(10)
        << (kind == ActionKind::put ? "put/screw" : std::string(reasoning::to_string(kind)))
        << std::right << std::setprecision(2) << std::setw(8) << l.median << " s   " << l.reached
        << " of " << l.events << "\n";
  }
  out << "\n" << std::setprecision(3);
  // Packets: the images recognised of the table camera (identical ones are reused), frames
  // of the person camera, observations of the symbolic layer.
  out << "  stage               seconds   packets   per packet (ms)   share of real time\n";
  for (const auto& s : r.stages) {
    const double per_packet = s.packets == 0 ? 0 : 1000.0 * s.seconds / s.packets;
    out << "  " << std::left << std::setw(18) << s.stage << std::right << std::setw(9)
        << std::setprecision(1) << s.seconds << std::setw(10) << s.packets << std::setw(18)
        << std::setprecision(2) << per_packet << std::setw(17) << std::setprecision(2)
        << (r.session_seconds > 0 ? s.seconds / r.session_seconds : 0) << "\n";
  }
  return out.str();
}

namespace {

nlohmann::json table_json(const SessionEvaluationReport& r) {
  const auto looked = r.table_looked();
  const auto [in_areas, changes] = r.table_changes();
  return {
      {"recognition", r.table_recognition},
      {"precision", r.table_precision()},
      {"recall", r.table_recall()},
      {"images", looked.images},
      {"whole_images", looked.whole_images},
      {"pixel_share", looked.images > 0 ? looked.pixel_share / looked.images : 0.0},
      {"cpu_ms_per_image", looked.images > 0 ? 1000.0 * looked.cpu_seconds / looked.images : 0.0},
      {"frames", r.frames},
      {"changes", changes},
      {"changes_in_areas", in_areas}};
}

}  // namespace

std::string format_table_recognition_comparison(
    const std::vector<SessionEvaluationReport>& reports) {
  std::ostringstream out;
  out << std::fixed;
  if (reports.empty()) return "";
  const auto& first = reports.front();
  out << "Table recognition, whole image vs task-based (thesis §6.7): level " << first.level << ", "
      << first.sessions.size() << " sessions (" << first.frames << " table frames) of persons";
  for (int p : first.persons) out << " " << p;
  out << "\n\n  recognition   table P   table R   images   whole   pixels looked at   CPU ms per "
         "image   action P   action R   hands   changes in areas\n";
  for (const auto& r : reports) {
    const auto looked = r.table_looked();
    const double n = std::max(1, looked.images);
    out << "  " << std::left << std::setw(12) << r.table_recognition << std::right
        << std::setprecision(3) << std::setw(9) << r.table_precision() << std::setw(10)
        << r.table_recall() << std::setw(9) << looked.images << std::setw(8) << looked.whole_images
        << std::setprecision(1) << std::setw(17) << 100.0 * looked.pixel_share / n << " %"
        << std::setprecision(2) << std::setw(19) << 1000.0 * looked.cpu_seconds / n
        << std::setprecision(3) << std::setw(11) << r.precision() << std::setw(11) << r.recall()
        << std::setw(8) << r.hand_contents_right();
    const auto [in_areas, changes] = r.table_changes();
    out << std::setw(10) << in_areas << " of " << changes << "\n";
  }
  out << "\n  (images: those recognised; whole-image recognition reuses an image equal to the one "
         "before, so its CPU per image is its cost per frame of a live camera)\n";
  return out.str();
}

std::string table_recognition_comparison_json(const std::vector<SessionEvaluationReport>& reports) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : reports) j.push_back(nlohmann::json::parse(session_report_json(r)));
  return nlohmann::json{{"table_recognition", j}}.dump();
}

std::string session_report_json(const SessionEvaluationReport& r) {
  nlohmann::json j;
  j["level"] = r.level;
  j["persons"] = r.persons;
  j["sessions"] = r.sessions.size();
  j["frames"] = r.frames;
  j["seconds"] = r.session_seconds;
  j["action_precision"] = r.precision();
  j["action_recall"] = r.recall();
  j["assembly_right"] = r.assemblies_right();
  j["assembly_right_camera"] = r.assemblies_right(&SessionOutcome::camera_assembly_right);
  j["assembly_right_process"] = r.assemblies_right(&SessionOutcome::process_assembly_right);
  j["hand_contents_right"] = r.hand_contents_right();
  j["dialog_right"] = r.dialog_right();
  j["hands_found"] = r.hands_found();
  j["table"] = table_json(r);
  for (auto kind : {ActionKind::pick, ActionKind::place, ActionKind::put}) {
    const auto l = r.hand_latency(kind);
    j["hand_latency"]
     [kind == ActionKind::put ? "put_screw" : std::string(reasoning::to_string(kind))] = {
         {"median", l.median}, {"reached", l.reached}, {"events", l.events}};
  }
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : r.stages)
    stages.push_back({{"stage", s.stage}, {"seconds", s.seconds}, {"packets", s.packets}});
  j["stages"] = stages;
  nlohmann::json per = nlohmann::json::array();
  for (const auto& s : r.sessions)
    per.push_back({{"person", s.person},
                   {"truth_events", s.truth_events},
                   {"detected_events", s.detected_events},
                   {"matched_events", s.matched_events},
                   {"matched_ignoring_hand", s.matched_ignoring_hand},
                   {"assembly_right", s.assembly_right},
                   {"true_assembly", s.true_assembly},
                   {"stored_assembly", s.stored_assembly},
                   {"visual_assembly", s.visual_assembly},
                   {"assembly_right_camera", s.camera_assembly_right},
                   {"assembly_right_process", s.process_assembly_right},
                   {"seconds", s.seconds},
                   {"seconds_right", s.seconds_right},
                   {"questions", s.questions},
                   {"answers_right", s.answers_right},
                   {"hands_found", s.hands_found},
                   {"table_truth", s.table_truth},
                   {"table_found", s.table_found},
                   {"table_matched", s.table_matched},
                   {"table_changes", s.table_changes},
                   {"table_changes_in_areas", s.table_changes_in_areas},
                   {"hand_latencies", latencies_json(s.hand_latencies)},
                   {"truth", s.truth_timeline},
                   {"detected", s.detected_timeline}});
  j["per_session"] = per;
  return j.dump();
}

}  // namespace werkbank::eval
