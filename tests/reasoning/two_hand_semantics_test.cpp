// The one two-hand semantics (two_hand_model.hpp): plans on the two-hand model (Fig. 7.6, the
// step errors), the choices where the former interpreters disagreed (what may be placed, a
// placed name picked twice), and observed explicit actions through the ActionDetector.
#include <gtest/gtest.h>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/reasoning/action_detector.hpp"
#include "werkbank/reasoning/plan_execution.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::reasoning {
namespace {

using assembly::parse_assembly;

PlanRun run(const std::string& text, const assembly::AssemblyStore* store = nullptr) {
  auto plan = assembly::parse_plan(text, "plan.txt");
  EXPECT_TRUE(plan.ok()) << plan.error().message;
  return run_plan(plan.value(), store);
}

TEST(PlanExecution, Fig76IsBuiltSubassembliesFirstAndHasTheLiaisonGraphOfFig25) {
  // Fig. 7.6 / p. 143, moved here from assembly's plan test with execute_plan.
  auto a = parse_assembly("(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)");
  ASSERT_TRUE(a.ok());
  auto plan = assembly::generate_plan(*a);
  ASSERT_TRUE(plan.ok());
  auto r = run_plan(*plan);
  ASSERT_TRUE(r.ok()) << r.failure;
  ASSERT_EQ(r.placed.size(), 3u);
  EXPECT_EQ(r.placed.back(), *a);
  auto fig25 = parse_assembly("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))");
  EXPECT_EQ(assembly::LiaisonGraph::from_assembly(r.placed.back()),
            assembly::LiaisonGraph::from_assembly(*fig25));
  // `pick ASSEMBLY 1` takes the very assembly placed before (same scene id).
  EXPECT_EQ(r.steps[3].kind, ActionKind::place);
  EXPECT_EQ(r.steps[7].kind, ActionKind::pick);
  EXPECT_EQ(r.steps[7].id, r.steps[3].id);
}

struct StepError {
  const char* text;
  const char* failure;
};
class PlanStepErrors : public testing::TestWithParam<StepError> {};

TEST_P(PlanStepErrors, NameTheLineTheStepAndWhy) {
  auto r = run(GetParam().text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failure, GetParam().failure);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlanStepErrors,
    testing::Values(
        StepError{"pick bolt\npick cube\npick bar3\n",
                  "line 3: pick bar3: both hands are full (left: bolt | right: cube)"},
        StepError{"pick bolt\nput\n",
                  "line 2: put: Put and Screw need a part or assembly in each hand (left: bolt "
                  "| right: empty)"},
        StepError{"pick red-round-bolt\npick wood-bar3\nput\nplace\n",
                  "line 4: place: the left hand holds the partial assembly [red-round-bolt "
                  "wood-bar3], which is not tightened with a nut part: only a part or a "
                  "complete assembly is placed (p. 44, footnote 3)"},
        StepError{"place\n", "line 1: place: both hands are empty"},
        StepError{"pick bolt\npick cube\nplace\n",
                  "line 3: place: both hands are full (left: bolt | right: cube): say which "
                  "hand places"},
        StepError{"pick airplane\n",
                  "line 1: pick airplane: \"airplane\" is neither a part nor a known assembly "
                  "name"},
        StepError{"pick bolt#1\npick cube#1\nscrew\nplace A\npick A\nplace\npick A\n",
                  "line 7: pick A: the A placed at line 4 was picked up at line 5 and is no "
                  "longer on the table"}));

TEST(PlanExecution, PlacesAPartAndTheCompleteAssemblyOfTwoFullHands) {
  // p. 47 footnote 4 / Fig. 2.12 Place(X): a part may be put back; generate_plan of a part.
  auto part = run("pick red-round-bolt\nplace\n");
  ASSERT_TRUE(part.ok()) << part.failure;
  EXPECT_EQ(part.result->notation(), "red-round-bolt");
  // Of two full hands, the one holding a complete assembly places.
  auto both = run("pick bolt#1\npick cube#1\nscrew\npick ring\nplace\n");
  ASSERT_TRUE(both.ok()) << both.failure;
  EXPECT_EQ(both.steps.back().hand, Hand::left);
  EXPECT_EQ(both.result->notation(), "(bolt#1 cube#1)");
  EXPECT_EQ(both.hands.hand(Hand::right)->label, "ring");
}

TEST(PlanExecution, PickNamePrefersThePlacedAssemblyThenAPartThenTheStore) {
  assembly::InMemoryAssemblyStore store;
  store.add("wing", *parse_assembly("(yellow-round-bolt wood-bar7 orange-rhomb-nut)"));
  store.add("A", *parse_assembly("(blue-round-bolt green-cube)"));
  auto stored = run("pick wing\nplace\n", &store);
  ASSERT_TRUE(stored.ok()) << stored.failure;
  EXPECT_EQ(stored.result->notation(), "(yellow-round-bolt wood-bar7 orange-rhomb-nut)");
  // A name the plan placed shadows the stored one.
  auto placed =
      run("pick red-round-bolt\npick yellow-cube\nscrew\nplace A\npick A\nplace\n", &store);
  ASSERT_TRUE(placed.ok()) << placed.failure;
  EXPECT_EQ(placed.result->notation(), "(red-round-bolt yellow-cube)");
  EXPECT_FALSE(run("pick wing\n").ok());  // no store: not a part, not placed
}

TEST(TwoHandModel, PickingAndPlacingHands) {
  TwoHandModel hands;
  EXPECT_EQ(hands.picking_hand().value(), Hand::left);  // Fig. 2.13: hand 1 first
  EXPECT_EQ(hands.picking_hand(Hand::right).value(), Hand::right);
  hands.take(Hand::left, Held::of(*parse_assembly("red-round-bolt"), "p1"));
  EXPECT_EQ(hands.picking_hand().value(), Hand::right);
  EXPECT_EQ(hands.picking_hand(Hand::left).error().message,
            "the left hand already holds red-round-bolt");
  EXPECT_EQ(hands.placing_hand().value(), Hand::left);
  EXPECT_EQ(hands.placing_hand(Hand::right).error().message, "the right hand is empty");
  hands.take(Hand::right, Held::of(*parse_assembly("wood-bar3"), "p2"));
  // The bolt hand named: only that assignment is tried.
  EXPECT_FALSE(hands.connect(ConnectMode::put_only, Hand::right).ok());
  auto c = hands.connect(ConnectMode::put_only, Hand::left);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(hands.result_id(*c, "a7"), "a7");  // a bolt alone starts a new assembly
  hands.apply(*c, "a7");
  EXPECT_TRUE(hands.is_empty(Hand::right));
  EXPECT_FALSE(hands.placing_hand().ok());  // a partial assembly is not placed
  hands.take(Hand::right, Held::of(*parse_assembly("yellow-cube"), "p3"));
  auto s = hands.connect(ConnectMode::screw_only);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(hands.result_id(*s, "a8"), "a7");  // Fig. 2.13: the assembly keeps its id
}

constexpr const char* kScene = R"json({
  "table":[{"id":"p1","part":"red-round-bolt","x":100,"y":300},
           {"id":"p2","part":"wood-bar3","x":300,"y":150},
           {"id":"p3","part":"yellow-cube","x":150,"y":100},
           {"id":"a1","assembly":"(blue-round-bolt green-cube)","x":800,"y":500}],
  "hands":{"left":{"id":"h1","part":"green-hexagon-bolt"},"right":null}})json";

