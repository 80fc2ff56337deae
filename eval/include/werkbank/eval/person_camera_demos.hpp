#pragma once
// The demo sections of the person camera (`werkbank demo`): skin colour segmentation of a photo
// (thesis Ch. 4; a generated frame when the shared photo is missing), and hand tracking and
// activity recognition of a generated person never seen in training (Ch. 5).

#include <iosfwd>

namespace werkbank::eval {

// Writes the skin demo on `out` and the number of regions found to `regions` (when given);
// 1 after a message on `out` when the skin options or model cannot be read.
int skin_demo(std::ostream& out, int* regions = nullptr);
// Writes the tracking and activity demo on `out`; 1 after a message when training fails.
int gestures_demo(std::ostream& out);

}  // namespace werkbank::eval
