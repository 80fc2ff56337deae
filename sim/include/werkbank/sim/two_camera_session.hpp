#pragma once
// One scripted construction session seen by both cameras at once (issue 15): a plan (as
// `data/plans/*.plan` or a generated one, session_generator.hpp), a simulated person
// (activity_generator.hpp) and a seed give, at 25 Hz,
//   - the person camera's frames: the person performing one activity per plan step (a
//     Pick/Place for pick and place, a Connect for put and screw) with hands and forearms,
//     face, clothing, a cluttered room, a wooden table and the parts held in the hands
//     (person_camera.hpp, PersonSceneLook);
//   - the table camera's frames: the parts on the table (table_camera.hpp), a part vanishing
//     when a hand grasps it and a placed assembly's parts appearing where it is put down;
//   - the truth per frame: hand positions, hand contents, table contents, and the true action
//     events (reasoning's event lines, timed at the frame where the hand touches the table or
//     the joining ends).
// The person chooses the hands (person_picking_hand, the simulator's own rule: the hand on
// the part's side of the table, the dominant one near the middle, now and then the other),
// not the two-hand model's "empty hand, left first"; the plan's semantics (reasoning::run_plan
// with that choice) say what each hand then holds. The parts lie on a 5 x 2 grid in an order
// shuffled per session.
//
//   auto plan = assembly::parse_plan(text, "demo-propeller.plan").value();
//   auto session = script_two_camera_session(plan, SimPerson::random(301, 1), 7, {}).value();
//   cv::Mat person = render_session_person_frame(session, 40);   // 192 x 144 BGR
//   cv::Mat table = render_session_table_frame(session, 40);     // 640 x 480 BGR
//   write_two_camera_session(session, "/tmp/session");  // person/, table/, truth*.jsonl
//
// `werkbank sim session --plan P --seed S --out DIR` writes one; `werkbank eval session`
// runs many through the pipeline.

#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/sim/action_scene.hpp"
#include "werkbank/sim/activity_generator.hpp"
#include "werkbank/sim/person_camera.hpp"
#include "werkbank/sim/table_camera.hpp"

