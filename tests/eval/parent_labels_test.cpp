// Issue 27, item 1: parent-level labels are enough. Generated labelled streams with their child
// labels removed (find_child_segments cuts each parent at the hand's velocity minima) train
// models that recognise held-out generated sequences about as well as models trained from the
// child labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/eval/labelled_evaluation.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/perception/actions/learned_context.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

struct Streams {
  ActionDomain domain;
  std::vector<LabelledStream> children, parents;  // as labelled; child labels removed
};

// Persons 1-3 x 4 sequences of the generator's training set (seed 1), as labelled streams.
const Streams& streams() {
  static const Streams s = [] {
    Streams out;
    auto domain = ActionDomain::load(data_file("domains/construction/actions.json"));
    EXPECT_TRUE(domain) << domain.error().message;
    out.domain = *domain;
    eval::ActivityTrainingOptions train;
    train.persons = 3;
    train.sequences_per_person = 4;
    for (const auto& g : eval::generated_training(train)) {
      auto text = eval::labelled_stream_text(g.sequence, g.scene, out.domain);
      EXPECT_TRUE(text) << text.error().message;
      std::istringstream in(*text);
      auto stream = read_labelled_stream(in, "generated", out.domain);
      EXPECT_TRUE(stream) << stream.error().message;
      out.children.push_back(*stream);
      LabelledStream parents = *stream;
      parents.children.clear();
      out.parents.push_back(std::move(parents));
    }
    return out;
  }();
  return s;
}

eval::ActionReport recognised_by(const GestureModelSet& models,
                                 const ActionDomain& domain_in = streams().domain) {
  ActionDomain domain = domain_in;
  domain.samples = 1000;  // a small N keeps the test fast
  eval::ActionEvaluationOptions o;
  o.persons = 3;
  o.sequences_per_person = 2;
  o.compare_activities = false;
  return eval::evaluate_actions(domain, models, GestureModelSet{}, Domain{}, o);
}

}  // namespace

