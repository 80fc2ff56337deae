#pragma once
// A generated office (thesis Ch. 6.6, Fig. 6.5): a person at a desk with the phone on the
// left, the cup in the middle, the book on the right and the keyboard in front (the mouse
// beside it), seen by the person camera (192 x 144 px, 25 Hz, image y grows towards the
// desk). The right hand does the office actions of p. 113, each `repetitions` times in random
// order: pick up phone ... hang up phone, take cup ... stop drinking, pick book ... stop
// reading, type on keyboard. With the ambiguities of p. 130: small sips while the cup is
// held, page flips while reading, small head motions while phoning, and short trajectories to
// and from the keyboard with typing in between. The person's speed, amplitude, jitter and
// pauses are SimPerson's. The symbolic scene Θ_t has the five objects with ids; per frame the
// object recognition misses some, calls some by a wrong type and jitters them (SceneNoise's
// missed / wrong_type / position); a held object moves with the hand and is seen only now and
// then. The ground truth says which child model covers which frames and which object each
// action manipulated.
//
//   const auto office = generate_office_sequence(SimPerson::random(101, 2), 7);
//   // office.motion.right[f]: the right hand; office.motion.activities[i].parent: "take cup";
//   // office.scene.frames[f]: the objects; office.scene.truth[i]: pick o1 (cup)

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "werkbank/sim/action_scene.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::sim {

struct OfficeOptions {
  int repetitions = 10;    // of each behaviour (phone, drink, read, type)
  SceneNoise noise;        // missed, wrong_type and position are used
  double seen_held = 0.4;  // per frame: a held object is reported at the hand
};

// Where things are on this sequence's desk (image px).
struct OfficeDesk {
  std::array<double, 2> rest, phone, cup, book, keyboard, mouse, ear, mouth, reading;
};

struct OfficeSequence {
  ActivitySequence motion;  // segments: child model names ("reach left"); parents: actions
  ActionScene scene;        // truth: one per activity (pick / place / touch and the object)
  OfficeDesk desk;
};

// The child models of an office action, in the order the generator performs them.
std::vector<std::string> office_children(const std::string& action);

OfficeSequence generate_office_sequence(const SimPerson& person, std::uint64_t seed,
                                        const OfficeOptions& options = {});

}  // namespace werkbank::sim
