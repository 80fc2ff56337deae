// Integrated action recognition on a generated sequence with its symbolic scene (thesis
// Ch. 6.5): the actions, the picked objects, and the global hand contents around Connects.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/action_evaluation.hpp"
#include "werkbank/perception/actions/action_examples.hpp"
#include "werkbank/pipeline/symbolic_stages.hpp"
#include "werkbank/pipeline/workbench.hpp"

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

// The demo's sequence (validation person 202, sequence 1) as the symbolic layer takes what
// the recogniser saw, with no table camera: every action of its truth, in order, each part
// by its colour and type, the assembly in the hand that placed it.
void expect_demo_sequence(const std::vector<reasoning::ActionEvent>& events,
                          const std::string& all) {
  ASSERT_EQ(events.size(), 6u) << all;
  const reasoning::ActionKind kinds[] = {
      reasoning::ActionKind::pick, reasoning::ActionKind::pick,  reasoning::ActionKind::put,
      reasoning::ActionKind::pick, reasoning::ActionKind::screw, reasoning::ActionKind::place};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(events[i].kind, kinds[i]) << i << "\n" << all;
  EXPECT_EQ(events[0].hand, Hand::right) << all;
  EXPECT_EQ(events[0].subject, "red-round-bolt") << all;
  EXPECT_EQ(events[1].hand, Hand::left) << all;
  EXPECT_EQ(events[1].subject, "wood-bar5") << all;
  EXPECT_EQ(reasoning::describe(events[2].hands), "left: empty | right: [red-round-bolt wood-bar5]")
      << all;
  EXPECT_EQ(events[3].hand, Hand::left) << all;
  EXPECT_EQ(events[3].subject, "orange-rhomb-nut") << all;
  EXPECT_EQ(reasoning::describe(events[4].hands),
            "left: empty | right: (red-round-bolt wood-bar5 orange-rhomb-nut)")
      << all;
  EXPECT_EQ(events[5].hand, Hand::right) << all;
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
  expect_demo_sequence(events, all);
  EXPECT_EQ(reasoning::describe(stage.session().scene().hands), "left: empty | right: empty");
}

// The recogniser as a Workbench stage: trained models in WorkbenchOptions::actions, the
// hands and an objects stream as sources; what it recognises feeds the two-hand model
// (SymbolicStage::take_recognised) with no table camera at all.
TEST(ActionRecognition, WorkbenchRunsTheRecogniserOnHandsAndObjectsStreams) {
  const auto& t = trained();
  const std::string models = testing::TempDir() + "werkbank_workbench_action_models.json";
  {
    std::ofstream out(models);
    out << t.trajectories.to_json() << "\n";
  }
  pipeline::WorkbenchOptions options;
  options.memory = reasoning::PartMemoryOptions::unfiltered();
  options.actions.models = models;
  options.actions.samples = t.domain.samples;
  auto created = pipeline::Workbench::create(options);
  ASSERT_TRUE(created) << created.error().message;
  auto bench = std::make_unique<pipeline::Workbench>(std::move(created).value());
  // The demo's sequence (validation person 202, sequence 1), as the two streams a person
  // camera and its object recognition would deliver.
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(202, 2), 201);
  const auto scene = sim::generate_action_scene(seq, {}, 201);
  std::vector<pipeline::Packet> hands, objects;
  for (int f = 0; f < seq.frames(); ++f) {
    reasoning::Observation o;
    o.t = f / 25.0;
    o.stream = reasoning::StreamKind::objects;
    o.objects = scene.frames[static_cast<size_t>(f)];
    objects.push_back(std::move(o));
    hands.push_back(pipeline::ImageHands{f / 25.0,
                                         {{Hand::left, {seq.left[f][0], seq.left[f][1]}},
                                          {Hand::right, {seq.right[f][0], seq.right[f][1]}}}});
  }
  // The objects first: a frame's hands are seen in that frame's scene (ties go in the order
  // the sources were added).
  bench->add_source(
      pipeline::GeneratorSource::of("objects", pipeline::StreamType::observations, objects));
  bench->add_source(pipeline::GeneratorSource::of("hands", pipeline::StreamType::hands, hands));
  std::vector<reasoning::ActionEvent> events;
  bench->subscribe([&](const pipeline::WorkbenchEvent& e) {
    if (e.kind == pipeline::WorkbenchEvent::Kind::action) events.push_back(e.action);
  });
  ASSERT_TRUE(bench->run());
  std::string all;
  for (const auto& e : events) all += reasoning::describe(e) + " / " + e.reason + "\n";
  expect_demo_sequence(events, all);
  EXPECT_NE(events[0].reason.find("action recognition alone updates the hand states"),
            std::string::npos)
      << all;
  EXPECT_EQ(reasoning::describe(bench->scene().hands), "left: empty | right: empty");
}