// Where a Pick or Place turns from down to up the hand is slowest; in a Connect the hands slow
// down before and while they join the parts, and the labelled Move away starts later than the
// slowest frame. Measured on the training persons 1-3 (the test recognises persons 101-103).
TEST(ParentLabels, FoundChildBoundariesLieNearTheLabelledOnes) {
  const auto& s = streams();
  std::map<bool, std::vector<double>> errors;  // by: a Connect's boundary
  for (size_t k = 0; k < s.parents.size(); ++k) {
    auto found = find_child_segments(s.parents[k], s.domain);
    ASSERT_TRUE(found) << found.error().message;
    ASSERT_EQ(found->children.size(), s.children[k].children.size());
    for (const auto& truth : s.children[k].children) {
      if (truth.child != "Pick up" && truth.child != "Place up" && truth.child != "Move away")
        continue;  // the second child's start is the boundary
      for (const auto& c : found->children)
        if (c.child == truth.child && c.hand == truth.hand && c.end == truth.end)
          errors[truth.child == "Move away"].push_back(std::abs(c.start - truth.start) * 25.0);
    }
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  ASSERT_EQ(errors[false].size(), 48u);  // 12 sequences x 4 Picks/Places
  ASSERT_EQ(errors[true].size(), 24u);   // x 2 Connects
  std::cout << "median boundary error: Pick/Place " << median(errors[false]) << " frames, Connect "
            << median(errors[true]) << " frames\n";
  // Measured: 1 frame and 10 frames.
  EXPECT_LE(median(errors[false]), 1.5);
  EXPECT_LE(median(errors[true]), 10.5);
}

TEST(ParentLabels, ModelsFromParentLabelsRecogniseAsWellAsFromChildLabels) {
  const auto& s = streams();
  auto spec = GestureModelSet::load_file(s.domain.trajectories_file);
  ASSERT_TRUE(spec) << spec.error().message;
  auto from_children = train_from_labelled(*spec, s.domain, s.children);
  ASSERT_TRUE(from_children) << from_children.error().message;
  auto from_parents = train_from_labelled(*spec, s.domain, s.parents);
  ASSERT_TRUE(from_parents) << from_parents.error().message;
  const auto a = recognised_by(*from_children), b = recognised_by(*from_parents);
  // Held-out persons 101-103 x 2 sequences (36 parents, 18 picks), N = 1000. Measured: from
  // child labels 33 of 36 parents (0.917), Pick/Place with the right label 0.875, 18 of 18
  // picked objects right; from parent labels 27 of 36 (0.750; the Connects lose most, their
  // found Move away starts too early), 0.917, 17 of 18.
  EXPECT_NEAR(a.parent_rate(), 33.0 / 36, 1e-9);
  EXPECT_EQ(a.picks, 18);
  EXPECT_EQ(a.picks_object, 18);
  // About as well: Pick/Place and the picked objects within 0.05 and one object; every parent
  // within 0.20.
  EXPECT_GE(b.pick_place_rate(), a.pick_place_rate() - 0.05);
  EXPECT_GE(b.picks_object, a.picks_object - 1);
  EXPECT_GE(b.parent_rate(), a.parent_rate() - 0.20);
  std::cout << "from child labels: parents " << a.parent_rate() << ", pick/place "
            << a.pick_place_rate() << ", picked object " << a.picks_object << " of " << a.picks
            << "; from parent labels: " << b.parent_rate() << ", " << b.pick_place_rate() << ", "
            << b.picks_object << " of " << b.picks << "\n";
}

// The context areas learned from the same parent-labelled streams (learned_context.hpp) in
// place of the domain's hand-set ones.
TEST(ParentLabels, LearnedContextAreasRecogniseHeldOutSequences) {
  const auto& s = streams();
  auto spec = GestureModelSet::load_file(s.domain.trajectories_file);
  ASSERT_TRUE(spec) << spec.error().message;
  auto models = train_from_labelled(*spec, s.domain, s.parents);
  ASSERT_TRUE(models) << models.error().message;
  auto learned = learn_context_areas(s.domain, s.parents, {});
  ASSERT_TRUE(learned) << learned.error().message;
  const auto a = recognised_by(*models), b = recognised_by(*models, learned->domain);
  for (const auto& area : learned->areas) std::cout << describe(area) << "\n";
  // Measured: Pick down's object ahead within -29.3..15.6 deg and 30.7 px while the hand
  // approaches (hand-set: -35..35, 55 px), within 6.4 px while it comes down (hand-set 8).
  ASSERT_EQ(learned->areas.size(), 5u);
  EXPECT_EQ(describe(learned->areas[0]),
            "Pick down step 1: relative -29.3..15.6 deg, radius 30.7 px from 223 frames, another "
            "object inside in 37 % of them: needs context");
  EXPECT_EQ(describe(learned->areas[1]),
            "Pick down step 2: absolute -180.0..180.0 deg, radius 6.4 px from 267 frames, another "
            "object inside in 3 % of them: needs context");
  // Held-out persons 101-103 (N = 1000), measured: hand-set areas 27 of 36 parents, Pick/Place
  // right 0.917, 17 of 18 objects; learned areas 27 of 36, 0.958, 18 of 18.
  EXPECT_GE(b.pick_place_rate(), a.pick_place_rate());
  EXPECT_GE(b.picks_object, a.picks_object);
  EXPECT_EQ(b.picks_object, 18);
  // Saved with the models (their context section), the domain file's areas give way to them.
  GestureModelSet saved = models.value();
  saved.context = context_section(learned->domain);
  const auto c = recognised_by(saved);
  EXPECT_EQ(c.picks_object, b.picks_object);
  EXPECT_DOUBLE_EQ(c.pick_place_rate(), b.pick_place_rate());
  EXPECT_DOUBLE_EQ(c.parent_rate(), b.parent_rate());
  std::cout << "hand-set areas: parents " << a.parent_rate() << ", pick/place "
            << a.pick_place_rate() << ", picked object " << a.picks_object << " of " << a.picks
            << "; learned: " << b.parent_rate() << ", " << b.pick_place_rate() << ", "
            << b.picks_object << " of " << b.picks << "\n";
}

// The F factors by leave-one-recording-out inside three training recordings
// (labelled_evaluation.hpp): every grid row is scored on the 3 held-out recordings' labels
// (3 x 6 actions, 3 x 3 picks with their object), the chosen one is the best row.
TEST(ParentLabels, TheFFactorsAreChosenByLeavingOneRecordingOut) {
  const auto& s = streams();
  auto spec = GestureModelSet::load_file(s.domain.trajectories_file);
  ASSERT_TRUE(spec) << spec.error().message;
  const std::vector<LabelledStream> three(s.parents.begin(), s.parents.begin() + 3);
  std::vector<std::string> said;
  auto choice = eval::choose_factors(s.domain, *spec, three, eval::default_factor_grid(), {},
                                     [&](const std::string& line) { said.push_back(line); });
  ASSERT_TRUE(choice) << choice.error().message;
  ASSERT_EQ(choice->grid.size(), 4u);
  double best = -1e9;
  for (const auto& row : choice->grid) {
    std::cout << eval::describe(row) << "\n";
    EXPECT_EQ(row.held_out.actions, 18);
    EXPECT_EQ(row.held_out.with_object, 9);
    EXPECT_LE(row.held_out.recognised, 18);
    best = std::max(best, row.held_out.score());
  }
  bool chosen_is_best = false;
  for (const auto& row : choice->grid)
    chosen_is_best |=
        row.factors.necessary == choice->chosen.necessary && row.held_out.score() == best;
  EXPECT_TRUE(chosen_is_best);
  EXPECT_EQ(said.size(), 4u);
  const std::vector<LabelledStream> two(s.parents.begin(), s.parents.begin() + 2);
  EXPECT_EQ(eval::choose_factors(s.domain, *spec, two, eval::default_factor_grid(), {},
                                 [](const std::string&) {})
                .error()
                .message,
            "choosing the F factors by leave-one-recording-out needs at least 3 labelled "
            "recordings, got 2");
}
