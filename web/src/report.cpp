// The report of a recorded run (report.hpp): the recording's streams read back, drawn as
// inline SVG in one HTML page.
#include "werkbank/web/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "werkbank/assembly/assembly_svg.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/pipeline/streams.hpp"
#include "werkbank/reasoning/action_key.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::web {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using reasoning::ActionEvent;
using reasoning::ActionKind;

// --- reading the recording: each stream through its reader ------------------------------

bool is_action(ActionKind k) { return k != ActionKind::error && k != ActionKind::fusion; }

struct Activity {
  double t = 0;
  std::string model, connect;
  double p_end = 0;
};

struct Reply {
  double t = 0;
  std::string text, reply;
};

struct HandPoint {
  double t = 0, x = 0, y = 0;
};

// A probabilities.jsonl line: every parent model's end probability in one frame.
struct Probabilities {
  double t = 0;
  std::map<std::string, double> p_end;
};

// An image.jsonl line: the time and size of one camera image (no pixels).
struct ImageNote {
  double t = 0;
  bool table = false;  // the table camera's; else the person camera's
  std::optional<int> width, height;
};

struct Timing {
  std::string stage;
  double seconds = 0;
  int calls = 0;
};

struct Recording {
  std::vector<ActionEvent> actions;  // every action event, errors and fusions included
  std::vector<Activity> activities;
  std::vector<Reply> replies;
  std::vector<pipeline::StoredAssembly> stored;
  std::map<std::string, std::vector<HandPoint>> tracks;  // "left", "right"
  int hand_frames = 0;
  std::vector<Probabilities> probabilities;
  std::vector<std::string> models;  // in the order first seen
  std::vector<Timing> timings;
  std::string bench;  // the workbench that ran it (timings.json; "" in older recordings)
  int images = 0, table_images = 0;
  int width = 0, height = 0;  // the person camera's
  double end = 0;             // the last time of any stream
  std::optional<reasoning::SceneState> scene;
  std::string frame_png;  // the recorded person frame as PNG bytes
};

// Every record of the JSON Lines file `file` that `parse` reads; the lines it cannot read
// are problems "FILE:LINE: reason - skipped" (core::read_json_lines).
template <typename T>
std::vector<T> read_stream(const fs::path& file, std::vector<std::string>& problems,
                           const std::function<Result<T>(std::string_view)>& parse) {
  std::ifstream in(file);
  core::LineProblems found;
  auto records = core::read_json_lines<T>(in, file.string(), parse, found);
  for (const auto& p : found.list()) problems.push_back(p.message());
  return records;
}

// The JSON object of a line of a stream that has no reader of its own (the Workbench's
// image notes and end probabilities), with its time.
Result<json> timed_object(std::string_view line) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Result<json>::failure("not a JSON object");
  auto t = j.find("t");
  if (t == j.end() || !t->is_number()) return Result<json>::failure("no numeric \"t\"");
  return j;
}

Result<ImageNote> parse_image_note(std::string_view line) {
  auto j = timed_object(line);
  if (!j) return j.error();
  ImageNote note;
  note.t = (*j)["t"].get<double>();
  auto camera = j->find("camera");
  note.table = camera != j->end() && camera->is_string() && camera->get<std::string>() == "table";
  if (auto w = j->find("width"); w != j->end() && w->is_number()) note.width = w->get<int>();
  if (auto h = j->find("height"); h != j->end() && h->is_number()) note.height = h->get<int>();
  return note;
}

Result<Probabilities> parse_probabilities(std::string_view line) {
  auto j = timed_object(line);
  if (!j) return j.error();
  Probabilities p;
  p.t = (*j)["t"].get<double>();
  auto map = j->find("p_end");
  if (map == j->end() || !map->is_object())
    return Result<Probabilities>::failure("no \"p_end\" object");
  for (const auto& [model, value] : map->items())
    if (value.is_number()) p.p_end[model] = value.get<double>();
  return p;
}

// The events stream (pipeline/streams.hpp): actions, activities, replies, stored assemblies.
void read_events(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  for (auto& e :
       read_stream<pipeline::WorkbenchEvent>(file, problems, pipeline::parse_event_line)) {
    r.end = std::max(r.end, e.t);
    switch (e.kind) {
      case pipeline::WorkbenchEvent::Kind::action:
        r.actions.push_back(std::move(e.action));
        break;
      case pipeline::WorkbenchEvent::Kind::activity:
        r.activities.push_back({e.t, e.activity.model, e.activity.connect, e.activity.p_end});
        break;
      case pipeline::WorkbenchEvent::Kind::reply:
        r.replies.push_back({e.t, e.text, e.reply});
        break;
      case pipeline::WorkbenchEvent::Kind::stored:
        r.stored.push_back(std::move(e.stored));
        break;
      case pipeline::WorkbenchEvent::Kind::change:
        break;
    }
  }
}

// The hands stream (reasoning/observation.hpp): the tracks of the hands in the image.
void read_hands(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  for (const auto& o :
       read_stream<reasoning::Observation>(file, problems, reasoning::parse_observation_line)) {
    r.end = std::max(r.end, o.t);
    ++r.hand_frames;
    for (const auto& h : o.hands)
      r.tracks[std::string(reasoning::to_string(h.hand))].push_back(
          {o.t, h.position.x, h.position.y});
  }
}

