// Labelled example streams and training from them (action_examples.hpp).
#include "werkbank/perception/actions/action_examples.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <istream>

#include <nlohmann/json.hpp>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/perception/activities/trajectory_io.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {
namespace {

using nlohmann::json;

// Times of frames and segment ends are written as the same doubles; this only absorbs rounding
// by other writers.
constexpr double kTimeTolerance = 1e-6;

const ActionParentModel* find_parent(const ActionDomain& domain, const std::string& name) {
  for (const auto& p : domain.parents)
    if (p.name == name) return &p;
  return nullptr;
}

std::string names_of_children(const ActionDomain& domain) {
  std::string s;
  for (const auto& c : domain.children) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

std::string names_of_parents(const ActionDomain& domain) {
  std::string s;
  for (const auto& p : domain.parents) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

// A label line's fields, checked against the domain; the reason when something is wrong.
Result<LabelledSegment> parse_label(const json& j, const ActionDomain& domain) {
  LabelledSegment s;
  const auto number = [&](const char* key, double& out) -> std::string {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number())
      return std::string("a label line needs a number \"") + key + "\"";
    out = it->get<double>();
    if (!std::isfinite(out)) return std::string("\"") + key + "\" is not finite";
    return "";
  };
  const auto text = [&](const char* key) -> std::string {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
  };
  if (auto why = number("t", s.start); !why.empty()) return Error{why};
  if (auto why = number("end", s.end); !why.empty()) return Error{why};
  if (!(s.end > s.start))
    return Error{"the label ends at " + std::to_string(s.end) + " s, not after its start " +
                 std::to_string(s.start) + " s"};
  s.hand = text("hand");
  if (s.hand != "left" && s.hand != "right" && s.hand != "both")
    return Error{"the label has hand \"" + s.hand + "\", expected left, right or both"};
  s.child = text("child");
  s.parent = text("parent");
  s.connect = text("connect");
  s.object = text("object");
  const auto* parent = find_parent(domain, s.parent);
  if (!parent)
    return Error{"unknown parent model \"" + s.parent + "\"; the domain " + domain.name + " has " +
                 names_of_parents(domain)};
  if (!s.child.empty()) {
    if (domain.child_index(s.child) < 0)
      return Error{"unknown child model \"" + s.child + "\"; the domain " + domain.name + " has " +
                   names_of_children(domain)};
    if (std::find(parent->children.begin(), parent->children.end(), s.child) ==
        parent->children.end())
      return Error{"the child model \"" + s.child + "\" is not a child of \"" + s.parent + "\""};
  }
  if (!s.connect.empty() && parent->action != "connect")
    return Error{"\"connect\" is only for a connect parent, not \"" + s.parent + "\""};
  return s;
}

// The frames [first, last) of a segment; first == last when it holds none.
std::pair<size_t, size_t> frames_of(const LabelledStream& stream, double start, double end) {
  const auto first = std::lower_bound(stream.t.begin(), stream.t.end(), start - kTimeTolerance);
  const auto last = std::lower_bound(first, stream.t.end(), end - kTimeTolerance);
  return {static_cast<size_t>(first - stream.t.begin()),
          static_cast<size_t>(last - stream.t.begin())};
}

std::string where(const LabelledStream& stream, int line) {
  return stream.source + ":" + std::to_string(line) + ": ";
}

// A hand's speed per frame (px per frame; the first frame 0), averaged over the frame and its
// two neighbours; a speed below `rest` counts as `rest` (the hand rests).
std::vector<double> resting_speed(const std::vector<std::array<double, 2>>& p, double rest) {
  const size_t n = p.size();
  std::vector<double> v(n, 0.0), out(n, 0.0);
  for (size_t f = 1; f < n; ++f) v[f] = std::hypot(p[f][0] - p[f - 1][0], p[f][1] - p[f - 1][1]);
  for (size_t f = 0; f < n; ++f) {
    const size_t from = f ? f - 1 : 0, to = std::min(n - 1, f + 1);
    double sum = 0;
    for (size_t g = from; g <= to; ++g) sum += v[g];
    out[f] = std::max(rest, sum / static_cast<double>(to - from + 1));
  }
  return out;
}

// The bounds first = b_0 < b_1 < … < b_k = last of k pieces of at least m frames whose inner
// bounds have the least summed speed (dynamic programming over the cuts); empty when the
// frames are too few. Of equal sums the latest cuts win: a child starts where the hand sets
// off again after a rest.
std::vector<size_t> least_speed_bounds(const std::vector<double>& speed, size_t first, size_t last,
                                       size_t k, size_t m) {
  if (k == 0 || last < first + k * m) return {};
  const size_t n = last - first;
  constexpr double kNone = 1e300;
  // cost[i][c]: the least sum of cuts 1..i with cut i at frame first + c; from: cut i - 1.
  std::vector<std::vector<double>> cost(k, std::vector<double>(n + 1, kNone));
  std::vector<std::vector<size_t>> from(k, std::vector<size_t>(n + 1, 0));
  cost[0][0] = 0;
  for (size_t i = 1; i < k; ++i)
    for (size_t c = i * m; c + (k - i) * m <= n; ++c) {
      const double here = speed[first + c];
      for (size_t b = (i - 1) * m; b + m <= c; ++b)
        if (cost[i - 1][b] < kNone && cost[i - 1][b] + here <= cost[i][c]) {
          cost[i][c] = cost[i - 1][b] + here;
          from[i][c] = b;
        }
    }
  size_t best = 0;
  if (k > 1) {
    double least = kNone;
    for (size_t c = (k - 1) * m; c + m <= n; ++c)
      if (cost[k - 1][c] <= least) least = cost[k - 1][c], best = c;
  }
  std::vector<size_t> bounds(k + 1, first);
  bounds[k] = last;
  for (size_t i = k - 1; i >= 1; --i) {
    bounds[i] = first + best;
    best = from[i][best];
  }
  return bounds;
}

// Whether a child label of `parent`'s model and of one of its hands lies inside it.
bool has_child_labels(const LabelledStream& stream, const LabelledSegment& parent,
                      const std::string& hand) {
  return std::any_of(stream.children.begin(), stream.children.end(), [&](const auto& c) {
    return c.parent == parent.parent && (c.hand == hand || c.hand == "both" || hand == "both") &&
           c.start < parent.end - kTimeTolerance && c.end > parent.start + kTimeTolerance;
  });
}

}  // namespace

std::string to_label_line(const LabelledSegment& s) {
  nlohmann::ordered_json j;
  j["t"] = s.start;
  j["stream"] = "label";
  j["end"] = s.end;
  j["hand"] = s.hand;
  if (!s.child.empty()) j["child"] = s.child;
  j["parent"] = s.parent;
  if (!s.connect.empty()) j["connect"] = s.connect;
  if (!s.object.empty()) j["object"] = s.object;
  return j.dump();
}

Result<LabelledStream> read_labelled_stream(std::istream& in, const std::string& source,
                                            const ActionDomain& domain) {
  LabelledStream out;
  out.source = source;
  core::JsonLinesReader reader(in, source);
  std::string line;
  std::vector<reasoning::SceneObject> objects;  // the last objects line's
  while (reader.next(line)) {
    const std::string at = source + ":" + std::to_string(reader.line_number()) + ": ";
    json j;
    try {
      j = json::parse(line, nullptr, false);
    } catch (const std::exception&) {
      j = json::value_t::discarded;
    }
    if (j.is_discarded()) return Error{at + "not valid JSON"};
    if (!j.is_object()) return Error{at + "not a JSON object"};
    const auto stream = j.find("stream");
    if (stream != j.end() && stream->is_string() && stream->get<std::string>() == "label") {
      auto segment = parse_label(j, domain);
      if (!segment) return Error{at + segment.error().message};
      segment.value().line = reader.line_number();
      auto& list = segment->child.empty() ? out.parents : out.children;
      list.push_back(std::move(segment).value());
      continue;
    }
    auto observation = reasoning::parse_observation_line(line);
    if (!observation) return Error{at + observation.error().message};
    if (observation->stream == reasoning::StreamKind::objects) objects = observation->objects;
    if (observation->stream != reasoning::StreamKind::hands) continue;
    std::array<bool, 2> seen{false, false};
    std::array<double, 2> left{0, 0}, right{0, 0};
    for (const auto& h : observation->hands) {
      const bool is_left = h.hand == reasoning::Hand::left;
      seen[is_left ? 0 : 1] = true;
      (is_left ? left : right) = {h.position.x, h.position.y};
    }
    for (int h = 0; h < 2; ++h)
      if (domain.hands[static_cast<size_t>(h)] && !seen[static_cast<size_t>(h)])
        return Error{at + "a hands line of a labelled stream needs the " +
                     (h == 0 ? "left" : "right") + " hand (every hand of the domain " +
                     domain.name + ")"};
    if (!out.t.empty() && !(observation->t > out.t.back()))
      return Error{at + "the hands line's t " + std::to_string(observation->t) +
                   " s is not after the previous one's " + std::to_string(out.t.back()) + " s"};
    out.t.push_back(observation->t);
    out.left.push_back(left);
    out.right.push_back(right);
    out.objects.push_back(objects);
  }
  if (out.t.empty()) return Error{source + ": no hands line"};
  for (const auto* list : {&out.children, &out.parents})
    for (const auto& s : *list) {
      const auto [first, last] = frames_of(out, s.start, s.end);
      if (first == last)
        return Error{where(out, s.line) + "the label " + std::to_string(s.start) + "-" +
                     std::to_string(s.end) + " s holds no hands frame"};
    }
  return out;
}

Result<LabelledStream> read_labelled_stream(const std::filesystem::path& path,
                                            const ActionDomain& domain) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open labelled stream " + path.string()};
  return read_labelled_stream(in, path.string(), domain);
}

