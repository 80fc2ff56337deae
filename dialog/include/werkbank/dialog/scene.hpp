#pragma once
// The scene the dialog talks about: reasoning's SceneState (table items with ids and
// positions, the two hands), read from a scene file and changed only by observed events.
//
// Scene file (`werkbank dialog --scene SCENE.json`, the same shape as reasoning's to_json):
//   {"table":[{"id":"p1","part":"red-round-bolt","x":120,"y":300},
//             {"id":"a1","assembly":"(blue-round-bolt green-cube)","x":400,"y":200}],
//    "hands":{"left":{"id":"h1","part":"blue-hexagon-bolt"},"right":null}}
//
// Event lines (one JSON object; `werkbank dialog` applies lines that start with '{'):
//   {"event":"pick","hand":"left","id":"p1"}          table item p1 into the left hand
//   {"event":"place","hand":"left","x":300,"y":250}   what the left hand holds onto the table
//   {"event":"put","hand":"left","id":"a2"}           misc part of one hand onto the bolt part
//   {"event":"screw","hand":"left","id":"a2"}         of the other; "hand" (optional) names the
//                                                     bolt hand, "id" (optional) the result
//   {"event":"new","id":"p7","part":"red-cube","x":50,"y":80}   a part added to the table
// The dialog never changes the scene by itself: only these observed actions do.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::dialog {

Result<reasoning::SceneState> parse_scene(std::string_view json_text, std::string_view source);
Result<reasoning::SceneState> load_scene(const std::filesystem::path& path);

// What an applied event did, for guided instruction and for "this".
struct ObservedAction {
  reasoning::ActionKind kind = reasoning::ActionKind::pick;
  reasoning::Hand hand = reasoning::Hand::left;  // the hand that acted / holds the result
  std::string id;                                // the item picked, placed, made or added
  std::string notation;                          // its notation
  std::string other;                             // put/screw: the notation of the other part
};

// Applies one event line to the scene. Errors say what was wrong and leave the scene as it
// was: "event: no table item has the id \"p9\"", "event put: the hands hold red-round-bolt
// and yellow-cube: a yellow-cube is a nut part; it cannot be put onto a bolt like a bar".
Result<ObservedAction> apply_event(reasoning::SceneState& scene, std::string_view json_line);

// The hand content for a notation: part, partial or complete assembly.
reasoning::HandContent hand_content(const std::string& id, const std::string& notation);

}  // namespace werkbank::dialog
