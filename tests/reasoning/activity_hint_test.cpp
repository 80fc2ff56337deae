// Recognised activities reach the symbolic layer (SymbolicSession, ActionDetector::
// take_activity): the hand an activity names chooses the hand of the next Pick/Place within
// the window, and the session lists the activities it took. Data-driven: only `hand` and
// `connect` are read, so the model names here are arbitrary.
#include <gtest/gtest.h>

#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {
namespace {

Observation line(const std::string& text) {
  auto parsed = parse_observation_line(text);
  EXPECT_TRUE(parsed.ok()) << text;
  return parsed.value();
}

std::vector<ActionEvent> run(SymbolicSession& session, const std::vector<std::string>& lines) {
  std::vector<ActionEvent> events;
  for (const auto& l : lines)
    for (const auto& step : session.process(line(l)))
      events.insert(events.end(), step.events.begin(), step.events.end());
  return events;
}

const std::string kBolt =
    R"({"t":0,"stream":"table","objects":[{"type":"round-bolt","colour":"red","x":100,"y":100}]})";
const std::string kEmpty = R"({"t":1,"stream":"table","objects":[]})";
const std::string kPlaced =
    R"({"t":2,"stream":"table","objects":[{"type":"round-bolt","colour":"red","x":300,"y":100}]})";

TEST(ActivityHints, TheNamedHandPicksAndPlaces) {
  SymbolicSession session(PartMemoryOptions::unfiltered());
  auto events =
      run(session, {kBolt, R"({"t":0.5,"event":"activity","parent":"M1","hand":"right"})", kEmpty,
                    R"({"t":1.5,"event":"activity","parent":"M2","hand":"right"})", kPlaced});
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[1].kind, ActionKind::pick);
  EXPECT_EQ(events[1].hand, Hand::right);
  EXPECT_EQ(events[2].kind, ActionKind::place);  // footnote 4 of p. 47: a similar part
  EXPECT_EQ(events[2].hand, Hand::right);
  EXPECT_NE(events[2].reason.find("the right hand as the recognised activity M2 (p_end 0, "
                                  "t=1.5) says"),
            std::string::npos)
      << events[2].reason;
  ASSERT_EQ(session.activities().size(), 2u);
  EXPECT_EQ(session.activities()[0].activity.model, "M1");
  EXPECT_DOUBLE_EQ(session.activities()[1].t, 1.5);
}

TEST(ActivityHints, AnActivityOutsideTheWindowOrWithoutAHandChangesNothing) {
  SymbolicSession late(PartMemoryOptions::unfiltered(), {}, 0.2);
  auto events =
      run(late, {kBolt, R"({"t":0.5,"event":"activity","parent":"M1","hand":"right"})", kEmpty});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].hand, Hand::left);
  SymbolicSession no_hand(PartMemoryOptions::unfiltered());
  events = run(no_hand, {kBolt, R"({"t":0.5,"event":"activity","parent":"Connect"})", kEmpty});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].hand, Hand::left);
  EXPECT_EQ(no_hand.activities().size(), 1u);
}

TEST(ObservationLines, EveryKindWritesWhatTheReaderReads) {
  for (
      const std::string text :
      {R"({"objects":[{"colour":"red","type":"round-bolt","x":1.0,"y":2.0}],"stream":"table","t":0.5})",
       R"({"hands":[{"hand":"left","x":1.0,"y":2.0}],"stream":"hands","t":0.5})",
       R"({"stream":"text","t":0.5,"text":"take the red bolt"})",
       R"({"action":"connect","connect":"Put","event":"activity","p_end":0.2,"parent":"Connect","t":0.5})",
       R"({"stream":"other","t":0.5})"}) {
    EXPECT_EQ(to_json_line(line(text)), text);
  }
}

// The hand-to-object association (issue 28): with both hands empty, a pick goes to the hand
// that came nearest the part within 0.5 s of the moment it was last seen (t = 0.5: the right
// hand, 10 mm away), even when the other hand is nearer by the time the disappearance is
// reported (t = 1.0: the left hand at 30 mm); without hand positions, to the left hand.
TEST(HandPositions, ThePickGoesToTheHandNearestThePartWhenItWasLastSeen) {
  const std::string bolt_at_half =
      R"({"t":0.5,"stream":"table","objects":[{"type":"round-bolt","colour":"red","x":100,"y":100}]})";
  const std::vector<std::string> table{kBolt, bolt_at_half, kEmpty};
  const std::vector<std::string> with_hands{
      kBolt,
      R"({"t":0.5,"stream":"hands","hands":[{"hand":"left","x":300,"y":300},{"hand":"right","x":100,"y":110}]})",
      bolt_at_half,
      R"({"t":1,"stream":"hands","hands":[{"hand":"left","x":100,"y":130},{"hand":"right","x":400,"y":0}]})",
      kEmpty};
  SymbolicSession seen(PartMemoryOptions::unfiltered());
  auto events = run(seen, with_hands);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].kind, ActionKind::pick);
  EXPECT_EQ(events[1].hand, Hand::right);
  SymbolicSession unseen(PartMemoryOptions::unfiltered());
  events = run(unseen, table);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].hand, Hand::left);
}

}  // namespace
}  // namespace werkbank::reasoning
