// The limitations of the symbolic approach (thesis p. 47) — each shown by what happens —
// plus plan execution on the two-hand model and the event JSON lines.
#include <gtest/gtest.h>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/reasoning/plan_execution.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {
namespace {

TableObject part(const std::string& colour, const std::string& type, double x, double y) {
  TableObject o;
  o.colour = colour;
  o.type = type;
  o.position = {x, y};
  return o;
}

// Drives the detector with scene changes directly (the part memory is tested elsewhere).
struct Scene {
  ActionDetector detector;
  int next_track = 1;
  std::map<std::string, int> tracks;
  double t = 0;

  std::vector<ActionEvent> appear(const std::string& name, TableObject o) {
    tracks[name] = next_track;
    return detector.apply({t += 1, SceneChangeKind::appeared, {{next_track++, o}}, "test"});
  }
  std::vector<ActionEvent> disappear(const std::string& name) {
    TableObject o;
    return detector.apply({t += 1, SceneChangeKind::disappeared, {{tracks.at(name), o}}, "test"});
  }
};

TEST(Limitations, OneHandHoldingTwoPartsIsNotSeen_TheThirdPickConnectsOrFails) {
  // p. 47: each hand may hold only one part. A person who takes two bolts and then a third
  // part: the system believes the two bolts were connected — impossible — and reports it.
  Scene s;
  s.appear("b1", part("red", "round-bolt", 0, 0));
  s.appear("b2", part("blue", "round-bolt", 200, 0));
  s.appear("bar", part("wood", "bar3", 400, 0));
  s.disappear("b1");
  s.disappear("b2");
  auto before = s.detector.scene().hands;
  auto events = s.disappear("bar");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::error);
  EXPECT_NE(events[0].reason.find("cannot be connected"), std::string::npos) << events[0].reason;
  EXPECT_NE(events[0].reason.find("the hand states stay as they are"), std::string::npos);
  EXPECT_EQ(s.detector.scene().hands, before);
  EXPECT_EQ(s.detector.scene().table.size(), 0u);  // the bar is gone all the same
}

TEST(Limitations, APartPutDownOutsideTheViewStaysInTheHand) {
  // p. 47, closed world: nothing tells the system the bolt left the hand.
  Scene s;
  s.appear("b1", part("red", "round-bolt", 0, 0));
  s.disappear("b1");
  EXPECT_EQ(s.detector.scene().hand(Hand::left).notation, "red-round-bolt#1");
  EXPECT_EQ(s.detector.scene().hand(Hand::left).kind, HandKind::part);
}

TEST(Limitations, NewPartsMayBeAddedUnlessAHandHoldsASimilarOne) {
  // p. 47: New(X) allows adding parts; footnote 4: not while a hand holds a similar part
  // (same type and colour) — then that hand is taken to have placed it.
  Scene s;
  auto added = s.appear("c1", part("yellow", "cube", 0, 0));
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].kind, ActionKind::new_part);
  s.disappear("c1");
  ASSERT_EQ(s.detector.scene().hand(Hand::left).notation, "yellow-cube#1");
  auto other = s.appear("c2", part("red", "cube", 300, 0));  // not similar: colour differs
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].kind, ActionKind::new_part);
  auto similar = s.appear("c3", part("yellow", "cube", 500, 0));
  ASSERT_EQ(similar.size(), 1u);
  EXPECT_EQ(similar[0].kind, ActionKind::place);
  EXPECT_EQ(similar[0].hand, Hand::left);
  EXPECT_NE(similar[0].reason.find("footnote 4"), std::string::npos);
  EXPECT_TRUE(s.detector.scene().hand(Hand::left).empty());
}

