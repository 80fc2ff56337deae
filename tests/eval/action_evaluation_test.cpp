// Integrated action recognition on a generated sequence with its symbolic scene (thesis
// Ch. 6.5): the actions, the picked objects, and the global hand contents around Connects.
#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"

using namespace werkbank;
using namespace werkbank::perception;

namespace {

struct Trained {
  ActionDomain domain;
  GestureModelSet trajectories;
};

const Trained& trained() {
  static const Trained t = [] {
    auto domain = ActionDomain::load(data_file("domains/construction/actions.json"));
    EXPECT_TRUE(domain) << domain.error().message;
    auto spec = GestureModelSet::load_file(domain->trajectories_file);
    EXPECT_TRUE(spec) << spec.error().message;
    eval::ActivityTrainingOptions train;
    train.persons = 3;
    train.sequences_per_person = 4;
    auto models = eval::train_hand_trajectories(*spec, train);
    EXPECT_TRUE(models) << models.error().message;
    Trained out{*domain, *models};
    out.domain.samples = 1000;  // a small N keeps the test fast
    return out;
  }();
  return t;
}

}  // namespace

TEST(HandExamples, TwoHandChildModelsGiveOneExamplePerHand) {
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(1, 1), 7);
  const auto examples = eval::hand_examples(seq);
  int approach_l = 0, approach_r = 0, down_l = 0;
  for (const auto& e : examples) {
    approach_l += e.label == "Approach L";
    approach_r += e.label == "Approach R";
    down_l += e.label == "Hand down L";
    ASSERT_FALSE(e.frames.empty());
    EXPECT_EQ(e.frames[0].size(), 2u);
  }
  // The test sequence of p. 105: 2 Connects, 2 Pick/Place with the left hand.
  EXPECT_EQ(approach_l, 2);
  EXPECT_EQ(approach_r, 2);
  EXPECT_EQ(down_l, 2);
}

TEST(ActionScene, PicksHaveSameTypePartsWithinReach) {
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(101, 2), 200);
  const auto scene = sim::generate_action_scene(seq, {}, 200);
  ASSERT_EQ(scene.truth.size(), seq.activities.size());
  std::vector<std::string> actions;
  for (const auto& t : scene.truth) actions.push_back(t.action);
  EXPECT_EQ(actions,
            (std::vector<std::string>{"pick", "pick", "connect", "pick", "connect", "place"}));
  for (const auto& t : scene.truth) {
    if (t.action != "pick") continue;
    int same = 0;
    for (const auto& p : scene.parts) same += p.type == t.type;
    EXPECT_GE(same, 2) << t.type;
    EXPECT_LE(same, 4) << t.type;
  }
}

TEST(ActionRecognition, UnknownHandContentsAfterConnectAreResolvedByTheNextPickOrPlace) {
  const auto& t = trained();
  auto created = ActionRecogniser::create(t.domain, t.trajectories);
  ASSERT_TRUE(created) << created.error().message;
  auto recogniser = std::make_unique<ActionRecogniser>(std::move(created).value());
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(101, 2), 200);
  const auto scene = sim::generate_action_scene(seq, {}, 200);
  std::vector<RecognisedAction> actions;
  // The hand contents after each action.
  std::vector<std::array<HandContents, 2>> after;
  bool connected = false, checked = false;
  for (int f = 0; f < seq.frames() && !checked; ++f) {
    for (auto& a : recogniser->step(seq.left[f], seq.right[f], scene.frames[f], f / 25.0)) {
      const std::array<HandContents, 2> now{recogniser->contents(Hand::left),
                                            recogniser->contents(Hand::right)};
      if (a.action == "connect" && !connected) {
        connected = true;
        // p. 111: after the ConnectXX both GHCs are unknown; the connected parts are what the
        // two hands held, named left first.
        EXPECT_EQ(now[0].state, HoldingState::unknown);
        EXPECT_EQ(now[1].state, HoldingState::unknown);
        ASSERT_GE(after.size(), 2u);
        EXPECT_EQ(a.object, after.back()[0].object + "+" + after.back()[1].object);
      } else if (connected && (a.action == "pick" || a.action == "place")) {
        // The next Pick or Place resolves both: a Pick shows that the other hand holds the
        // connected parts, a Place that this hand held them and the other is empty.
        const auto me = static_cast<size_t>(*a.hand), other = 1 - me;
        EXPECT_NE(now[0].state, HoldingState::unknown);
        EXPECT_NE(now[1].state, HoldingState::unknown);
        if (a.action == "pick") {
          EXPECT_EQ(now[me].state, HoldingState::holding);
          EXPECT_EQ(now[me].object, a.object);
          EXPECT_EQ(now[other].state, HoldingState::holding);
          EXPECT_EQ(now[other].type, "assembly");
          EXPECT_NE(a.reason.find("hand holds"), std::string::npos) << a.reason;
        } else {
          EXPECT_EQ(now[me].state, HoldingState::empty);
          EXPECT_EQ(now[other].state, HoldingState::empty);
          EXPECT_EQ(a.type, "assembly");
          EXPECT_NE(a.reason.find("this hand held the connected parts"), std::string::npos)
              << a.reason;
        }
        checked = true;
      }
      after.push_back(now);
      actions.push_back(std::move(a));
    }
  }
  EXPECT_TRUE(connected);
  EXPECT_TRUE(checked);
  // The first two actions are the picks of p. 105's sequence with the right hands.
  ASSERT_GE(actions.size(), 2u);
  EXPECT_EQ(actions[0].action, "pick");
  EXPECT_EQ(actions[0].hand, Hand::right);
  EXPECT_EQ(actions[1].action, "pick");
  EXPECT_EQ(actions[1].hand, Hand::left);
}