ActionEvent apply(ActionDetector& d, const std::string& line) {
  auto action = parse_observed_action(line);
  EXPECT_TRUE(action.ok()) << line << ": " << action.error().message;
  auto event = d.apply_observed(action.value());
  EXPECT_TRUE(event.ok()) << line << ": " << event.error().message;
  return event.ok() ? event.value() : ActionEvent{};
}

TEST(ObservedActions, StartFromASceneAndApplyPickPutScrewPlaceNew) {
  auto scene = parse_scene(kScene, "scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ActionDetector d;
  d.start_from(*scene);
  EXPECT_EQ(d.scene().table.size(), 4u);
  EXPECT_EQ(d.scene().hand(Hand::left).notation, "green-hexagon-bolt");
  // Both hands would be full after this pick; the bolt of the scene stays left.
  auto pick = apply(d, R"({"event":"pick","id":"p2"})");
  EXPECT_EQ(pick.kind, ActionKind::pick);
  EXPECT_EQ(pick.hand, Hand::right);
  EXPECT_EQ(pick.hands[1].notation, "wood-bar3");
  EXPECT_EQ(d.scene().find("p2"), nullptr);
  auto put = apply(d, R"({"event":"put"})");
  EXPECT_EQ(put.kind, ActionKind::put);
  EXPECT_EQ(put.hand, Hand::left);  // the bolt hand keeps the result
  EXPECT_EQ(put.id, "a2");          // after the scene's a1
  EXPECT_EQ(put.result, "[green-hexagon-bolt wood-bar3]");
  EXPECT_TRUE(put.hands[1].empty());
  apply(d, R"({"event":"pick","hand":"right","id":"p3"})");
  auto screw = apply(d, R"({"event":"screw","hand":"left"})");
  EXPECT_EQ(screw.id, "a2");
  EXPECT_EQ(screw.hands[0].kind, HandKind::complete_assembly);
  auto place = apply(d, R"({"event":"place","x":400,"y":250})");
  EXPECT_EQ(place.hand, Hand::left);
  const TableItem* placed = d.scene().find("a2");
  ASSERT_NE(placed, nullptr);
  EXPECT_TRUE(placed->is_assembly);
  EXPECT_EQ(placed->notation, "(green-hexagon-bolt wood-bar3 yellow-cube)");
  EXPECT_DOUBLE_EQ(placed->position.x, 400);
  auto added = apply(d, R"({"event":"new","id":"p9","part":"red-cube","x":5,"y":6})");
  EXPECT_EQ(added.kind, ActionKind::new_part);
  EXPECT_NE(d.scene().find("p9"), nullptr);
  EXPECT_EQ(d.scene().history.size(), 6u);
}

// Issue 30: after a wrong Screw the guide advised "Unscrew the nut part …", but
// {"event":"unscrew"} was an unknown event. Unscrew takes off the outermost part (the nut
// part, then the last misc part) into the free hand, and the parts get their ids back.
TEST(ObservedActions, UnscrewUndoesScrewAndPutAndGivesThePartsTheirIdsBack) {
  auto scene = parse_scene(kScene, "scene.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ActionDetector d;
  d.start_from(*scene);
  apply(d, R"({"event":"pick","id":"p2"})");
  apply(d, R"({"event":"put"})");
  apply(d, R"({"event":"pick","hand":"right","id":"p3"})");
  apply(d, R"({"event":"screw","hand":"left"})");
  auto unscrew = apply(d, R"({"event":"unscrew"})");
  EXPECT_EQ(unscrew.kind, ActionKind::unscrew);
  EXPECT_EQ(unscrew.hand, Hand::left);
  EXPECT_EQ(unscrew.subject, "(green-hexagon-bolt wood-bar3 yellow-cube)");
  EXPECT_EQ(unscrew.object, "yellow-cube");
  EXPECT_EQ(unscrew.result, "[green-hexagon-bolt wood-bar3]");
  EXPECT_EQ(unscrew.id, "a2");  // the assembly that stays one keeps its id
  EXPECT_EQ(unscrew.hands[1].id, "p3");
  EXPECT_EQ(unscrew.hands[1].notation, "yellow-cube");
  EXPECT_EQ(to_string(ActionKind::unscrew), "unscrew");
  // The right hand is full: the bar cannot come off.
  auto refused = d.apply_observed(*parse_observed_action(R"({"event":"take-apart"})"));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "both hands are full (left: [green-hexagon-bolt wood-bar3] | right: yellow-cube): put "
            "one thing down first, the part that comes off needs a hand");
  apply(d, R"({"event":"place","hand":"right","x":1,"y":2})");
  auto apart = apply(d, R"({"event":"take-apart","hand":"left"})");
  EXPECT_EQ(apart.object, "wood-bar3");
  EXPECT_EQ(apart.hands[0].notation, "green-hexagon-bolt");
  EXPECT_EQ(apart.hands[0].kind, HandKind::part);
  EXPECT_EQ(apart.hands[1].id, "p2");
  // A single part has nothing to unscrew; the event line reads back.
  auto single = d.apply_observed(*parse_observed_action(R"({"event":"unscrew","hand":"left"})"));
  ASSERT_FALSE(single.ok());
  EXPECT_NE(single.error().message.find("a single part: there is nothing to unscrew"),
            std::string::npos);
  auto line = parse_action_event(to_json_line(apart));
  ASSERT_TRUE(line.ok()) << line.error().message;
  EXPECT_EQ(line->kind, ActionKind::unscrew);
  EXPECT_EQ(line->object, "wood-bar3");
}

TEST(ObservedActions, AnImpossibleActionIsAnErrorThatChangesNothing) {
  auto scene = parse_scene(kScene, "scene.json");
  ASSERT_TRUE(scene.ok());
  ActionDetector d;
  d.start_from(*scene);
  const std::string before = to_json(d.scene());
  auto refuse = [&](const std::string& line, const std::string& message) {
    auto action = parse_observed_action(line);
    ASSERT_TRUE(action.ok()) << action.error().message;
    auto event = d.apply_observed(*action);
    ASSERT_FALSE(event.ok()) << line;
    EXPECT_EQ(event.error().message, message);
    EXPECT_EQ(to_json(d.scene()), before) << line;
  };
  refuse(R"({"event":"pick","id":"p9"})", "no table item has the id \"p9\"");
  refuse(R"({"event":"pick","hand":"left","id":"p1"})",
         "the left hand already holds green-hexagon-bolt");
  refuse(R"({"event":"put"})",
         "Put and Screw need a part or assembly in each hand (left: green-hexagon-bolt | "
         "right: empty)");
  refuse(R"({"event":"place","hand":"right"})", "the right hand is empty");
  refuse(R"({"event":"new","id":"p1","part":"red-cube"})", "the id \"p1\" is in use");
  // A partial assembly is not placed (p. 44, footnote 3).
  apply(d, R"({"event":"pick","id":"p2"})");
  apply(d, R"({"event":"put","id":"a5"})");
  const std::string held = to_json(d.scene());
  auto place = d.apply_observed(*parse_observed_action(R"({"event":"place"})"));
  ASSERT_FALSE(place.ok());
  EXPECT_NE(place.error().message.find("partial assembly [green-hexagon-bolt wood-bar3]"),
            std::string::npos)
      << place.error().message;
  EXPECT_EQ(to_json(d.scene()), held);
}

TEST(ObservedActions, EventLinesAreCheckedWhenRead) {
  EXPECT_EQ(parse_observed_action(R"({"event":"jump"})").error().message,
            "event jump: unknown event (events: pick, place, put, screw, unscrew, new)");
  EXPECT_EQ(parse_observed_action(R"({"event":"pick","hand":"middle"})").error().message,
            "event pick: \"hand\" must be \"left\" or \"right\"");
  EXPECT_EQ(parse_observed_action(R"({"event":"new","part":"red-cube"})").error().message,
            "event new: needs an \"id\"");
  EXPECT_FALSE(parse_observed_action(R"({"event":"new","id":"p1","part":"sprocket"})").ok());
  EXPECT_FALSE(parse_observed_action(R"({"event":)").ok());
  EXPECT_FALSE(parse_observed_action("{}").ok());
  EXPECT_EQ(
      parse_scene(R"({"table":[{"id":"p1","part":"bar3"},{"id":"p1","part":"cube"}]})", "s.json")
          .error()
          .message,
      "s.json: table[1]: the id \"p1\" is used twice");
}

// `werkbank dialog --scene` reads the line `werkbank run` ends with: {"scene":{...}} with its
// history; a key that is no part of a scene is named instead of giving an empty table.
TEST(ObservedActions, TheSceneLineOfARunIsReadAndUnknownKeysAreNamed) {
  ActionDetector d;
  apply(d, R"({"event":"new","id":"p1","part":"red-round-bolt","x":10,"y":20})");
  apply(d, R"({"event":"new","id":"p2","part":"wood-bar3","x":30,"y":40})");
  apply(d, R"({"event":"pick","hand":"left","id":"p1"})");
  const auto line = "{\"scene\":" + to_json(d.scene()) + "}";
  auto read = parse_scene(line, "run.jsonl");
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->table.size(), 1u);
  EXPECT_EQ(read->table.front().id, "p2");
  EXPECT_EQ(read->table.front().notation, "wood-bar3");
  EXPECT_EQ(read->hands[static_cast<int>(Hand::left)].notation, "red-round-bolt");
  EXPECT_EQ(read->hands[static_cast<int>(Hand::left)].id, "p1");
  EXPECT_EQ(parse_scene(R"({"tabel":[]})", "s.json").error().message,
            "s.json: unknown key \"tabel\" (a scene has \"table\" and \"hands\")");
  EXPECT_EQ(parse_scene(R"({"scene":{"parts":[]}})", "s.json").error().message,
            "s.json: unknown key \"parts\" (a scene has \"table\" and \"hands\")");
}

