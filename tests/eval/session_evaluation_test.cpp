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
  // What the chain gets on this session (easy level): the pick is found 1.2 s late (the
  // part memory's T_skip), and the placed round bolt is read as a hexagon bolt, so the place
  // becomes a `new` — one of two right, one of two found.
  EXPECT_EQ(s.truth_timeline, "pick red-round-bolt 1.56 s, place 3.88 s");
  EXPECT_EQ(s.detected_timeline, "pick red-round-bolt 2.72 s, new red-hexagon-bolt 4.08 s");
  EXPECT_EQ(s.matched_events, 1);
  EXPECT_DOUBLE_EQ(r.precision(), 0.5);
  EXPECT_DOUBLE_EQ(r.recall(), 0.5);
  EXPECT_FALSE(s.assembly_right);  // nothing was stored
  const std::string table = format_session_report(r);
  EXPECT_NE(table.find("action precision                          0.500   1 of 2 detected"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("objects"), std::string::npos) << table;
}

}  // namespace
}  // namespace werkbank::eval
