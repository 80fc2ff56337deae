#pragma once
// TwoHandModel: the contents of the two hands (thesis p. 42) and the connections the rules
// of Fig. 2.12 make between them, using assembly/'s put and screw.
//
// Each hand holds nothing, a part, a partial assembly [BOLT MISC+], a complete assembly
// (BOLT MISC* NUT), or something unknown (a label the catalogue does not know, or — for the
// integrated recogniser — a content it could not name). Hand 1 is `left`, hand 2 `right`.
//
// Deterministic hand assignment (used when the observations do not say which hand):
//   - Pick: the empty hand; when both are empty, the hand nearer the part if hand positions
//     are known, otherwise the left hand (hand 1) — as in Fig. 2.13, where the first part
//     goes to hand 1;
//   - Put / Screw: the result stays in the hand that held the BOLT-PART, the other hand
//     becomes empty (Fig. 2.12: "hand 1: (X,Y), hand 2: Empty");
//   - Place: the hand that held the placed assembly.
//
//   TwoHandModel hands;
//   hands.take(Hand::left, Held::part(*parse_part("red-round-bolt#1"), "p1"));
//   hands.take(Hand::right, Held::part(*parse_part("wood-bar3#2"), "p2"));
//   auto c = hands.connect(ConnectMode::put_or_screw);   // Put, bolt in the left hand
//   hands.apply(*c, "a1");                                 // left: [red-round-bolt#1 wood-bar3#2]

#include <optional>
#include <string>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/reasoning/events.hpp"

namespace werkbank::reasoning {

// What one hand holds when it is not empty.
struct Held {
  std::optional<assembly::Assembly> structure;  // empty when the content is unknown
  std::string label;                            // notation, or the unknown label
  std::string id;                               // scene id ("p3", "a1")

  static Held of(assembly::Assembly structure, std::string id);
  static Held unknown(std::string label, std::string id);
  HandKind kind() const;
};

enum class ConnectMode {
  put_or_screw,  // a part disappeared while both hands were full (p. 44): Put preferred
  screw_only,    // a complete assembly is needed (an assembly appeared, p. 44 / p. 138)
  put_only,      // a plan's `put` step
};

// A possible Put or Screw between the two hands.
struct Connection {
  ActionKind kind = ActionKind::put;  // put or screw
  Hand bolt_hand = Hand::left;        // keeps the result
  assembly::Assembly result;
  std::string bolt_label, other_label;
};

class TwoHandModel {
 public:
  const std::optional<Held>& hand(Hand h) const { return hands_[static_cast<int>(h)]; }
  bool is_empty(Hand h) const { return !hand(h).has_value(); }
  bool both_full() const { return hands_[0] && hands_[1]; }
  bool both_empty() const { return !hands_[0] && !hands_[1]; }
  // The empty hand, left first; nullopt when both are full.
  std::optional<Hand> first_empty() const;

  // Precondition: the hand is empty.
  void take(Hand h, Held held);
  // Precondition: the hand is full. Returns what it held.
  Held release(Hand h);

  // Whether the two contents can be connected (Fig. 2.12 Put/Screw preconditions). The
  // error explains why not, e.g. "the hands hold red-round-bolt#1 and blue-round-bolt#2:
  // put: … ; screw: …".
  Result<Connection> connect(ConnectMode mode) const;
  // Applies a connection: the result (scene id `id`) in the bolt hand, the other hand empty.
  void apply(const Connection& connection, std::string id);

  // The hand states as the scene state shows them.
  HandStates states() const;

 private:
  std::optional<Held> hands_[2];
};

}  // namespace werkbank::reasoning
