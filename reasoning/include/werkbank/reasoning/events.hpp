#pragma once
// The value types that flow through werkbank's symbolic layer (thesis p. 41-45, Fig. 2.10):
//
//   observation stream ──> PartMemory ──> SceneChange ──> ActionDetector ──> ActionEvent
//   (TableFrame per image)   (New / Disappeared / cluster)   (Fig. 2.12 rules)
//
// Every value carries its time `t` in seconds and can be written as one JSON line
// (docs/streams.md, "events"); `to_json_line` / `parse_action_event` are
// the only JSON the rest of the project needs to know about, so nlohmann types stay inside
// reasoning/. Positions are table coordinates: x to the person's right, y away from them.
//
// Example event line (what `werkbank replay --json` prints and db/ stores as a session log):
//   {"t":12.9,"event":"pick","hand":"left","id":"p3","part":"red-round-bolt#3",
//    "reason":"red-round-bolt#3 disappeared and the left hand was empty",
//    "hands":{"left":{"kind":"part","id":"p3","part":"red-round-bolt#3"},"right":null}}

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::reasoning {

struct TablePosition {
  double x = 0;
  double y = 0;

  bool operator==(const TablePosition&) const = default;
};

// One recognised object in one table image: a part (`type` + `colour`, e.g. "bar3", "wood")
// or an assembly recognised as a whole (`assembly` holds its notation, type/colour empty).
struct TableObject {
  std::string type;
  std::string colour;
  std::string assembly;  // assembly notation when the recogniser saw a whole assembly
  TablePosition position;
  double confidence = 1.0;  // the recogniser's, in [0,1]; 1 when the stream gives none

  bool is_assembly() const { return !assembly.empty(); }
  // "colour-type" for a part ("red-round-bolt"), the notation for an assembly.
  std::string label() const;
};

// All objects the recogniser found in one table image (`"stream":"table"`).
struct TableFrame {
  double t = 0;
  std::vector<TableObject> objects;
};

// The two hands. Hand 1 is `left`, hand 2 is `right` (Fig. 2.12's "hand 1/hand 2" only says
// that two different hands are meant). When the observation stream names no hand, the
// detector assigns hands by the deterministic rule documented in action_detector.hpp.
enum class Hand { left = 0, right = 1 };
std::string_view to_string(Hand hand);                        // "left" / "right"
std::optional<Hand> hand_from_string(std::string_view word);  // "left", "right", "1", "2"
inline Hand other(Hand hand) { return hand == Hand::left ? Hand::right : Hand::left; }

// What a hand holds (thesis p. 42, the two-hand model's hand states).
enum class HandKind {
  empty,              // nothing
  part,               // one elementary part: BOLT-PART, MISC-PART or NUT-PART
  partial_assembly,   // [BOLT MISC+], not yet tightened with a nut part
  complete_assembly,  // (BOLT MISC* NUT)
  unknown,            // something the (later, integrated) recogniser could not name
};
std::string_view to_string(HandKind kind);  // "empty", "part", "partial", "complete", "unknown"

struct HandContent {
  HandKind kind = HandKind::empty;
  std::string id;        // scene id of what is held ("p3", "a1"); empty when the hand is empty
  std::string notation;  // "red-round-bolt#3", "[red-round-bolt#3 wood-bar3#4]", "(…)"

  bool empty() const { return kind == HandKind::empty; }
  bool operator==(const HandContent&) const = default;
};
using HandStates = std::array<HandContent, 2>;  // indexed by static_cast<int>(Hand)

// What the part memory reports to the action detector (p. 43, Fig. 2.11).
enum class SceneChangeKind {
  appeared,          // "X new": one stable new object (part or recognised assembly)
  disappeared,       // "X disappeared": missing for more than T_skip
  cluster_appeared,  // several new parts at once: a placed assembly (p. 137)
};
std::string_view to_string(SceneChangeKind kind);  // "new", "disappeared", "cluster"

// One stable object of the part memory: its memory id, its stabilised label and position.
struct StableObject {
  int track = 0;  // the part memory's id for it, unique within one memory
  TableObject object;
};

struct SceneChange {
  double t = 0;
  SceneChangeKind kind = SceneChangeKind::appeared;
  std::vector<StableObject> objects;  // one object, or the whole cluster
  std::string reason;                 // "wood-bar3 missing for 0.62 s > T_skip 0.5 s"
  double last_seen = -1;              // disappeared: when the object was last seen (-1 unknown)
};

// The actions of Fig. 2.12 plus what the detector reports when it cannot explain a change.
enum class ActionKind {
  new_part,  // New(X): a part added to the table (partial closed world, p. 47)
  pick,      // Pick(X): X taken from the table into an empty hand
  put,       // Put(X,Y): misc part Y put onto bolt part X
  screw,     // Screw(X,Y): bolt part X screwed into nut part Y
  connect,   // Connect: the held assembly completed before a Place (p. 138)
  place,     // Place(X): X put onto the table, the hand becomes empty
  unscrew,   // the undo of Put/Screw: the outermost part of the assembly X in one hand
             // (its nut part, else its last misc part) taken off into the other, empty hand
             // (`object` the part taken off, `result` what is left; two_hand_model.hpp)
  fusion,    // a placed assembly handed on for fusion with the visual structure (§7.2)
  error,     // no rule explains the change; the hand states are unchanged (p. 47)
};
std::string_view to_string(ActionKind kind);  // "new", "pick", "put", …, "error"
std::optional<ActionKind> action_kind_from_string(std::string_view word);

// One inferred action with its reason and the hand states after it.
struct ActionEvent {
  double t = 0;
  ActionKind kind = ActionKind::error;
  std::optional<Hand> hand;  // the hand that acts / ends up holding the result
  std::string id;            // scene id of the subject ("p3", "a1")
  std::string subject;       // X: part token or assembly notation
  std::string object;        // Y of Put/Screw: what the other hand gave; of Unscrew: what
                             // came off into the other hand
  std::string result;        // the assembly that Put/Screw/Connect made, the visual
                             // structure for fusion
  std::string reason;        // why it was inferred, in words ("Put inferred: both hands …")
  HandStates hands;          // the two-hand model after this event
};

// One JSON object without a newline: {"t":…,"event":"pick","hand":"left",…}. Fields that
// are empty are left out; `hands` is always there.
std::string to_json_line(const ActionEvent& event);
// Reads what to_json_line wrote (unknown fields are ignored).
Result<ActionEvent> parse_action_event(std::string_view line);
// "Pick(red-round-bolt#3) by left: <reason>" — the text form `werkbank replay` prints.
std::string describe(const ActionEvent& event);
// "left: red-round-bolt#3 | right: empty"
std::string describe(const HandStates& hands);

}  // namespace werkbank::reasoning