// p. 134-135: with no table camera, the recognised actions alone update the symbolic layer's
// hand states (pipeline::SymbolicStage, the rule of ActionDetector::take_recognised), so the
// hands' contents are known by colour and type from the person camera's objects.
TEST(ActionRecognition, RecognisedActionsFeedTheSymbolicStagesHandStates) {
  const auto& t = trained();
  auto created = ActionRecogniser::create(t.domain, t.trajectories);
  ASSERT_TRUE(created) << created.error().message;
  auto recogniser = std::make_unique<ActionRecogniser>(std::move(created).value());
  // The demo's sequence: validation person 202, sequence 1 (seed 2).
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(202, 2), 201);
  const auto scene = sim::generate_action_scene(seq, {}, 201);
  pipeline::SymbolicStage stage(reasoning::PartMemoryOptions::unfiltered());
  std::vector<reasoning::ActionEvent> events;
  const auto keep = [&](const std::vector<pipeline::WorkbenchEvent>& out) {
    for (const auto& e : out) events.push_back(e.action);
  };
  std::vector<std::string> recognised;
  std::vector<reasoning::SceneObject> seen;  // every object as last seen
  for (int f = 0; f < seq.frames(); ++f) {
    for (const auto& o : scene.frames[f]) {
      auto same =
          std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.id == o.id; });
      if (same == seen.end())
        seen.push_back(o);
      else
        *same = o;
    }
    reasoning::Observation frame;
    frame.t = f / 25.0;
    keep(stage.process(frame, frame.t));
    for (const auto& a : recogniser->step(seq.left[f], seq.right[f], scene.frames[f], frame.t)) {
      recognised.push_back(to_json_line(a));
      if (auto h = to_hand_action(a, seen)) keep(stage.take_recognised(*h));
    }
  }
  reasoning::Observation end;
  end.t = 100;
  keep(stage.process(end, end.t));
  std::string all;
  for (const auto& e : events) all += reasoning::describe(e) + "\n";
  for (const auto& r : recognised) all += r + "\n";
  ASSERT_GE(events.size(), 3u) << all;
  EXPECT_EQ(events[0].kind, reasoning::ActionKind::pick) << all;
  EXPECT_EQ(events[0].hand, Hand::right) << all;
  EXPECT_EQ(events[0].subject, "red-round-bolt") << all;
  EXPECT_EQ(events[1].kind, reasoning::ActionKind::pick) << all;
  EXPECT_EQ(events[1].hand, Hand::left) << all;
  EXPECT_EQ(events[1].subject, "wood-bar5") << all;
  EXPECT_EQ(events[2].kind, reasoning::ActionKind::put) << all;
  EXPECT_EQ(reasoning::describe(events[2].hands), "left: empty | right: [red-round-bolt wood-bar5]")
      << all;
  // The recogniser sees the left hand place the assembly that Fig. 2.12's convention had put
  // into the bolt's (right) hand: the recognised hand decides.
  ASSERT_EQ(events.size(), 5u) << all;
  EXPECT_EQ(events[3].kind, reasoning::ActionKind::place) << all;
  EXPECT_EQ(events[3].hand, Hand::left) << all;
  EXPECT_EQ(events[3].subject, "[red-round-bolt wood-bar5]") << all;
  EXPECT_NE(events[3].reason.find("action recognition saw the left hand place it"),
            std::string::npos)
      << all;
  EXPECT_EQ(reasoning::describe(events[3].hands), "left: empty | right: empty") << all;
  // The last reach is taken for a Pick of a socket (the truth: the left hand picks a rhomb-nut;
  // Table 6.2's errors carry over), a label the catalogue does not parse: an unknown content.
  const auto& right = stage.session().scene().hands[1];
  EXPECT_EQ(right.kind, reasoning::HandKind::unknown) << all;
  EXPECT_EQ(right.notation, "wood-socket") << all;
  EXPECT_EQ(right.id, "o13") << all;
}
