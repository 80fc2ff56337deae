#pragma once
// The hand's direction of motion as the integrated recogniser reads it (action_recogniser.cpp)
// and as the learned context areas measure it (learned_context.cpp): one definition for both.
#include <cstddef>
#include <numbers>

namespace werkbank::perception::motion {

inline constexpr std::size_t kDirectionFrames = 3;  // displacement over the last 3 frames
inline constexpr double kDirectionMinimum = 1.5;    // px over those frames; slower: no direction
inline constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace werkbank::perception::motion
