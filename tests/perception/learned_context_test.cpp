// Context areas learned from labelled recordings (learned_context.hpp) on a hand-made example
// whose answer is known.
#include "werkbank/perception/actions/learned_context.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "werkbank/core/data_files.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

// The right hand moves along +x at 2 px per frame (x = 20 + 2 f, y = 50) for 24 frames; one
// Pick of o5 labelled at the parent level over frames 0-19 (found children: Pick down over
// the first frames). To pin Pick down's steps the child is labelled too: frames 0-19. The
// object lies, per frame of Pick down, at the hand plus (r, θ) relative to the direction of
// motion: frames 6-11 (u in (0.3, 0.6], the domain's relative step 1) at θ = -20, -12, -4, 4,
// 12, 20 degrees and r = 30, 35, … 55 px; frames 12-19 (the absolute step 2) at r = 2, 3, … 9
// px, θ = 90 degrees.
// With `distractor`, a second cube o6 lies 3 px behind the hand (against its motion) in every
// frame.
std::string hand_made_stream(bool distractor = false) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"t":0,"stream":"label","end":0.8,"hand":"right","child":"Pick down","parent":"Pick","object":"o5"})"
    << "\n"
    << R"({"t":0,"stream":"label","end":0.96,"hand":"right","parent":"Pick","object":"o5"})"
    << "\n";
  for (int f = 0; f < 24; ++f) {
    const double t = f / 25.0, hx = 20 + 2 * f, hy = 50;
    double r = 60, theta = 0;
    if (f >= 6 && f <= 11) r = 30 + 5 * (f - 6), theta = -20 + 8 * (f - 6);
    if (f >= 12) r = 2 + (f - 12), theta = 90;
    const double a = theta * std::numbers::pi / 180;
    s << "{\"t\":" << t << ",\"stream\":\"objects\",\"objects\":[{\"id\":\"o5\",\"type\":\"cube\","
      << "\"x\":" << hx + r * std::cos(a) << ",\"y\":" << hy + r * std::sin(a) << "}";
    if (distractor)
      s << ",{\"id\":\"o6\",\"type\":\"cube\",\"x\":" << hx - 3 << ",\"y\":" << hy << "}";
    s << "]}\n";
    s << "{\"t\":" << t << ",\"stream\":\"hands\",\"hands\":[{\"hand\":\"left\",\"x\":10,\"y\":10},"
      << "{\"hand\":\"right\",\"x\":" << hx << ",\"y\":" << hy << "}]}\n";
  }
  return s.str();
}

struct Learned {
  ActionDomain domain;
  Result<LearnedContext> learned;
};

Learned learn(double coverage, bool distractor = false) {
  auto domain = ActionDomain::load(data_file("domains/construction/actions.json"));
  EXPECT_TRUE(domain) << domain.error().message;
  std::istringstream in(hand_made_stream(distractor));
  auto stream = read_labelled_stream(in, "hand-made.jsonl", *domain);
  EXPECT_TRUE(stream) << stream.error().message;
  ContextLearningOptions o;
  o.coverage = coverage;
  return {*domain, learn_context_areas(*domain, {*stream}, o)};
}

}  // namespace

TEST(LearnedContext, AllFramesGiveTheExtremeAnglesAndTheLargestDistance) {
  const auto [domain, learned] = learn(1.0);
  ASSERT_TRUE(learned) << learned.error().message;
  ASSERT_EQ(learned->areas.size(), 2u);
  const auto& relative = learned->areas[0];
  EXPECT_EQ(relative.child, "Pick down");
  EXPECT_EQ(relative.step, 1u);
  EXPECT_EQ(relative.frames, 6);
  EXPECT_EQ(relative.area.orientation, ContextOrientation::relative);
  EXPECT_NEAR(relative.area.alpha, -20.0, 1e-9);
  EXPECT_NEAR(relative.area.beta, 20.0, 1e-9);
  EXPECT_NEAR(relative.area.radius, 55.0, 1e-9);
  const auto& absolute = learned->areas[1];
  EXPECT_EQ(absolute.step, 2u);
  EXPECT_EQ(absolute.frames, 8);
  EXPECT_EQ(absolute.area.orientation, ContextOrientation::absolute);
  EXPECT_DOUBLE_EQ(absolute.area.alpha, -180.0);
  EXPECT_DOUBLE_EQ(absolute.area.beta, 180.0);
  EXPECT_NEAR(absolute.area.radius, 9.0, 1e-9);
  // In the domain the recogniser runs: the learned geometry in place of the hand-set 55 px
  // and 8 px, the irrelevant first step and the other children as they were.
  const auto& pick_down = learned->domain.children[0].context;
  EXPECT_NEAR(pick_down[1].area.radius, 55.0, 1e-9);
  EXPECT_NEAR(pick_down[1].area.alpha, -20.0, 1e-9);
  EXPECT_NEAR(pick_down[2].area.radius, 9.0, 1e-9);
  EXPECT_EQ(pick_down[0].importance, ContextImportance::irrelevant);
  EXPECT_EQ(describe(relative),
            "Pick down step 1: relative -20.0..20.0 deg, radius 55.0 px from 6 frames, another "
            "object inside in 0 % of them: needs context");
}

