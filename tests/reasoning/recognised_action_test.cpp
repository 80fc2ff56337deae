// The integrated recogniser's actions in the symbolic layer (ActionDetector::take_recognised,
// thesis p. 134-135) and the one rule where it and the table camera disagree: the table camera
// decides what happened on the table, action recognition which hand, the two-hand model what
// a hand can do; an action no table change confirms within the window updates the hand
// states on its own.
#include <gtest/gtest.h>

#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {
namespace {

std::vector<ActionEvent> run(SymbolicSession& session, const std::vector<std::string>& lines) {
  std::vector<ActionEvent> events;
  for (const auto& l : lines) {
    auto parsed = parse_observation_line(l);
    EXPECT_TRUE(parsed.ok()) << l;
    for (const auto& step : session.process(parsed.value()))
      events.insert(events.end(), step.events.begin(), step.events.end());
  }
  return events;
}

RecognisedHandAction recognised(double t, ActionKind kind, std::optional<Hand> hand,
                                std::string label = "", std::string object = "") {
  RecognisedHandAction a;
  a.t = t;
  a.kind = kind;
  a.hand = hand;
  a.label = std::move(label);
  a.object = std::move(object);
  a.p = 0.5;
  a.p_end = 0.3;
  return a;
}

const std::string kBolt =
    R"({"t":0,"stream":"table","objects":[{"type":"round-bolt","colour":"red","x":100,"y":100}]})";
const std::string kEmpty = R"({"t":1,"stream":"table","objects":[]})";

TEST(RecognisedActions, ATableChangeInTheWindowTakesTheRecognisedHand) {
  SymbolicSession session(PartMemoryOptions::unfiltered());
  run(session, {kBolt});
  EXPECT_TRUE(
      session
          .take_recognised(recognised(0.5, ActionKind::pick, Hand::right, "red-round-bolt", "o3"))
          .empty());
  const auto events = run(session, {kEmpty});
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::pick);
  EXPECT_EQ(events[0].hand, Hand::right);  // without it: the left hand (both empty, p. 45)
  EXPECT_EQ(events[0].id, "p1");
  EXPECT_NE(events[0].reason.find("the right hand as the recognised activity "
                                  "Pick(red-round-bolt) (action recognition) (p_end 0.3, t=0.5)"),
            std::string::npos)
      << events[0].reason;
  // Confirmed: nothing more when its window has passed.
  EXPECT_TRUE(session.advance(5).empty());
  EXPECT_EQ(describe(session.scene().hands), "left: empty | right: red-round-bolt#1");
}

TEST(RecognisedActions, APickTheDetectorPutIntoTheOtherHandMovesToTheRecognisedHand) {
  SymbolicSession session(PartMemoryOptions::unfiltered());
  const auto inferred = run(session, {kBolt, kEmpty});
  ASSERT_EQ(inferred.size(), 2u);  // New, then Pick into the left hand (both were empty)
  EXPECT_EQ(inferred[1].hand, Hand::left);
  const auto events = session.take_recognised(
      recognised(1.5, ActionKind::pick, Hand::right, "red-round-bolt", "o3"));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::pick);
  EXPECT_EQ(events[0].hand, Hand::right);
  EXPECT_EQ(events[0].id, "p1");  // the table camera's part, not the person camera's o3
  EXPECT_EQ(events[0].reason,
            "red-round-bolt#1 is in the right hand, not the left: Pick(red-round-bolt) by the "
            "right hand recognised at t=1.5 (p_end 0.3, object o3 with P_O share 0.5, Eq. 6.9) "
            "(the table camera decides what was picked, action recognition which hand)");
  EXPECT_EQ(describe(session.scene().hands), "left: empty | right: red-round-bolt#1");
  EXPECT_TRUE(session.advance(5).empty());
}

