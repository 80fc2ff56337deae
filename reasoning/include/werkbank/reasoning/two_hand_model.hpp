#pragma once
// TwoHandModel: the contents of the two hands (thesis p. 42) and the one interpreter of the
// hand actions Pick, Put, Screw and Place (Fig. 2.12). Every path that changes hands goes
// through it: the action detector's rules, the observed explicit actions of the dialog and
// the pipeline (ActionDetector::apply_observed), construction plans (run_plan: `werkbank db
// add --plan`, `werkbank plan verify`, the session generator) and so the dialog's guide.
//
// Each hand holds nothing, a part, a partial assembly [BOLT MISC+], a complete assembly
// (BOLT MISC* NUT), or something unknown (a label the catalogue does not know, or — for the
// integrated recogniser — a content it could not name). Hand 1 is `left`, hand 2 `right`.
//
// The semantics (one for every caller; where the thesis speaks, as it says):
//   - Pick (picking_hand): into the hand that is named, which must be empty; when none is
//     named, the empty hand, left first — as in Fig. 2.13, where the first part goes to
//     hand 1 (the action detector alone may choose the nearer hand when both are empty and
//     hand positions are known). Fig. 2.12's precondition "X on table": a thing is picked
//     from the table, so it is no longer there — a plan's `pick NAME` of an assembly it
//     placed earlier takes that assembly off the table, and a second `pick NAME` finds
//     nothing (run_plan).
//   - Put / Screw (connect): Put needs a BOLT-PART and a MISC-PART, Screw a BOLT-PART and a
//     NUT-PART (Fig. 2.12); either hand may hold the bolt part unless one is named; the
//     result stays in the hand that held the BOLT-PART, the other hand becomes empty
//     (Fig. 2.12: "hand 1: (X,Y), hand 2: Empty"). An assembly keeps its scene id while parts
//     are added to it (Fig. 2.13: the partial assembly of row 3 is placed as "assembly2").
//   - Place (placing_hand): the hand that is named; when none is named, the only full hand,
//     or of two full hands the one holding a complete assembly. What may be placed is a part
//     (Fig. 2.12 Place(X); p. 47 footnote 4) or a complete assembly (p. 44 footnote 3: "a
//     complete assembly that can be placed on the table"; Fig. 7.6 places each subassembly
//     complete). A partial assembly [BOLT MISC+] is not tightened and is not placed: an
//     explicit Place of it is refused; the action detector, which only sees parts appear,
//     infers a Connect first (p. 138) instead.
//   - Unscrew (disconnect), the undo of Put / Screw: the assembly in one hand gives its
//     outermost part — the nut part of a complete assembly (BOLT MISC* NUT), else the last
//     misc part of a partial one [BOLT MISC+] — into the other hand, which must be empty;
//     what is left stays in the first hand (a partial assembly, or the bolt part alone).
//     Not in the thesis (Fig. 2.12 has no undo); a guided session needs it to recover from
//     a wrong Put or Screw ("Unscrew the nut part, put a ring on the bolt, …").
//   - An action that cannot be done changes nothing and says why (p. 47: "the hand states
//     are not changed and the system generates an error message").
//
//   TwoHandModel hands;
//   hands.take(*hands.picking_hand(), Held::of(*parse_assembly("red-round-bolt#1"), "p1"));
//   hands.take(*hands.picking_hand(), Held::of(*parse_assembly("wood-bar3#2"), "p2"));
//   auto c = hands.connect(ConnectMode::put_only);   // Put, bolt in the left hand
//   hands.apply(*c, hands.result_id(*c, "a1"));      // left: [red-round-bolt#1 wood-bar3#2]
//   hands.placing_hand();   // error: a partial assembly is not placed (p. 44, footnote 3)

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
  put_only,      // a plan's `put` step, an observed Put
};

// A possible Unscrew: the assembly in `assembly_hand` split into what stays (`rest`) and
// the outermost part that goes into the other hand (`removed`).
struct Disconnection {
  Hand assembly_hand = Hand::left;
  assembly::Assembly rest, removed;
  std::string assembly_label;  // the notation before
  bool was_complete = false;   // the nut part came off (an unscrew) rather than a misc part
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

  // The hand a Pick goes into: `named` (it must be empty), or the first empty hand, left
  // first. Errors: "the left hand already holds red-round-bolt", "both hands are full
  // (left: … | right: …)".
  Result<Hand> picking_hand(std::optional<Hand> named = std::nullopt) const;
  // Whether the two contents can be connected (Fig. 2.12 Put/Screw preconditions), with the
  // bolt part in `bolt_hand` when one is named. The error explains why not, e.g. "the hands
  // hold red-round-bolt#1 and blue-round-bolt#2, which cannot be connected (put …; …)".
  Result<Connection> connect(ConnectMode mode, std::optional<Hand> bolt_hand = std::nullopt) const;
  // The scene id a connection's result gets: the bolt hand's id when it already holds an
  // assembly ("a…", Fig. 2.13), else `fresh`.
  std::string result_id(const Connection& connection, std::string fresh) const;
  // Applies a connection: the result (scene id `id`) in the bolt hand, the other hand empty.
  void apply(const Connection& connection, std::string id);
  // Whether the assembly in `named` (else in the one hand holding an assembly while the
  // other is empty) can give its outermost part to the other hand. Errors: "both hands are
  // empty", "the left hand holds the red round bolt, a single part: there is nothing to
  // unscrew", "both hands are full (…): put one thing down first".
  Result<Disconnection> disconnect(std::optional<Hand> named = std::nullopt) const;
  // Applies it: `rest_id` for what stays, `removed_id` for the part in the other hand.
  void apply(const Disconnection& disconnection, std::string rest_id, std::string removed_id);
  // The hand a Place empties (rules above). Errors: "both hands are empty", "the right hand
  // is empty", "both hands are full (…): say which hand places", "the left hand holds the
  // partial assembly [red-round-bolt wood-bar3], which is not tightened with a nut part:
  // only a part or a complete assembly is placed (p. 44, footnote 3)".
  Result<Hand> placing_hand(std::optional<Hand> named = std::nullopt) const;

  // The hand states as the scene state shows them.
  HandStates states() const;

 private:
  std::optional<Held> hands_[2];
};

}  // namespace werkbank::reasoning