void read_images(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  for (const auto& note : read_stream<ImageNote>(file, problems, parse_image_note)) {
    r.end = std::max(r.end, note.t);
    if (note.table) {
      ++r.table_images;
      continue;
    }
    ++r.images;
    if (note.width) r.width = *note.width;
    if (note.height) r.height = *note.height;
  }
}

void read_probabilities(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  r.probabilities = read_stream<Probabilities>(file, problems, parse_probabilities);
  for (const auto& p : r.probabilities)
    for (const auto& [model, value] : p.p_end)
      if (std::find(r.models.begin(), r.models.end(), model) == r.models.end())
        r.models.push_back(model);
}

// timings.json: {"bench": "NAME", "stages":[{"stage","seconds","calls"}]}.
void read_timings(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  std::ifstream in(file);
  json j = json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("stages") || !j["stages"].is_array()) {
    problems.push_back(file.string() + ": not a timings object - skipped");
    return;
  }
  auto number = [](const json& s, const char* key) {
    auto it = s.find(key);
    return it != s.end() && it->is_number() ? it->get<double>() : 0.0;
  };
  if (j.contains("bench") && j["bench"].is_string()) r.bench = j["bench"].get<std::string>();
  for (const auto& s : j["stages"]) {
    auto stage = s.find("stage");
    r.timings.push_back({stage != s.end() && stage->is_string() ? stage->get<std::string>() : "",
                         number(s, "seconds"), static_cast<int>(number(s, "calls"))});
  }
}

// The recorded person frame as PNG bytes, for the trajectories' background.
void read_frame(const fs::path& file, std::vector<std::string>& problems, Recording& r) {
  const cv::Mat frame = cv::imread(file.string(), cv::IMREAD_COLOR);
  std::vector<unsigned char> png;
  if (frame.empty() || !cv::imencode(".png", frame, png)) {
    problems.push_back(file.string() + ": not a readable image - skipped");
    return;
  }
  r.frame_png.assign(png.begin(), png.end());
  if (r.width == 0) r.width = frame.cols, r.height = frame.rows;
}

Recording read_recording(const fs::path& dir, std::vector<std::string>& problems) {
  Recording r;
  if (fs::exists(dir / "events.jsonl")) read_events(dir / "events.jsonl", problems, r);
  if (fs::exists(dir / "hands.jsonl")) read_hands(dir / "hands.jsonl", problems, r);
  if (fs::exists(dir / "image.jsonl")) read_images(dir / "image.jsonl", problems, r);
  if (fs::exists(dir / "probabilities.jsonl"))
    read_probabilities(dir / "probabilities.jsonl", problems, r);
  if (fs::exists(dir / "observations.jsonl"))
    for (const auto& o : read_stream<reasoning::Observation>(dir / "observations.jsonl", problems,
                                                             reasoning::parse_observation_line))
      r.end = std::max(r.end, o.t);
  if (fs::exists(dir / "timings.json")) read_timings(dir / "timings.json", problems, r);
  if (fs::exists(dir / "scene.json")) {
    auto scene = reasoning::load_scene(dir / "scene.json");
    if (scene)
      r.scene = std::move(scene).value();
    else
      problems.push_back(scene.error().message + " - skipped");
  }
  if (fs::exists(dir / "person-frame.ppm")) read_frame(dir / "person-frame.ppm", problems, r);
  return r;
}

// The true actions of a truth file (an events stream; its activities and replies are no
// actions).
std::vector<ActionEvent> read_truth(const fs::path& file, std::vector<std::string>& problems) {
  std::vector<ActionEvent> truth;
  for (auto& e : read_stream<pipeline::WorkbenchEvent>(file, problems, pipeline::parse_event_line))
    if (e.kind == pipeline::WorkbenchEvent::Kind::action && is_action(e.action.kind))
      truth.push_back(std::move(e.action));
  return truth;
}

// --- text -------------------------------------------------------------------------------

std::string escape(std::string_view text) { return assembly::xml_escape(text); }

std::string fixed(double v, int digits = 2) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

// The colours of the charts (the same per action kind / model everywhere).
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
const char* colour(size_t i) { return kPalette[i % std::size(kPalette)]; }

constexpr ActionKind kActionRows[] = {ActionKind::new_part, ActionKind::pick,    ActionKind::put,
                                      ActionKind::screw,    ActionKind::connect, ActionKind::place,
                                      ActionKind::fusion,   ActionKind::error};

// --- a time axis shared by the charts ---------------------------------------------------

struct TimeAxis {
  double end = 1;
  double left = 110, width = 760;  // plot area in px
  double x(double t) const { return left + width * std::clamp(t / end, 0.0, 1.0); }
  // Ticks, a grid and the axis title under a plot of `top` .. `bottom`.
  std::string draw(double top, double bottom) const {
    std::ostringstream s;
    const double steps[] = {0.5, 1, 2, 5, 10, 20, 30, 60, 120, 300, 600};
    double step = steps[std::size(steps) - 1];
    for (double c : steps)
      if (end / c <= 12) {
        step = c;
        break;
      }
    s << "<line x1='" << left << "' y1='" << bottom << "' x2='" << left + width << "' y2='"
      << bottom << "' stroke='#333'/>";
    for (double t = 0; t <= end + 1e-9; t += step) {
      s << "<line x1='" << x(t) << "' y1='" << top << "' x2='" << x(t) << "' y2='" << bottom + 4
        << "' stroke='#ddd'/><text x='" << x(t) << "' y='" << bottom + 16
        << "' font-size='11' text-anchor='middle'>" << fixed(t, step < 1 ? 1 : 0) << "</text>";
    }
    s << "<text x='" << left + width / 2 << "' y='" << bottom + 32
      << "' font-size='12' text-anchor='middle'>session time t (s)</text>";
    return s.str();
  }
};

