#pragma once
// Stage: one box of the data flow (docs/streams.md) with a declared input and output stream
// and a uniform `process(input, t)` (MediaPipe's calculators in small: GetContract, then
// Process). A stage knows nothing of the stages around it; the Workbench builds the stages its
// configuration names (stage_list in workbench.hpp), walks them by the streams their contracts
// read and write, records their streams, times each under its contract's name and replays a
// stream from its boundary.
//
//   class Doubler : public Stage<RegionsFrame, RegionsFrame> {
//    public:
//     StageContract contract() const override {
//       return {"doubler", StreamType::regions, StreamType::regions};
//     }
//     std::vector<RegionsFrame> process(const RegionsFrame& in, double t) override {
//       return {in, in};
//     }
//   };
//
// `process` returns zero or more outputs for one input (a tracker gives one hands frame per
// regions frame, an activity recogniser an activity only when one ends).

#include <string>
#include <vector>

#include "werkbank/pipeline/streams.hpp"

namespace werkbank::pipeline {

struct StageContract {
  std::string name;  // "skin segmentation", "hand tracking", …
  StreamType input = StreamType::observations;
  StreamType output = StreamType::events;
  bool operator==(const StageContract&) const = default;
};

template <typename In, typename Out>
class Stage {
 public:
  using Input = In;
  using Output = Out;
  virtual ~Stage() = default;
  virtual StageContract contract() const = 0;
  // Consumes one input at time t (seconds) and returns what it produced, in order.
  virtual std::vector<Out> process(const In& input, double t) = 0;
};

}  // namespace werkbank::pipeline
