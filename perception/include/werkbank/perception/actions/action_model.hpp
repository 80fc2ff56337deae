#pragma once
// Action models with symbolic context (thesis Ch. 6.2-6.5) as data: M = (Precondition, X_T,
// C_T, Effect) (Eq. 6.2), the symbolic model context c_t = (c_imp, c_orient, c_α, c_β, c_r,
// c_type) per time step (Eq. 6.6, Table 6.1), context areas (Fig. 6.2), the context factor of
// Algorithm 1 and the object probabilities of Eq. 6.9. The recogniser that runs them is
// action_recogniser.hpp; the construction domain of p. 124 is
// data/domains/construction/actions.json.
//
//   auto actions = ActionDomain::load(data_file("domains/construction/actions.json"));
//   const ContextStep& c = actions->children[0].context_at(5, 20);  // c_t of step 5 of 20
//   double p = context_factor(c.importance, in_area, psi_id, actions->factors, rng);
//
// The file:
//   {"name":"construction","trajectories":"../../gestures/construction_hands.json",
//    "samples":3000,
//    "factors":{"necessary":1.05,"optional":1.00,"missing":0.95,"nocontext":1.00},
//    "hands":["left","right"],
//    "children":[{"name":"Pick down","trajectory":"Hand down","precondition":"empty",
//                 "effect":"holding",
//                 "context":[{"until":0.3,"importance":"irrelevant"},
//                            {"until":1.0,"importance":"necessary","orientation":"absolute",
//                             "alpha":-180,"beta":180,"radius":14,"type":"X"}]}, …],
//    "parents":[{"name":"Pick","children":["Pick down","Pick up"],"action":"pick"}, …]}
// A child's trajectory names a trajectory model; the recogniser of hand L uses the model
// "TRAJECTORY L" (and R). `type` is an object type, "X" (any object: the thesis's variable
// of Pick(X)) or "other-hand" (the other hand, L or R, Eq. 6.13). Instead of "until" segments
// a context may list one entry per model time step ("steps":[…], Table 6.1).
//
// A minimal file (issue 27: a new domain taught from recordings) names only the actions, the
// hands and the object types; everything else is learned from labelled recordings:
//   {"name":"kitchen","hands":["right"],"objects":["pot","shaker","board"],
//    "actions":[{"name":"stir"},{"name":"salt","children":["reach","shake","back"]}]}
// Each action is a parent of action "touch" (its object is reported, the hand contents stay)
// whose children (default approach, act, leave) are child models "ACTION CHILD" of precondition
// empty, no effect and a context learned from the recordings (learn_context_steps); object
// types are free strings (the one area classifier "all" knows them); F factors are the thesis's
// until `actions train` chooses them by cross-validation; `trajectory_spec` makes the models.

#include <array>
#include <cstdint>
#include <filesystem>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/activities/condensation.hpp"

