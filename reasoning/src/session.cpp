// SymbolicSession (session.hpp).
#include "werkbank/reasoning/session.hpp"

#include <cassert>

#include "bounded.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::reasoning {

SymbolicSession::SymbolicSession(PartMemoryOptions memory, ActionDetectorOptions detector,
                                 double activity_window)
    : memory_(memory),
      detector_(detector),
      activity_window_(activity_window),
      history_limit_(detector.history_limit) {
  assert(activity_window_ >= 0);
}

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
    case StreamKind::activity:
      detector_.take_activity(observation.t, observation.activity, activity_window_);
      detail::push_bounded(activities_, TakenActivity{observation.t, observation.activity},
                           history_limit_);
      ++activities_taken_;
      return {};
    default:  // text, other; actions go through apply_observed
      return {};
  }
}

Result<ActionEvent> SymbolicSession::apply_observed(const Observation& observation) {
  assert(observation.stream == StreamKind::action);
  auto parsed = parse_observed_action(observation.text);
  if (!parsed) return parsed.error();
  ObservedAction action = std::move(parsed).value();
  if (action.t == 0) action.t = observation.t;  // the line gives no time of its own
  auto event = detector_.apply_observed(action);
  if (!event)
    return Result<ActionEvent>::failure("event " + std::string(to_string(action.kind)) + ": " +
                                        event.error().message);
  return event;
}

}  // namespace werkbank::reasoning