std::string svg_open(double width, double height, const std::string& label) {
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' viewBox='0 0 " << width << " " << height << "' role='img' aria-label='" << escape(label)
    << "' font-family='sans-serif'>";
  return s.str();
}

// --- truth ------------------------------------------------------------------------------

// For each truth action, the index of the recognised action it matched (-1 none).
std::vector<int> match(const std::vector<ActionEvent>& truth,
                       const std::vector<ActionEvent>& recognised) {
  std::vector<int> out(truth.size(), -1);
  std::vector<bool> used(recognised.size(), false);
  for (size_t i = 0; i < truth.size(); ++i) {
    int best = -1;
    for (size_t j = 0; j < recognised.size(); ++j) {
      const auto& a = truth[i];
      const auto& b = recognised[j];
      // The same action and, for a pick or new, the same part kind (colour-type, identity
      // aside), as `werkbank eval session` compares them.
      if (used[j] || reasoning::action_key(a) != reasoning::action_key(b) ||
          std::abs(a.t - b.t) > kMatchSeconds)
        continue;
      if (a.hand && b.hand && *a.hand != *b.hand) continue;
      if (best < 0 || std::abs(b.t - a.t) < std::abs(recognised[best].t - a.t))
        best = static_cast<int>(j);
    }
    if (best >= 0) {
      used[best] = true;
      out[i] = best;
    }
  }
  return out;
}

std::string action_title(const ActionEvent& e, const char* what) {
  std::string s = std::string(what) + " " + std::string(reasoning::to_string(e.kind)) +
                  " at t=" + fixed(e.t) + "s";
  if (e.hand) s += ", " + std::string(reasoning::to_string(*e.hand)) + " hand";
  if (!e.subject.empty()) s += ": " + e.subject;
  if (!e.result.empty()) s += " → " + e.result;
  if (!e.reason.empty()) s += " (" + e.reason + ")";
  return s;
}

// --- the sections -----------------------------------------------------------------------

std::string timeline(const Recording& r, const std::vector<ActionEvent>* truth,
                     const std::vector<int>& matched, const TimeAxis& axis) {
  const double row = 26, top = 30;
  const int rows = static_cast<int>(std::size(kActionRows)) + 1;  // + activities
  const double bottom = top + row * rows;
  std::ostringstream s;
  s << svg_open(900, bottom + 50, "timeline of recognised actions");
  std::set<size_t> hit;
  for (int m : matched)
    if (m >= 0) hit.insert(static_cast<size_t>(m));
  for (int i = 0; i < rows; ++i) {
    const double y = top + row * i + row / 2;
    const std::string name =
        i < rows - 1 ? std::string(reasoning::to_string(kActionRows[i])) : "activity";
    s << "<text x='" << axis.left - 8 << "' y='" << y + 4 << "' font-size='12' text-anchor='end'>"
      << name << "</text><line x1='" << axis.left << "' y1='" << y << "' x2='"
      << axis.left + axis.width << "' y2='" << y << "' stroke='#eee'/>";
  }
  s << axis.draw(top, bottom);
  auto row_of = [&](ActionKind k) {
    return static_cast<int>(std::find(std::begin(kActionRows), std::end(kActionRows), k) -
                            std::begin(kActionRows));
  };
  for (size_t j = 0; j < r.actions.size(); ++j) {
    const auto& e = r.actions[j];
    const double y = top + row * row_of(e.kind) + row / 2 - (truth ? 4 : 0);
    const bool right = !truth || !is_action(e.kind) || hit.count(j);
    s << "<circle class='recognised' cx='" << axis.x(e.t) << "' cy='" << y << "' r='4.5' fill='"
      << (right ? colour(row_of(e.kind)) : "#fff") << "' stroke='" << colour(row_of(e.kind))
      << "' stroke-width='2'><title>" << escape(action_title(e, right ? "recognised" : "spurious"))
      << "</title></circle>";
  }
  if (truth)
    for (size_t i = 0; i < truth->size(); ++i) {
      const auto& e = (*truth)[i];
      const double x = axis.x(e.t), y = top + row * row_of(e.kind) + row / 2 + 6;
      s << "<path class='truth' d='M" << x << "," << y - 5 << " L" << x + 5 << "," << y + 4 << " L"
        << x - 5 << "," << y + 4 << " Z' fill='" << (matched[i] >= 0 ? "#333" : "#fff")
        << "' stroke='#333' stroke-width='1.5'><title>"
        << escape(action_title(e, matched[i] >= 0 ? "true (found)" : "true (missed)"))
        << "</title></path>";
    }
  for (const auto& a : r.activities) {
    const double y = top + row * (rows - 1) + row / 2;
    s << "<rect x='" << axis.x(a.t) - 2 << "' y='" << y - 7 << "' width='4' height='14' fill='"
      << colour(static_cast<size_t>(std::find(r.models.begin(), r.models.end(), a.model) -
                                    r.models.begin()))
      << "'><title>"
      << escape(a.model + " at t=" + fixed(a.t) + "s, p_end " + fixed(a.p_end, 3) +
                (a.connect.empty() ? "" : ", " + a.connect))
      << "</title></rect>";
  }
  // Legend.
  s << "<g font-size='11'><circle cx='120' cy='12' r='4.5' fill='#1f77b4'/><text x='130' "
       "y='16'>recognised"
    << (truth ? " (found in the truth)" : "") << "</text>";
  if (truth)
    s << "<circle cx='320' cy='12' r='4.5' fill='#fff' stroke='#1f77b4' stroke-width='2'/>"
         "<text x='330' y='16'>recognised, not in the truth</text><path d='M520,7 L525,16 "
         "L515,16 Z' fill='#333'/><text x='532' y='16'>true, found</text>"
         "<path d='M640,7 L645,16 L635,16 Z' fill='#fff' stroke='#333'/><text x='652' "
         "y='16'>true, missed</text>";
  s << "</g></svg>";
  return s.str();
}

