#pragma once
// SymbolicSession: the whole symbolic layer of Fig. 2.10 on one observation stream — part
// memory, then the action detector — with a log of what happened, for replay, the demo,
// the evaluation and tests.
//
//   SymbolicSession session(PartMemoryOptions::load_file(…).value());
//   for (const auto& o : stream.observations)
//     for (const auto& step : session.process(o)) print(step);
//   session.scene();   // table, hands, history

#include <vector>

#include "werkbank/reasoning/action_detector.hpp"
#include "werkbank/reasoning/part_memory.hpp"

namespace werkbank::reasoning {

// One scene change and the action events it caused.
struct SessionStep {
  SceneChange change;
  std::vector<ActionEvent> events;
};

class SymbolicSession {
 public:
  explicit SymbolicSession(PartMemoryOptions memory = {}, ActionDetectorOptions detector = {});

  // Table frames go through the part memory and the detector, hand positions to the
  // detector; text and other lines only advance the time.
  std::vector<SessionStep> process(const Observation& observation);
  std::vector<SessionStep> process(const TableFrame& frame);

  const SceneState& scene() const { return detector_.scene(); }
  const PartMemory& memory() const { return memory_; }
  const ActionDetector& detector() const { return detector_; }

 private:
  PartMemory memory_;
  ActionDetector detector_;
};

}  // namespace werkbank::reasoning
