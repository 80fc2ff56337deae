// SceneState's JSON and text forms (scene_state.hpp).
#include "werkbank/reasoning/scene_state.hpp"

#include <sstream>

#include "json_util.hpp"

namespace werkbank::reasoning {

const TableItem* SceneState::find(const std::string& id) const {
  for (const auto& item : table)
    if (item.id == id) return &item;
  return nullptr;
}

std::string to_json(const SceneState& scene) {
  nlohmann::json j;
  j["t"] = scene.t;
  j["table"] = nlohmann::json::array();
  for (const auto& item : scene.table) {
    nlohmann::json o{{"id", item.id}, {"x", item.position.x}, {"y", item.position.y}};
    o[item.is_assembly ? "assembly" : "part"] = item.notation;
    j["table"].push_back(o);
  }
  j["hands"] = detail::hands_json(scene.hands);
  j["history"] = nlohmann::json::array();
  for (const auto& e : scene.history) j["history"].push_back(detail::event_json(e));
  return j.dump();
}

std::string describe(const SceneState& scene) {
  std::ostringstream out;
  out << "table (" << scene.table.size() << " objects):\n";
  for (const auto& item : scene.table)
    out << "  " << item.id << "  " << item.notation << "  at (" << item.position.x << ", "
        << item.position.y << ")\n";
  out << "hands: " << describe(scene.hands) << "\n";
  return out.str();
}

}  // namespace werkbank::reasoning
