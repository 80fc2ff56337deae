// The virtual constructor (virtual_constructor.hpp): an instruction as observed actions.
#include "werkbank/dialog/virtual_constructor.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

namespace werkbank::dialog {

namespace {

using reasoning::Hand;

std::string line(const std::string& event, std::optional<Hand> hand, const std::string& id,
                 std::optional<reasoning::TablePosition> at = std::nullopt) {
  nlohmann::ordered_json j;
  j["event"] = event;
  if (hand) j["hand"] = std::string(reasoning::to_string(*hand));
  if (!id.empty()) j["id"] = id;
  if (at) {
    j["x"] = std::lround(at->x);
    j["y"] = std::lround(at->y);
  }
  return j.dump();
}

std::optional<Hand> holding(const reasoning::SceneState& scene, const std::string& id) {
  for (Hand h : {Hand::left, Hand::right})
    if (!scene.hand(h).empty() && scene.hand(h).id == id) return h;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> enact(const Action& action, const reasoning::SceneState& scene) {
  std::vector<std::string> lines;
  auto on_table = [&](const std::string& id) { return scene.find(id) != nullptr; };
  if (action.verb == "take") {
    if (!on_table(action.object)) return lines;
    lines.push_back(line("pick", reasoning::hand_from_string(action.hand), action.object));
  } else if (action.verb == "place") {
    auto hand = holding(scene, action.object);
    if (!hand) return lines;
    reasoning::TablePosition at{100, 300};
    if (!scene.table.empty()) {
      const auto rightmost = std::max_element(
          scene.table.begin(), scene.table.end(),
          [](const auto& a, const auto& b) { return a.position.x < b.position.x; });
      at = {rightmost->position.x + 100, rightmost->position.y};
    }
    lines.push_back(line("place", hand, action.object, at));
  } else if (action.verb == "put" || action.verb == "screw") {
    // Both things into the hands (the target first, so the bolt takes the left hand when
    // both are on the table), then the join.
    bool free[2] = {scene.hand(Hand::left).empty(), scene.hand(Hand::right).empty()};
    for (const auto& id : {action.target, action.object}) {
      if (holding(scene, id)) continue;
      if (!on_table(id)) return {};
      const Hand h = free[0] ? Hand::left : Hand::right;
      if (!free[static_cast<int>(h)]) return {};
      free[static_cast<int>(h)] = false;
      lines.push_back(line("pick", h, id));
    }
    lines.push_back(line(action.verb, std::nullopt, ""));
  } else if (action.verb == "unscrew") {
    auto hand = holding(scene, action.object);
    if (!hand) return lines;
    lines.push_back(line("unscrew", hand, ""));
  }
  return lines;
}

}  // namespace werkbank::dialog
