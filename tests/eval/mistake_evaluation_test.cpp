// The mistake evaluation on a small subset (docs/results.md's table runs `werkbank eval mistakes`):
// every kind is injected, and the stated targets hold — recall and precision >= 0.95 per
// kind, no correct step flagged, every mistake-free run completed.
#include <gtest/gtest.h>

#include "werkbank/eval/mistake_evaluation.hpp"

namespace werkbank::eval {
namespace {

TEST(MistakeEvaluation, EveryKindIsDetectedWithTheRightAdviceOnASmallSubset) {
  MistakeEvaluationOptions options;
  options.sessions = 30;
  auto e = evaluate_mistakes(options);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_EQ(e->sessions, 30);
  EXPECT_EQ(e->completed, 30);
  EXPECT_EQ(e->false_alarms, 0);
  ASSERT_EQ(e->rows.size(), 7u);
  for (const auto& row : e->rows) {
    SCOPED_TRACE(row.kind);
    EXPECT_GT(row.injected, 0);
    EXPECT_GE(row.recall(), 0.95);
    EXPECT_GE(row.precision(), 0.95);
    EXPECT_EQ(row.right_advice, row.right_kind);
  }
  EXPECT_NE(format_mistakes(*e).find("| wrong-colour | "), std::string::npos);
  EXPECT_NE(format_mistakes(*e).find("| wrong-hand | "), std::string::npos);
}

TEST(MistakeEvaluation, RefusesNoSessions) {
  MistakeEvaluationOptions options;
  options.sessions = 0;
  EXPECT_FALSE(evaluate_mistakes(options).ok());
}

}  // namespace
}  // namespace werkbank::eval
