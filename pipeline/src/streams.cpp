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
      return j.dump();
    }
    case WorkbenchEvent::Kind::reply:  // typed text may be any bytes: invalid UTF-8 replaced
      return json{{"t", event.t}, {"event", "reply"}, {"text", event.text}, {"reply", event.reply}}
          .dump(-1, ' ', false, json::error_handler_t::replace);
  }
  return "{}";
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
