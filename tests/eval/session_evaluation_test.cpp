// One tiny generated two-camera session through the whole Workbench (session_evaluation.hpp):
// concrete counts of true events, questions and seconds, and the measures they give.
#include "werkbank/eval/session_evaluation.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "werkbank/eval/activity_evaluation.hpp"

namespace werkbank::eval {
namespace {

TEST(SessionEvaluation, OneTinySessionGivesConcreteNumbers) {
  auto domain = perception::load_domain("construction").value();
  auto spec = perception::GestureModelSet::load_file(domain.models_file).value();
  const auto models = std::filesystem::path(::testing::TempDir()) / "session-eval-models.json";
  std::ofstream(models) << train_construction_models(spec, domain, {}).value().to_json() << "\n";

  SessionEvaluationOptions o;
  o.sessions = 1;
  o.level = sim::TableDifficulty::easy;
  o.persons = {301};
  o.plan = "pick red-round-bolt\nplace\n";
  o.gesture_models = models;
  const auto r = evaluate_sessions(o).value();
  ASSERT_EQ(r.sessions.size(), 1u);
  const auto& s = r.sessions[0];
  EXPECT_EQ(s.truth_events, 2);
  EXPECT_EQ(s.seconds, static_cast<int>(r.session_seconds));
  EXPECT_EQ(s.questions, 2 * static_cast<int>(r.session_seconds / 2));
  EXPECT_EQ(r.frames, static_cast<int>(std::lround(r.session_seconds * 25)));
  // What the chain gets on this session (easy level): both actions found, nothing else.
  EXPECT_EQ(s.detected_events, 2);
  EXPECT_EQ(s.matched_events, 2);
  EXPECT_DOUBLE_EQ(r.precision(), 1.0);
  EXPECT_DOUBLE_EQ(r.recall(), 1.0);
  const std::string table = format_session_report(r);
  EXPECT_NE(table.find("action precision                          1.000"), std::string::npos)
      << table;
  EXPECT_NE(table.find("objects"), std::string::npos) << table;
}

}  // namespace
}  // namespace werkbank::eval
