#include "werkbank/assembly/recognition.hpp"
#include "werkbank/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "werkbank/assembly/description.hpp"
#include "werkbank/core/json_problems.hpp"

namespace werkbank::assembly {

namespace {

using nlohmann::json;

struct Point {
  double x, y;
};

// The ports of a recognised part in image coordinates (thesis p. 38: a hole of a bar holds
// one bolt): bar holes along the bar's axis, one port at the centre for other parts.
std::vector<Point> ports_of(const RecognisedPart& p, const RecognitionOptions& o) {
  const PartType* t = type_of(p.part);
  std::vector<Point> out;
  if (t->function == PartFunction::misc && t->holes > 1) {
    for (int i = 0; i < t->holes; ++i) {
      const double s = (i - (t->holes - 1) / 2.0) * o.hole_pitch;
      out.push_back({p.x + s * p.axis_x, p.y + s * p.axis_y});
    }
  } else {
    out.push_back({p.x, p.y});
  }
  return out;
}

}  // namespace

Status RecognitionOptions::validate() const {
  if (!(hole_pitch > 0)) {
    return Status::failure("recognition.hole_pitch must be > 0, got " +
                           core::format_number(hole_pitch));
  }
  if (!(axis_tolerance > 0 && axis_tolerance < hole_pitch / 2)) {
    return Status::failure("recognition.axis_tolerance must be in (0, hole_pitch/2), got " +
                           core::format_number(axis_tolerance));
  }
  if (!(bolt_reach > 0)) {
    return Status::failure("recognition.bolt_reach must be > 0, got " +
                           core::format_number(bolt_reach));
  }
  return ok_status();
}

Result<RecognitionOptions> RecognitionOptions::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Result<RecognitionOptions>::failure(path + ": cannot open");
  RecognitionOptions o;
  const std::string text(std::istreambuf_iterator<char>(in), {});
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return Result<RecognitionOptions>::failure(path + ": " + core::json_problem(text, e.what()));
  }
  try {
    if (j.contains("hole_pitch")) o.hole_pitch = j.at("hole_pitch").get<double>();
    if (j.contains("axis_tolerance")) o.axis_tolerance = j.at("axis_tolerance").get<double>();
    if (j.contains("bolt_reach")) o.bolt_reach = j.at("bolt_reach").get<double>();
  } catch (const json::exception& e) {
    return Result<RecognitionOptions>::failure(path + ": " + core::json_library_words(e.what()));
  }
  if (auto s = o.validate(); !s)
    return Result<RecognitionOptions>::failure(path + ": " + s.error().message);
  return o;
}

Result<Cluster> parse_cluster(std::string_view json_text, std::string_view source) {
  const std::string src = source.empty() ? "cluster" : std::string(source);
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return Result<Cluster>::failure(src + ": " + core::json_problem(json_text, e.what()));
  }
  if (!doc.is_object() || !doc.contains("parts") || !doc["parts"].is_array()) {
    return Result<Cluster>::failure(src + ": expected an object with an array \"parts\"");
  }
  Cluster c;
  for (std::size_t i = 0; i < doc["parts"].size(); ++i) {
    const json& e = doc["parts"][i];
    const std::string where = src + ": parts[" + std::to_string(i) + "]: ";
    if (!e.is_object()) return Result<Cluster>::failure(where + "must be an object");
    if (!e.contains("type") || !e["type"].is_string()) {
      return Result<Cluster>::failure(where + "type is missing or not a string");
    }
    std::string token = e["type"].get<std::string>();
    if (e.contains("colour")) {
      if (!e["colour"].is_string())
        return Result<Cluster>::failure(where + "colour must be a string");
      token = e["colour"].get<std::string>() + "-" + token;
    }
    auto part = parse_part(token);
    if (!part) return Result<Cluster>::failure(where + part.error().message);
    RecognisedPart r;
    r.part = *part;
    for (const char* f : {"x", "y"}) {
      if (!e.contains(f) || !e[f].is_number()) {
        return Result<Cluster>::failure(where + f + " is missing or not a number");
      }
    }
    r.x = e["x"].get<double>();
    r.y = e["y"].get<double>();
    if (e.contains("axis")) {
      const json& a = e["axis"];
      if (!a.is_array() || a.size() != 2 || !a[0].is_number() || !a[1].is_number()) {
        return Result<Cluster>::failure(where + "axis must be [dx, dy]");
      }
      const double ax = a[0].get<double>(), ay = a[1].get<double>();
      const double n = std::hypot(ax, ay);
      if (!(n > 0) || !std::isfinite(n)) {
        return Result<Cluster>::failure(where + "axis must not be zero");
      }
      r.axis_x = ax / n;
      r.axis_y = ay / n;
    }
    if (e.contains("conf")) {
      if (!e["conf"].is_number()) return Result<Cluster>::failure(where + "conf must be a number");
      r.confidence = e["conf"].get<double>();
    }
    if (e.contains("standing")) {
      if (!e["standing"].is_boolean())
        return Result<Cluster>::failure(where + "standing must be true or false");
      r.standing = e["standing"].get<bool>();
    }
    if (e.contains("layer")) {
      if (!e["layer"].is_number_integer() || e["layer"].get<long long>() < 0)
        return Result<Cluster>::failure(where + "layer must be an integer >= 0");
      r.layer = static_cast<int>(std::min<long long>(e["layer"].get<long long>(), 1 << 20));
    }
    if (!std::isfinite(r.x) || !std::isfinite(r.y)) {
      return Result<Cluster>::failure(where + "x and y must be finite");
    }
    c.parts.push_back(std::move(r));
  }
  return c;
}

