// SymbolicSession on observed explicit actions (an action observation: the event line a
// person reports): started from a scene, applied through the detector's two-hand model, at
// the observation's time; a refusal says why and changes nothing.
#include <gtest/gtest.h>

#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {
namespace {

constexpr const char* kScene = R"json({
  "table":[{"id":"p1","part":"red-round-bolt","x":120,"y":300},
           {"id":"p2","part":"wood-bar3","x":420,"y":200}],
  "hands":{"left":null,"right":null}})json";

Observation action(double t, std::string line) {
  Observation o;
  o.t = t;
  o.stream = StreamKind::action;
  o.text = std::move(line);
  return o;
}

TEST(SessionObservedAction, APickFromTheStartSceneAtTheObservationsTime) {
  SymbolicSession session;
  session.start_from(*parse_scene(kScene, "scene"));
  auto event = session.apply_observed(action(2.5, R"({"event":"pick","hand":"left","id":"p1"})"));
  ASSERT_TRUE(event) << event.error().message;
  EXPECT_EQ(event->kind, ActionKind::pick);
  EXPECT_EQ(event->t, 2.5);
  EXPECT_EQ(session.scene().hand(Hand::left).id, "p1");
  EXPECT_EQ(session.scene().table.size(), 1u);
  // The line's own time wins.
  auto own =
      session.apply_observed(action(3, R"({"t":7,"event":"pick","hand":"right","id":"p2"})"));
  ASSERT_TRUE(own) << own.error().message;
  EXPECT_EQ(own->t, 7);
}

TEST(SessionObservedAction, ARefusalSaysWhyAndChangesNothing) {
  SymbolicSession session;
  session.start_from(*parse_scene(kScene, "scene"));
  ASSERT_TRUE(session.apply_observed(action(1, R"({"event":"pick","hand":"left","id":"p1"})")));
  const std::string before = to_json(session.scene());
  auto full = session.apply_observed(action(2, R"({"event":"pick","hand":"left","id":"p2"})"));
  ASSERT_FALSE(full);
  EXPECT_EQ(full.error().message, "event pick: the left hand already holds red-round-bolt");
  auto unknown = session.apply_observed(action(3, R"({"event":"jump"})"));
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message,
            "event jump: unknown event (events: pick, place, put, screw, unscrew, new)");
  EXPECT_EQ(to_json(session.scene()), before);
  // process() leaves action observations to apply_observed.
  EXPECT_TRUE(session.process(action(4, R"({"event":"place","hand":"left"})")).empty());
  EXPECT_EQ(to_json(session.scene()), before);
}

}  // namespace
}  // namespace werkbank::reasoning
