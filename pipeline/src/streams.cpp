// The JSON Lines forms of the Workbench's streams (streams.hpp).
#include "werkbank/pipeline/streams.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace werkbank::pipeline {

namespace {

using nlohmann::json;

constexpr std::string_view kStreamNames[] = {"image", "regions", "hands", "observations", "events"};

// A JSON object with a finite numeric "t", or the reason it is not one.
Result<json> timed_object(std::string_view line) {
  auto j = json::parse(line, nullptr, false);
  if (j.is_discarded()) return Result<json>::failure("not valid JSON");
  if (!j.is_object()) return Result<json>::failure("not a JSON object");
  auto t = j.find("t");
  if (t == j.end() || !t->is_number() || !std::isfinite(t->get<double>()))
    return Result<json>::failure("the line has no numeric \"t\"");
  return j;
}

bool number(const json& j, const char* key) { return j.contains(key) && j[key].is_number(); }

}  // namespace

std::string_view to_string(StreamType stream) { return kStreamNames[static_cast<int>(stream)]; }

std::optional<StreamType> stream_type_from_string(std::string_view word) {
  for (int i = 0; i < 5; ++i)
    if (kStreamNames[i] == word) return static_cast<StreamType>(i);
  return std::nullopt;
}

std::string to_json_line(const RegionsFrame& frame) {
  json regions = json::array();
  for (const auto& r : frame.regions)
    regions.push_back({{"cx", r.cx},
                       {"cy", r.cy},
                       {"area", r.area},
                       {"bbox", {r.x, r.y, r.width, r.height}},
                       {"face", r.face}});
  return json{{"t", frame.t}, {"stream", "regions"}, {"regions", regions}}.dump();
}

Result<RegionsFrame> parse_regions_line(std::string_view line) {
  auto j = timed_object(line);
  if (!j) return j.error();
  RegionsFrame frame;
  frame.t = (*j)["t"].get<double>();
  auto it = j->find("regions");
  if (it == j->end() || !it->is_array())
    return Result<RegionsFrame>::failure("a regions line needs a \"regions\" array");
  for (size_t i = 0; i < it->size(); ++i) {
    const auto& rj = (*it)[i];
    const std::string where = "region " + std::to_string(i + 1);
    if (!rj.is_object() || !number(rj, "cx") || !number(rj, "cy"))
      return Result<RegionsFrame>::failure(where + " needs numeric \"cx\" and \"cy\"");
    Region r;
    r.cx = rj["cx"].get<double>();
    r.cy = rj["cy"].get<double>();
    if (number(rj, "area")) r.area = rj["area"].get<double>();
    if (rj.contains("bbox")) {
      const auto& b = rj["bbox"];
      if (!b.is_array() || b.size() != 4 ||
          !std::all_of(b.begin(), b.end(), [](const json& v) { return v.is_number(); }))
        return Result<RegionsFrame>::failure(where + " has a \"bbox\" that is not [x,y,w,h]");
      r.x = b[0].get<int>();
      r.y = b[1].get<int>();
      r.width = b[2].get<int>();
      r.height = b[3].get<int>();
    }
    r.face = rj.value("face", false);
    frame.regions.push_back(r);
  }
  return frame;
}

std::string to_json_line(const ImageHands& hands) {
  json list = json::array();
  if (hands.left)
    list.push_back({{"hand", "left"}, {"x", (*hands.left)[0]}, {"y", (*hands.left)[1]}});
  if (hands.right)
    list.push_back({{"hand", "right"}, {"x", (*hands.right)[0]}, {"y", (*hands.right)[1]}});
  return json{{"t", hands.t}, {"stream", "hands"}, {"hands", list}}.dump();
}

Result<ImageHands> parse_image_hands_line(std::string_view line) {
  // The same form as reasoning's hands observation, in image pixels.
  auto o = reasoning::parse_observation_line(line);
  if (!o) return o.error();
  if (o->stream != reasoning::StreamKind::hands)
    return Result<ImageHands>::failure("not a hands line (expected \"stream\":\"hands\")");
  ImageHands hands;
  hands.t = o->t;
  for (const auto& h : o->hands)
    (h.hand == reasoning::Hand::left ? hands.left : hands.right) =
        std::array<double, 2>{h.position.x, h.position.y};
  return hands;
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
