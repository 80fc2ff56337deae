// Scene files and observed event lines (scene_io.hpp).
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/core/enum_words.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "json_util.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/json_problems.hpp"

namespace werkbank::reasoning {

namespace {

// The notation of an item object ("part" or "assembly"), checked by assembly/'s parser.
Result<std::string> item_notation(const nlohmann::json& item, const std::string& where) {
  if (item.contains("part") && item.at("part").is_string()) {
    const auto text = item.at("part").get<std::string>();
    auto part = assembly::parse_part(text);
    if (!part) return Result<std::string>::failure(where + ": part: " + part.error().message);
    return text;
  }
  if (item.contains("assembly") && item.at("assembly").is_string()) {
    const auto text = item.at("assembly").get<std::string>();
    auto parsed = assembly::parse_assembly(text);
    if (!parsed)
      return Result<std::string>::failure(where + ": assembly: " + parsed.error().message);
    return parsed->notation();
  }
  return Result<std::string>::failure(where + ": needs \"part\" or \"assembly\" (a string)");
}

double number_or(const nlohmann::json& j, const char* key, double fallback) {
  if (j.contains(key) && j.at(key).is_number()) return j.at(key).get<double>();
  return fallback;
}

// The hand content for a notation: part, partial or complete assembly.
HandContent hand_content(const std::string& id, const std::string& notation) {
  HandContent content;
  content.id = id;
  content.notation = notation;
  content.kind = HandKind::part;
  if (!notation.empty() && notation.front() == '[') content.kind = HandKind::partial_assembly;
  if (!notation.empty() && notation.front() == '(') content.kind = HandKind::complete_assembly;
  return content;
}

}  // namespace

Result<SceneState> parse_scene(std::string_view json_text, std::string_view source) {
  const std::string where(source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return Result<SceneState>::failure(where + ": " + core::json_problem(json_text, e.what()));
  }
  if (!j.is_object()) return Result<SceneState>::failure(where + ": a scene must be an object");
  // The last line of `werkbank run` wraps the scene: {"scene":{...}}.
  if (j.size() == 1 && j.contains("scene") && j.at("scene").is_object()) {
    nlohmann::json inner = std::move(j.at("scene"));
    j = std::move(inner);
  }
  for (const auto& [key, value] : j.items()) {
    // "history" and "t" are what to_json(SceneState) writes beside the contents (a scene
    // starts from the contents only); "about" is a file's comment.
    if (key != "table" && key != "hands" && key != "history" && key != "t" && key != "about")
      return Result<SceneState>::failure(where + ": unknown key \"" + key +
                                         "\" (a scene has \"table\" and \"hands\")");
  }
  SceneState scene;
  std::set<std::string> ids;
  auto claim = [&](const nlohmann::json& item, const std::string& at) -> Result<std::string> {
    if (!item.contains("id") || !item.at("id").is_string() ||
        item.at("id").get<std::string>().empty())
      return Result<std::string>::failure(at + ": needs an \"id\" (a non-empty string)");
    auto id = item.at("id").get<std::string>();
    if (!ids.insert(id).second)
      return Result<std::string>::failure(at + ": the id \"" + id + "\" is used twice");
    return id;
  };
  if (j.contains("table")) {
    if (!j.at("table").is_array())
      return Result<SceneState>::failure(where + ": \"table\" must be a list");
    int index = 0;
    for (const auto& item : j.at("table")) {
      const std::string at = where + ": table[" + std::to_string(index++) + "]";
      if (!item.is_object()) return Result<SceneState>::failure(at + ": must be an object");
      auto id = claim(item, at);
      if (!id) return Result<SceneState>::failure(id.error().message);
      auto notation = item_notation(item, at);
      if (!notation) return Result<SceneState>::failure(notation.error().message);
      TableItem t;
      t.id = *id;
      t.notation = *notation;
      t.is_assembly = item.contains("assembly");
      t.position = {number_or(item, "x", 0), number_or(item, "y", 0)};
      scene.table.push_back(t);
    }
  }
  if (j.contains("hands")) {
    const auto& hands = j.at("hands");
    if (!hands.is_object())
      return Result<SceneState>::failure(where + ": \"hands\" must be an object");
    for (const auto& [key, value] : hands.items()) {
      auto hand = hand_from_string(key);
      if (!hand)
        return Result<SceneState>::failure(where + ": hands." + key +
                                           ": a hand is \"left\" or \"right\"");
      if (value.is_null()) continue;
      const std::string at = where + ": hands." + key;
      if (!value.is_object())
        return Result<SceneState>::failure(at + ": must be an object or null");
      auto id = claim(value, at);
      if (!id) return Result<SceneState>::failure(id.error().message);
      auto notation = item_notation(value, at);
      if (!notation) return Result<SceneState>::failure(notation.error().message);
      scene.hands[static_cast<int>(*hand)] = hand_content(*id, *notation);
    }
  }
  return scene;
}

Result<SceneState> load_scene(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Result<SceneState>::failure(path.string() + ": cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path.string());
}

Result<ObservedAction> parse_observed_action(std::string_view json_line) {
  using R = Result<ObservedAction>;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_line);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range ("1e999")
    return R::failure("event: not valid JSON: " + core::json_library_words(e.what()));
  }
  if (!j.is_object() || !j.contains("event") || !j.at("event").is_string())
    return R::failure("event: needs \"event\": pick, place, put, screw, unscrew or new");
  const std::string kind = j.at("event").get<std::string>();
  const std::string where = "event " + kind;
  // The actions a person (or a test) may report; their words are the event stream's.
  static constexpr core::EnumWords<ActionKind, 6> kObservable{{{
      {ActionKind::pick, "pick"},
      {ActionKind::place, "place"},
      {ActionKind::put, "put"},
      {ActionKind::screw, "screw"},
      {ActionKind::unscrew, "unscrew"},
      {ActionKind::new_part, "new"},
  }}};
  ObservedAction action;
  if (auto observed = kObservable.parse(kind)) {
    action.kind = *observed;
  } else if (kind == "take-apart" || kind == "take_apart") {  // the same undo, in other words
    action.kind = ActionKind::unscrew;
  } else {
    return R::failure(where + ": unknown event (events: " + kObservable.list() + ")");
  }
  if (j.contains("hand")) {
    if (!j.at("hand").is_string() ||
        !(action.hand = hand_from_string(j.at("hand").get<std::string>())))
      return R::failure(where + ": \"hand\" must be \"left\" or \"right\"");
  }
  action.t = number_or(j, "t", 0);
  action.id = detail::string_field(j, "id");
  action.position = {number_or(j, "x", 0), number_or(j, "y", 0)};
  if (action.kind == ActionKind::new_part) {
    if (action.id.empty()) return R::failure(where + ": needs an \"id\"");
    auto notation = item_notation(j, where);
    if (!notation) return R::failure(notation.error().message);
    action.notation = *notation;
    action.is_assembly = j.contains("assembly");
  }
  return action;
}

}  // namespace werkbank::reasoning
