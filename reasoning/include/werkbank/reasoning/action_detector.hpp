#pragma once
// ActionDetector: the rule-based inference of thesis p. 44-45 (Fig. 2.12) and the
// placed-assembly rule of p. 137-138, on the scene changes of the part memory.
//
// Rules (preconditions on the scene change and the two-hand model, effects on both):
//   X disappeared, a hand empty       -> Pick(X) into that hand (assignment: two_hand_model.hpp)
//   X disappeared, both hands full    -> Put or Screw of the two contents (Put preferred),
//                                        then Pick(X) into the freed hand (p. 44); when the
//                                        contents cannot be connected: an error event, the
//                                        hand states stay as they are (p. 47)
//   X new, a hand holds a similar part (same type and colour) -> Place(X) from it
//                                        (footnote 4 of p. 47), else New(X)
//   several new parts at once / a new recognised assembly   -> the placed-assembly rule:
//       candidates are a complete assembly in one hand, the Screw of both hands' contents
//       (p. 44), or a partial assembly alone in one hand (a Connect is inferred, p. 138);
//       the candidate that contains the largest share of the recognised parts is taken as
//       placed when that share is >= placed_fraction (75 %, p. 138): [Screw|Connect],
//       Place, and a Fusion hand-off of the process and visual structures (§7.2).
//       Without a candidate the parts are added as New; with candidates below the share,
//       an error event says so and the parts are added as New.
// Every event carries its reason ("Put inferred: both hands full and wood-bar5 disappeared").
//
// Observed explicit actions (scene_io.hpp: a dialog's event lines, what a person reports)
// are not inferred but applied through the same two-hand model (apply_observed); a
// detector can start from a given scene (start_from) instead of an empty table.
//
//   ActionDetector detector;
//   for (const auto& change : memory.process(frame))
//     for (const auto& event : detector.apply(change)) std::cout << describe(event) << "\n";
//   detector.scene();   // table, hands, history

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/reasoning/scene_state.hpp"
#include "werkbank/reasoning/two_hand_model.hpp"

namespace werkbank::reasoning {

// One documented default per field (CONVENTIONS.md 3); `duplicates` pairs such option
// structs across modules by their shape alone.
struct ActionDetectorOptions {
  // p. 138: share of the recognised new parts that must be in the held assembly for it to
  // be taken as placed. In (0,1].
  double placed_fraction = 0.75;
  // Hand positions from a "hands" stream older than this (seconds) are not used to choose
  // the picking hand. >= 0.
  double hand_position_max_age = 1.0;
  // The hand-to-object association of a Pick while both hands are empty: the hand whose
  // position (a "hands" stream in the table's coordinates) came nearest to the part within
  // this many seconds of the moment the part was last seen; without positions in that time,
  // the latest ones (hand_position_max_age), else hand 1. >= 0.
  double hand_association_window = 0.5;
  // false: hand positions are not used at all (the two-hand model's rule and the recognised
  // activities' hands alone), the baseline of the association (`werkbank eval session
  // --no-hand-positions`).
  bool use_hand_positions = true;
  // How long hand positions are kept for that association: longer than the part memory's
  // T_skip (1.2 s) plus the window, since a disappearance is reported T_skip after it. > 0.
  double hand_history_seconds = 3.0;
  // A new part that the camera sees only after the rest of a placed assembly (it was
  // occluded when the assembly was put down) is taken as that assembly's part when it
  // appears within late_part_window seconds of the Place, within late_part_radius (table
  // units) of the assembly, and the assembly has a part of its kind not yet seen. >= 0.
  double late_part_window = 1.5;
  double late_part_radius = 150;
  // The most recent action events kept in scene().history; older ones are dropped, so a
  // workbench that runs all day holds a bounded scene (the Workbench logs every event in
  // its database session, where `werkbank dialog --session` recalls all of them). 2000
  // events are about 30 minutes of the soak's dense generated sessions and several hours
  // of the thesis's sessions (a few dozen actions each). >= 1.
  std::size_t history_limit = 2000;
  // A recognised Connect of the person camera (an activity with a Put / Screw type, or the
  // integrated recogniser's Put / Screw) connects the two hands' contents at once when both
  // hands are full and the two-hand model can make that connection (the hand states follow
  // the hands, thesis p. 134-135); the part the table camera sees disappear next is then a
  // Pick into the freed hand. false: it only chooses Put or Screw when the table camera's
  // next disappearance infers the connection (p. 44), and the hands show it from then on.
  // Default false; `werkbank eval session` turns it on (its choice: docs/results.md, "End to
  // end on two cameras").
  bool connect_at_once = false;
  Status validate() const;
};

// What the detector hands on for liaison-graph fusion when it takes an assembly as placed
// (p. 138): the process structure from the hands and what the table camera saw.
struct FusionHandOff {
  double t = 0;
  std::string id;                             // scene id of the placed assembly
  assembly::Assembly process;                 // the structure built by the hands
  std::optional<assembly::Assembly> visual;   // a recognised assembly, when the camera gave one
  std::vector<std::string> recognised_parts;  // colour-type of every recognised new part
  double matched_fraction = 0;                // share of them found in `process`
};

// An action the integrated recogniser of the person camera recognised (thesis Ch. 6,
// perception's ActionRecogniser): Pick(X) / Place(X) by one hand, or Put / Screw.
struct RecognisedHandAction {
  double t = 0;
  ActionKind kind = ActionKind::pick;  // pick, place, put or screw
  std::optional<Hand> hand;            // pick and place
  std::string object;                  // the person camera's object id ("o3"), or ""
  std::string label;                   // what it is, colour-type ("red-round-bolt"), or ""
  double p = 0;                        // a pick's share of Σ_j P_O (Eq. 6.9)
  double p_end = 0;                    // the parent's end probability (Eq. 5.10)
};

class ActionDetector {
 public:
  explicit ActionDetector(ActionDetectorOptions options = {});

