#pragma once
// Where sim/'s generated persons meet perception's tracker: the regions of a generated frame
// (sim::render_regions) as the tracker's input, and a whole generated regions stream for
// `werkbank track --generate N`.
//
//   for (const auto& frame : generated_regions_stream(7)) tracker.step(frame.regions);

#include <cstdint>
#include <memory>
#include <vector>

#include "werkbank/perception/tracking/hand_tracker.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/sim/activity_generator.hpp"

namespace werkbank::scenarios {

// One generated frame's regions. A region is a face when the face alone forms it (the face
// detector finds a face that no hand overlaps).
std::vector<perception::TrackerRegion> tracker_regions(const std::vector<sim::SimRegion>& frame);

// Generated person `person` (drawn with seed 1) performing the test sequence (seed 1), its
// skin regions rendered with seed `person`: one regions frame per video frame, t = f / 25 Hz.
std::vector<perception::RegionsFrame> generated_regions_stream(int person);
// The same as the Workbench's source of a regions stream ("generated person").
std::unique_ptr<pipeline::Source> generated_regions_source(int person);

}  // namespace werkbank::scenarios