Result<RecognitionResult> recognise(const Cluster& cluster, const RecognitionOptions& options) {
  if (auto s = options.validate(); !s) return Result<RecognitionResult>::failure(s.error().message);
  const int n = static_cast<int>(cluster.parts.size());
  RecognitionResult result;
  struct Candidate {
    int bolt, part, port;
    double along, off;
  };
  std::vector<Candidate> candidates;
  std::vector<std::vector<Point>> ports(n);
  for (int i = 0; i < n; ++i) ports[i] = ports_of(cluster.parts[i], options);
  for (int b = 0; b < n; ++b) {
    const RecognisedPart& bolt = cluster.parts[b];
    if (type_of(bolt.part)->function != PartFunction::bolt) continue;
    for (int p = 0; p < n; ++p) {
      if (type_of(cluster.parts[p].part)->function == PartFunction::bolt) continue;
      for (std::size_t k = 0; k < ports[p].size(); ++k) {
        const double dx = ports[p][k].x - bolt.x, dy = ports[p][k].y - bolt.y;
        if (bolt.standing) {
          // 2.5D: the axis points into the image; the layer orders the parts under the head.
          const double off = std::hypot(dx, dy);
          if (off <= options.axis_tolerance) {
            candidates.push_back({b, p, static_cast<int>(k), 1.0 + cluster.parts[p].layer, off});
          }
          continue;
        }
        const double along = dx * bolt.axis_x + dy * bolt.axis_y;
        const double off = std::abs(-dx * bolt.axis_y + dy * bolt.axis_x);
        if (off <= options.axis_tolerance && along > 0 && along <= options.bolt_reach) {
          candidates.push_back({b, p, static_cast<int>(k), along, off});
        }
      }
    }
  }
  // A port takes one bolt (the nearest axis); a part takes at most as many bolts as it has
  // holes or threads; a part sits once on a bolt.
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.off < b.off; });
  std::set<std::pair<int, int>> port_taken;
  std::set<std::pair<int, int>> on_bolt;
  std::map<int, int> bolts_of;
  std::map<int, std::vector<Candidate>> per_bolt;
  for (const Candidate& c : candidates) {
    const PartType* t = type_of(cluster.parts[c.part].part);
    const int capacity = t->function == PartFunction::misc ? t->holes : t->threads;
    const bool multi_port = ports[c.part].size() > 1;
    if (multi_port && port_taken.count({c.part, c.port})) continue;
    if (on_bolt.count({c.bolt, c.part})) continue;
    if (bolts_of[c.part] >= capacity) continue;
    port_taken.insert({c.part, c.port});
    on_bolt.insert({c.bolt, c.part});
    ++bolts_of[c.part];
    per_bolt[c.bolt].push_back(c);
  }
  // Lines: parts in order along the bolt, up to the first nut that takes all thread, within
  // the thread length.
  std::vector<std::vector<int>> lines;  // over cluster indices
  std::vector<bool> explained(n, false);
  for (auto& [b, list] : per_bolt) {
    std::sort(list.begin(), list.end(),
              [](const Candidate& x, const Candidate& y) { return x.along < y.along; });
    const PartType* bt = type_of(cluster.parts[b].part);
    std::vector<int> line{b};
    double used = 0;
    bool closed = false;
    for (const Candidate& c : list) {
      const PartType* t = type_of(cluster.parts[c.part].part);
      if (closed) {
        result.report.push_back("region " + std::to_string(c.part) + " (" +
                                to_string(cluster.parts[c.part].part) + ") lies beyond the " +
                                cluster.parts[line.back()].part.type + " that closes bolt region " +
                                std::to_string(b));
        continue;
      }
      if (used + t->thickness > bt->thread_length) {
        result.report.push_back("region " + std::to_string(c.part) +
                                " does not fit on the thread of bolt region " + std::to_string(b));
        continue;
      }
      used += t->thickness;
      line.push_back(c.part);
      closed = t->consumes_thread;
    }
    if (line.size() > 1) lines.push_back(std::move(line));
  }
  // Keep the lines that together form a valid liaison graph.
  std::vector<std::vector<int>> kept;
  for (auto& line : lines) {
    auto trial = kept;
    trial.push_back(line);
    std::map<int, int> index;
    std::vector<Part> parts;
    std::vector<std::vector<int>> graph_lines;
    for (const auto& l : trial) {
      std::vector<int> gl;
      for (int v : l) {
        auto [it, fresh] = index.emplace(v, static_cast<int>(parts.size()));
        if (fresh) parts.push_back(cluster.parts[v].part);
        gl.push_back(it->second);
      }
      graph_lines.push_back(gl);
    }
    if (LiaisonGraph::make(parts, graph_lines)) {
      kept.push_back(line);
    } else {
      result.report.push_back("the line of bolt region " + std::to_string(line[0]) +
                              " does not fit the others and is left out");
    }
  }
  std::map<int, int> index;
  std::vector<Part> parts;
  std::vector<std::vector<int>> graph_lines;
  for (const auto& l : kept) {
    std::vector<int> gl;
    for (int v : l) {
      auto [it, fresh] = index.emplace(v, static_cast<int>(parts.size()));
      if (fresh) {
        parts.push_back(cluster.parts[v].part);
        result.graph_part_to_region.push_back(v);
      }
      gl.push_back(it->second);
      explained[v] = true;
    }
    graph_lines.push_back(gl);
  }
  if (kept.empty() && n == 1) {
    // A cluster of one part is that part.
    parts.push_back(cluster.parts[0].part);
    graph_lines.push_back({0});
    result.graph_part_to_region.push_back(0);
    explained[0] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (!explained[i]) result.unexplained.push_back(i);
  }
  if (!parts.empty()) {
    auto g = LiaisonGraph::make(parts, graph_lines);
    if (!g) return Result<RecognitionResult>::failure(g.error().message);
    result.graph = std::move(g).value();
    DescribeOptions d;
    d.max_descriptions = 64;
    auto descriptions = describe(result.graph, d);
    for (const auto& a : descriptions) {
      if (a.is_complete()) {
        result.structure = a;
        break;
      }
    }
    if (!result.structure && !descriptions.empty()) result.structure = descriptions.front();
    if (!result.structure) {
      result.report.push_back(
          "the lines found form no single assembly of the grammar (several assemblies, or a "
          "cycle)");
    }
  }
  return result;
}