TEST(ActionRecognition, WorkbenchRefusesUntrainedActionModels) {
  pipeline::WorkbenchOptions options;
  options.actions.models = data_file("gestures/construction_hands.json");
  auto bench = pipeline::Workbench::create(options);
  ASSERT_FALSE(bench);
  EXPECT_NE(bench.error().message.find("construction_hands.json is not trained"), std::string::npos)
      << bench.error().message;
}

// p. 100, `werkbank actions train --examples`: the training persons written as labelled
// example streams (hands + objects + label lines) and read back train the same trajectory
// models and Put/Screw references as training on the generator directly, and the models
// recognise a held-out sequence the same way.
TEST(ActionExamples, LabelledStreamsOfTheTrainingPersonsTrainTheSameModelsAsTheGenerator) {
  const auto& t = trained();
  eval::ActivityTrainingOptions train;  // as trained(): 3 persons x 4 sequences
  train.persons = 3;
  train.sequences_per_person = 4;
  std::vector<LabelledStream> streams;
  int connects = 0;
  for (const auto& g : eval::generated_training(train)) {
    auto text = eval::labelled_stream_text(g.sequence, g.scene, t.domain);
    ASSERT_TRUE(text) << text.error().message;
    std::istringstream in(*text);
    const std::string name = "p" + std::to_string(g.person) + "-s" + std::to_string(g.index);
    auto stream = read_labelled_stream(in, name, t.domain);
    ASSERT_TRUE(stream) << stream.error().message;
    EXPECT_EQ(stream->t.size(), static_cast<size_t>(g.sequence.frames())) << name;
    EXPECT_EQ(stream->children.size(), g.sequence.segments.size()) << name;
    EXPECT_EQ(stream->parents.size(), g.sequence.activities.size()) << name;
    for (const auto& p : stream->parents) connects += !p.connect.empty();
    streams.push_back(std::move(stream).value());
  }
  ASSERT_EQ(streams.size(), 12u);
  EXPECT_EQ(streams[0].source, "p1-s0");
  EXPECT_EQ(connects, 24);  // two Connects per sequence of p. 105
  // The first sequence's first labels: the right hand's Pick of a bolt.
  EXPECT_EQ(streams[0].parents[0].parent, "Pick");
  EXPECT_EQ(streams[0].parents[0].hand, "right");
  EXPECT_EQ(streams[0].children[0].child, "Pick down");
  EXPECT_EQ(streams[0].children[1].child, "Pick up");

  auto spec = GestureModelSet::load_file(t.domain.trajectories_file);
  ASSERT_TRUE(spec) << spec.error().message;
  auto from_files = train_from_labelled(*spec, t.domain, streams);
  ASSERT_TRUE(from_files) << from_files.error().message;
  EXPECT_EQ(from_files->to_json(), t.trajectories.to_json());
  EXPECT_EQ(from_files->connect.references.size(), 4u);  // Put, Screw L, Screw R, Screw LR

  // A held-out test person's sequence, recognised with both model sets.
  const auto seq = sim::generate_construction_sequence(sim::SimPerson::random(103, 2), 201);
  const auto scene = sim::generate_action_scene(seq, {}, 201);
  const auto recognise = [&](const GestureModelSet& models) {
    auto recogniser = ActionRecogniser::create(t.domain, models);
    EXPECT_TRUE(recogniser) << recogniser.error().message;
    std::string events;
    for (int f = 0; f < seq.frames(); ++f)
      for (const auto& a :
           recogniser.value().step(seq.left[f], seq.right[f], scene.frames[f], f / 25.0))
        events += a.action + " " + std::string(a.hand ? reasoning::to_string(*a.hand) : "-") + " " +
                  a.object + "\n";
    return events;
  };
  const std::string generated = recognise(t.trajectories);
  EXPECT_EQ(recognise(*from_files), generated);
  // Every action of the truth (pick o7; pick o11; connect; pick o12; connect; place), with the
  // right hands and parts.
  EXPECT_EQ(generated,
            "pick right o7\npick left o11\nconnect - o11+o7\npick left o12\n"
            "connect - o12+o11+o7\nplace right o12+o11+o7\n");
}
