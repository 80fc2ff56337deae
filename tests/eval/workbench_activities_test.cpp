// Recognised activities reach the symbolic layer through the Workbench: models trained on
// sim/'s generated persons (eval/activity_evaluation.hpp), the hands of an unseen person at
// the Workbench's hands boundary, the activity stage giving each recognised parent model its
// meaning from the construction domain (data/domains/construction/domain.json), the symbolic layer
// listing what it took.
#include <gtest/gtest.h>

#include <fstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/activity_evaluation.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::eval {
namespace {

TEST(WorkbenchActivities, TrainedModelsTurnAPersonsHandsIntoActivitiesWithTheirHands) {
  auto domain = perception::load_domain("construction");
  ASSERT_TRUE(domain) << domain.error().message;
  auto spec = GestureModelSet::load_file(domain->models_file);
  ASSERT_TRUE(spec) << spec.error().message;
  ActivityTrainingOptions train;
  train.persons = 3;
  train.sequences_per_person = 4;
  auto models = train_construction_models(*spec, *domain, train);
  ASSERT_TRUE(models) << models.error().message;
  models.value().parameters.samples = 1000;
  const std::string file = testing::TempDir() + "werkbank_workbench_activities_models.json";
  {
    std::ofstream out(file);
    out << models->to_json();
  }
  pipeline::WorkbenchOptions options;
  options.person_camera.gesture_models = file;
  auto workbench = pipeline::Workbench::create(options).value();
  std::vector<reasoning::ActivityObservation> activities;
  workbench.subscribe([&](const pipeline::WorkbenchEvent& e) {
    if (e.kind == pipeline::WorkbenchEvent::Kind::activity) activities.push_back(e.activity);
  });
  const auto sequence = sim::generate_construction_sequence(sim::SimPerson::random(101, 2), 7);
  for (int f = 0; f < sequence.frames(); ++f) {
    const auto& left = sequence.left[static_cast<size_t>(f)];
    const auto& right = sequence.right[static_cast<size_t>(f)];
    ASSERT_TRUE(workbench
                    .push(pipeline::ImageHands{f / sequence.frame_rate,
                                               {{reasoning::Hand::left, {left[0], left[1]}},
                                                {reasoning::Hand::right, {right[0], right[1]}}}})
                    .ok());
  }
  EXPECT_TRUE(workbench.problems().empty());
  // Every parent model of the sequence, in order, with its Put/Screw type (ground truth).
  ASSERT_EQ(activities.size(), sequence.activities.size());
  for (size_t i = 0; i < activities.size(); ++i) {
    EXPECT_EQ(activities[i].model, sequence.activities[i].parent) << i;
    EXPECT_EQ(activities[i].connect, sequence.activities[i].connect_type) << i;
  }
  for (const auto& a : activities) {
    if (a.model == "Pick/Place L") {
      EXPECT_EQ(a.hand, reasoning::Hand::left);
    }
    if (a.model == "Pick/Place R") {
      EXPECT_EQ(a.hand, reasoning::Hand::right);
    }
    if (a.model == "Connect") {
      EXPECT_FALSE(a.hand.has_value());
      EXPECT_EQ(a.action, "connect");
    } else {
      EXPECT_EQ(a.action, "pick_or_place");
    }
    EXPECT_GT(a.p_end, 0);
  }
  EXPECT_EQ(workbench.snapshot().activities.size(), activities.size());
}

}  // namespace
}  // namespace werkbank::eval
