#pragma once
// Integrated action recognition with object context (thesis Ch. 6.4-6.5): the Condensation
// engine of condensation.hpp with the symbolic context of an ActionDomain (action_model.hpp).
// One HandActionRecogniser per hand (p. 108) reads that hand's velocity (vx, vy), its
// position, the other hand's position and the objects of the scene Θ_t (Eq. 6.13); the
// ActionRecogniser of both hands keeps the global hand contents (GHC, Eq. 6.17), resolves the
// unknown GHCs after a Connect by the next Pick or Place (p. 111), merges ConnectLR and
// ConnectRL recognised at about the same time into one Connect, classifies it as Put or Screw
// (p. 106-107) and says which object each Pick took (Eq. 6.9).
//
//   auto recogniser = ActionRecogniser::create(actions, trained_trajectories);
//   for (each frame)
//     for (const auto& e : recogniser->step(left, right, objects, t))
//       std::cout << to_json_line(e) << "\n";
//   // {"t":3.12,"event":"pick","hand":"left","object":"o3","type":"round-bolt","p":0.83,…}

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/activities/condensation.hpp"
#include "werkbank/perception/activities/put_screw.hpp"
#include "werkbank/reasoning/action_detector.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::perception {

using reasoning::Hand;
using reasoning::SceneObject;

// HC / GHC: ∅, X (with the object's id and type) or unknown (p. 109-111).
struct HandContents {
  HoldingState state = HoldingState::empty;
  std::string object;  // the id held ("o3"; "o1+o2" for an assembly of connected parts)
  std::string type;    // its type ("round-bolt"; "assembly")
};

// An object and its probability of Eq. 6.9, by the scene's id.
struct ObjectEvidence {
  std::string object;
  std::string type;
  double probability = 0.0;  // P_O(O_j, µ)
};

// One hand's recogniser: a CondensationRecogniser whose SymbolicContext is this object.
class HandActionRecogniser final : public SymbolicContext {
 public:
  // `models` is hand_model_set(domain, trajectories, "L" or "R"): child i is domain child i.
  HandActionRecogniser(const ActionDomain& domain, GestureModelSet models, Hand hand);
  HandActionRecogniser(const HandActionRecogniser&) = delete;
  HandActionRecogniser& operator=(const HandActionRecogniser&) = delete;

  void reset();
  // One frame: this hand's and the other hand's image positions and the scene.
  std::vector<Recognition> step(std::array<double, 2> hand, std::array<double, 2> other,
                                std::span<const SceneObject> objects, double t);

  // Eq. 6.9 over the current samples of `child`, most probable first (the other hand, when a
  // context expects it, is listed as "L"/"R").
  std::vector<ObjectEvidence> object_evidence(int child) const;

  Hand hand() const { return hand_; }
  const HandContents& contents() const { return contents_; }  // this hand's GHC
  void set_contents(HandContents contents);
  const CondensationRecogniser& filter() const { return filter_; }
  const ActionDomain& domain() const { return domain_; }
  // The direction of motion (degrees) the relative context areas used at the last step.
  double direction() const { return direction_; }
  // Whether the relative context areas hold objects at the last step: the hand moved, or the
  // domain keeps the last direction at rest (ActionDomain::relative_areas_at_rest).
  bool relative_areas_open() const { return moving_ || domain_.relative_areas_at_rest; }
  // The hand's position at the last step ({0, 0} before the first).
  std::array<double, 2> position() const { return last_.value_or(std::array<double, 2>{0, 0}); }
  // The context segment of `s`'s model step (an index into its child's context; 0 when the
  // child has none).
  int context_segment(const Sample& s) const;

  // SymbolicContext
  bool may_start(int child) const override;
  void initialise(Sample& s) const override;
  bool transition(Sample& s, int finished) const override;
  double factor(Sample& s) override;

 private:
  int intern(const std::string& id, const std::string& type);
  void prepare_context(std::array<double, 2> hand, std::array<double, 2> other,
                       std::span<const SceneObject> objects);

  ActionDomain domain_;
  CondensationRecogniser filter_;
  Hand hand_;
  HandContents contents_;
  int held_id_ = 0;
  std::mt19937_64 rng_;
  std::optional<std::array<double, 2>> last_;
  std::vector<std::array<double, 2>> recent_;  // the last positions, for the direction
  double direction_ = 90.0;                    // towards the table until the hand moves
  bool moving_ = false;                        // the hand moved over the last frames
  // Interned ids: 0 none, 1 the other hand; names and types by id.
  std::unordered_map<std::string, int> ids_;
  std::vector<std::string> names_, types_;
  // Per child: the context segment of each model step, and Θ_t,contextarea per segment.
  std::vector<std::vector<int>> segment_of_step_;
  std::vector<std::vector<std::vector<int>>> in_area_;
};

