// Observation stream reader (observation.hpp).
#include "werkbank/reasoning/observation.hpp"

#include <cmath>
#include <fstream>
#include <istream>

#include "json_util.hpp"
#include "werkbank/core/json_lines.hpp"

namespace werkbank::reasoning {

namespace {

using nlohmann::json;

// A finite number field, or an error naming it.
Result<double> number_field(const json& j, const char* key, const std::string& where) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_number())
    return Result<double>::failure(where + " has no numeric \"" + key + "\"");
  double v = it->get<double>();
  if (!std::isfinite(v))
    return Result<double>::failure(where + " has a non-finite \"" + key + "\"");
  return v;
}

Result<TableObject> parse_object(const json& j, size_t index) {
  const std::string where = "object " + std::to_string(index + 1);
  if (!j.is_object()) return Result<TableObject>::failure(where + " is not a JSON object");
  TableObject o;
  o.assembly = detail::string_field(j, "assembly");
  o.type = detail::string_field(j, "type");
  o.colour = detail::string_field(j, "colour");
  if (o.assembly.empty()) {
    if (o.type.empty())
      return Result<TableObject>::failure(where + " has no \"type\" and no \"assembly\"");
    if (o.colour.empty()) return Result<TableObject>::failure(where + " has no \"colour\"");
  }
  auto x = number_field(j, "x", where);
  if (!x) return x.error();
  auto y = number_field(j, "y", where);
  if (!y) return y.error();
  o.position = {*x, *y};
  if (j.contains("conf")) {
    auto c = number_field(j, "conf", where);
    if (!c) return c.error();
    if (*c < 0 || *c > 1)
      return Result<TableObject>::failure(where + " has \"conf\" " + std::to_string(*c) +
                                          ", expected a number in [0,1]");
    o.confidence = *c;
  }
  return o;
}

}  // namespace

Result<Observation> parse_observation_line(std::string_view line) {
  auto j = json::parse(line, nullptr, false);
  if (j.is_discarded()) return Result<Observation>::failure("not valid JSON");
  if (!j.is_object()) return Result<Observation>::failure("not a JSON object");
  auto t = number_field(j, "t", "the line");
  if (!t) return t.error();
  Observation o;
  o.t = *t;
  const std::string stream = detail::string_field(j, "stream");
  if (detail::string_field(j, "event") == "activity") {
    o.stream = StreamKind::activity;
    auto& a = o.activity;
    a.model = detail::string_field(j, "parent");
    if (a.model.empty())
      return Result<Observation>::failure("an activity line needs a \"parent\" (the model)");
    if (j.contains("p_end")) {
      auto p = number_field(j, "p_end", "the activity");
      if (!p) return p.error();
      if (*p < 0 || *p > 1)
        return Result<Observation>::failure("the activity has \"p_end\" " + std::to_string(*p) +
                                            ", expected a number in [0,1]");
      a.p_end = *p;
    }
    if (j.contains("hand")) {
      const auto name = detail::string_field(j, "hand");
      a.hand = hand_from_string(name);
      if (!a.hand)
        return Result<Observation>::failure("the activity has hand \"" + name +
                                            "\", expected \"left\" or \"right\"");
    }
    a.action = detail::string_field(j, "action");
    a.connect = detail::string_field(j, "connect");
    if (j.contains("hand_score")) {
      auto p = number_field(j, "hand_score", "the activity");
      if (!p) return p.error();
      a.hand_score = *p;
    }
  } else if (stream == "table") {
    o.stream = StreamKind::table;
    o.table.t = o.t;
    auto it = j.find("objects");
    if (it == j.end() || !it->is_array())
      return Result<Observation>::failure("a table line needs an \"objects\" array");
    for (size_t i = 0; i < it->size(); ++i) {
      auto obj = parse_object((*it)[i], i);
      if (!obj) return obj.error();
      o.table.objects.push_back(std::move(obj).value());
    }
  } else if (stream == "hands") {
    o.stream = StreamKind::hands;
    auto it = j.find("hands");
    if (it == j.end() || !it->is_array())
      return Result<Observation>::failure("a hands line needs a \"hands\" array");
    for (size_t i = 0; i < it->size(); ++i) {
      const auto& hj = (*it)[i];
      const std::string where = "hand " + std::to_string(i + 1);
      auto name = detail::string_field(hj, "hand");
      auto hand = hand_from_string(name);
      if (!hand)
        return Result<Observation>::failure(where + " has hand \"" + name +
                                            "\", expected \"left\" or \"right\"");
      auto x = number_field(hj, "x", where);
      if (!x) return x.error();
      auto y = number_field(hj, "y", where);
      if (!y) return y.error();
      std::optional<double> score;
      if (hj.contains("score")) {
        auto s = number_field(hj, "score", where);
        if (!s) return s.error();
        score = *s;
      }
      o.hands.push_back({*hand, {*x, *y}, score});
    }
  } else if (stream == "objects") {
    o.stream = StreamKind::objects;
    auto it = j.find("objects");
    if (it == j.end() || !it->is_array())
      return Result<Observation>::failure("an objects line needs an \"objects\" array");
    for (size_t i = 0; i < it->size(); ++i) {
      const auto& oj = (*it)[i];
      const std::string where = "object " + std::to_string(i + 1);
      if (!oj.is_object()) return Result<Observation>::failure(where + " is not a JSON object");
      SceneObject object;
      object.id = detail::string_field(oj, "id");
      object.type = detail::string_field(oj, "type");
      object.colour = detail::string_field(oj, "colour");
      object.assembly = detail::string_field(oj, "assembly");
      if (object.id.empty()) return Result<Observation>::failure(where + " has no \"id\"");
      if (object.type.empty() && object.is_assembly()) object.type = "assembly";
      if (object.type.empty())
        return Result<Observation>::failure(where + " has no \"type\" and no \"assembly\"");
      auto x = number_field(oj, "x", where);
      if (!x) return x.error();
      auto y = number_field(oj, "y", where);
      if (!y) return y.error();
      object.position = {*x, *y};
      o.objects.push_back(std::move(object));
    }
  } else if (stream == "text") {
    o.stream = StreamKind::text;
    o.text = detail::string_field(j, "text");
  } else if (stream == "action") {
    o.stream = StreamKind::action;
    auto it = j.find("line");
    if (it == j.end() || !it->is_string())
      return Result<Observation>::failure(
          "an action line needs the event line as a \"line\" string");
    o.text = it->get<std::string>();
  } else {
    o.stream = StreamKind::other;
  }
  return o;
}

