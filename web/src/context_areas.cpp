// The context areas around a hand (context_areas.hpp).
#include "werkbank/web/context_areas.hpp"

#include <cmath>
#include <numbers>

namespace werkbank::web {

perception::HoldingState holding_state(const reasoning::HandContent& content) {
  switch (content.kind) {
    case reasoning::HandKind::empty:
      return perception::HoldingState::empty;
    case reasoning::HandKind::unknown:
      return perception::HoldingState::unknown;
    default:
      return perception::HoldingState::holding;
  }
}

namespace {

std::string type_word(const perception::ContextType& type) {
  switch (type.kind) {
    case perception::ContextTypeKind::object_type:
      return type.type;
    case perception::ContextTypeKind::other_hand:
      return "other-hand";
    case perception::ContextTypeKind::any_object:
      break;
  }
  return "X";  // any object: the one the action binds
}

}  // namespace

std::vector<DrawnContextArea> context_areas_around(const perception::ActionDomain& domain,
                                                   reasoning::Hand hand,
                                                   std::array<double, 2> position,
                                                   double direction_degrees,
                                                   perception::HoldingState contents) {
  std::vector<DrawnContextArea> areas;
  for (const auto& model : domain.children) {
    if (!perception::precondition_holds(model.precondition, contents)) continue;
    for (const auto& step : model.context) {
      if (step.importance == perception::ContextImportance::irrelevant) continue;
      const double turn = step.area.orientation == perception::ContextOrientation::relative
                              ? direction_degrees
                              : 0.0;
      const bool circle = step.area.beta - step.area.alpha >= 360.0;
      areas.push_back(
          {hand, model.name,
           step.importance == perception::ContextImportance::necessary ? "necessary" : "optional",
           type_word(step.type), position, step.area.radius,
           circle ? -180.0 : step.area.alpha + turn, circle ? 180.0 : step.area.beta + turn});
    }
  }
  return areas;
}

double motion_direction(const std::vector<std::array<double, 2>>& track, double fallback,
                        int lookback, double min_distance) {
  if (track.size() < 2) return fallback;
  const auto& last = track.back();
  const auto& before =
      track[track.size() - 1 - std::min<std::size_t>(track.size() - 1, std::max(lookback, 1))];
  const double dx = last[0] - before[0], dy = last[1] - before[1];
  if (std::hypot(dx, dy) < min_distance) return fallback;
  return std::atan2(dy, dx) * 180.0 / std::numbers::pi;
}

}  // namespace werkbank::web
