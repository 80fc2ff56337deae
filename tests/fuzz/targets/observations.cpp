// Observation streams (reasoning/observation.hpp, docs/streams.md): every non-blank line is
// an observation or a problem, the problems are capped with one summary, and a valid observation
// prints to a line that reads back the same.
#include <sstream>

#include "../fuzz_target.hpp"
#include "werkbank/core/json_lines.hpp"
#include "werkbank/reasoning/observation.hpp"

using namespace werkbank;

WERKBANK_FUZZ_TARGET(observations) {
  std::istringstream in{std::string(input)};
  const auto stream = reasoning::read_observations(in, "fuzz.jsonl");
  FUZZ_CHECK(stream.problems.size() <= core::kProblemsShown + 1);
  if (stream.observations.empty() && !stream.problems.empty()) FUZZ_CHECK(!stream.verdict.ok());
  if (!stream.observations.empty()) FUZZ_CHECK(stream.verdict.ok());
  for (const auto& o : stream.observations) {
    const std::string line = reasoning::to_json_line(o);
    auto again = reasoning::parse_observation_line(line);
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(reasoning::to_json_line(*again) == line);
  }
}
