#pragma once
// What the dialog's files share (private to dialog/): the things of the scene, the open
// question, the guide, one turn, and the wording helpers (wording.cpp).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/dialog/dialog.hpp"

namespace werkbank::dialog {

using assembly::Assembly;
using reasoning::ActionKind;

// One thing the person can refer to: a table item or a hand content.
struct Dialog::Thing {
  std::string id, notation;
  std::optional<Hand> hand;  // empty: on the table
  double x = 0, y = 0;
  std::optional<Assembly> structure;
  bool is_assembly() const { return structure && !structure->is_part(); }
  const assembly::Part* part() const {
    return structure && structure->is_part() ? &structure->part() : nullptr;
  }
};

struct Dialog::Pending {
  Utterance utterance;
  bool object_slot = true;  // which slot the question is about
  std::optional<std::string> bound_object;
  std::vector<std::string> candidates;
  NounPhrase np;
  std::string question;
};

struct Dialog::Guide {
  std::string name;
  assembly::Plan plan;
  std::size_t step = 0;
  std::map<std::string, std::string> placed;  // name given by a place step -> scene id
  std::string mistake;                        // the kind of the last feedback's mistake, or ""
};

struct Dialog::Resolution {
  std::vector<Thing> matches;
  std::string problem;  // a reply when resolution failed for another reason than no match
};

// One utterance being answered: its parse, the slots a clarification bound already, the
// things of the scene and the reply so far (input filled in).
struct Dialog::Turn {
  const Utterance& u;
  const std::optional<std::string>& bound_object;
  const std::optional<std::string>& bound_target;
  const std::vector<Thing>& all;
  const Reply& reply;

  // The thing with this scene id, or nullptr.
  const Thing* find(const std::string& id) const {
    for (const auto& t : all)
      if (t.id == id) return &t;
    return nullptr;
  }
};

// An action event as guidance compares it with a plan step.
struct Dialog::Observed {
  ActionKind kind = ActionKind::pick;
  std::string id;        // the item picked, placed, made or added
  std::string notation;  // its notation
};

// The canonical key of an assembly's liaison graph: equal for every description of one
// structure (Fig. 2.5).
std::string structure_key(const Assembly& a);
// Names compare as the database compares them (db::fold_name).
bool folded_equal(const std::string& a, const std::string& b);

// Wording (wording.cpp): how the dialog says things.
namespace wording {
// "three-hole bar" for bar3, "round bolt" for round-bolt.
std::string type_words(const std::string& type);
// "red round bolt", "three-hole bar" (a colour that every part of the type has is left out).
std::string part_words(const std::string& colour, const std::string& type);
// "a red cube", "an orange rhomb nut".
std::string with_article(const std::string& words);
// "a, b and c" (last = "and") or "a, b or c".
std::string join(const std::vector<std::string>& items, const std::string& last);
// "no", "one" … "ten", then digits.
std::string number_word(std::size_t n);
std::string plural_of(const std::string& noun);
std::string capitalise(std::string s);
// "your left hand"
std::string hand_text(Hand h);
// "(120, 300)"
std::string coordinates(double x, double y);
// The description of a noun phrase for "There is no …": the typed words without article,
// from the system's side (from_system_side).
std::string np_words(const NounPhrase& np);
// The person's words as werkbank says them back: my -> your, I / me -> you, am -> are,
// mine -> yours, word by word ("your" stays: people say "your left hand" for their own).
std::string from_system_side(const std::string& text);
// "just now", "12 seconds ago", "3 minutes ago", "2 hours ago", "5 days ago".
std::string ago(double seconds);
}  // namespace wording

}  // namespace werkbank::dialog