Result<LabelledStream> find_child_segments(LabelledStream stream, const ActionDomain& domain,
                                           int min_frames, double rest_speed) {
  const auto left = resting_speed(stream.left, rest_speed),
             right = resting_speed(stream.right, rest_speed);
  std::vector<double> both(left.size());
  for (size_t f = 0; f < both.size(); ++f)
    both[f] = (domain.hands[0] ? left[f] : 0.0) + (domain.hands[1] ? right[f] : 0.0);
  std::vector<LabelledSegment> found;
  for (const auto& p : stream.parents) {
    if (has_child_labels(stream, p, p.hand)) continue;
    const auto* parent = find_parent(domain, p.parent);
    if (!parent->transitions.empty())
      return Error{where(stream, p.line) + "the parent \"" + p.parent +
                   "\" branches between its children; label its child segments"};
    const auto [first, last] = frames_of(stream, p.start, p.end);
    const auto& speed = p.hand == "left" ? left : p.hand == "right" ? right : both;
    const auto bounds = least_speed_bounds(speed, first, last, parent->children.size(),
                                           static_cast<size_t>(std::max(min_frames, 1)));
    if (bounds.empty())
      return Error{where(stream, p.line) + "the label holds " + std::to_string(last - first) +
                   " frames, too few for " + std::to_string(parent->children.size()) +
                   " children of " + std::to_string(min_frames) + " frames"};
    for (size_t c = 0; c < parent->children.size(); ++c) {
      LabelledSegment child = p;
      child.connect.clear();
      child.child = parent->children[c];
      child.start = c == 0 ? p.start : stream.t[bounds[c]];
      child.end = c + 1 == parent->children.size() ? p.end : stream.t[bounds[c + 1]];
      found.push_back(std::move(child));
    }
  }
  for (auto& c : found) stream.children.push_back(std::move(c));
  return stream;
}