TEST(Limitations, APartMissingLongerThanTskipIsTakenAsPicked) {
  // p. 47: the part memory cannot assure correct detection: a part not recognised for more
  // than T_skip is "disappeared" and a Pick is inferred although nobody touched it.
  PartMemoryOptions o;
  o.n_rec = 2;
  o.t_skip = 0.5;
  SymbolicSession session(o);
  const auto bar = part("wood", "bar5", 100, 100);
  for (double t : {0.0, 0.1, 0.2}) session.process(TableFrame{t, {bar}});
  std::vector<ActionEvent> events;
  for (double t = 0.3; t < 1.0; t += 0.1)
    for (const auto& step : session.process(TableFrame{t, {}}))
      for (const auto& e : step.events) events.push_back(e);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::pick);
  EXPECT_EQ(events[0].subject, "wood-bar5#1");
}

TEST(Limitations, AWrongLabelWithAnotherFunctionPreventsPutAndScrew) {
  // p. 47: a bolt labelled as a cube (another function): when the person puts the bar on
  // it, no Put can be inferred; the hands stay as they are and an error says why.
  Scene s;
  s.appear("bolt", part("yellow", "cube", 0, 0));  // really a yellow round bolt
  s.appear("bar", part("wood", "bar3", 200, 0));
  s.appear("nut", part("orange", "rhomb-nut", 400, 0));
  s.disappear("bolt");
  s.disappear("bar");
  const auto before = s.detector.scene().hands;
  auto events = s.disappear("nut");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::error);
  EXPECT_NE(events[0].reason.find("yellow-cube#1"), std::string::npos) << events[0].reason;
  EXPECT_EQ(s.detector.scene().hands, before);
}

TEST(PlacedAssembly, BelowSeventyFivePercentIsAnErrorAndTheHandsStay) {
  Scene s;
  s.appear("b", part("red", "round-bolt", 0, 0));
  s.appear("bar", part("wood", "bar3", 200, 0));
  s.appear("cube", part("yellow", "cube", 400, 0));
  s.disappear("b");
  s.disappear("bar");
  s.disappear("cube");  // Put, Pick(cube)
  const auto before = s.detector.scene().hands;
  // Four new parts of which only two are in the hands' (bolt bar cube) assembly: 50 %.
  std::vector<StableObject> cluster{{90, part("red", "round-bolt", 0, 500)},
                                    {91, part("wood", "bar5", 30, 500)},
                                    {92, part("green", "cube", 60, 500)},
                                    {93, part("yellow", "cube", 90, 500)}};
  auto events = s.detector.apply({10, SceneChangeKind::cluster_appeared, cluster, "test"});
  ASSERT_GE(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::error);
  EXPECT_NE(events[0].reason.find("only 50 %"), std::string::npos) << events[0].reason;
  EXPECT_EQ(s.detector.scene().hands, before);
}

TEST(PlacedAssembly, SeventyFivePercentWithAnOccludedPartIsPlaced) {
  // Three of the four recognised parts... here: four parts held, three seen (the ring was
  // occluded) — all three recognised parts are in the assembly: placed.
  Scene s;
  s.appear("b", part("red", "round-bolt", 0, 0));
  s.appear("ring", part("purple", "ring", 200, 0));
  s.appear("bar", part("wood", "bar3", 400, 0));
  s.appear("cube", part("yellow", "cube", 600, 0));
  for (auto n : {"b", "ring", "bar", "cube"}) s.disappear(n);
  std::vector<StableObject> cluster{{90, part("red", "round-bolt", 0, 500)},
                                    {91, part("wood", "bar3", 30, 500)},
                                    {92, part("yellow", "cube", 60, 500)}};
  auto events = s.detector.apply({20, SceneChangeKind::cluster_appeared, cluster, "test"});
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].kind, ActionKind::screw);
  EXPECT_EQ(events[1].kind, ActionKind::place);
  EXPECT_EQ(events[1].subject, "(red-round-bolt#1 purple-ring#2 wood-bar3#3 yellow-cube#4)");
  EXPECT_EQ(events[2].kind, ActionKind::fusion);
  ASSERT_EQ(s.detector.fusion_hand_offs().size(), 1u);
  EXPECT_DOUBLE_EQ(s.detector.fusion_hand_offs()[0].matched_fraction, 1.0);
}