namespace werkbank::sim {

struct TwoCameraSessionOptions {
  // Of both cameras: the table camera's level (TableDifficulty) and the person camera's look
  // at the same level (PersonSceneLook::at).
  TableDifficulty level = TableDifficulty::medium;
  int person_width = 192, person_height = 144;  // 192 x 144 (the thesis's) or 640 x 480
  // The one table both cameras see (docs/streams.md, "One table, two cameras"): the person
  // camera's pixels (of 192 x 144) to table coordinates in mm, a 3 x 3 homography, row-major.
  // The same as the Workbench's default (pipeline::TableCameraOptions::person_to_table; a
  // pipeline test holds them equal): x = (u - 96) * 512/192, y = (v - 70) * 384/74.
  std::array<double, 9> person_to_table{512.0 / 192,      0, -256, 0, 384.0 / 74,
                                        -70 * 384.0 / 74, 0, 0,    1};
  // Where the arms come from: each shoulder's table position (mm; y < 0 is off the table, on
  // the person's side), left and right.
  std::array<double, 2> left_shoulder{-150, -60}, right_shoulder{150, -60};
  // What the table camera is shown of the person's work, each switchable to tell the stages'
  // losses apart: the arms over the table during a reach, and a placed one-bolt assembly drawn
  // assembled (else as its parts in a row 45 mm apart, the earlier simulator's drawing).
  bool arms = true;
  bool assembled = true;
};

// What is true in one frame (both cameras' frame f, t = f / 25 s).
struct SessionFrameTruth {
  double t = 0;
  std::array<double, 2> left{0, 0}, right{0, 0};  // hand centres, person-camera pixels
  reasoning::HandStates hands;                    // what each hand holds
  std::vector<TablePartPlacement> table;          // what lies on the table
};

struct TwoCameraSession {
  assembly::Plan plan;
  SimPerson person;
  std::uint64_t seed = 0;
  TwoCameraSessionOptions options;
  ActivitySequence sequence;                   // the person's hands and activities
  std::vector<reasoning::ActionEvent> events;  // the true events, in time order
  std::vector<SessionFrameTruth> frames;
  std::vector<std::string> placed;  // the notation of every assembly placed, in order
  // Per activity of `sequence`: its action ("pick" with the hand and the part's type and
  // colour — type "assembly" for a placed assembly picked again —, "place", "connect").
  std::vector<ActionTruth> actions;
  int frame_count() const { return static_cast<int>(frames.size()); }
};

// The hand a simulated person picks with while both hands are free — the simulator's rule,
// sharing nothing with reasoning's two-hand model: the left hand for a part left of
// -middle_mm (table x, mm: to the person's right), the right one right of middle_mm, the
// dominant hand (SimPerson::left_handed) in between; then the other hand when `draw` (uniform
// in [0, 1)) is below the person's swap_rate.
reasoning::Hand person_picking_hand(const SimPerson& person, double part_x_mm, double draw,
                                    double middle_mm = 50);

// Fails when the plan cannot be run ("line 4: screw: …") or needs more parts than the
// table holds (at most 10 picked parts).
Result<TwoCameraSession> script_two_camera_session(const assembly::Plan& plan,
                                                   const SimPerson& person, std::uint64_t seed,
                                                   const TwoCameraSessionOptions& options);

// Frame f (0 <= f < frame_count()) of each camera, CV_8UC3 BGR. The table camera's image
// shows the frame's parts and, over them, the arm of each hand that is over the table.
cv::Mat render_session_person_frame(const TwoCameraSession& session, int f);
cv::Mat render_session_table_frame(const TwoCameraSession& session, int f);
// The table frame with its truth (labels: which part or arm, 65535, each pixel shows).
TableScene render_session_table_scene(const TwoCameraSession& session, int f);

// The arms over the table in frame f: a hand whose person-camera position maps onto the table
// (table y > 0 by options.person_to_table: during a reach) is drawn at that table position,
// its arm from its shoulder. None while the hands are at rest or connecting (above the table).
std::vector<TableArm> session_table_arms(const TwoCameraSession& session, int f);

// Whether the table camera's frames f and g are the same image (the same parts where they
// were, the same arms): a caller need not draw or recognise g again.
bool same_table_image(const TwoCameraSession& session, int f, int g);

// The scene Θ_t the person camera's integrated action recogniser reads (the `objects` stream,
// person-camera pixels of 192 x 144; action_scene.hpp): each picked part lies where the hand
// ends its reach, with 1-3 more of its type within reach and clutter, and is reported with
// `noise` (missed, wrong type, position jitter) until the hand lifts it. It is generated from
// the truth, not recognised in the table camera's pixels.
ActionScene session_action_scene(const TwoCameraSession& session, const SceneNoise& noise = {});

// One line per frame of DIR/truth.jsonl: {"frame":f,"t":…,"left":[x,y],"right":[x,y],
// "hands":{"left":"…","right":"…"},"table":["red-round-bolt",…]} (hands: the held notation,
// "" when empty).
std::string session_frame_truth_line(const SessionFrameTruth& frame, int f);

struct WrittenSession {
  int frames = 0;
  std::filesystem::path person, table, truth, events, objects;
};
// Writes DIR/person/frameNNNN.png, DIR/table/frameNNNN.png, DIR/truth.jsonl,
// DIR/truth-events.jsonl (the events as `werkbank run --record` writes its events.jsonl),
// DIR/objects.jsonl (session_action_scene with the default noise, for `werkbank run
// --objects … --action-models …`) and DIR/plan.plan.
Result<WrittenSession> write_two_camera_session(const TwoCameraSession& session,
                                                const std::filesystem::path& dir);

}  // namespace werkbank::sim
