#pragma once
// SceneState: what the symbolic layer believes about the workbench at one moment — the
// stable table contents (part memory, p. 42), what each hand holds (two-hand model, p. 42)
// and the actions inferred so far. The dialog resolves references against it ("the red
// bolt", "what is in my left hand?") and the perception's integrated recogniser reads it
// as symbolic context (Ch. 6). It is a plain value: copy it, compare it, print it.
//
//   const SceneState& s = detector.scene();
//   for (const auto& item : s.table) std::cout << item.id << " " << item.notation << "\n";
//   if (s.hand(Hand::left).kind == HandKind::part) …
//
// JSON form (to_json), the scene file `werkbank dialog --scene` reads, plus the history:
//   {"t":20.0,
//    "table":[{"id":"p1","part":"red-round-bolt","x":120,"y":300},
//             {"id":"a1","assembly":"(red-round-bolt#1 wood-bar3#2
//             yellow-cube#3)","x":400,"y":200}],
//    "hands":{"left":{"id":"p4","part":"blue-hexagon-bolt"},"right":null},
//    "history":[{…one ActionEvent JSON object per inferred action…}]}
// A hand holding an assembly has "assembly":NOTATION instead of "part" (and "kind":
// "partial"/"complete"); an unknown content is {"id":…,"unknown":true}.

#include <string>
#include <vector>

#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning {

// One object lying on the table.
struct TableItem {
  std::string id;        // scene id: "p<n>" for a part, "a<n>" for an assembly
  std::string notation;  // part token without identity ("red-round-bolt") or assembly notation
  bool is_assembly = false;
  TablePosition position;  // table coordinates (x right, y away from the person)
  double since = 0;        // time the part memory reported it stable

  bool operator==(const TableItem&) const = default;
};

struct SceneState {
  double t = 0;                      // time of the last observation taken into account
  std::vector<TableItem> table;      // ordered by id number, parts before assemblies
  HandStates hands;                  // indexed by static_cast<int>(Hand)
  std::vector<ActionEvent> history;  // every action event (errors included), in order

  const HandContent& hand(Hand h) const { return hands[static_cast<int>(h)]; }
  // The table item with this id, or nullptr.
  const TableItem* find(const std::string& id) const;
};

// The scene as one JSON object (format above), without a trailing newline.
std::string to_json(const SceneState& scene);
// Human-readable: the table items one per line, then both hands.
std::string describe(const SceneState& scene);

}  // namespace werkbank::reasoning