// The labels of a chart's bars that do not fit into their bar: numbered in the bar, written
// out in full below the chart. A label is never cut ("[red-hexagon-bo").
struct BarLegend {
  std::vector<std::string> labels;
  int number(const std::string& label) {
    auto it = std::find(labels.begin(), labels.end(), label);
    if (it != labels.end()) return static_cast<int>(it - labels.begin()) + 1;
    labels.push_back(label);
    return static_cast<int>(labels.size());
  }
  std::string html() const {
    if (labels.empty()) return "";
    std::ostringstream s;
    s << "<ol class='legend'>";
    for (const auto& label : labels) s << "<li>" << escape(label) << "</li>";
    s << "</ol>";
    return s.str();
  }
};

// The text in a bar of `width` pixels: the whole label when it fits (font_size * 0.6 per
// character), else its number in `legend` when that fits, else nothing (the bar's title still
// has it).
std::string bar_label(const std::string& label, double x, double y, double width, double font_size,
                      BarLegend& legend) {
  const double per_character = 0.6 * font_size;
  std::string text = label;
  if (static_cast<double>(label.size()) * per_character > width) {
    if (width < 3 * per_character) return "";
    text = std::to_string(legend.number(label));
  }
  std::ostringstream s;
  s << "<text x='" << x << "' y='" << y << "' font-size='" << font_size << "'>" << escape(text)
    << "</text>";
  return s.str();
}

// Segments of constant content of one hand, from the action events' hand states.
struct Segment {
  double from = 0, to = 0;
  std::string label;
};

std::string hands_chart(const Recording& r, const TimeAxis& axis) {
  std::vector<Segment> lanes[2];
  std::string current[2];
  double since[2] = {0, 0};
  for (const auto& e : r.actions) {
    for (int h = 0; h < 2; ++h) {
      const std::string now = e.hands[h].empty() ? "" : e.hands[h].notation;
      if (now == current[h]) continue;
      if (!current[h].empty()) lanes[h].push_back({since[h], e.t, current[h]});
      current[h] = now;
      since[h] = e.t;
    }
  }
  for (int h = 0; h < 2; ++h)
    if (!current[h].empty()) lanes[h].push_back({since[h], axis.end, current[h]});
  const double top = 10, row = 34, bottom = top + 2 * row;
  std::ostringstream s;
  BarLegend legend;
  s << svg_open(900, bottom + 50, "hand contents over time");
  const char* names[2] = {"left hand", "right hand"};
  for (int h = 0; h < 2; ++h) {
    const double y = top + row * h;
    s << "<text x='" << axis.left - 8 << "' y='" << y + row / 2 + 4
      << "' font-size='12' text-anchor='end'>" << names[h] << "</text>";
    for (const auto& seg : lanes[h]) {
      const bool assembly = seg.label.find_first_of("([") != std::string::npos;
      const double x0 = axis.x(seg.from), x1 = std::max(axis.x(seg.to), x0 + 1);
      s << "<rect x='" << x0 << "' y='" << y + 4 << "' width='" << x1 - x0 << "' height='"
        << row - 8 << "' fill='" << (assembly ? "#f2c078" : "#9ecae1") << "' stroke='#555'><title>"
        << escape(seg.label) << " from t=" << fixed(seg.from) << "s to " << fixed(seg.to)
        << "s</title></rect>";
      s << bar_label(seg.label, x0 + 4, y + row / 2 + 4, x1 - x0 - 6, 10, legend);
    }
  }
  s << axis.draw(top, bottom) << "<g font-size='11'><rect x='600' y='" << bottom + 36
    << "' width='12' height='10' fill='#9ecae1'/><text x='616' y='" << bottom + 45
    << "'>a part</text><rect x='680' y='" << bottom + 36
    << "' width='12' height='10' fill='#f2c078'/><text x='696' y='" << bottom + 45
    << "'>an assembly</text></g></svg>";
  return s.str() + legend.html();
}

