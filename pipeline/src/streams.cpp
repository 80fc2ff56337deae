// The stream names and the Workbench's event lines (streams.hpp); the regions and hands
// streams are written and read by perception and reasoning.
#include "werkbank/pipeline/streams.hpp"

#include <nlohmann/json.hpp>

namespace werkbank::pipeline {

namespace {

using nlohmann::json;

constexpr std::string_view kStreamNames[] = {"image", "regions", "hands", "observations", "events"};

}  // namespace

std::string_view to_string(StreamType stream) { return kStreamNames[static_cast<int>(stream)]; }

std::optional<StreamType> stream_type_from_string(std::string_view word) {
  for (int i = 0; i < 5; ++i)
    if (kStreamNames[i] == word) return static_cast<StreamType>(i);
  return std::nullopt;
}

std::string_view to_string(WorkbenchEvent::Kind kind) {
  switch (kind) {
    case WorkbenchEvent::Kind::change:
      return "change";
    case WorkbenchEvent::Kind::action:
      return "action";
    case WorkbenchEvent::Kind::activity:
      return "activity";
    case WorkbenchEvent::Kind::stored:
      return "stored";
    case WorkbenchEvent::Kind::reply:
      return "reply";
  }
  return "?";
}

std::string to_json_line(const WorkbenchEvent& event) {
  switch (event.kind) {
    case WorkbenchEvent::Kind::change:
      return json{{"t", event.t},
                  {"event", "change"},
                  {"change", std::string(reasoning::to_string(event.change.kind))},
                  {"reason", event.change.reason}}
          .dump();
    case WorkbenchEvent::Kind::action:
      return reasoning::to_json_line(event.action);
    case WorkbenchEvent::Kind::activity:
      return reasoning::to_json_line(event.t, event.activity);
    case WorkbenchEvent::Kind::stored: {
      const auto& s = event.stored;
      json j{{"t", event.t},
             {"event", "stored"},
             {"id", s.scene_id},
             {"db_id", s.database_id},
             {"inserted", s.inserted},
             {"liaison", s.liaison_lines},
             {"canonical_key", s.canonical_key}};
      if (!s.notation.empty()) j["notation"] = s.notation;
      if (!s.visual_lines.empty()) {
        j["visual"] = s.visual_lines;
        j["process"] = s.process_lines;
      }
      return j.dump();
    }
    case WorkbenchEvent::Kind::reply:  // typed text may be any bytes: invalid UTF-8 replaced
      return json{{"t", event.t}, {"event", "reply"}, {"text", event.text}, {"reply", event.reply}}
          .dump(-1, ' ', false, json::error_handler_t::replace);
  }
  return "{}";
}

namespace {

std::string string_of(const json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

StoredAssembly stored_of(const json& j) {
  StoredAssembly s;
  s.scene_id = string_of(j, "id");
  s.notation = string_of(j, "notation");
  s.canonical_key = string_of(j, "canonical_key");
  if (auto id = j.find("db_id"); id != j.end() && id->is_number_integer())
    s.database_id = id->get<long long>();
  if (auto inserted = j.find("inserted"); inserted != j.end() && inserted->is_boolean())
    s.inserted = inserted->get<bool>();
  for (const auto& [key, to] :
       {std::pair{"liaison", &s.liaison_lines}, std::pair{"visual", &s.visual_lines},
        std::pair{"process", &s.process_lines}})
    if (auto lines = j.find(key); lines != j.end() && lines->is_array())
      for (const auto& l : *lines)
        if (l.is_string()) to->push_back(l.get<std::string>());
  return s;
}

}  // namespace

Result<WorkbenchEvent> parse_event_line(std::string_view line) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Result<WorkbenchEvent>::failure("not a JSON object");
  WorkbenchEvent e;
  const std::string event = string_of(j, "event");
  if (event == "activity") {
    auto o = reasoning::parse_observation_line(line);
    if (!o) return o.error();
    e.kind = WorkbenchEvent::Kind::activity;
    e.t = o->t;
    e.activity = o->activity;
    return e;
  }
  if (event != "reply" && event != "stored" && event != "change") {
    auto action = reasoning::parse_action_event(line);
    if (!action) return action.error();
    e.kind = WorkbenchEvent::Kind::action;
    e.t = action->t;
    e.action = std::move(action).value();
    return e;
  }
  auto t = j.find("t");
  if (t == j.end() || !t->is_number())
    return Result<WorkbenchEvent>::failure("a " + event + " line has no numeric \"t\"");
  e.t = t->get<double>();
  if (event == "reply") {
    e.kind = WorkbenchEvent::Kind::reply;
    e.text = string_of(j, "text");
    e.reply = string_of(j, "reply");
  } else if (event == "stored") {
    e.kind = WorkbenchEvent::Kind::stored;
    e.stored = stored_of(j);
    e.stored.t = e.t;
  } else {
    e.kind = WorkbenchEvent::Kind::change;
    e.change.t = e.t;
    e.change.reason = string_of(j, "reason");
    const std::string kind = string_of(j, "change");
    for (auto k : {reasoning::SceneChangeKind::appeared, reasoning::SceneChangeKind::disappeared,
                   reasoning::SceneChangeKind::cluster_appeared})
      if (reasoning::to_string(k) == kind) e.change.kind = k;
  }
  return e;
}

void HandPair::see(const std::vector<reasoning::HandObservation>& hands) {
  for (const auto& h : hands)
    (h.hand == reasoning::Hand::left ? left_ : right_) = Position{h.position.x, h.position.y};
}

std::optional<std::pair<HandPair::Position, HandPair::Position>> HandPair::positions(
    std::array<bool, 2> needed) const {
  if ((needed[0] && !left_) || (needed[1] && !right_)) return std::nullopt;
  const Position left = left_.value_or(right_.value_or(Position{0, 0}));
  return std::pair{left, right_.value_or(left)};
}

}  // namespace werkbank::pipeline
