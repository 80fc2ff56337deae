#pragma once
// The context areas drawn around a hand on the person-camera view (thesis Fig. 6.2): for every
// action model of the domain (data/domains/NAME/actions.json, perception/action_model.hpp)
// whose precondition the hand's contents satisfy, each area of its context that is not
// irrelevant — where that model would look for its context object while the hand moves as it
// does now. Relative areas are turned by the hand's direction of motion; the angles come out
// as absolute image angles (0° along +x, 90° along +y, downwards in the image), so a drawing
// needs no knowledge of the models.
//
//   auto domain = perception::load_action_domain("construction").value();
//   auto areas = context_areas_around(domain, Hand::left, {100, 80}, 90.0, HoldingState::empty);
//   // Pick down, necessary: from 55° to 125°, radius 55 (a segment below the hand);
//   // Pick down, optional: the whole circle of radius 12.

#include <array>
#include <string>
#include <vector>

#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::web {

struct DrawnContextArea {
  reasoning::Hand hand = reasoning::Hand::left;
  std::string model;               // the child model ("Pick down")
  std::string importance;          // "necessary" or "optional"
  std::string type;                // c_type: "X" (the object the action binds), "other-hand", …
  std::array<double, 2> centre{};  // the hand, person-camera pixels
  double radius = 0;
  double from = -180, to = 180;  // absolute image angles in degrees; to - from = 360: a circle
};

// The hand's holding state for the models' preconditions.
perception::HoldingState holding_state(const reasoning::HandContent& content);

std::vector<DrawnContextArea> context_areas_around(const perception::ActionDomain& domain,
                                                   reasoning::Hand hand,
                                                   std::array<double, 2> position,
                                                   double direction_degrees,
                                                   perception::HoldingState contents);

// The hand's direction of motion in image degrees from its track (oldest first): from the
// point `lookback` positions before the last to the last; `fallback` when the hand moved less
// than `min_distance` pixels over them.
double motion_direction(const std::vector<std::array<double, 2>>& track, double fallback,
                        int lookback = 4, double min_distance = 1.0);

}  // namespace werkbank::web