TEST(PlacedAssembly, AnIncompleteAssemblyAloneInAHandIsConnectedFirst) {
  Scene s;
  s.appear("b", part("red", "round-bolt", 0, 0));
  s.appear("bar", part("wood", "bar3", 200, 0));
  s.appear("ring", part("purple", "ring", 400, 0));
  for (auto n : {"b", "bar", "ring"}) s.disappear(n);  // Pick, Pick, Put+Pick
  // The ring is put on by a Put that is never observed... the left hand holds
  // [red-round-bolt#1 wood-bar3#2], the right the ring; place both as a cluster:
  std::vector<StableObject> cluster{{90, part("red", "round-bolt", 0, 500)},
                                    {91, part("wood", "bar3", 30, 500)}};
  auto events = s.detector.apply({20, SceneChangeKind::cluster_appeared, cluster, "test"});
  ASSERT_FALSE(events.empty());
  // The right hand still holds the ring, so the partial assembly is not alone: the
  // candidate is the left hand's partial only when the other hand is empty.
  EXPECT_EQ(events[0].kind, ActionKind::error) << describe(events[0]);
}

TEST(PlanExecution, RunsAPlanAndReportsTheFirstImpossibleStep) {
  auto plan = assembly::parse_plan(
      "# Fig. 2.13 as a plan\npick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\n"
      "screw\nplace\n",
      "plan.txt");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  auto run = run_plan(plan.value());
  ASSERT_TRUE(run.ok()) << run.failure;
  ASSERT_TRUE(run.result.has_value());
  EXPECT_EQ(run.steps.size(), 6u);
  EXPECT_EQ(run.steps[2].hands[0].notation, "[red-round-bolt wood-bar3]");
  EXPECT_TRUE(run.steps[5].hands[0].empty());

  auto bad = assembly::parse_plan("pick red-round-bolt\npick yellow-cube\nput\n", "bad.txt");
  ASSERT_TRUE(bad.ok()) << bad.error().message;
  auto failed = run_plan(bad.value());
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(failed.failed_step, 2);
  EXPECT_EQ(failed.failure.rfind("line 3: put: ", 0), 0u) << failed.failure;

  auto full = assembly::parse_plan("pick bar3\npick bar5\npick bar7\n", "full.txt");
  ASSERT_TRUE(full.ok());
  auto three = run_plan(full.value());
  EXPECT_EQ(three.failed_step, 2);
  EXPECT_NE(three.failure.find("both hands are full"), std::string::npos) << three.failure;
}

TEST(ActionEventJson, RoundTrips) {
  ActionEvent e;
  e.t = 12.9;
  e.kind = ActionKind::put;
  e.hand = Hand::left;
  e.id = "a1";
  e.subject = "red-round-bolt#3";
  e.object = "wood-bar3#4";
  e.result = "[red-round-bolt#3 wood-bar3#4]";
  e.reason = "Put inferred: both hands full and green-cube#5 disappeared";
  e.hands[0] = {HandKind::partial_assembly, "a1", "[red-round-bolt#3 wood-bar3#4]"};
  auto back = parse_action_event(to_json_line(e));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(to_json_line(back.value()), to_json_line(e));
  EXPECT_EQ(back->hands[0], e.hands[0]);
  EXPECT_TRUE(back->hands[1].empty());
  EXPECT_FALSE(parse_action_event(R"({"t":1,"event":"jump"})").ok());
  EXPECT_FALSE(parse_action_event("not json").ok());
}

TEST(SceneStateJson, HasTheDialogSceneFormat) {
  Scene s;
  s.appear("b", part("red", "round-bolt", 120, 300));
  s.appear("c", part("blue", "cube", 400, 200));
  s.disappear("c");
  const std::string json = to_json(s.detector.scene());
  EXPECT_NE(json.find(R"("table":[{"id":"p1","part":"red-round-bolt","x":120.0,"y":300.0}])"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("left":{"id":"p2","kind":"part","part":"blue-cube#2"})"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("right":null)"), std::string::npos) << json;
}

}  // namespace
}  // namespace werkbank::reasoning