Result<ActionExamples> action_examples(const LabelledStream& stream, const ActionDomain& domain,
                                       const GestureModelSet& spec) {
  // Raw frame differences over the whole stream, as the generator's examples (eval's
  // hand_examples): a segment's first frame keeps the velocity into it.
  const auto left = one_hand_features(stream.left, 0), right = one_hand_features(stream.right, 0);
  const auto has_model = [&](const std::string& name) {
    return std::any_of(spec.children.begin(), spec.children.end(),
                       [&](const ChildModel& c) { return c.name == name; });
  };
  ActionExamples out;
  for (const auto& s : stream.children) {
    const auto& trajectory =
        domain.children[static_cast<size_t>(domain.child_index(s.child))].trajectory;
    const auto [first, last] = frames_of(stream, s.start, s.end);
    for (const char* hand : {"left", "right"}) {
      if (s.hand != hand && s.hand != "both") continue;
      const bool is_left = hand[0] == 'l';
      std::string name = trajectory + (is_left ? " L" : " R");
      if (!has_model(name)) name = trajectory;
      if (!has_model(name))
        return Error{where(stream, s.line) + "the child \"" + s.child + "\" has trajectory \"" +
                     trajectory + "\", and " + spec.name + " has no model \"" + trajectory +
                     (is_left ? " L" : " R") + "\" nor \"" + trajectory + "\""};
      FeatureExample e;
      e.label = name;
      e.subject = stream.source;
      const auto& frames = is_left ? left : right;
      e.frames.assign(frames.begin() + static_cast<std::ptrdiff_t>(first),
                      frames.begin() + static_cast<std::ptrdiff_t>(last));
      out.trajectories.push_back(std::move(e));
    }
  }
  // Put/Screw: from the end of the Connect's first child segment (when its Approach is
  // recognised) to the Connect's end, the hands' vertical velocities (put_screw.hpp).
  // Frames per second to the nearest thousandth (25 for the generator's t = f / 25).
  const double frame_rate = stream.t.size() > 1 && stream.t.back() > stream.t.front()
                                ? std::round(1000.0 * static_cast<double>(stream.t.size() - 1) /
                                             (stream.t.back() - stream.t.front())) /
                                      1000.0
                                : 25.0;
  const auto features = two_hand_features(stream.left, stream.right);
  for (const auto& p : stream.parents) {
    if (p.connect.empty()) continue;
    double from = p.end;
    for (const auto& c : stream.children)
      if (c.start >= p.start - kTimeTolerance && c.end <= p.end + kTimeTolerance)
        from = std::min(from, c.end);
    const auto [first, last] = frames_of(stream, from, p.end);
    if (first == last)
      return Error{where(stream, p.line) + "the Connect has no frame after its first child " +
                   "segment (label its Approach and Move away inside it)"};
    std::vector<double> l, r;
    for (size_t f = first; f < last; ++f) {
      l.push_back(features[f][1]);
      r.push_back(features[f][3]);
    }
    out.connects.push_back({p.connect, connect_features(l, r, frame_rate)});
  }
  return out;
}

Result<GestureModelSet> train_from_labelled(const GestureModelSet& spec, const ActionDomain& domain,
                                            const std::vector<LabelledStream>& streams,
                                            double reject_factor) {
  std::vector<FeatureExample> examples;
  std::vector<ConnectExample> connects;
  for (const auto& labelled : streams) {
    auto stream = find_child_segments(labelled, domain);
    if (!stream) return stream.error();
    auto e = action_examples(*stream, domain, spec);
    if (!e) return e.error();
    for (auto& x : e.value().trajectories) examples.push_back(std::move(x));
    for (auto& c : e.value().connects) connects.push_back(c);
  }
  auto trained = train_models(spec, examples);
  if (!trained) return trained;
  GestureModelSet out = std::move(trained).value();
  if (!connects.empty()) out.connect = train_connect_classifier(connects, reject_factor);
  return out;
}

}  // namespace werkbank::perception
