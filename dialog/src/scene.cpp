// Scene files and observed events for the dialog (scene.hpp).
#include "werkbank/dialog/scene.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::dialog {

using reasoning::ActionKind;
using reasoning::Hand;
using reasoning::HandContent;
using reasoning::HandKind;
using reasoning::SceneState;
using reasoning::TableItem;

HandContent hand_content(const std::string& id, const std::string& notation) {
  HandContent content;
  content.id = id;
  content.notation = notation;
  content.kind = HandKind::part;
  if (!notation.empty() && notation.front() == '[') content.kind = HandKind::partial_assembly;
  if (!notation.empty() && notation.front() == '(') content.kind = HandKind::complete_assembly;
  return content;
}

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

std::string next_assembly_id(const SceneState& scene) {
  std::set<std::string> used;
  for (const auto& item : scene.table) used.insert(item.id);
  for (const auto& h : scene.hands) used.insert(h.id);
  for (int n = 1;; ++n) {
    std::string id = "a";
    id += std::to_string(n);
    if (!used.count(id)) return id;
  }
}

bool id_in_use(const SceneState& scene, const std::string& id) {
  if (scene.find(id)) return true;
  for (const auto& h : scene.hands)
    if (!h.empty() && h.id == id) return true;
  return false;
}

double number_or(const nlohmann::json& j, const char* key, double fallback) {
  if (j.contains(key) && j.at(key).is_number()) return j.at(key).get<double>();
  return fallback;
}

}  // namespace

Result<SceneState> parse_scene(std::string_view json_text, std::string_view source) {
  const std::string where(source);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    return Result<SceneState>::failure(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) return Result<SceneState>::failure(where + ": a scene must be an object");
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
      auto hand = reasoning::hand_from_string(key);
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

Result<ObservedAction> apply_event(SceneState& scene, std::string_view json_line) {
  using R = Result<ObservedAction>;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_line);
  } catch (const nlohmann::json::parse_error& e) {
    return R::failure(std::string("event: not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("event") || !j.at("event").is_string())
    return R::failure("event: needs \"event\": pick, place, put, screw or new");
  const std::string kind = j.at("event").get<std::string>();
  const std::string where = "event " + kind;
  std::optional<Hand> hand;
  if (j.contains("hand")) {
    if (!j.at("hand").is_string() ||
        !(hand = reasoning::hand_from_string(j.at("hand").get<std::string>())))
      return R::failure(where + ": \"hand\" must be \"left\" or \"right\"");
  }
  auto string_field = [&](const char* key) {
    return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : std::string();
  };
  auto& hands = scene.hands;
  auto content = [&](Hand h) -> HandContent& { return hands[static_cast<int>(h)]; };
  ObservedAction action;
  if (kind == "pick") {
    const std::string id = string_field("id");
    auto it = std::find_if(scene.table.begin(), scene.table.end(),
                           [&](const TableItem& t) { return t.id == id; });
    if (it == scene.table.end())
      return R::failure(where + ": no table item has the id \"" + id + "\"");
    if (!hand) {
      if (content(Hand::left).empty())
        hand = Hand::left;
      else if (content(Hand::right).empty())
        hand = Hand::right;
      else
        return R::failure(where + ": both hands are full");
    }
    if (!content(*hand).empty())
      return R::failure(where + ": the " + std::string(to_string(*hand)) + " hand already holds " +
                        content(*hand).notation);
    content(*hand) = hand_content(it->id, it->notation);
    action = {ActionKind::pick, *hand, it->id, it->notation, ""};
    scene.table.erase(it);
    return action;
  }
  if (kind == "place") {
    if (!hand) {
      if (!content(Hand::left).empty() && content(Hand::right).empty())
        hand = Hand::left;
      else if (content(Hand::left).empty() && !content(Hand::right).empty())
        hand = Hand::right;
      else
        return R::failure(where + ": say which hand places (\"hand\":\"left\" or \"right\")");
    }
    if (content(*hand).empty())
      return R::failure(where + ": the " + std::string(to_string(*hand)) + " hand is empty");
    const HandContent held = content(*hand);
    TableItem t;
    t.id = held.id;
    t.notation = held.notation;
    t.is_assembly =
        held.kind == HandKind::partial_assembly || held.kind == HandKind::complete_assembly;
    t.position = {number_or(j, "x", 0), number_or(j, "y", 0)};
    scene.table.push_back(t);
    content(*hand) = HandContent{};
    return ObservedAction{ActionKind::place, *hand, held.id, held.notation, ""};
  }
  if (kind == "put" || kind == "screw") {
    if (content(Hand::left).empty() || content(Hand::right).empty())
      return R::failure(where + ": needs a part in each hand");
    auto left = assembly::parse_assembly(content(Hand::left).notation);
    auto right = assembly::parse_assembly(content(Hand::right).notation);
    if (!left || !right)
      return R::failure(where + ": the hands hold something that is not a baufix part");
    std::vector<Hand> order;
    if (hand)
      order = {*hand};
    else
      order = {Hand::left, Hand::right};
    std::string reasons;
    for (Hand bolt_hand : order) {
      const auto& bolt = bolt_hand == Hand::left ? *left : *right;
      const auto& other = bolt_hand == Hand::left ? *right : *left;
      auto made = kind == "put" ? assembly::put(bolt, other) : assembly::screw(bolt, other);
      if (!made) {
        reasons += (reasons.empty() ? "" : "; ") + made.error().message;
        continue;
      }
      std::string id = string_field("id");
      if (id.empty())
        id = next_assembly_id(scene);
      else if (id_in_use(scene, id) && id != content(Hand::left).id &&
               id != content(Hand::right).id)
        return R::failure(where + ": the id \"" + id + "\" is in use");
      const std::string other_notation = content(reasoning::other(bolt_hand)).notation;
      const std::string notation = made->notation();
      content(reasoning::other(bolt_hand)) = HandContent{};
      content(bolt_hand) = hand_content(id, notation);
      return ObservedAction{kind == "put" ? ActionKind::put : ActionKind::screw, bolt_hand, id,
                            notation, other_notation};
    }
    return R::failure(where + ": the hands hold " + content(Hand::left).notation + " and " +
                      content(Hand::right).notation + ": " + reasons);
  }
  if (kind == "new") {
    const std::string id = string_field("id");
    if (id.empty()) return R::failure(where + ": needs an \"id\"");
    if (id_in_use(scene, id)) return R::failure(where + ": the id \"" + id + "\" is in use");
    auto notation = item_notation(j, where);
    if (!notation) return R::failure(notation.error().message);
    TableItem t;
    t.id = id;
    t.notation = *notation;
    t.is_assembly = j.contains("assembly");
    t.position = {number_or(j, "x", 0), number_or(j, "y", 0)};
    scene.table.push_back(t);
    return ObservedAction{ActionKind::new_part, Hand::left, id, *notation, ""};
  }
  return R::failure(where + ": unknown event (events: pick, place, put, screw, new)");
}

}  // namespace werkbank::dialog
