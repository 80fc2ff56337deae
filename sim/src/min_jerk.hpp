#pragma once
// The minimum-jerk profile a generated hand follows between two points (Flash & Hogan 1985):
// the share of the way travelled at time share s in [0, 1]. Used by the activity and the
// office generators.

namespace werkbank::sim {

inline double min_jerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

}  // namespace werkbank::sim