  // Applies one scene change and returns the action events it caused (also appended to
  // scene().history).
  std::vector<ActionEvent> apply(const SceneChange& change);
  // The latest hand positions (a "hands" observation, table coordinates), kept for
  // hand_history_seconds to choose the picking hand (hand_association_window).
  void observe_hands(double t, const std::vector<HandObservation>& hands);
  // Advances the scene's time without a change.
  void set_time(double t) { scene_.t = t; }
  // Starts from `scene` (a scene file, scene_io.hpp): its table items and hand contents,
  // with the structures their notations give (unknown contents when they do not parse),
  // and its history. Whatever the detector held before is dropped; new ids continue after
  // the largest "p<n>" and "a<n>" in the scene.
  void start_from(const SceneState& scene);
  // Applies one observed explicit action through the two-hand model (two_hand_model.hpp):
  // Pick of a table item, Put/Screw of the hands' contents, Place onto the table, New.
  // Returns the event (hands after it; appended to the history), or an error that changes
  // nothing: "no table item has the id \"p9\"", "both hands are full (…)", "the hands hold
  // red-round-bolt and yellow-cube, which cannot be connected (…)", "the left hand holds the
  // partial assembly […], which is not tightened …", "the id \"p1\" is in use".
  Result<ActionEvent> apply_observed(const ObservedAction& action);

  const SceneState& scene() const { return scene_; }
  const TwoHandModel& hands() const { return hands_; }
  // Placed assemblies handed on for fusion and not yet taken, in order.
  const std::vector<FusionHandOff>& fusion_hand_offs() const { return fusions_; }
  // Returns those and forgets them (a long session holds none it has handed on).
  std::vector<FusionHandOff> take_fusion_hand_offs();
  // A recognised activity (perception's activities stream) taken as a hint for the next
  // action within `window` seconds: an activity naming a hand chooses the hand of the next
  // Pick or Place (when that hand can do it); one with a Connect type ("Put", "Screw L")
  // chooses Put or Screw when both hands are full and a part disappears. The event's reason
  // names the activity. Data-driven: only `hand` and `connect` are read, never model names.
  // With options.connect_at_once a Connect's connection is made here; its event comes out of
  // the next settle_recognised().
  void take_activity(double t, const ActivityObservation& activity, double window);
  // A recognised action of the integrated recogniser (thesis Ch. 6, p. 134-135), and the one
  // rule where it and this detector disagree: the table camera decides *what* happened on the
  // table (which part, whether a part disappeared or appeared), action recognition decides
  // *which hand* whenever that hand can do the action, and the two-hand model decides what a
  // hand can do. So
  //   - a table change within `window` s after it is inferred as always, with the recognised
  //     hand (as take_activity's hint; the reason says so);
  //   - a Pick the detector inferred within `window` s before it into the other hand moves to
  //     the recognised hand when that one is empty (the detector had only guessed the hand);
  //     the returned pick event says why;
  //   - one that no table change confirms within `window` s is applied on its own to the hand
  //     states (the table camera may not see the part in the hand, p. 135): Pick puts the
  //     recognised part (label, the person camera's id) into the hand, Place empties it, Put
  //     / Screw connects the two contents; what the two-hand model refuses is an error event
  //     and changes nothing. settle_recognised(t) does this for those whose window ended.
  // Returns the events it caused (also in scene().history).
  std::vector<ActionEvent> take_recognised(const RecognisedHandAction& action, double window);
  std::vector<ActionEvent> settle_recognised(double t);