TEST(LearnedContext, CoverageTakesTheQuantilesAboutTheMeanAngle) {
  const auto [domain, learned] = learn(0.8);
  ASSERT_TRUE(learned) << learned.error().message;
  ASSERT_EQ(learned->areas.size(), 2u);
  // Six angles -20 … 20 (step 8): the quantiles 0.1 and 0.9 lie half a step inside the ends
  // (position 0.5 and 4.5 of 0..5): -16 and 16; distances 30 … 55: the quantile 0.8 at
  // position 4 is 50. Eight distances 2 … 9: position 5.6, 7.6.
  EXPECT_NEAR(learned->areas[0].area.alpha, -16.0, 1e-9);
  EXPECT_NEAR(learned->areas[0].area.beta, 16.0, 1e-9);
  EXPECT_NEAR(learned->areas[0].area.radius, 50.0, 1e-9);
  EXPECT_NEAR(learned->areas[1].area.radius, 7.6, 1e-9);
}

TEST(LearnedContext, BadOptionsAreNamed) {
  ContextLearningOptions o;
  o.coverage = 1.5;
  EXPECT_EQ(o.validate().error().message,
            "context learning coverage must be in (0, 1], got 1.500000");
}

// Which model needs context: the cube o6 3 px behind the hand lies inside the absolute 9 px area
// of Pick down's last step in all 8 frames (as often as the labelled o5): that step singles
// nothing out and becomes irrelevant. The relative area ahead of the hand never holds o6
// (it lies at 180 degrees to the motion) and keeps its context.
TEST(LearnedContext, AnAreaThatHoldsAnotherObjectAsOftenNeedsNoContext) {
  const auto [domain, learned] = learn(1.0, true);
  ASSERT_TRUE(learned) << learned.error().message;
  ASSERT_EQ(learned->areas.size(), 2u);
  EXPECT_DOUBLE_EQ(learned->areas[0].others, 0.0);
  EXPECT_TRUE(learned->areas[0].needed);
  EXPECT_DOUBLE_EQ(learned->areas[1].others, 1.0);
  EXPECT_FALSE(learned->areas[1].needed);
  const auto& pick_down = learned->domain.children[0].context;
  EXPECT_EQ(pick_down[1].importance, ContextImportance::necessary);
  EXPECT_EQ(pick_down[2].importance, ContextImportance::irrelevant);
  EXPECT_NE(describe(learned->areas[1]).find("another object inside in 100 % of them: no context"),
            std::string::npos)
      << describe(learned->areas[1]);
}