// A recognised action (the event lines of `werkbank actions recognize`).
struct RecognisedAction {
  double t = 0;
  std::string action;  // pick, place, connect, touch
  std::string name;    // the parent model ("take cup"); JSON "action" when it differs
  std::optional<Hand> hand;
  std::string object;  // the id manipulated (pick: Eq. 6.9's best; place: what the hand held)
  std::string type;
  double p = 0;         // pick: P_O(object) / Σ_j P_O(O_j) (Eq. 6.9); place: 1 when known
  double p_end = 0;     // the parent's end probability (Eq. 5.10)
  std::string connect;  // Put, Screw L, … for a connect ("" without trained references)
  std::vector<ObjectEvidence> evidence;  // a pick's candidates, probability = share of Σ_j P_O
  std::string reason;  // why: "GHC unknown after the connect; the pick resolves it" …
};

// {"t":…,"event":"pick","hand":"left","object":"o3","type":"round-bolt","p":0.83,"p_end":…}
std::string to_json_line(const RecognisedAction& action);

// The symbolic layer's form of a recognised action (reasoning::ActionDetector::
// take_recognised): a pick's label is the colour and type of its object as last seen in
// `seen` (the objects seen so far: at its recognition the hand hides the part; the type alone
// when no colour is known; an assembly's notation for an assembly), a connect is a Put or a Screw
// by its post-processed type; nullopt for a connect without one.
std::optional<reasoning::RecognisedHandAction> to_hand_action(const RecognisedAction& action,
                                                              std::span<const SceneObject> objects);

class ActionRecogniser {
 public:
  // `trajectories` must be trained and hold "TRAJECTORY L" and "TRAJECTORY R" for every
  // child model of the domain; its Put/Screw references classify Connects, and its context
  // section (the areas and F factors learned with it, apply_context_section) takes the place
  // of the domain's.
  static Result<ActionRecogniser> create(const ActionDomain& domain,
                                         const GestureModelSet& trajectories);
  void reset();
  std::vector<RecognisedAction> step(std::array<double, 2> left, std::array<double, 2> right,
                                     std::span<const SceneObject> objects, double t);
  // Whether the domain has a recogniser for `h` (the office domain: the right hand only).
  bool has_hand(Hand h) const { return hands_[static_cast<size_t>(h)] != nullptr; }
  // The recogniser of `h`; has_hand(h) must hold.
  const HandActionRecogniser& hand(Hand h) const { return *hands_[static_cast<size_t>(h)]; }
  // The GHC of `h` (empty for a hand the domain has no recogniser for).
  const HandContents& contents(Hand h) const;
  // Child recognitions of the last step, per hand (for evaluations and reports).
  const std::vector<Recognition>& last_recognitions(Hand h) const {
    return last_[static_cast<size_t>(h)];
  }

 private:
  ActionRecogniser() = default;
  void on_child(Hand h, const Recognition& r, double t);
  void restore(const std::array<HandContents, 2>& contents);
  void on_parent(Hand h, const Recognition& r, double t, std::vector<RecognisedAction>& out);

  std::array<std::unique_ptr<HandActionRecogniser>, 2> hands_;
  ConnectClassifierModel connect_model_;
  double frame_rate_ = 25.0;
  double connect_window_ = 1.0;
  std::array<std::vector<Recognition>, 2> last_;
  std::array<HandContents, 2> placing_;  // what the hand held when its place child ended
  std::array<std::string, 2> resolved_;  // the reason recorded when an unknown GHC resolved
  // Per hand: the child whose effect was applied last, the state before it (both hands, the
  // connected parts), so a parent that disagrees with its child can undo it, and the
  // evidence of Eq. 6.9 at that child's recognition.
  struct Applied {
    int child = -1;
    double t = 0;  // when it was recognised
    std::array<HandContents, 2> contents;
    HandContents assembly;
    std::vector<ObjectEvidence> evidence;
  };
  std::array<Applied, 2> applied_;
  std::array<std::vector<ObjectEvidence>, 2> touched_;  // Eq. 6.9 at a no-effect context child
  std::array<std::optional<double>, 2> connect_time_;   // a ConnectXX waiting for the other
  std::array<double, 2> connect_p_{0, 0};
  HandContents assembly_;  // the connected parts, while both GHCs are unknown
  int approach_frame_ = -1;
  std::optional<std::array<double, 2>> last_left_, last_right_;
  ConnectRecording recording_;  // vertical velocities since the pending Approach
  int frame_ = 0;
};

}  // namespace werkbank::perception
