#pragma once
// The judgement of competing interpretations (thesis p. 38): "After evaluating the hierarchy,
// several competing interpretations of the scene are available. The selection of the best
// interpretation is performed by calculating a judgment for each interpretation … derived based
// on the segmentation and classification data … as well as on context knowledge. For example,
// context knowledge can be used if individual baufix elements are likely to be part of an
// assembly due to their proximity. In this case assemblage knowledge provides a measure how
// well a specific element would fit into an assembly made out of the surrounding elements."
//
// After voting and the geometry rules (object_rules.hpp), hypotheses close together — the same
// independent area of the segmentation hierarchy, or overlapping or touching boxes — form a
// group. An interpretation of a group gives each member one of its `candidates` best-voted
// types (its current type among them; an alternative only when the catalogue offers it in the
// member's colour). Its judgement is
//
//   J = sum over members of log(share of the member's votes for its type)
//       + weight * assemblage_fit(the members' types)
//
// and the best interpretation that keeps the geometry rules wins (the current one on a tie).
// assemblage_fit counts the members that fit an assembly made of the others, from the
// catalogue's roles and ports (assembly/catalogue.hpp), with no part names:
//   - a bolt fits when a nut part has a free thread for it (each nut part takes `threads`
//     bolts);
//   - a nut part fits when a bolt is there to be screwed into it (one bolt per nut);
//   - a misc part fits when it has a hole and a bolt is there whose thread it still fits on
//     (the bolts' thread lengths, less the thickness of the nuts that fit, summed over all
//     bolts: an estimate that does not pack parts onto single bolts).
// A group with a member whose type the catalogue does not know (LEGO bricks) is left as it is,
// and so is a single hypothesis: it has no surrounding elements.
//
//   bolt + bar + a blue part whose votes tie between bolt and cube, touching:
//     interpretation bolt: 1 of 3 fits (the bar); cube: 3 of 3 → the blue part becomes a cube.
//   the same blue part alone: unchanged (round-bolt, the tie's first evidence).

#include <string>
#include <vector>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/perception/objects/object_rules.hpp"

namespace werkbank::perception {

struct JudgementOptions {
  // The weight of the assemblage measure against the classification evidence (log vote
  // shares); >= 0, 0: the evidence and the geometry rules alone. The default is the
  // recogniser's (ObjectRecogniserOptions::judgement_weight).
  double weight = 0.5;
  // Each member's best-voted types that compete (its current type always among them).
  int candidates = 3;
  // Interpretations judged per group at most: when the members' candidates multiply to more,
  // the members whose second-best vote is smallest keep only their current type.
  int max_interpretations = 729;
  // Boxes this many pixels apart or closer count as touching.
  int touching_gap = 2;
  // assemblage_fit's hidden bolts (a bar and a cube fit: a bolt may be hidden under the bar).
  bool hidden_bolts = true;
};

// One judged group: its members (indices into the hypotheses), their types before and after,
// and the judgements of the current and the chosen interpretation.
struct JudgedGroup {
  std::vector<int> members;
  std::vector<std::string> before, after;
  int interpretations = 0;
  double current = 0, chosen = 0;
};

struct Judgement {
  std::vector<JudgedGroup> groups;  // groups of two or more with known types only
  int changed = 0;                  // hypotheses whose type changed
};

// The groups of close hypotheses (each a list of indices, singletons included), in order of
// their first member.
std::vector<std::vector<int>> close_groups(const std::vector<ObjectHypothesis>& hypotheses,
                                           int touching_gap = 2);

// How many of `types` fit an assembly made of the others (above). Null entries are not
// counted and give nothing. With `hidden_bolts`, a bolt the camera does not see may join a
// misc part and a nut part: a nut part without a visible bolt fits when a misc part is there,
// a misc part without room on a visible bolt fits when a nut part is there.
int assemblage_fit(const std::vector<const assembly::PartType*>& types, bool hidden_bolts = false);

// Judges the competing interpretations of every group and gives each hypothesis the type (and
// the confidence, its share of the votes) of the best one. Hypotheses keep their order and
// number.
Judgement judge_interpretations(std::vector<ObjectHypothesis>& hypotheses,
                                const assembly::Catalogue& catalogue,
                                const JudgementOptions& options = {});

}  // namespace werkbank::perception
