#pragma once
// Reading a scene and observed explicit actions: the scene file a dialog (or a pipeline)
// starts from, and the event lines that say what the person did when no camera infers it.
// The ActionDetector applies them through its two-hand model (apply_observed), so an
// observed action obeys the same two-hand semantics as every other (two_hand_model.hpp).
//
// Scene file (`werkbank dialog --scene SCENE.json`, the same shape as to_json(SceneState)):
//   {"table":[{"id":"p1","part":"red-round-bolt","x":120,"y":300},
//             {"id":"a1","assembly":"(blue-round-bolt green-cube)","x":400,"y":200}],
//    "hands":{"left":{"id":"h1","part":"blue-hexagon-bolt"},"right":null}}
// The last line `werkbank run` prints, {"scene":{...}}, is read too ("history" and "t" are
// ignored), "about" is a comment; any other key is an error.
//
// Event lines (one JSON object each; `werkbank dialog` applies lines that start with '{'):
//   {"event":"pick","hand":"left","id":"p1"}          table item p1 into the left hand
//   {"event":"place","hand":"left","x":300,"y":250}   what the left hand holds onto the table
//   {"event":"put","hand":"left","id":"a2"}           misc part of one hand onto the bolt part
//   {"event":"screw","hand":"left","id":"a2"}         of the other; "hand" (optional) names the
//                                                     bolt hand, "id" (optional) the result
//   {"event":"unscrew","hand":"left"}                 the undo of Put/Screw: the outermost
//                                                     part of the assembly in that hand (its
//                                                     nut part, else its last misc part) into
//                                                     the other, empty hand; "take-apart" is
//                                                     the same event
//   {"event":"new","id":"p7","part":"red-cube","x":50,"y":80}   a part added to the table
// "hand" is optional everywhere (the two-hand model chooses), "t" (seconds) too.
//
//   auto scene = load_scene("data/dialog/demo_scene.json");
//   ActionDetector detector;
//   detector.start_from(*scene);
//   auto action = parse_observed_action(R"({"event":"pick","hand":"left","id":"p1"})");
//   auto event = detector.apply_observed(*action);   // Pick(red-round-bolt) by left

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::reasoning {

// Errors name the source and the place: "scene.json: table[2]: the id \"p1\" is used twice".
Result<SceneState> parse_scene(std::string_view json_text, std::string_view source);
Result<SceneState> load_scene(const std::filesystem::path& path);

// One observed explicit action, as an event line gives it.
struct ObservedAction {
  double t = 0;
  ActionKind kind = ActionKind::pick;  // pick, put, screw, unscrew, place or new_part
  std::optional<Hand> hand;  // pick/place: the hand; put/screw: the bolt hand; unscrew: the
                             // hand holding the assembly
  std::string id;            // pick: the table item; put/screw: the result (may be empty); new
  std::string notation;      // new: the part token or assembly notation (checked)
  bool is_assembly = false;  // new: an assembly rather than a part
  TablePosition position;    // place, new
};

// Errors say what was wrong: "event: not valid JSON: …", "event pick: \"hand\" must be
// \"left\" or \"right\"", "event jump: unknown event (events: pick, place, put, screw, unscrew,
// new)".
Result<ObservedAction> parse_observed_action(std::string_view json_line);

}  // namespace werkbank::reasoning
