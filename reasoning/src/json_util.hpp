#pragma once
// JSON helpers private to reasoning/ (nlohmann stays inside the module).
#include <nlohmann/json.hpp>
#include <string>

#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning::detail {

// The string field `key` of `j`, or "" when absent or not a string.
inline std::string string_field(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) return {};
  auto it = j.find(key);
  if (it == j.end() || !it->is_string()) return {};
  return it->get<std::string>();
}

nlohmann::json hand_json(const HandContent& content);
nlohmann::json hands_json(const HandStates& hands);
nlohmann::json event_json(const ActionEvent& event);

}  // namespace werkbank::reasoning::detail
