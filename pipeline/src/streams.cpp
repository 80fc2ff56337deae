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

}  // namespace werkbank::pipeline
