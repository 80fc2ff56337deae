#pragma once
// The virtual constructor (thesis p. 121: the system showed each understood instruction in
// a virtual scene): an instruction the dialog gave, carried out on the scene as the observed
// actions a person would report — event lines the owner of the scene applies through the
// two-hand model (reasoning/two_hand_model.hpp, the one interpreter of take / put / screw /
// place), so a text-only user sees the hands and the table change (`werkbank dialog --act`).
//
//   auto reply = dialog.respond("put the bar on the red bolt", scene);
//   for (const auto& line : enact(*reply.action, scene))     // pick p1, pick p4, put
//     conversation.observe(line);

#include <string>
#include <vector>

#include "werkbank/dialog/dialog.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::dialog {

// The event lines ({"event":"pick","hand":"left","id":"p1"}, …) that carry out `action` on
// `scene`: take — a Pick into the action's hand; place — a Place by the hand that holds it,
// at a free spot right of the rightmost table item; put / screw — a Pick of each of the two
// things still on the table (the target first, into the first empty hand), then the Put or
// Screw (the two-hand model finds the bolt hand); unscrew — an Unscrew by the hand that
// holds the assembly. Empty when the action names nothing the scene has; the two-hand model
// refuses what cannot be done.
std::vector<std::string> enact(const Action& action, const reasoning::SceneState& scene);

}  // namespace werkbank::dialog