namespace werkbank::perception {

// c_imp (p. 104).
enum class ContextImportance { irrelevant, necessary, optional };
// c_orient (Fig. 6.2): relative to the hand's direction of motion, or absolute.
enum class ContextOrientation { relative, absolute };

// A context area (p. 103, Fig. 6.2): the segment of a circle of radius c_r around the hand
// between the angles c_α and c_β (degrees). Angles are image angles: 0° along +x, 90° along
// +y (towards the table, the image's y grows downwards); for a relative area 0° is the hand's
// direction of motion. α = -180, β = 180 is the whole circle.
struct ContextArea {
  ContextOrientation orientation = ContextOrientation::absolute;
  double alpha = -180.0;
  double beta = 180.0;
  double radius = 0.0;
  // Whether `object` lies in the area of a hand at `hand` moving in `direction_degrees`
  // (ignored for an absolute area).
  bool contains(std::array<double, 2> hand, double direction_degrees,
                std::array<double, 2> object) const;
};

// What a context expects (c_type).
enum class ContextTypeKind { object_type, any_object, other_hand };
struct ContextType {
  ContextTypeKind kind = ContextTypeKind::any_object;
  std::string type;  // for object_type
  bool matches_object(const std::string& object_type) const {
    return kind == ContextTypeKind::any_object ||
           (kind == ContextTypeKind::object_type && object_type == type);
  }
};

// c_t of Eq. 6.6 over a stretch of the model: the steps up to fraction `until` of its length.
struct ContextStep {
  double until = 1.0;
  ContextImportance importance = ContextImportance::irrelevant;
  ContextArea area;
  ContextType type;
};

// Hand contents (HC, GHC): like a state of the two-hand model (p. 109), ∅ / X / unknown.
enum class HoldingState { empty = 0, holding = 1, unknown = 2 };
// The precondition P on the hand contents and the effect E (Eq. 6.2, p. 110).
enum class ActionEffect { none, holding, empty, unknown };
// p. 111: after a ConnectXX the contents are unknown and allow both Pick and Place, so an
// unknown HC satisfies every precondition.
inline bool precondition_holds(HoldingState precondition, HoldingState contents) {
  return contents == HoldingState::unknown || precondition == contents;
}
// The office domain's hand state (Eq. 6.21, p. 113): the precondition may name the type the
// hand must hold (M(2) = (P: GHS = phone, lift left)); `held_type` "" (a held object of no
// known type) satisfies any.
inline bool precondition_holds(HoldingState precondition, const std::string& holds,
                               HoldingState contents, const std::string& held_type) {
  if (!precondition_holds(precondition, contents)) return false;
  return contents != HoldingState::holding || holds.empty() || held_type.empty() ||
         holds == held_type;
}

// M^(µ) = (Precondition, X_T, C_T, Effect) (Eq. 6.2).
struct ActionChildModel {
  std::string name;
  std::string trajectory;  // X_T: the trajectory model (without the hand suffix)
  HoldingState precondition = HoldingState::empty;
  std::string holds;  // with precondition holding: the type held ("" any; "holds" in the file)
  ActionEffect effect = ActionEffect::none;
  std::vector<ContextStep> context;  // C_T as segments in order; empty: all irrelevant

  // c_t for model step `step` (0-based) of a model of `length` steps: the first segment
  // whose `until` is at least (step + 0.5) / length.
  const ContextStep& context_at(int step, int length) const;
  bool has_context() const;
  // The first object type its context expects ("" when none names one): the type of the
  // object an effect "holding" takes when no sample was bound to one.
  std::string context_object_type() const;
};

// R^(ν) (Eq. 5.3) and the symbolic action it means: pick, place, connect, or touch (an action
// on an object the hand does not take, e.g. type on keyboard: the object of Eq. 6.9 is
// reported, the hand contents stay).
struct ActionParentModel {
  std::string name;
  std::vector<std::string> children;
  std::string action;
  // a_ij (Eq. 5.4) between the positions of `children`; empty: Eq. 5.5 (a_i,i+1 = 1). In the
  // file: "transitions":[{"from":"reach left","to":"lift left","p":0.5}, …]. A child with no
  // transition out ends the parent (the office parents branch into two ends, p. 114).
  std::vector<std::vector<double>> transitions;
};

// The context factors of Algorithm 1; the thesis's values (p. 111) are the defaults.
struct ContextFactors {
  double necessary = 1.05;
  double optional = 1.00;
  double missing = 0.95;
  double nocontext = 1.00;
  Status validate() const;  // every factor > 0
};

// An object classifier of task-based object recognition (p. 117) and the types it knows
// (unified_areas.hpp).
struct AreaClassifier {
  std::string name;
  std::vector<std::string> types;
};

struct ActionDomain {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path trajectories_file;  // the trajectory models (spec or trained)
  int samples = 3000;                       // N (p. 111)
  double connect_window = 1.0;              // s: ConnectLR and ConnectRL this close are one Connect
  ContextFactors factors;
  std::vector<ActionChildModel> children;
  std::vector<ActionParentModel> parents;
  // Which hands have a recogniser ("hands":["right"]: the office domain, p. 113); index 0 left.
  std::array<bool, 2> hands{true, true};
  // The object classifiers for the unified context areas ("classifiers":[{"name":"desk",
  // "types":["cup","book"]}, …]); none listed: one classifier "all" that knows every type.
  std::vector<AreaClassifier> classifiers;
  // Pieces of the unified context areas whose summed sample weight is below this are left out
  // ("area_min_weight"; a share of the weights, in [0, 1]; default 0.01, its choice:
  // docs/results.md, "Office actions and unified context areas").
  double area_min_weight = 0.01;
  // false ("relative_areas_at_rest": false): while the hand rests (moved less than 1.5 px over
  // the last 3 frames) a relative context area, which points along the direction of motion
  // (Fig. 6.2a), has no direction and holds no object; true (the default): it keeps the last
  // direction.
  bool relative_areas_at_rest = true;
  // Which generated world `werkbank eval actions` tests it on: "construction" or "office" ("":
  // none, a minimal domain).
  std::string generator = "construction";
  // A minimal domain (below): the context steps themselves are learned (learned_context.hpp).
  bool learn_context_steps = false;