 private:
  struct Item {
    TableItem item;
    std::vector<int> tracks;
    std::optional<assembly::Assembly> structure;  // parts: with their identity
    std::vector<std::string> recognised;          // placed assemblies: kinds seen so far
  };
  bool absorb_late_part(const SceneChange& change, const StableObject& object);
  struct Candidate {
    ActionKind before = ActionKind::place;  // place (nothing first), screw or connect
    Hand hand = Hand::left;
    std::optional<Connection> connection;
    assembly::Assembly structure;
    double fraction = 0;
  };

  ActionEvent& emit(std::vector<ActionEvent>& out, double t, ActionKind kind,
                    std::optional<Hand> hand, std::string id, std::string subject,
                    std::string reason);
  void on_disappeared(const SceneChange& change, std::vector<ActionEvent>& out);
  void on_new_part(const SceneChange& change, const StableObject& object,
                   std::vector<ActionEvent>& out);
  void on_new_group(const SceneChange& change, std::vector<ActionEvent>& out);
  void add_part(double t, const StableObject& object, std::vector<ActionEvent>& out,
                const std::string& reason);
  Hand choose_picking_hand(const TablePosition& at, double last_seen) const;
  std::optional<Hand> associated_hand(const TablePosition& at, double last_seen) const;
  std::string new_part_id();
  std::string new_assembly_id();
  std::string result_id(const Connection& connection);
  bool id_in_use(const std::string& id) const;
  void reserve_id(const std::string& id);
  void sync_table();
  // Appends to scene().history, dropping the oldest beyond history_limit.
  void remember(const ActionEvent& event);

  ActionDetectorOptions options_;
  TwoHandModel hands_;
  SceneState scene_;
  std::map<std::string, Item> items_;
  std::map<int, std::string> track_item_;
  std::set<int> consumed_tracks_;
  std::vector<FusionHandOff> fusions_;
  int next_part_ = 1;
  int next_assembly_ = 1;
  std::optional<TablePosition> hand_position_[2];
  double hand_position_t_[2] = {0, 0};
  struct HandSample {
    double t = 0;
    std::optional<TablePosition> at[2];
  };
  std::deque<HandSample> hand_track_;  // the last hand_history_seconds of positions
  // Recognised activities waiting for the action they name (take_activity).
  struct ActivityHint {
    double t = 0, until = 0;
    ActivityObservation activity;
  };
  std::optional<ActivityHint> hand_hint_, connect_hint_;
  // Recognised actions waiting for a table change to confirm them (take_recognised).
  struct PendingRecognised {
    RecognisedHandAction action;
    double until = 0;
    size_t history_at = 0;  // scene_.history's size when it came
  };
  std::vector<PendingRecognised> pending_;
  size_t recognised_checked_ = 0;  // history events before this were matched already
  void apply_recognised_alone(const PendingRecognised& p, std::vector<ActionEvent>& out);
  // connect_at_once: connects both hands' contents as `type` ("Put…", "Screw…") says, when it
  // can; the event goes into `out` and the history. Returns whether it connected.
  bool connect_now(double t, const std::string& type, const std::string& why,
                   std::vector<ActionEvent>& out);
  std::vector<ActionEvent> connected_;  // connect_now's events for settle_recognised
  std::string recognised_text(const RecognisedHandAction& a) const;
  std::optional<Hand> hinted_hand(double t) const;
  std::string use_hand_hint(Hand chosen);
};

}  // namespace werkbank::reasoning
