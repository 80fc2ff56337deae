#pragma once
// The evaluation of the symbolic action detection on generated sessions (`werkbank eval
// symbolic`, README "Symbolic action detection"): per noise level, the share of sessions
// whose detected action sequence equals the plan exactly, and the precision and recall of
// the detected actions against the plan (longest common subsequence matching), with and
// without the part memory's filtering.

#include <string>
#include <vector>

#include "werkbank/reasoning/part_memory.hpp"
#include "werkbank/reasoning/session_generator.hpp"

namespace werkbank::reasoning {

struct EvaluationScore {
  int sessions = 0;
  int exact = 0;      // detected sequence == plan
  long truth = 0;     // actions in the plans
  long detected = 0;  // actions detected (errors included)
  long matched = 0;   // LCS of the two sequences, summed
  double exact_share() const { return sessions ? double(exact) / sessions : 0; }
  double precision() const { return detected ? double(matched) / double(detected) : 1; }
  double recall() const { return truth ? double(matched) / double(truth) : 1; }
};

struct EvaluationRow {
  double level = 1;
  EvaluationScore filtered;    // the part memory with the given options
  EvaluationScore unfiltered;  // PartMemoryOptions::unfiltered()
};

// The detected comparable actions of one generated session (events at t >= start).
std::vector<TruthAction> detect_actions(const GeneratedSession& session,
                                        const PartMemoryOptions& memory);

// `sessions` random sessions per level, seeded with `seed` (the same sessions for both
// variants and, up to the noise, for every level).
std::vector<EvaluationRow> evaluate_symbolic(const std::vector<double>& levels, int sessions,
                                             unsigned seed, const GeneratorOptions& generator,
                                             const PartMemoryOptions& memory);

// The table of the README.
std::string format_evaluation(const std::vector<EvaluationRow>& rows);

}  // namespace werkbank::reasoning
