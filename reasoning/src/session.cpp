// SymbolicSession (session.hpp).
#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {

SymbolicSession::SymbolicSession(PartMemoryOptions memory, ActionDetectorOptions detector)
    : memory_(memory), detector_(detector) {}

std::vector<SessionStep> SymbolicSession::process(const TableFrame& frame) {
  std::vector<SessionStep> steps;
  for (const auto& change : memory_.process(frame))
    steps.push_back({change, detector_.apply(change)});
  detector_.set_time(frame.t);
  return steps;
}

std::vector<SessionStep> SymbolicSession::process(const Observation& observation) {
  switch (observation.stream) {
    case StreamKind::table:
      return process(observation.table);
    case StreamKind::hands:
      detector_.observe_hands(observation.t, observation.hands);
      return {};
    default:
      return {};
  }
}

}  // namespace werkbank::reasoning
