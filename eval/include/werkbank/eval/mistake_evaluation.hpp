#pragma once
// The evaluation of the dialog's mistake explanations in guided building (`werkbank eval
// mistakes`, docs/results.md, "The dialog"): generated construction plans (sim/'s session
// generator, without noise and without `new` steps) are stored as an assembly with its plan;
// a dialog guides a simulated person through it (pipeline::Conversation, events applied by
// the two-hand model); in each session one mistake of each kind is injected at a step where
// it can happen — a part of the right type in another colour, a part of another type, a misc
// part that belongs later on the same bolt, the nut part while a misc part is still due (the
// bolt would miss a part), picking the next part instead of putting an assembly aside (a
// step skipped), another assembly than the one the step picks up (wrong target), the due part
// taken with the hand that holds something or the assembly placed with the empty hand (wrong
// hand: the two-hand model refuses it, the guide explains the refusal). Per kind:
// injected, detected (the feedback names a mistake), the right kind, the right advice (it
// names what to take or do instead), and precision and recall of the kind over all feedback
// (a correct step flagged as a mistake counts against precision) — as Assembly101 and
// IndustReal report mistake detection.

#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::eval {

struct MistakeRow {
  std::string kind;      // wrong-colour, wrong-type, wrong-order, missing-part, …
  int injected = 0;      // sessions in which this mistake was made
  int detected = 0;      // … whose feedback named some mistake
  int right_kind = 0;    // … named this kind
  int right_advice = 0;  // … and said what to do instead
  int flagged = 0;       // feedback of any step that named this kind
  double precision() const { return flagged ? double(right_kind) / flagged : 1; }
  double recall() const { return injected ? double(right_kind) / injected : 1; }
};

struct MistakeEvaluation {
  int sessions = 0;
  std::vector<MistakeRow> rows;  // one per kind, in the order above
  int correct_steps = 0;         // steps done right, each answered by feedback
  int false_alarms = 0;          // … whose feedback named a mistake
  int completed = 0;             // sessions whose mistake-free run ended "you have built"
};

struct MistakeEvaluationOptions {
  int sessions = 200;  // >= 1
  unsigned seed = 1;   // of the first session
  Status validate() const;
};

Result<MistakeEvaluation> evaluate_mistakes(const MistakeEvaluationOptions& options);

// The table of docs/results.md.
std::string format_mistakes(const MistakeEvaluation& evaluation);

// `werkbank eval mistakes`: a line that says what is evaluated (written at once), then the
// evaluation's table on `out`.
Status write_mistake_evaluation(const MistakeEvaluationOptions& options, std::ostream& out);

}  // namespace werkbank::eval
