// A generated session as a Workbench source (generated_session.hpp).
#include "werkbank/scenarios/generated_session.hpp"

#include <random>
#include <string>
#include <utility>
#include <vector>

namespace werkbank::scenarios {

std::unique_ptr<pipeline::GeneratorSource> generated_session_source(
    unsigned seed, const sim::GeneratorOptions& options) {
  std::mt19937 rng(seed);
  const auto session = sim::generate_session(rng, options);
  std::vector<pipeline::Packet> packets;
  for (const auto& frame : session.frames) {
    reasoning::Observation o;
    o.t = frame.t;
    o.stream = reasoning::StreamKind::table;
    o.table = frame;
    packets.push_back(std::move(o));
  }
  return pipeline::GeneratorSource::of("generated session " + std::to_string(seed),
                                       pipeline::StreamType::observations, std::move(packets));
}

}  // namespace werkbank::scenarios
