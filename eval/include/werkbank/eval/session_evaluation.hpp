#pragma once
// The whole system end to end on generated two-camera sessions (issue 15, `werkbank eval
// session`): each session is a random valid plan (sim::generate_session) performed by a
// generated person and rendered by both cameras (sim/two_camera_session.hpp); its frames go
// through every stage of the Workbench (skin → tracking → activities; objects; symbolic
// layer; fusion) with a dialog attached, and the results are compared with the truth:
//   - actions: precision and recall of the detected action events against the true ones
//     (same kind, same hand, and for pick/new the same part kind, within `match_window`
//     seconds; the match ignoring the hand is reported beside it, to say what the hands cost);
//   - the final assembly: the last assembly stored (fused) has the liaison graph of the last
//     one placed (assembly::isomorphic); so too, apart, the two inputs of that fusion: the
//     table camera's visual graph alone and the hands' process structure alone;
//   - hand contents: at every full second both hands hold what the truth says (the same
//     part kinds);
//   - the dialog: "what is in my left hand?" / "… right hand?" asked every 2 s, right when
//     the answer says empty exactly when the hand is empty and otherwise refers to a thing
//     of the true part kinds;
//   - the table contents: per frame, the table stage's objects against the parts the truth has
//     on the table (same type and colour within `table_match_mm`; a recognised assembly as
//     its parts at its position, within 75 mm more), precision and recall;
//   - per-stage time (wall clock, from the Workbench's stream tap), and the table stage's CPU
//     time per image it recognised (TableObjectStage::looked).
//
//   SessionEvaluationOptions o;  o.sessions = 5;  o.level = sim::TableDifficulty::medium;
//   auto report = evaluate_sessions(o).value();
//   std::cout << format_session_report(report);

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/table_camera.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/sim/table_camera.hpp"
#include "werkbank/sim/two_camera_session.hpp"