// The learned context saved with the models (the model file's context section) and read back
// into a fresh domain, as the recogniser does (action_model.hpp).
TEST(LearnedContext, TheSavedSectionPutsTheLearnedAreasInPlaceOfTheDomains) {
  const auto [domain, learned] = learn(1.0, true);
  ASSERT_TRUE(learned) << learned.error().message;
  auto loaded = GestureModelSet::load_file(data_file("gestures/construction_hands.json"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  GestureModelSet models = loaded.value();
  models.context = context_section(learned->domain, "1 labelled stream");
  auto reread = GestureModelSet::parse(models.to_json(), "models.json");
  ASSERT_TRUE(reread) << reread.error().message;
  ActionDomain taught = domain;
  ASSERT_TRUE(apply_context_section(taught, reread->context, "models.json"));
  const auto& pick_down = taught.children[0].context;
  ASSERT_EQ(pick_down.size(), 3u);
  EXPECT_DOUBLE_EQ(pick_down[1].area.radius, 55.0);
  EXPECT_NEAR(pick_down[1].area.alpha, -20.0, 1e-9);
  EXPECT_EQ(pick_down[1].area.orientation, ContextOrientation::relative);
  EXPECT_EQ(pick_down[1].type.kind, ContextTypeKind::any_object);
  EXPECT_EQ(pick_down[2].importance, ContextImportance::irrelevant);
  EXPECT_DOUBLE_EQ(pick_down[0].until, 0.3);
  EXPECT_TRUE(taught.children[1].context.empty());  // Pick up: no context
  EXPECT_EQ(taught.children[4].context[1].type.kind, ContextTypeKind::other_hand);
  EXPECT_DOUBLE_EQ(taught.factors.necessary, 2.0);
  // No section: the domain file's hand-set areas.
  ActionDomain untouched = domain;
  ASSERT_TRUE(apply_context_section(untouched, "", "models.json"));
  EXPECT_DOUBLE_EQ(untouched.children[0].context[2].area.radius, 8.0);
}

TEST(LearnedContext, ASectionOfAnotherDomainOrABadAreaIsNamed) {
  auto loaded = ActionDomain::load(data_file("domains/construction/actions.json"));
  ASSERT_TRUE(loaded) << loaded.error().message;
  ActionDomain domain = loaded.value();
  EXPECT_EQ(apply_context_section(domain, R"({"children":[{"name":"Pick sideways","context":[]}]})",
                                  "m.json")
                .error()
                .message,
            "m.json: context.children[0].name 'Pick sideways' is not a child model of domain "
            "construction (trained for another domain?)");
  EXPECT_EQ(
      apply_context_section(
          domain,
          R"({"children":[{"name":"Pick down","context":[{"until":1,"importance":"necessary","type":"X","radius":0}]}]})",
          "m.json")
          .error()
          .message,
      "m.json: context.children[0].context[0].radius must be > 0 for a necessary context");
  EXPECT_DOUBLE_EQ(domain.children[0].context[2].area.radius, 8.0);  // left as it was
}

// Issue 27 item 4: a minimal domain file names actions, hands and object types only; its
// children, trajectory spec and (from recordings) context steps are made and learned.
TEST(MinimalDomain, ActionsHandsAndObjectTypesAreEnough) {
  auto parsed = ActionDomain::parse(
      R"({"name":"kitchen","hands":["right"],"objects":["pot","shaker"],
          "actions":[{"name":"stir"},{"name":"salt","children":["reach","shake"]}]})",
      "kitchen.json", ".");
  ASSERT_TRUE(parsed) << parsed.error().message;
  const ActionDomain& d = *parsed;
  ASSERT_EQ(d.children.size(), 5u);
  EXPECT_EQ(d.children[0].name, "stir approach");
  EXPECT_EQ(d.children[2].trajectory, "stir leave");
  EXPECT_EQ(d.children[4].name, "salt shake");
  EXPECT_TRUE(d.children[0].context.empty());
  ASSERT_EQ(d.parents.size(), 2u);
  EXPECT_EQ(d.parents[1].action, "touch");
  EXPECT_EQ(d.parents[1].children, (std::vector<std::string>{"salt reach", "salt shake"}));
  EXPECT_FALSE(d.hands[0]);
  EXPECT_TRUE(d.hands[1]);
  EXPECT_TRUE(d.learn_context_steps);
  ASSERT_EQ(d.classifiers.size(), 1u);
  EXPECT_EQ(d.classifiers[0].types, (std::vector<std::string>{"pot", "shaker"}));
  auto spec = trajectory_spec(d);
  ASSERT_TRUE(spec) << spec.error().message;
  ASSERT_EQ(spec->children.size(), 5u);  // the right hand's only
  EXPECT_EQ(spec->children[0].name, "stir approach R");
  EXPECT_FALSE(spec->trained());
  EXPECT_EQ(
      ActionDomain::parse(R"({"name":"k","actions":[{"name":"a"}],"factors":{}})", "k.json", ".")
          .error()
          .message,
      "k.json: a minimal domain file (with \"actions\") has no \"factors\": it is learned "
      "from the recordings");
}

// The kitchen recordings of the guide's worked example: every child of stir gets a context on
// the pots, of salt on the shaker (the labelled objects' one type), learned from r1-r4.
TEST(MinimalDomain, TheContextStepsAndTheirTypesAreLearnedFromTheRecordings) {
  auto domain = ActionDomain::load(data_file("examples/kitchen/actions.json"));
  ASSERT_TRUE(domain) << domain.error().message;
  std::vector<LabelledStream> streams;
  for (int k = 1; k <= 4; ++k) {
    auto s = read_labelled_stream(
        data_file("examples/kitchen/r" + std::to_string(k) + ".jsonl").string(), *domain);
    ASSERT_TRUE(s) << s.error().message;
    streams.push_back(*s);
  }
  auto learned = learn_context_areas(*domain, streams, {});
  ASSERT_TRUE(learned) << learned.error().message;
  const auto& d = learned->domain;
  const auto& stir_act = d.children[static_cast<size_t>(d.child_index("stir act"))].context;
  ASSERT_EQ(stir_act.size(), 2u);
  EXPECT_EQ(stir_act[1].type.type, "pot");
  EXPECT_EQ(stir_act[1].importance, ContextImportance::necessary);
  EXPECT_GT(stir_act[1].area.radius, 5.0);
  EXPECT_LT(stir_act[1].area.radius, 30.0);  // the hand circles 7 px about the pot
  const auto& salt_act = d.children[static_cast<size_t>(d.child_index("salt act"))].context;
  EXPECT_EQ(salt_act[1].type.type, "shaker");
  // Leaving a pot, the area around the hand soon holds the other pot: no context there.
  const auto& stir_leave = d.children[static_cast<size_t>(d.child_index("stir leave"))].context;
  EXPECT_EQ(stir_leave[1].importance, ContextImportance::irrelevant);
}