std::string table_chart(const Recording& r, const TimeAxis& axis) {
  // id -> segments on the table (New, Place put it there; Pick took it).
  std::map<std::string, std::vector<Segment>> items;
  std::map<std::string, double> on_table;
  std::map<std::string, std::string> label;
  std::vector<std::string> order;
  for (const auto& e : r.actions) {
    if (e.id.empty()) continue;
    if (e.kind == ActionKind::new_part || e.kind == ActionKind::place) {
      if (!on_table.count(e.id)) on_table[e.id] = e.t;
      label[e.id] = !e.result.empty() ? e.result : e.subject;
      if (std::find(order.begin(), order.end(), e.id) == order.end()) order.push_back(e.id);
    } else if (e.kind == ActionKind::pick && on_table.count(e.id)) {
      items[e.id].push_back({on_table[e.id], e.t, label[e.id]});
      on_table.erase(e.id);
    }
  }
  for (const auto& [id, t] : on_table) items[id].push_back({t, axis.end, label[id]});
  if (order.empty()) return "<p class='none'>No part was seen on the table.</p>";
  const double top = 10, row = 16, bottom = top + row * static_cast<double>(order.size());
  std::ostringstream s;
  BarLegend legend;
  s << svg_open(900, bottom + 40, "table contents over time");
  for (size_t i = 0; i < order.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    const auto& id = order[i];
    const std::string& what = label[id];
    s << "<text x='" << axis.left - 8 << "' y='" << y + 12 << "' font-size='10' text-anchor='end'>"
      << escape(id) << "</text>";
    for (const auto& seg : items[id]) {
      const bool assembly = seg.label.find_first_of("([") != std::string::npos;
      const double x0 = axis.x(seg.from), x1 = std::max(axis.x(seg.to), x0 + 1);
      s << "<rect x='" << x0 << "' y='" << y + 2 << "' width='" << x1 - x0 << "' height='"
        << row - 4 << "' fill='" << (assembly ? "#f2c078" : "#c7e9c0")
        << "' stroke='#777' stroke-width='0.5'><title>" << escape(id + ": " + seg.label)
        << " on the table from t=" << fixed(seg.from) << "s to " << fixed(seg.to)
        << "s</title></rect>";
      s << bar_label(what, x0 + 3, y + 12, x1 - x0 - 4, 9, legend);
    }
  }
  s << axis.draw(top, bottom) << "</svg>";
  return s.str() + legend.html();
}