// A detector that runs all day keeps only the last history_limit events in its scene (the
// rest is in the database's session log); a scene started from that history continues its
// ids after the largest in it, though table and hands are empty.
TEST(ObservedActions, TheHistoryKeepsTheLastEventsAndIdsGoOnAfterIt) {
  ActionDetectorOptions options;
  options.history_limit = 3;
  ActionDetector d(options);
  for (const char* id : {"p1", "p2", "p3", "p4", "p5"})
    (apply)(d, std::string(R"({"event":"new","id":")") + id +  // not std::apply
                   R"(","part":"red-cube","x":1,"y":2})");
  ASSERT_EQ(d.scene().history.size(), 3u);
  EXPECT_EQ(d.scene().history.front().id, "p3");
  EXPECT_EQ(d.scene().history.back().id, "p5");
  EXPECT_EQ(d.scene().table.size(), 5u);  // only the history is bounded
  SceneState cleared = d.scene();
  cleared.table.clear();
  d.start_from(cleared);
  TableObject cube;
  cube.colour = "red";
  cube.type = "cube";
  const auto added = d.apply({9, SceneChangeKind::appeared, {{1, cube}}, "seen"});
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].id, "p6");  // not p1: p5 is in the history
  EXPECT_EQ(d.scene().history.size(), 3u);
  ActionDetectorOptions none;
  none.history_limit = 0;
  EXPECT_EQ(none.validate().error().message, "action_detector.history_limit must be >= 1, got 0");
}

}  // namespace
}  // namespace werkbank::reasoning