namespace {

// One attempt at drawing the liaison graph: `choose(k)` picks among k alternatives (the
// hole a further bolt passes through, the side it comes from, the face of a cube).
std::optional<Cluster> draw(const LiaisonGraph& g, const RecognitionOptions& options,
                            const std::function<int(int)>& choose, std::string& why) {
  const int n = static_cast<int>(g.size());
  const auto& lines = g.lines();
  // Parts sit at `spacing` intervals along a bolt; the longest line just fits a drawn bolt of
  // 3.5 hole pitches (a fixed length of the drawing, not the recogniser's bolt_reach).
  constexpr double kDrawnBolt = 3.5;
  std::size_t longest = 1;
  for (const auto& l : lines) longest = std::max(longest, l.size() - 1);
  const double spacing = kDrawnBolt * options.hole_pitch / (static_cast<double>(longest) + 0.5);
  Cluster c;
  c.parts.resize(n);
  std::vector<bool> placed(n, false);
  std::vector<std::vector<int>> free_ports(n);
  std::vector<std::vector<Point>> used_dirs(n);
  std::vector<Point> bolt_dir(n, {1, 0});
  std::vector<bool> line_done(lines.size(), false);
  for (int v = 0; v < n; ++v) {
    c.parts[v].part = g.parts()[v];
    const PartType* t = type_of(g.parts()[v]);
    for (int k = 0; k < std::max(t->holes, t->threads); ++k) free_ports[v].push_back(k);
  }
  struct Todo {
    std::size_t line;
    Point head, dir;
  };
  std::vector<Todo> todo;
  if (lines.empty() || lines[0].size() < 2) {
    why = "a single part needs no layout";
    return std::nullopt;
  }
  todo.push_back({0, {0, 0}, {1, 0}});
  auto take = [&](int v, int which) {
    const int port = free_ports[v][which];
    free_ports[v].erase(free_ports[v].begin() + which);
    return port;
  };
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const Todo t = todo[k];
    if (line_done[t.line]) continue;
    line_done[t.line] = true;
    const auto& line = lines[t.line];
    RecognisedPart& bolt = c.parts[line[0]];
    bolt.x = t.head.x;
    bolt.y = t.head.y;
    bolt.axis_x = t.dir.x;
    bolt.axis_y = t.dir.y;
    placed[line[0]] = true;
    for (std::size_t i = 1; i < line.size(); ++i) {
      const int v = line[i];
      const Point at{t.head.x + i * spacing * t.dir.x, t.head.y + i * spacing * t.dir.y};
      if (placed[v]) continue;  // the part this line hangs from
      placed[v] = true;
      const PartType* pt = type_of(g.parts()[v]);
      RecognisedPart& r = c.parts[v];
      const bool bar = pt->function == PartFunction::misc && pt->holes > 1;
      if (bar) {
        const Point w{-t.dir.y, t.dir.x};
        const int hole = take(v, choose(static_cast<int>(free_ports[v].size())));
        const double s = (hole - (pt->holes - 1) / 2.0) * options.hole_pitch;
        r.x = at.x - s * w.x;
        r.y = at.y - s * w.y;
        r.axis_x = w.x;
        r.axis_y = w.y;
      } else {
        r.x = at.x;
        r.y = at.y;
        take(v, 0);
      }
      bolt_dir[v] = t.dir;
      used_dirs[v].push_back(t.dir);
      for (std::size_t l2 = 0; l2 < lines.size(); ++l2) {
        if (line_done[l2]) continue;
        const auto& other = lines[l2];
        const auto pos = std::find(other.begin() + 1, other.end(), v);
        if (pos == other.end()) continue;
        const double k2 = static_cast<double>(pos - other.begin());
        Point q{r.x, r.y}, dir = bolt_dir[v];
        if (free_ports[v].empty()) {
          why = "no port left to draw";
          return std::nullopt;
        }
        if (bar) {
          const int hole = take(v, choose(static_cast<int>(free_ports[v].size())));
          const double s = (hole - (pt->holes - 1) / 2.0) * options.hole_pitch;
          q = {r.x + s * r.axis_x, r.y + s * r.axis_y};
          if (choose(2) == 1) dir = {-dir.x, -dir.y};
        } else {
          // Another thread of a cube: a face no bolt uses yet.
          std::vector<Point> faces;
          Point d = bolt_dir[v];
          for (int turn = 0; turn < 4; ++turn) {
            bool used = false;
            for (const Point& u : used_dirs[v]) {
              used = used || (std::abs(u.x - d.x) < 1e-9 && std::abs(u.y - d.y) < 1e-9);
            }
            if (!used) faces.push_back(d);
            d = {-d.y, d.x};
          }
          if (faces.empty()) {
            why = "no face left to draw";
            return std::nullopt;
          }
          dir = faces[choose(static_cast<int>(faces.size()))];
          take(v, 0);
        }
        used_dirs[v].push_back(dir);
        todo.push_back({l2, {q.x - k2 * spacing * dir.x, q.y - k2 * spacing * dir.y}, dir});
      }
    }
  }
  for (int v = 0; v < n; ++v) {
    if (!placed[v]) {
      why = "the assembly is not connected";
      return std::nullopt;
    }
  }
  for (auto& r : c.parts) r.part.id.clear();  // recognition does not know identities
  return c;
}

}  // namespace

Result<Cluster> lay_out(const Assembly& assembly, const RecognitionOptions& options) {
  if (auto s = options.validate(); !s) return Result<Cluster>::failure(s.error().message);
  const LiaisonGraph g = LiaisonGraph::from_assembly(assembly);
  std::string why;
  // First the plain drawing (first choice everywhere), then seeded random choices.
  if (auto c = draw(
          g, options, [](int) { return 0; }, why))
    return *c;
  std::mt19937 rng(20031);
  for (int attempt = 0; attempt < 300; ++attempt) {
    auto choose = [&](int k) { return static_cast<int>(rng() % static_cast<unsigned>(k)); };
    if (auto c = draw(g, options, choose, why)) return *c;
  }
  return Result<Cluster>::failure("cannot lay out " + assembly.notation() + ": " + why);
}

}  // namespace werkbank::assembly