  int child_index(const std::string& name) const;
  static Result<ActionDomain> load(const std::filesystem::path& file);
  static Result<ActionDomain> parse(const std::string& json_text, const std::string& where,
                                    const std::filesystem::path& folder);
};

// The action domain by name (data/domains/NAME/actions.json; a name is a word without '/' that
// does not end in ".json") or by path (a file or its folder), as every `--domain` takes it.
Result<ActionDomain> load_action_domain(const std::string& name_or_path);

// The context learned with the models (CONVENTIONS.md 17: learned values are saved with the
// model): the "context" section of a trained model file (GestureModelSet::context) holds the F
// factors and every child's context steps in the domain file's form, a child with "context":[]
// needing none:
//   "context":{"domain":"construction","learned_from":"2 labelled streams",
//              "factors":{"necessary":2.0,"optional":1.0,"missing":0.5,"nocontext":1.0},
//              "children":[{"name":"Pick down","context":[{"until":0.3,"importance":
//                           "irrelevant"},…]},{"name":"Pick up","context":[]},…]}
// context_section writes `domain`'s; apply_context_section puts a section's factors and contexts
// in place of `domain`'s ("" leaves it as it is: a model file without the section runs the
// domain file's hand-set areas). An error names `where` and the field, or a child the domain
// does not have.
std::string context_section(const ActionDomain& domain, const std::string& learned_from = "");
Status apply_context_section(ActionDomain& domain, const std::string& section,
                             const std::string& where);

// The trajectory models' spec of `domain`: its "trajectories" file, or for a minimal domain one
// untrained one-hand model per child and hand ("stir act R": features vx, vy at 25 Hz, the
// recogniser's default parameters with the domain's N).
Result<GestureModelSet> trajectory_spec(const ActionDomain& domain);

// Builds one hand's model set for the Condensation engine: child µ of the domain gets the
// trajectory model "TRAJECTORY SUFFIX" of `trajectories` (suffix "L" or "R"), parents chain
// them by Eq. 5.5. The error names the missing trajectory model.
Result<GestureModelSet> hand_model_set(const ActionDomain& domain,
                                       const GestureModelSet& trajectories,
                                       const std::string& suffix);

// Algorithm 1 (p. 108): the context factor p_symb of one sample at one step, and the update
// of its object binding Ψ_ID (0 = unbound). `in_area` is Θ_t,contextarea: the ids of the
// objects of the right type in the context area (never 0). An unbound sample at a context step
// is bound to a random one of them (lines 6-10).
double context_factor(ContextImportance importance, std::span<const int> in_area, int& object_id,
                      const ContextFactors& factors, std::mt19937_64& rng);

// Eq. 6.9: P_O(O_j, µ) = Σ π_i over the samples of child µ with φ > end_fraction · φ_max bound
// to O_j; one entry per bound object, most probable first.
struct ObjectProbability {
  int object = 0;
  double probability = 0.0;
};
std::vector<ObjectProbability> object_probabilities(std::span<const Sample> samples,
                                                    std::span<const double> weights, int child,
                                                    double phi_max, double end_fraction = 0.9);

}  // namespace werkbank::perception
