// Evaluations: generated construction sequences (Table 5.1, Put/Screw) and the shared real
// trajectory sets against the $1 and 1-NN baselines. Skip with a message when shared data is
// absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/eval/gesture_evaluation.hpp"
#include "werkbank/sim/activity_generator.hpp"

using namespace werkbank::perception;
using namespace werkbank::eval;

namespace {
const Domain& construction() {
  static const Domain d = load_domain("construction").value();
  return d;
}
// Models trained on 3 generated persons x 4 sequences (quicker than docs/results.md's 5 x 12).
werkbank::Result<GestureModelSet> small_models() {
  auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/construction.json"));
  if (!spec) return spec.error();
  ActivityTrainingOptions train;
  train.persons = 3;
  train.sequences_per_person = 4;
  return train_construction_models(*spec, construction(), train);
}
}  // namespace

TEST(ActivityRecognition, GeneratedSequenceIsRecognised) {
  auto models = small_models();
  ASSERT_TRUE(models) << models.error().message;
  EXPECT_EQ(models->children[0].examples, 3 * 4 * 2);  // two Pick/Place L per sequence
  EXPECT_EQ(models->connect.references.size(), 4u);
  models.value().parameters.samples = 1000;
  ActivityEvaluationOptions eval;
  eval.persons = 1;
  eval.sequences_per_person = 1;
  const auto report = evaluate_activities(*models, construction(), eval);
  EXPECT_EQ(report.sequences, 1);
  int total = 0;
  for (const auto& p : report.parents) total += p.total;
  EXPECT_EQ(total, 6);  // 6 parent models of 12 child models
  // All six are recognised (1000 samples, models of 3 persons); one miss is the margin.
  EXPECT_GE(report.parent_rate(), 5.0 / 6) << format_report(report);
}

// The domain gives every parent recognition its hand and action, and its Put/Screw type; a
// domain without the post-processor leaves Connects unrefined (the engine knows no baufix).
TEST(ActivityRecognition, TheDomainSaysWhatARecognitionMeans) {
  auto models = small_models();
  ASSERT_TRUE(models) << models.error().message;
  const auto seq = werkbank::sim::generate_construction_sequence(
      werkbank::sim::SimPerson::random(150, 4), 4, "Screw R");
  auto run = [&](const Domain& domain) {
    ActivityRecogniser recogniser(*models, domain);
    std::vector<werkbank::reasoning::ActivityObservation> out;
    for (int f = 0; f < seq.frames(); ++f)
      for (const auto& e : recogniser.step(seq.left[f], seq.right[f], f / 25.0))
        if (e.recognition.is_parent) out.push_back(e.activity);
    return out;
  };
  const auto with = run(construction());
  ASSERT_EQ(with.size(), 6u);
  EXPECT_EQ(with[0].model, "Pick/Place R");
  EXPECT_EQ(with[0].hand, werkbank::reasoning::Hand::right);
  EXPECT_EQ(with[0].action, "pick_or_place");
  EXPECT_EQ(with[1].hand, werkbank::reasoning::Hand::left);
  EXPECT_EQ(with[2].model, "Connect");
  EXPECT_FALSE(with[2].hand.has_value());
  EXPECT_EQ(with[2].action, "connect");
  EXPECT_EQ(with[2].connect, "Put");
  EXPECT_EQ(with[4].connect, "Screw R");
  EXPECT_GT(with[0].p_end, models->recognition_threshold());
  auto bare = Domain::parse(R"({"name":"bare","models":"construction.json","activities":[]})",
                            "bare.json", werkbank::data_file("gestures"));
  ASSERT_TRUE(bare) << bare.error().message;
  const auto without = run(*bare);
  ASSERT_EQ(without.size(), 6u);
  EXPECT_EQ(without[2].model, "Connect");
  EXPECT_EQ(without[2].connect, "");
  EXPECT_EQ(without[2].action, "");
  EXPECT_FALSE(without[0].hand.has_value());
}

TEST(ActivityEvaluation, ThirtySixSequencesOfSixUnseenPersons) {
  auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/construction.json"));
  ASSERT_TRUE(spec) << spec.error().message;
  auto models = train_construction_models(*spec, construction(), {});
  ASSERT_TRUE(models) << models.error().message;
  const auto report = evaluate_activities(*models, construction(), {});
  std::cout << format_report(report);
  EXPECT_EQ(report.sequences, 36);
  EXPECT_GE(report.parent_rate(), 0.95);  // docs/results.md's target
  // docs/results.md's measured 99.5 % (215 of 216), with a margin of 4 parent models.
  EXPECT_GE(report.parent_rate(), 211.0 / 216);
  EXPECT_EQ(report.connect_correct, report.connects_recognised);
}