// The liaison graph as nodes and lines: the parts on a circle, each bolt's line a path from
// the bolt through its parts in order.
std::string liaison_svg(const assembly::LiaisonGraph& g) {
  const size_t n = g.size();
  const double w = 260, h = 200, cx = w / 2, cy = h / 2, radius = n > 1 ? 70 : 0;
  std::vector<std::pair<double, double>> at(n);
  for (size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n) - M_PI / 2;
    at[i] = {cx + radius * std::cos(a), cy + radius * std::sin(a)};
  }
  std::ostringstream s;
  s << svg_open(w, h, "liaison graph");
  for (size_t l = 0; l < g.lines().size(); ++l) {
    const auto& line = g.lines()[l];
    s << "<polyline fill='none' stroke='" << colour(l) << "' stroke-width='2.5' points='";
    for (int p : line) s << at[p].first << "," << at[p].second << " ";
    s << "'><title>bolt line " << l + 1 << "</title></polyline>";
  }
  for (size_t i = 0; i < n; ++i) {
    const auto& part = g.parts()[i];
    const std::string name = assembly::to_string(part);
    s << "<circle cx='" << at[i].first << "' cy='" << at[i].second << "' r='9' fill='"
      << assembly::colour_css(part.colour) << "' stroke='#333'><title>" << escape(name)
      << "</title></circle><text x='" << at[i].first << "' y='" << at[i].second + 21
      << "' font-size='9' text-anchor='middle'>" << escape(name) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

std::string assemblies_section(const Recording& r, int& drawn, std::vector<std::string>& problems) {
  // (where it was seen, notation), each notation once, in the order of the run.
  std::vector<std::pair<std::string, std::string>> found;
  auto add = [&](const std::string& where, const std::string& notation) {
    if (notation.find_first_of("([") == std::string::npos) return;
    for (const auto& f : found)
      if (f.second == notation) return;
    found.emplace_back(where, notation);
  };
  for (const auto& e : r.actions)
    if (e.kind == ActionKind::put || e.kind == ActionKind::screw || e.kind == ActionKind::connect)
      add(std::string(reasoning::to_string(e.kind)) + " at t=" + fixed(e.t) + " s", e.result);
  if (r.scene) {
    for (const auto& item : r.scene->table)
      if (item.is_assembly) add("on the table at the end (" + item.id + ")", item.notation);
    for (int h = 0; h < 2; ++h)
      add(std::string(h == 0 ? "left" : "right") + " hand at the end", r.scene->hands[h].notation);
  }
  for (const auto& s : r.stored) add("stored (fused) at t=" + fixed(s.t) + " s", s.notation);
  if (found.empty()) return "<p class='none'>No assembly was built in this run.</p>";
  std::ostringstream s;
  for (const auto& [where, notation] : found) {
    auto parsed = assembly::parse_assembly(notation);
    if (!parsed) {
      problems.push_back("assembly \"" + notation + "\" (" + where +
                         "): " + parsed.error().message + " - not drawn");
      continue;
    }
    const auto graph = assembly::LiaisonGraph::from_assembly(parsed.value());
    ++drawn;
    s << "<figure class='assembly'><figcaption><b>" << escape(where) << "</b>: <code>"
      << escape(notation) << "</code></figcaption><div class='pictures'><div>"
      << assembly::assembly_svg(parsed.value(), {.scale = 2.0})
      << "<p>parts on their bolts</p></div><div>" << liaison_svg(graph)
      << "<p>liaison graph: <code>" << escape(graph.print("; "))
      << "</code></p></div></div></figure>";
  }
  return s.str();
}

std::string trajectories(const Recording& r) {
  if (r.tracks.empty()) return "<p class='none'>The run had no person camera (no hands.jsonl).</p>";
  const double w = r.width > 0 ? r.width : 192, h = r.height > 0 ? r.height : 144;
  const double scale = std::min(640.0 / w, 480.0 / h);
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w * scale << "' height='"
    << h * scale + 24 << "' viewBox='0 0 " << w << " " << h + 24 / scale
    << "' role='img' aria-label='hand trajectories' font-family='sans-serif'>";
  if (!r.frame_png.empty())
    s << "<image href='data:image/png;base64," << base64(r.frame_png) << "' x='0' y='0' width='"
      << w << "' height='" << h << "'/>";
  else
    s << "<rect x='0' y='0' width='" << w << "' height='" << h
      << "' fill='#f4f1ea' stroke='#999'/>";
  const std::map<std::string, const char*> colours = {{"left", "#1f77b4"}, {"right", "#d62728"}};
  double legend = 4;
  for (const auto& [hand, points] : r.tracks) {
    const auto it = colours.find(hand);
    const char* c = it == colours.end() ? "#2ca02c" : it->second;
    s << "<polyline fill='none' stroke='" << c << "' stroke-width='" << 1.5 / scale * 1.5
      << "' stroke-opacity='0.85' points='";
    for (const auto& p : points) s << fixed(p.x, 1) << "," << fixed(p.y, 1) << " ";
    s << "'><title>" << escape(hand) << " hand, " << points.size() << " frames</title></polyline>";
    s << "<circle cx='" << points.front().x << "' cy='" << points.front().y << "' r='" << 4 / scale
      << "' fill='" << c << "'><title>" << escape(hand) << " hand at t=" << fixed(points.front().t)
      << " s (start)</title></circle>";
    s << "<rect x='" << legend << "' y='" << h + 6 / scale << "' width='" << 10 / scale
      << "' height='" << 10 / scale << "' fill='" << c << "'/><text x='" << legend + 14 / scale
      << "' y='" << h + 15 / scale << "' font-size='" << 11 / scale << "'>" << escape(hand)
      << " hand (dot: start)</text>";
    legend += 150 / scale;
  }
  s << "</svg>";
  return s.str();
}

std::string probabilities_chart(const Recording& r, const TimeAxis& axis) {
  if (r.probabilities.empty())
    return "<p class='none'>The run recorded no end probabilities (no activity recognition: no "
           "person camera, or no trained models).</p>";
  const double top = 24, height = 200, bottom = top + height;
  std::ostringstream s;
  s << svg_open(900, bottom + 50, "end probabilities over time");
  for (double p = 0; p <= 1.0001; p += 0.25) {
    const double y = bottom - height * p;
    s << "<line x1='" << axis.left << "' y1='" << y << "' x2='" << axis.left + axis.width
      << "' y2='" << y << "' stroke='#eee'/><text x='" << axis.left - 6 << "' y='" << y + 4
      << "' font-size='11' text-anchor='end'>" << fixed(p) << "</text>";
  }
  s << "<line x1='" << axis.left << "' y1='" << top << "' x2='" << axis.left << "' y2='" << bottom
    << "' stroke='#333'/><text transform='translate(" << axis.left - 44 << "," << top + height / 2
    << ") rotate(-90)' font-size='12' text-anchor='middle'>p_end</text>";
  s << axis.draw(top, bottom);
  for (size_t m = 0; m < r.models.size(); ++m) {
    s << "<polyline fill='none' stroke='" << colour(m) << "' stroke-width='1.3' points='";
    for (const auto& p : r.probabilities) {
      auto it = p.p_end.find(r.models[m]);
      if (it != p.p_end.end())
        s << fixed(axis.x(p.t), 1) << ","
          << fixed(bottom - height * std::clamp(it->second, 0.0, 1.0), 1) << " ";
    }
    s << "'><title>" << escape(r.models[m]) << "</title></polyline>";
    s << "<rect x='" << axis.left + 10 + 150 * static_cast<double>(m) << "' y='4' width='14' "
      << "height='10' fill='" << colour(m) << "'/><text x='"
      << axis.left + 28 + 150 * static_cast<double>(m) << "' y='13' font-size='11'>"
      << escape(r.models[m]) << "</text>";
  }
  for (const auto& a : r.activities) {
    const size_t m = static_cast<size_t>(std::find(r.models.begin(), r.models.end(), a.model) -
                                         r.models.begin());
    s << "<line x1='" << axis.x(a.t) << "' y1='" << top << "' x2='" << axis.x(a.t) << "' y2='"
      << bottom << "' stroke='" << colour(m) << "' stroke-dasharray='3,3'><title>"
      << escape(a.model) << " recognised at t=" << fixed(a.t) << "s</title></line>";
  }
  s << "</svg>";
  return s.str();
}

std::string transcript(const Recording& r) {
  if (r.replies.empty()) return "<p class='none'>The run had no dialog (no text observations).</p>";
  std::ostringstream s;
  s << "<table class='transcript'><tr><th>t (s)</th><th>the person</th><th>werkbank</th></tr>";
  for (const auto& reply : r.replies)
    s << "<tr class='turn'><td>" << fixed(reply.t) << "</td><td>" << escape(reply.text)
      << "</td><td>" << escape(reply.reply) << "</td></tr>";
  s << "</table>";
  return s.str();
}

std::string timings_section(const Recording& r) {
  if (r.timings.empty()) return "<p class='none'>The run recorded no stage timings.</p>";
  double longest = 1e-9, total = 0;
  for (const auto& t : r.timings) longest = std::max(longest, t.seconds), total += t.seconds;
  const double row = 24, left = 190, width = 500;
  std::ostringstream s;
  s << svg_open(900, row * static_cast<double>(r.timings.size()) + 40, "stage timings");
  for (size_t i = 0; i < r.timings.size(); ++i) {
    const auto& t = r.timings[i];
    const double y = row * static_cast<double>(i) + 6;
    s << "<text x='" << left - 8 << "' y='" << y + 14 << "' font-size='12' text-anchor='end'>"
      << escape(t.stage) << "</text><rect x='" << left << "' y='" << y << "' width='"
      << std::max(1.0, width * t.seconds / longest) << "' height='" << row - 6 << "' fill='"
      << colour(i) << "'/><text x='" << left + width * t.seconds / longest + 6 << "' y='" << y + 14
      << "' font-size='11'>" << fixed(t.seconds, 3) << " s, " << t.calls << " calls, "
      << fixed(t.calls > 0 ? 1000 * t.seconds / t.calls : 0, 3) << " ms each</text>";
  }
  const double y = row * static_cast<double>(r.timings.size()) + 24;
  s << "<text x='" << left << "' y='" << y
    << "' font-size='12'>wall time of the stages: " << fixed(total, 3) << " s for " << fixed(r.end)
    << " s of session" << (r.end > 0 ? "; real-time factor " + fixed(total / r.end, 3) : "")
    << "</text></svg>";
  if (r.end > 0)
    s << "<p class='caption'>The real-time factor is the stages' wall time divided by the "
         "session's length: "
      << fixed(total / r.end, 3) << " s of computing per second of session. "
      << (total / r.end < 1 ? "Below 1, the stages keep up with a live camera."
                            : "At 1 or more, the stages are slower than a live camera.")
      << "</p>";
  return s.str();
}

constexpr const char* kStyle = R"(
body{font-family:sans-serif;margin:24px auto;max-width:960px;color:#222;line-height:1.4}
h1{font-size:24px;margin-bottom:4px}h2{font-size:19px;margin-top:32px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}
.none{color:#777;font-style:italic}.caption{color:#444;font-size:13px}
figure.assembly{border:1px solid #ddd;padding:8px;margin:12px 0}.pictures{display:flex;gap:24px;align-items:center;flex-wrap:wrap}
.pictures p{font-size:12px;color:#444;margin:4px 0;max-width:420px}code{font-size:12px}
ul.problems{font-size:12px;color:#a33}ol.legend{font-size:12px;margin:4px 0 0 0}
)";

// For each true action, the index into r.actions of the recognised action it matched (-1
// none); fills the counts of `out`.
std::vector<int> match_truth(const Recording& r, const std::vector<ActionEvent>& truth,
                             ReportResult& out) {
  std::vector<ActionEvent> recognised;
  std::vector<int> index;
  for (size_t j = 0; j < r.actions.size(); ++j)
    if (is_action(r.actions[j].kind)) {
      recognised.push_back(r.actions[j]);
      index.push_back(static_cast<int>(j));
    }
  std::vector<int> matched;
  for (int k : match(truth, recognised))
    matched.push_back(k >= 0 ? index[static_cast<size_t>(k)] : -1);
  out.truth_actions = static_cast<int>(truth.size());
  out.matched =
      static_cast<int>(std::count_if(matched.begin(), matched.end(), [](int k) { return k >= 0; }));
  return matched;
}

std::string summary(const Recording& r, const ReportResult& out, bool truth,
                    const fs::path& truth_file) {
  std::ostringstream h;
  h << "<table class='summary'>";
  if (!r.bench.empty()) h << "<tr><th>workbench</th><td>" << escape(r.bench) << "</td></tr>";
  h << "<tr><th>session</th><td>" << fixed(r.end) << " s</td></tr>"
    << "<tr><th>person-camera frames</th><td>" << r.images << " images, " << r.hand_frames
    << " hand frames</td></tr><tr><th>table-camera images</th><td>" << r.table_images
    << "</td></tr><tr><th>recognised actions</th><td>" << out.actions << " (and "
    << r.activities.size() << " activities)</td></tr>";
  if (truth) {
    const double p = out.actions > 0 ? static_cast<double>(out.matched) / out.actions : 0;
    const double rc =
        out.truth_actions > 0 ? static_cast<double>(out.matched) / out.truth_actions : 0;
    h << "<tr><th>against the truth</th><td>" << out.matched << " of " << out.truth_actions
      << " true actions found; precision " << fixed(p, 3) << ", recall " << fixed(rc, 3)
      << " (same action, part kind and hand within " << fixed(kMatchSeconds, 1) << " s; "
      << escape(truth_file.filename().string()) << ")</td></tr>";
  }
  h << "</table>\n";
  if (!out.events)
    h << "<p class='none'>The run inferred no events (no events.jsonl): nothing was picked, "
         "placed or said; the streams it recorded are shown below.</p>\n";
  return h.str();
}

// The sections of the page after the summary.
std::string sections(const Recording& r, const std::vector<ActionEvent>* truth,
                     const std::vector<int>& matched, const TimeAxis& axis, ReportResult& out) {
  std::ostringstream h;
  h << "<h2>Recognised actions over time</h2><p class='caption'>Each action the symbolic layer "
       "inferred (events.jsonl), one row per kind"
    << (truth ? "; the triangles below the dots are the true actions" : "; no truth was given")
    << ". The last row: activities the person camera's recogniser took. Hover for details.</p>"
    << timeline(r, truth, matched, axis) << "\n";
  h << "<h2>Hand contents over time</h2><p class='caption'>What the two-hand model says each "
       "hand holds, after every action.</p>"
    << hands_chart(r, axis) << "\n";
  h << "<h2>Table contents over time</h2><p class='caption'>Each scene id on the table from "
       "its New or Place until its Pick.</p>"
    << table_chart(r, axis) << "\n";
  h << "<h2>Assemblies</h2><p class='caption'>Every assembly of the run: its parts on their "
       "bolts (one row per bolt, as the thesis's Fig. 2.6/7.6; a part on two bolts numbered) and "
       "its liaison graph (one coloured line per bolt through the parts it holds).</p>"
    << assemblies_section(r, out.assemblies, out.problems) << "\n";
  h << "<h2>Hand trajectories</h2><p class='caption'>The tracked hands in the person camera's "
       "image ("
    << (r.frame_png.empty() ? "a plain canvas of the image's size" : "over a recorded frame")
    << ").</p>" << trajectories(r) << "\n";
  h << "<h2>End probabilities</h2><p class='caption'>Each parent model's end probability "
       "p_end per frame (as the thesis's Fig. 5.6); dashed: an activity taken.</p>"
    << probabilities_chart(r, axis) << "\n";
  h << "<h2>Dialog</h2>" << transcript(r) << "\n";
  h << "<h2>Stage timings</h2>" << timings_section(r) << "\n";
  return h.str();
}

}  // namespace

Result<ReportResult> make_report(const ReportOptions& options) {
  const fs::path& dir = options.run_dir;
  if (!fs::is_directory(dir))
    return Result<ReportResult>::failure(
        dir.string() + " is not a folder (a recording of `werkbank run --record`)");
  // A run that inferred nothing records no events.jsonl, but its other streams or its end.
  bool recorded = false;
  for (const char* file : {"events.jsonl", "observations.jsonl", "hands.jsonl", "regions.jsonl",
                           "image.jsonl", "timings.json", "scene.json"})
    recorded = recorded || fs::exists(dir / file);
  if (!recorded)
    return Result<ReportResult>::failure(
        dir.string() +
        " holds none of the files of a recording (events.jsonl, observations.jsonl, "
        "timings.json, …): not a recording of `werkbank run --record`");
  ReportResult out;
  out.events = fs::exists(dir / "events.jsonl");
  const Recording r = read_recording(dir, out.problems);
  std::optional<std::vector<ActionEvent>> truth;
  fs::path truth_file = options.truth;
  if (truth_file.empty() && fs::exists(dir / "truth-events.jsonl"))
    truth_file = dir / "truth-events.jsonl";
  if (!truth_file.empty()) {
    if (!fs::is_regular_file(truth_file))
      return Result<ReportResult>::failure(truth_file.string() + ": no such truth file");
    truth = read_truth(truth_file, out.problems);
  }
  std::vector<int> matched;
  out.truth_actions = -1;
  if (truth) matched = match_truth(r, *truth, out);
  out.actions = static_cast<int>(std::count_if(
      r.actions.begin(), r.actions.end(), [](const ActionEvent& e) { return is_action(e.kind); }));
  out.hand_frames = r.hand_frames;
  TimeAxis axis;
  axis.end = std::max(1.0, r.end);
  if (truth)
    for (const auto& e : *truth) axis.end = std::max(axis.end, e.t);

  const std::string title = options.title.empty() ? "werkbank run " + dir.string() : options.title;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>" << escape(title)
    << "</title><style>" << kStyle << "</style></head><body>\n<h1>" << escape(title) << "</h1>\n";
  h << summary(r, out, truth.has_value(), truth_file);
  h << sections(r, truth ? &*truth : nullptr, matched, axis, out);
  if (!out.problems.empty()) {
    h << "<h2>Problems reading the recording</h2><ul class='problems'>";
    for (const auto& p : out.problems) h << "<li>" << escape(p) << "</li>";
    h << "</ul>\n";
  }
  h << "</body></html>\n";
  out.html = h.str();
  return out;
}

}  // namespace werkbank::web
