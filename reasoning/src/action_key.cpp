// The comparable form of an action (action_key.hpp).
#include "werkbank/reasoning/action_key.hpp"

namespace werkbank::reasoning {

ActionKey action_key(const ActionEvent& event) {
  if (event.kind != ActionKind::new_part && event.kind != ActionKind::pick) return {event.kind, ""};
  const auto& token = event.subject;
  if (!token.empty() && (token.front() == '(' || token.front() == '['))
    return {event.kind, "assembly"};
  return {event.kind, token.substr(0, token.find('#'))};
}

}  // namespace werkbank::reasoning