ObservationStream read_observations(std::istream& in, std::string_view source) {
  ObservationStream out;
  core::JsonLinesReader reader(in, std::string(source));
  std::string line;
  while (reader.next(line)) {
    auto parsed = parse_observation_line(line);
    if (!parsed) {
      reader.report(parsed.error().message);
      continue;
    }
    parsed.value().line = reader.line_number();
    out.observations.push_back(std::move(parsed).value());
  }
  for (const auto& p : reader.problems().list()) out.problems.push_back({p.line, p.message()});
  out.verdict = reader.verdict();
  return out;
}

Result<ObservationStream> load_observations(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    return Result<ObservationStream>::failure("cannot open observation stream " + path.string());
  return read_observations(in, path.string());
}

std::string to_json_line(const TableFrame& frame) {
  json j{{"t", frame.t}, {"stream", "table"}, {"objects", json::array()}};
  for (const auto& o : frame.objects) {
    json oj;
    if (o.is_assembly()) {
      oj["assembly"] = o.assembly;
    } else {
      oj["type"] = o.type;
      oj["colour"] = o.colour;
    }
    oj["x"] = o.position.x;
    oj["y"] = o.position.y;
    if (o.confidence != 1.0) oj["conf"] = o.confidence;
    j["objects"].push_back(oj);
  }
  return j.dump();
}

std::string to_json_line(double t, const ActivityObservation& activity) {
  json j{{"t", t}, {"event", "activity"}, {"parent", activity.model}, {"p_end", activity.p_end}};
  if (activity.hand) j["hand"] = std::string(to_string(*activity.hand));
  if (!activity.action.empty()) j["action"] = activity.action;
  if (!activity.connect.empty()) j["connect"] = activity.connect;
  if (activity.hand_score) j["hand_score"] = std::round(*activity.hand_score * 1000) / 1000;
  return j.dump();
}

std::string to_json_line(double t, const std::vector<HandObservation>& hands) {
  json j{{"t", t}, {"stream", "hands"}, {"hands", json::array()}};
  for (const auto& h : hands) {
    json hj{{"hand", std::string(to_string(h.hand))}, {"x", h.position.x}, {"y", h.position.y}};
    if (h.score) hj["score"] = std::round(*h.score * 1000) / 1000;
    j["hands"].push_back(hj);
  }
  return j.dump();
}

std::string to_json_line(double t, const std::vector<SceneObject>& objects) {
  json j{{"t", t}, {"stream", "objects"}, {"objects", json::array()}};
  for (const auto& o : objects) {
    json oj{{"id", o.id}};
    if (o.is_assembly()) oj["assembly"] = o.assembly;
    if (!o.is_assembly() || o.type != "assembly") oj["type"] = o.type;
    if (!o.colour.empty()) oj["colour"] = o.colour;
    oj["x"] = o.position.x;
    oj["y"] = o.position.y;
    j["objects"].push_back(oj);
  }
  return j.dump();
}

std::string to_json_line(const Observation& observation) {
  switch (observation.stream) {
    case StreamKind::table: {
      TableFrame frame = observation.table;
      frame.t = observation.t;
      return to_json_line(frame);
    }
    case StreamKind::hands:
      return to_json_line(observation.t, observation.hands);
    case StreamKind::objects:
      return to_json_line(observation.t, observation.objects);
    case StreamKind::activity:
      return to_json_line(observation.t, observation.activity);
    // Typed text may be any bytes: invalid UTF-8 is replaced (U+FFFD) rather than thrown on.
    case StreamKind::text:
      return json{{"t", observation.t}, {"stream", "text"}, {"text", observation.text}}.dump(
          -1, ' ', false, json::error_handler_t::replace);
    case StreamKind::action:
      return json{{"t", observation.t}, {"stream", "action"}, {"line", observation.text}}.dump(
          -1, ' ', false, json::error_handler_t::replace);
    case StreamKind::other:
      break;
  }
  return json{{"t", observation.t}, {"stream", "other"}}.dump();
}

}  // namespace werkbank::reasoning
