#pragma once
// Simulated persons performing the thesis's construction test sequence (p. 105): pick a bolt,
// pick a bar, put the bar on the bolt, pick a cube, screw the cube on, place the assembly —
// 6 parent activities (Pick/Place L and R, Connect) made of 12 child models. Hand positions
// are in a 192 x 144 person-camera image at 25 Hz (image y grows towards the table). Each
// person has a speed, an amplitude, a skew of the vertical movements toward the table centre,
// a jitter and a pause length; the screwing hand(s) move up and down while regrasping.
// Also renders the hands and a moving face as skin regions (discs) that merge when they
// touch and vanish during occlusions, for the tracker.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace werkbank::sim {

struct SimPerson {
  int id = 0;
  double speed = 1.0;      // >1 faster
  double amplitude = 1.0;  // scale of all movements
  double skew = 0.5;       // 0..1: how much hand down/up leans toward the table centre
  double jitter = 0.5;     // σ of the measured hand position, pixels
  double pause = 1.0;      // scale of the pauses between activities
  // Which hand picks when both are free (sim's own rule, person_picking_hand in
  // two_camera_session.hpp): the hand on the part's side of the table, the dominant one near
  // the middle; `swap_rate` of those picks are made with the other hand all the same.
  bool left_handed = false;
  double swap_rate = 0.1;  // in [0, 1]
  // How the hands move (issue 28). min_jerk_line: every movement a straight minimum-jerk line
  // whose duration and length are the person's speed and amplitude times a draw (the earlier
  // simulator, and the trajectory models' own family). via_points: a curved path through a
  // drawn via-point, a skewed velocity profile, an overshoot of the target and a correction
  // back, a duration that grows with the distance, physiological tremor, screws whose
  // amplitude and rate change from turn to turn with regrasp pauses, and a hand that turns
  // (ActivitySequence::left_turn). The fields below act only with via_points.
  enum class Motion { min_jerk_line, via_points };
  Motion motion = Motion::min_jerk_line;
  double tremor = 0.4;      // amplitude, pixels
  double tremor_hz = 10;    // frequency (8-12 Hz is physiological tremor)
  double overshoot = 0.08;  // share of a movement's length beyond the target
  double curvature = 0.12;  // σ of the via-point's sideways offset, share of the length
  // A person drawn from the population, reproducibly from (id, seed): speed 0.8-1.25,
  // amplitude 0.85-1.15, jitter 0.2-0.6 px, pause scale 0.6-1.5 (the training range); left-
  // handed with probability 0.15, swap rate 0.05-0.15 (drawn after the others, so a person's
  // movements are those drawn before handedness existed); then tremor 0.2-0.6 px at 8-12 Hz,
  // overshoot 0.03-0.12, curvature 0.05-0.2 (motion stays min_jerk_line: set it to use them).
  static SimPerson random(int id, std::uint64_t seed);
  // A person outside that range in speed, amplitude and pauses (each below or above it, at
  // random): speed 0.6-0.8 or 1.25-1.5, amplitude 0.7-0.85 or 1.15-1.3, pause scale 0.3-0.6
  // or 1.5-2.5, jitter 0.6-1.0 px; handedness, swap rate and the via_points fields as random's.
  static SimPerson outside_range(int id, std::uint64_t seed);
};

// The order of the six activities.
enum class Script {
  thesis,       // pick bolt R, pick bar L, Put, pick cube L, screw, place R (p. 105)
  screw_first,  // pick bolt R, pick cube L, screw, pick bar L, Put, place R
};

struct ActivitySegment {  // one child model instance, frames [start, end)
  std::string child;
  std::string parent;
  int start = 0, end = 0;
};
struct ActivityInstance {  // one parent model instance
  std::string parent;
  int start = 0, end = 0;
  std::string connect_type;   // Put, Screw L, Screw R, Screw LR for a Connect
  std::vector<int> segments;  // indices into ActivitySequence::segments
  // The frame where the activity acts on the objects: the hand's grasp at the table (a
  // Pick/Place: the middle of its hold at the bottom), the end of the joining (a Connect).
  int contact = 0;
};

struct ActivitySequence {
  double frame_rate = 25.0;
  int person = 0;
  std::vector<std::array<double, 2>> left, right, face;  // measured (with jitter)
  // How far each hand has turned in the image from the forearm's direction, radians, per
  // frame (SimPerson::Motion::via_points; empty: never turns).
  std::vector<double> left_turn, right_turn;
  std::vector<ActivitySegment> segments;
  std::vector<ActivityInstance> activities;
  int frames() const { return static_cast<int>(left.size()); }
};

// Child and parent model names used by the generator and data/gestures/construction.json.
inline constexpr const char* kPickPlaceL = "Pick/Place L";
inline constexpr const char* kPickPlaceR = "Pick/Place R";
inline constexpr const char* kConnect = "Connect";

// The thesis's test sequence (or another order of it). `screw_type` "" draws Screw L/R/LR at
// random.
ActivitySequence generate_construction_sequence(const SimPerson& person, std::uint64_t seed,
                                                const std::string& screw_type = "",
                                                Script script = Script::thesis);

// One activity of a scripted sequence: a Pick/Place of one hand, or a Connect of both (its
// type Put, Screw L, Screw R or Screw LR).
struct ScriptedActivity {
  bool connect = false;
  bool left = false;         // the Pick/Place's hand
  std::string connect_type;  // the Connect's type
};

// The person performs `script` in order, with a pause before and after each activity (the
// thesis's test sequence is one such script). For construction plans of any length: a
// session (two_camera_session.hpp) maps each plan step to one scripted activity.
ActivitySequence generate_scripted_sequence(const SimPerson& person, std::uint64_t seed,
                                            const std::vector<ScriptedActivity>& script);

struct SimRegion {
  double cx = 0, cy = 0;
  int x = 0, y = 0, width = 0, height = 0;
  bool is_face = false;
  std::vector<std::pair<int, int>> pixels;
  int sources = 0;  // bit 0 left hand, bit 1 right hand, bit 2 face (ground truth)
};
struct RegionOptions {
  int width = 192, height = 144;
  double hand_radius = 9.0, face_radius = 12.0;
  double occlusion_rate = 0.01;  // per hand and frame: an occlusion starts
  int occlusion_frames = 4;
};
// Per frame: the skin regions. Overlapping discs form one region (is_face when the face is
// part of it and was detected, i.e. the face alone or with at most a small overlap).
std::vector<std::vector<SimRegion>> render_regions(const ActivitySequence& sequence,
                                                   const RegionOptions& options,
                                                   std::uint64_t seed);

}  // namespace werkbank::sim