namespace {
std::vector<TrajectoryExample> subset(const std::vector<TrajectoryExample>& all,
                                      const std::vector<std::string>& subjects, int every = 1) {
  std::vector<TrajectoryExample> out;
  int k = 0;
  for (const auto& e : all)
    if (std::find(subjects.begin(), subjects.end(), e.subject) != subjects.end() &&
        k++ % every == 0)
      out.push_back(e);
  return out;
}
}  // namespace

TEST(TrajectoryEvaluation, DollarLogsAgainstTheDollarRecogniser) {
  const auto dir = werkbank::shared_data_directory() / "trajectories" / "dollar1";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared data missing: " << dir;
  auto all = import_dollar1(dir);
  ASSERT_TRUE(all) << all.error().message;
  EXPECT_EQ(all->size(), 5280u);
  // A reduced run of docs/results.md's (every 3rd training example, every 10th test example:
  // 240 tests); docs/results.md's full run gives Condensation 0.984, $1 0.976, 1-NN 0.989.
  // Margin 0.03 for the smaller sample (one test example is 0.004).
  const auto train = subset(*all, {"s02", "s03", "s04", "s05", "s06"}, 3);
  const auto test = subset(*all, {"s07", "s08", "s09", "s10", "s11"}, 10);
  auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/one_hand.json"));
  ASSERT_TRUE(spec) << spec.error().message;
  auto models = train_from_examples(*spec, train);
  ASSERT_TRUE(models) << models.error().message;
  EXPECT_EQ(models->parents.size(), 16u);
  const auto ours = evaluate_condensation(*models, test);
  const auto dollar = evaluate_dollar(train, test);
  const auto nearest = evaluate_nearest_neighbour(train, test);
  std::cout << "condensation " << ours.accuracy() << "  $1 " << dollar.accuracy() << "  1-NN "
            << nearest.accuracy() << "\n";
  EXPECT_EQ(ours.total, 240);
  EXPECT_GT(ours.accuracy(), 0.984 - 0.03);
  EXPECT_GT(dollar.accuracy(), 0.976 - 0.03);
  EXPECT_GT(nearest.accuracy(), 0.989 - 0.03);
}

// docs/results.md's run itself (the authors' split, 208 test examples; deterministic): its
// numbers with a margin of 0.02 (4 test examples), and its target, Condensation above both
// baselines.
TEST(TrajectoryEvaluation, MidairAuthorsSplitAgainstTheDollarRecogniser) {
  const auto dir = werkbank::shared_data_directory() / "trajectories" / "midair";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared data missing: " << dir;
  auto all = import_midair(dir);
  ASSERT_TRUE(all) << all.error().message;
  std::vector<TrajectoryExample> train, test;
  for (const auto& e : *all) {
    if (e.extra.at("split") == "train") train.push_back(e);
    if (e.extra.at("split") == "test") test.push_back(e);
  }
  EXPECT_EQ(train.size(), 5u * 26u);
  EXPECT_EQ(test.size(), 208u);
  auto spec = GestureModelSet::load_file(werkbank::data_file("gestures/one_hand.json"));
  ASSERT_TRUE(spec) << spec.error().message;
  auto models = train_from_examples(*spec, train);
  ASSERT_TRUE(models) << models.error().message;
  const auto ours = evaluate_condensation(*models, test);
  const auto dollar = evaluate_dollar(train, test);
  const auto nearest = evaluate_nearest_neighbour(train, test);
  std::cout << "condensation " << ours.accuracy() << "  $1 " << dollar.accuracy() << "  1-NN "
            << nearest.accuracy() << "\n";
  EXPECT_GT(ours.accuracy(), 0.875 - 0.02);
  EXPECT_GT(dollar.accuracy(), 0.726 - 0.02);
  EXPECT_GT(nearest.accuracy(), 0.841 - 0.02);
  EXPECT_GT(ours.accuracy(), dollar.accuracy());
  EXPECT_GT(ours.accuracy(), nearest.accuracy());
}
