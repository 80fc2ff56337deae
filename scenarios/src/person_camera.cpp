// Generated regions for the tracker (person_camera.hpp).
#include "werkbank/scenarios/person_camera.hpp"

namespace werkbank::scenarios {

std::vector<perception::TrackerRegion> tracker_regions(const std::vector<sim::SimRegion>& frame) {
  std::vector<perception::TrackerRegion> out;
  out.reserve(frame.size());
  for (const auto& s : frame) {
    perception::TrackerRegion t;
    t.cx = s.cx;
    t.cy = s.cy;
    t.area = static_cast<double>(s.pixels.size());
    t.x = s.x;
    t.y = s.y;
    t.width = s.width;
    t.height = s.height;
    t.is_face = s.is_face && s.sources == 4;
    t.pixels = s.pixels;
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<perception::RegionsFrame> generated_regions_stream(int person) {
  const auto p = sim::SimPerson::random(person, 1);
  const auto seq = sim::generate_construction_sequence(p, 1);
  const auto frames = sim::render_regions(seq, {}, static_cast<std::uint64_t>(person));
  std::vector<perception::RegionsFrame> out;
  for (int f = 0; f < seq.frames(); ++f) {
    perception::RegionsFrame r;
    r.t = f / seq.frame_rate;
    r.regions = tracker_regions(frames[static_cast<size_t>(f)]);
    out.push_back(std::move(r));
  }
  return out;
}

std::unique_ptr<pipeline::Source> generated_regions_source(int person) {
  const auto frames = generated_regions_stream(person);
  return pipeline::GeneratorSource::of("generated person", pipeline::StreamType::regions,
                                       {frames.begin(), frames.end()});
}

}  // namespace werkbank::scenarios