namespace werkbank::eval {

struct SessionEvaluationOptions {
  int sessions = 50;
  sim::TableDifficulty level = sim::TableDifficulty::medium;
  // The generated sessions' world (its level is `level`): e.g. arms or assembled stacks off,
  // to tell what each costs (`werkbank eval session --table-world`).
  sim::TwoCameraSessionOptions world;
  // Generated persons, in turn (sim::SimPerson::random(id, seed)); the default 301-306 are
  // none of the training persons (1-5) nor the validation persons (201-206).
  std::vector<int> persons{301, 302, 303, 304, 305, 306};
  std::uint64_t seed = 1;  // of the plans, the persons' movements and the scenes
  // One plan for every session (assembly/plan.hpp's text); "" = a generated plan each.
  std::string plan;
  // Trained two-hand models (`werkbank gestures train --generated`); "" = the Workbench's
  // default (the domain's models file, which must be trained).
  std::filesystem::path gesture_models;
  // Trained one-hand trajectory models (`werkbank actions train --generated`): when given,
  // the integrated recogniser with object context (pipeline::ActionStage, thesis Ch. 6) runs
  // on the tracked hands in the session's `objects` stream (sim::session_action_scene: the
  // parts near the person in person-camera pixels, generated from the truth with
  // sim::SceneNoise's default noise), and its Pick(X)/Place(X)/Put/Screw update the hands
  // (thesis p. 134-135). "" = without it (the Ch. 5 activities only).
  std::filesystem::path action_models;
  // The table camera's image changes only when the table does, and object recognition is a
  // function of the image (TableObjectStage keeps nothing between images), so an image equal
  // to the one before is not recognised again: its result is pushed again with the new time.
  // The results are the same as recognising every image (SessionEvaluation test); the
  // "objects" stage time is then that of the images recognised. false = recognise every one.
  // Only with whole-image recognition: a task-based stage keeps objects between images.
  bool reuse_identical_table_frames = true;
  // The table stage: whole image or task-based (§6.7; with action_models only, the areas come
  // from the integrated recogniser), whole_image_every, area_margin, person_to_table.
  pipeline::TableCameraOptions table_camera;
  double table_match_mm = 40;  // a recognised part within this of a true one of its kind
  // Diagnosis of the areas (with action_models): a table change (a part taken or put down) is
  // inside an area when its pixel lies in a box the areas open (TableObjectStage::boxes_of) in
  // a frame within this many frames of it.
  int change_window = 12;
  // reasoning::ActionDetectorOptions::connect_at_once: a recognised Connect (the activity's
  // Put/Screw, or the integrated recogniser's) connects both hands' contents at once
  // (default on; its choice: docs/results.md, "End to end on two cameras").
  bool connect_at_once = true;
  // reasoning::ActionDetectorOptions::use_hand_positions: the tracked hands choose the hand of
  // a Pick while both are empty (hand-to-object association; default on: on validation
  // persons 201-206 on and off gave the same numbers, docs/results.md, "End to end on two
  // cameras").
  bool hand_positions = true;
  double match_window = 2.0;     // seconds between a detected and a true event
  double initial_scene = 0.5;    // detections before this time are the initial table
  double question_period = 2.0;  // seconds between the dialog's hand questions
  double hand_radius = 9.0;      // pixels (192 x 144): a tracked hand within it is found
  // Called after each session (done, total).
  std::function<void(int, int)> progress;
};

struct StageTime {
  std::string stage;  // "render person", "render table", "skin", "tracking", "activities",
                      // "objects", "symbolic"
  double seconds = 0;
  long long packets = 0;
};

struct SessionOutcome {
  int person = 0;
  int truth_events = 0, detected_events = 0, matched_events = 0;
  int matched_ignoring_hand = 0;  // matched by kind and part kind alone
  bool assembly_right = false;    // the fused graph stored last is the last one placed
  // The same for the two inputs of that fusion (§7.2): the visual graph (false when the table
  // camera saw no assembly) and the process structure's graph.
  bool camera_assembly_right = false, process_assembly_right = false;
  int seconds = 0, seconds_right = 0;
  int questions = 0, answers_right = 0;
  // Per true event that changes a hand (pick, place, put, screw): the seconds from the event
  // until the scene's hands first hold what the truth says (both hands, part kinds); -1 when
  // they did not before the next true event (or the session's end).
  struct HandLatency {
    reasoning::ActionKind kind = reasoning::ActionKind::pick;
    double seconds = -1;
  };
  std::vector<HandLatency> hand_latencies;
  // Diagnosis of the person camera: frames (per hand) where the tracker's hand lies within
  // `hand_radius` pixels of the true hand centre.
  int hand_frames = 0, hands_found = 0;
  std::string true_assembly, stored_assembly;  // notation / liaison key
  std::string visual_assembly;                 // the visual graph's lines, "" when none
  // Table contents, summed over the frames: true parts, recognised parts, matched ones.
  long long table_truth = 0, table_found = 0, table_matched = 0;
  pipeline::TableObjectStage::Looked table_looked;
  int table_changes = 0, table_changes_in_areas = 0;
  // "pick 1.32 s, put 7.96 s, …": the true and the detected events, for a reader of --json.
  std::string truth_timeline, detected_timeline;
};

struct SessionEvaluationReport {
  std::string level;
  std::vector<int> persons;
  std::vector<SessionOutcome> sessions;
  std::vector<StageTime> stages;
  double session_seconds = 0;  // simulated time of all sessions
  int frames = 0;              // frames of each camera
  double precision() const;
  double recall() const;
  // The share of sessions whose final assembly is right: fused (default), or by `which`.
  double assemblies_right(bool SessionOutcome::*which = &SessionOutcome::assembly_right) const;
  double hand_contents_right() const;
  double dialog_right() const;
  double hands_found() const;
  // Over every session's hand_latencies of `kind` (put and screw together as put): the median
  // of the latencies reached, how many were reached and how many there were.
  struct LatencySummary {
    double median = 0;
    int reached = 0, events = 0;
  };
  LatencySummary hand_latency(reasoning::ActionKind kind) const;
  std::string table_recognition;  // "whole" or "task-based"
  double table_precision() const;
  double table_recall() const;
  pipeline::TableObjectStage::Looked table_looked() const;  // summed over the sessions
  // The table changes inside an area's box, and all of them (SessionOutcome).
  std::pair<long long, long long> table_changes() const;
};

Result<SessionEvaluationReport> evaluate_sessions(const SessionEvaluationOptions& options);

// The events matched: greedy in time order, each true event takes the earliest unmatched
// detection of the same comparable form (sim::comparable: kind, part kind, hand; `with_hand`
// false leaves the hand out) within `window` seconds.
int match_session_events(const std::vector<reasoning::ActionEvent>& truth,
                         const std::vector<reasoning::ActionEvent>& detected, double window,
                         bool with_hand = true);

// The report as the thesis's tables: the results, then the per-stage time.
std::string format_session_report(const SessionEvaluationReport& report);
std::string session_report_json(const SessionEvaluationReport& report);
// Whole image against task-based (or any reports of one set of sessions): per report its table
// recognition, the table contents' precision and recall, images recognised (whole ones), the
// share of pixels looked at, the stage's CPU ms per image, and the action measures.
std::string format_table_recognition_comparison(
    const std::vector<SessionEvaluationReport>& reports);
std::string table_recognition_comparison_json(const std::vector<SessionEvaluationReport>& reports);

}  // namespace werkbank::eval
