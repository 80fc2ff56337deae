#pragma once
// ActionKey: what two actions share when an evaluation or a report counts them as the same
// action — the kind and, for a pick or new, the kind of part (colour-type, identity aside;
// "assembly" for a picked assembly); the subject is empty for the other kinds. Time and hand
// are compared by whoever matches (`werkbank eval session`, `werkbank report`).
//
//   if (action_key(truth) == action_key(recognised)) …

#include <string>

#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning {

struct ActionKey {
  ActionKind kind = ActionKind::pick;
  std::string subject;
  bool operator==(const ActionKey&) const = default;
};

ActionKey action_key(const ActionEvent& event);

}  // namespace werkbank::reasoning
