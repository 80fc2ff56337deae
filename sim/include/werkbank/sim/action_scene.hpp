#pragma once
// The symbolic scene Θ_t of a generated construction sequence (thesis Eq. 6.7/6.13), for the
// integrated action recogniser: the baufix parts on the table near the person, in the
// person-camera image coordinates of the hands, with ids that stay the same from frame to
// frame; for every Pick the part taken sits where the hand ends its reach and 1-3 more parts
// of the same type lie within reach; per frame the object recognition misses some parts,
// calls some by a wrong type and jitters their positions. A picked part is occluded by the
// hand (no longer reported). The generated hands reach the same table spot for every pick of
// one hand, so the parts of a later pick are laid there only once the earlier pick has cleared
// it. The ground truth says which action took which part.
//
//   const auto seq = generate_construction_sequence(person, seed);
//   const auto scene = generate_action_scene(seq, SceneNoise{}, seed);
//   // scene.frames[f]: the objects of frame f; scene.truth: pick o4 (round-bolt), pick o2, …

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::sim {

struct SceneNoise {
  double missed = 0.10;       // per object and frame: not reported
  double wrong_type = 0.05;   // per object and frame: reported with another type
  double position = 2.0;      // ± px, uniform, per coordinate and frame
  int same_type_min = 2;      // parts of the picked part's type within reach, the picked one
  int same_type_max = 4;      // included
  double reach = 22.0;        // px: the same-type parts lie 9 .. reach px from the picked one
  double grasp_offset = 5.0;  // px: the picked part lies up to this far from the hand centre
  int clutter = 4;            // parts of other types elsewhere on the table
};

// One action of the sequence and the part it manipulated.
struct ActionTruth {
  int activity = 0;                     // index into ActivitySequence::activities
  std::string action;                   // pick, place, connect
  std::optional<reasoning::Hand> hand;  // none for connect
  std::string object;                   // the part's id (pick), "" otherwise
  std::string type;
  std::string colour;
  // Where the object lay when the hand reached it, when it is not its place in `parts` (the
  // office: a cup put back lies a few px from where it was taken).
  std::optional<std::array<double, 2>> position;
};

struct ActionScene {
  std::vector<std::vector<reasoning::SceneObject>> frames;  // per frame of the sequence
  std::vector<ActionTruth> truth;                           // one per activity, in order
  std::vector<reasoning::SceneObject> parts;                // every part, true positions
};

ActionScene generate_action_scene(const ActivitySequence& sequence, const SceneNoise& noise,
                                  std::uint64_t seed);

// The scene of any scripted sequence (a two-camera session's, two_camera_session.hpp): one
// action per activity of `sequence`, in order — "pick" (its hand, and the part's `type` and
// `colour`; colour "" draws one), "place" or "connect" — laid out and reported as above; the
// truth's `object` says which id each pick took.
ActionScene generate_scripted_action_scene(const ActivitySequence& sequence,
                                           const std::vector<ActionTruth>& actions,
                                           const SceneNoise& noise, std::uint64_t seed);

}  // namespace werkbank::sim
