// One tiny generated two-camera session through the whole Workbench (session_evaluation.hpp):
// concrete counts of true events, questions and seconds, and the measures they give.
#include "werkbank/eval/session_evaluation.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "werkbank/eval/activity_evaluation.hpp"

namespace werkbank::eval {
namespace {

std::filesystem::path trained_models() {
  const auto models = std::filesystem::path(::testing::TempDir()) / "session-eval-models.json";
  if (std::filesystem::exists(models)) return models;
  auto domain = perception::load_domain("construction").value();
  auto spec = perception::GestureModelSet::load_file(domain.models_file).value();
  std::ofstream(models) << train_construction_models(spec, domain, {}).value().to_json() << "\n";
  return models;
}

TEST(SessionEvaluation, OneTinySessionGivesConcreteNumbers) {
  const auto models = trained_models();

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
  // part memory's T_skip) and the place 0.2 s late. (With the object model before the bolt
  // heads' dark mark, the placed round bolt was read as a hexagon bolt and the place became a
  // `new`: one of two right.)
  EXPECT_EQ(s.truth_timeline, "pick red-round-bolt 1.56 s, place 3.88 s");
  EXPECT_EQ(s.detected_timeline, "pick red-round-bolt 2.72 s, place 4.08 s");
  EXPECT_EQ(s.matched_events, 2);
  EXPECT_DOUBLE_EQ(r.precision(), 1.0);
  EXPECT_DOUBLE_EQ(r.recall(), 1.0);
  EXPECT_FALSE(s.assembly_right);  // a single bolt is no assembly: nothing was stored
  // The table contents: the bolt lies there until the pick's frame 39 and again from the
  // place's frame 97, and every frame's contents are right. 77 images were recognised, whole:
  // the three tables (bolt, empty table, placed bolt) and, since the arms are drawn over the
  // table (issue 28), every frame of the two reaches, whose arm moves (3 before it).
  EXPECT_EQ(r.table_recognition, "whole");
  EXPECT_EQ(s.table_truth, 39 + r.frames - 97);
  EXPECT_EQ(s.table_matched, s.table_truth);
  EXPECT_EQ(s.table_found, s.table_truth);
  EXPECT_EQ(s.table_looked.images, 77);
  EXPECT_EQ(s.table_looked.whole_images, 77);
  EXPECT_DOUBLE_EQ(r.table_precision(), 1.0);
  EXPECT_DOUBLE_EQ(r.table_recall(), 1.0);
  const std::string table = format_session_report(r);
  EXPECT_NE(table.find("action precision                          1.000   2 of 2 detected"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("objects"), std::string::npos) << table;
}

// Events are matched with their hand (issue 28): of four detections the one pick into the
// wrong hand is not a match, so precision and recall are 3 of 4 instead of 4 of 4.
TEST(SessionEvaluation, APickIntoTheWrongHandIsNotAMatch) {
  using reasoning::ActionKind;
  using reasoning::Hand;
  auto event = [](double t, ActionKind kind, Hand hand, std::string subject) {
    reasoning::ActionEvent e;
    e.t = t;
    e.kind = kind;
    e.hand = hand;
    e.subject = std::move(subject);
    return e;
  };
  const std::vector<reasoning::ActionEvent> truth{
      event(1.0, ActionKind::pick, Hand::right, "red-round-bolt#1"),
      event(3.0, ActionKind::pick, Hand::left, "wood-bar3#2"),
      event(5.0, ActionKind::put, Hand::right, "red-round-bolt#1"),
      event(7.0, ActionKind::place, Hand::right, "(red-round-bolt#1 wood-bar3#2)")};
  auto detected = truth;
  for (auto& e : detected) e.t += 1.2;
  EXPECT_EQ(match_session_events(truth, detected, 2.0), 4);
  detected[0].hand = Hand::left;  // the two-hand model's rule, not the person's hand
  detected[1].hand = Hand::right;
  EXPECT_EQ(match_session_events(truth, detected, 2.0), 2);
  EXPECT_EQ(match_session_events(truth, detected, 2.0, false), 4);
  detected[1].hand = Hand::left;
  EXPECT_EQ(match_session_events(truth, detected, 2.0), 3);  // P = R = 0.75
  EXPECT_EQ(match_session_events(truth, detected, 0.5), 0);  // and time still counts
}

std::string latencies(const SessionOutcome& s) {
  std::string out;
  for (const auto& l : s.hand_latencies)
    out += std::string(reasoning::to_string(l.kind)) + " " + std::to_string(l.seconds) + "; ";
  return out;
}

// An identical table image is not recognised again (reuse_identical_table_frames): the same
// detections as recognising every image. With connect_at_once the Put's hands are right when
// the Connect is recognised, not only at the next table change.
TEST(SessionEvaluation, ReusedTableImagesGiveTheSameResultsAndTheHandLatencyIsMeasured) {
  SessionEvaluationOptions o;
  o.sessions = 1;
  o.level = sim::TableDifficulty::easy;
  o.persons = {301};
  o.plan = "pick red-round-bolt\npick wood-bar3\nput\n";
  o.gesture_models = trained_models();
  const auto reused = evaluate_sessions(o).value();
  o.reuse_identical_table_frames = false;
  const auto every = evaluate_sessions(o).value();
  ASSERT_EQ(reused.sessions.size(), 1u);
  ASSERT_EQ(every.sessions.size(), 1u);
  const auto& a = reused.sessions[0];
  const auto& b = every.sessions[0];
  EXPECT_EQ(a.detected_timeline, b.detected_timeline);
  EXPECT_EQ(a.seconds_right, b.seconds_right);
  EXPECT_EQ(a.answers_right, b.answers_right);
  EXPECT_EQ(latencies(a), latencies(b));
  // The chain on this session: both picks are found 1.16 s late (T_skip); the Put leaves no
  // table change behind it (and no Connect is recognised), so the detector never infers it.
  // (With the object model before the bolt heads' dark mark the round bolt was read as a
  // hexagon bolt and no pick's hands were ever right.)
  EXPECT_EQ(a.truth_timeline, "pick red-round-bolt 1.56 s, pick wood-bar3 3.88 s, put 7.56 s");
  EXPECT_EQ(a.detected_timeline, "pick red-round-bolt 2.72 s, pick wood-bar3 5.04 s");
  EXPECT_EQ(latencies(a), "pick 1.160000; pick 1.160000; put -1.000000; ");
  // Packets of "objects": the table images recognised — the first, after each pick, and every
  // frame of a reach, whose arm over the table moves (3 before the arms were drawn).
  long long recognised = 0, all = 0;
  for (const auto& st : reused.stages)
    if (st.stage == "objects") recognised = st.packets;
  for (const auto& st : every.stages)
    if (st.stage == "objects") all = st.packets;
  EXPECT_EQ(recognised, 78);
  EXPECT_EQ(all, every.frames);

  o.reuse_identical_table_frames = true;
  o.connect_at_once = true;
  const auto at_once = evaluate_sessions(o).value();
  // No Connect was recognised here, so connect_at_once changes nothing (the detector's own
  // test, RecognisedActions.WithConnectAtOnce…, shows what it does).
  EXPECT_EQ(at_once.sessions[0].detected_timeline, a.detected_timeline);
  EXPECT_EQ(latencies(at_once.sessions[0]), latencies(a));
}

}  // namespace
}  // namespace werkbank::eval