TEST(RecognisedActions, UnconfirmedActionsUpdateTheHandsAloneAfterTheWindow) {
  SymbolicSession session(PartMemoryOptions::unfiltered());  // window 2 s
  session.take_recognised(recognised(1, ActionKind::pick, Hand::right, "red-round-bolt", "o3"));
  EXPECT_TRUE(session.advance(3).empty());  // still inside the window
  auto events = session.advance(3.5);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::pick);
  EXPECT_EQ(events[0].hand, Hand::right);
  EXPECT_DOUBLE_EQ(events[0].t, 3.0);
  EXPECT_EQ(events[0].reason,
            "Pick(red-round-bolt) by the right hand recognised at t=1 (p_end 0.3, object o3 with "
            "P_O share 0.5, Eq. 6.9); the table camera saw no part disappear within 2 s: action "
            "recognition alone updates the hand states (p. 135)");
  EXPECT_EQ(session.scene().hands[1].id, "o3");
  session.take_recognised(recognised(4, ActionKind::pick, Hand::left, "wood-bar3", "o8"));
  session.take_recognised(recognised(6, ActionKind::put, std::nullopt));
  events = session.advance(9);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ActionKind::pick);
  EXPECT_EQ(events[1].kind, ActionKind::put);
  EXPECT_EQ(events[1].hand, Hand::right);  // the bolt's hand keeps the result (Fig. 2.12)
  EXPECT_EQ(describe(session.scene().hands), "left: empty | right: [red-round-bolt wood-bar3]");
  // "What is in my right hand?" is now answered from action recognition alone.
  session.take_recognised(recognised(10, ActionKind::place, Hand::right));
  events = session.advance(13);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::place);
  EXPECT_EQ(describe(session.scene().hands), "left: empty | right: empty");
}

TEST(RecognisedActions, WhatTheTwoHandModelRefusesIsAnErrorAndChangesNothing) {
  SymbolicSession session(PartMemoryOptions::unfiltered());
  run(session, {kBolt, kEmpty});  // the left hand holds red-round-bolt#1
  session.advance(0);
  auto events = session.take_recognised(recognised(5, ActionKind::place, Hand::right));
  EXPECT_TRUE(events.empty());
  events = session.advance(7.5);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::error);
  EXPECT_EQ(events[0].reason,
            "Place by the right hand recognised at t=5 (p_end 0.3); the table camera saw no part "
            "appear within 2 s, but the right hand is empty: the hand states stay as they are "
            "(p. 47)");
  session.take_recognised(recognised(8, ActionKind::pick, Hand::left, "wood-bar3", "o8"));
  events = session.advance(11);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::error);
  EXPECT_NE(events[0].reason.find("but the left hand holds red-round-bolt#1"), std::string::npos)
      << events[0].reason;
  EXPECT_EQ(describe(session.scene().hands), "left: red-round-bolt#1 | right: empty");
}

// action_detector.connect_at_once: a recognised Connect joins the two hands' contents when it
// is recognised, not when the table camera next sees a part disappear (p. 44), so the hands
// are right in between; that disappearance is then a Pick into the freed hand.
std::vector<ActionEvent> connect_session(bool at_once, std::vector<ActionEvent>* after_cube) {
  ActionDetectorOptions detector;
  detector.connect_at_once = at_once;
  SymbolicSession session(PartMemoryOptions::unfiltered(), detector);
  run(session,
      {R"({"t":0,"stream":"table","objects":[)"
       R"({"type":"round-bolt","colour":"red","x":100,"y":100},)"
       R"({"type":"bar3","colour":"wood","x":300,"y":100},)"
       R"({"type":"cube","colour":"yellow","x":500,"y":100}]})",
       R"({"t":1,"stream":"table","objects":[)"
       R"({"type":"bar3","colour":"wood","x":300,"y":100},)"
       R"({"type":"cube","colour":"yellow","x":500,"y":100}]})",
       R"({"t":2,"stream":"table","objects":[)"
       R"({"type":"cube","colour":"yellow","x":500,"y":100}]})",
       R"({"t":3,"event":"activity","parent":"Connect","p_end":0.2,"action":"connect","connect":"Put"})"});
  auto events = session.advance(3);
  *after_cube = run(session, {R"({"t":4,"stream":"table","objects":[]})"});
  return events;
}

TEST(RecognisedActions, WithConnectAtOnceARecognisedPutJoinsTheHandsWhenItIsRecognised) {
  std::vector<ActionEvent> later;
  auto events = connect_session(true, &later);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ActionKind::put);
  EXPECT_DOUBLE_EQ(events[0].t, 3.0);
  EXPECT_EQ(describe(events[0].hands), "left: [red-round-bolt#1 wood-bar3#2] | right: empty");
  EXPECT_NE(events[0].reason.find("at once (both hands were full; p. 134-135)"), std::string::npos)
      << events[0].reason;
  ASSERT_EQ(later.size(), 1u);  // the cube's disappearance: only a Pick, into the freed hand
  EXPECT_EQ(later[0].kind, ActionKind::pick);
  EXPECT_EQ(later[0].hand, Hand::right);

  // Without it the Put is inferred only when the cube disappears (p. 44).
  events = connect_session(false, &later);
  EXPECT_TRUE(events.empty());
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[0].kind, ActionKind::put);
  EXPECT_DOUBLE_EQ(later[0].t, 4.0);
  EXPECT_EQ(later[1].kind, ActionKind::pick);
}

}  // namespace
}  // namespace werkbank::reasoning
