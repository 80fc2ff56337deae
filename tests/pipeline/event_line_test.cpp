// The events stream read back (streams.hpp parse_event_line): what to_json_line writes for
// each kind of WorkbenchEvent reads back as that kind with its fields, and a line that is no
// event says why (the report of a recording names it with its file and line).
#include <gtest/gtest.h>

#include "werkbank/pipeline/streams.hpp"

namespace werkbank::pipeline {
namespace {

WorkbenchEvent read_back(const WorkbenchEvent& event) {
  auto parsed = parse_event_line(to_json_line(event));
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().message);
  return parsed ? parsed.value() : WorkbenchEvent{};
}

TEST(EventLine, AnActionReadsBackAsReasoningsEvent) {
  WorkbenchEvent e;
  e.kind = WorkbenchEvent::Kind::action;
  e.action.t = 2.5;
  e.action.kind = reasoning::ActionKind::pick;
  e.action.hand = reasoning::Hand::left;
  e.action.id = "p3";
  e.action.subject = "red-round-bolt#3";
  const auto back = read_back(e);
  EXPECT_EQ(back.kind, WorkbenchEvent::Kind::action);
  EXPECT_DOUBLE_EQ(back.t, 2.5);
  EXPECT_EQ(back.action.kind, reasoning::ActionKind::pick);
  EXPECT_EQ(back.action.id, "p3");
  EXPECT_EQ(back.action.subject, "red-round-bolt#3");
}

TEST(EventLine, ActivitiesRepliesAndStoredAssembliesReadBack) {
  WorkbenchEvent activity;
  activity.kind = WorkbenchEvent::Kind::activity;
  activity.t = 7.1;
  activity.activity.model = "Connect";
  activity.activity.p_end = 0.21;
  activity.activity.connect = "Put";
  auto back = read_back(activity);
  EXPECT_EQ(back.kind, WorkbenchEvent::Kind::activity);
  EXPECT_DOUBLE_EQ(back.t, 7.1);
  EXPECT_EQ(back.activity.model, "Connect");
  EXPECT_DOUBLE_EQ(back.activity.p_end, 0.21);
  EXPECT_EQ(back.activity.connect, "Put");

  WorkbenchEvent reply;
  reply.kind = WorkbenchEvent::Kind::reply;
  reply.t = 2;
  reply.text = "what is in my left hand?";
  reply.reply = "Your left hand is empty.";
  back = read_back(reply);
  EXPECT_EQ(back.kind, WorkbenchEvent::Kind::reply);
  EXPECT_EQ(back.text, reply.text);
  EXPECT_EQ(back.reply, reply.reply);

  WorkbenchEvent stored;
  stored.kind = WorkbenchEvent::Kind::stored;
  stored.t = 12;
  stored.stored.scene_id = "a1";
  stored.stored.database_id = 4;
  stored.stored.inserted = true;
  stored.stored.notation = "(red-round-bolt () yellow-cube)";
  stored.stored.liaison_lines = {"red-round-bolt - yellow-cube"};
  stored.stored.canonical_key = "k";
  back = read_back(stored);
  EXPECT_EQ(back.kind, WorkbenchEvent::Kind::stored);
  EXPECT_DOUBLE_EQ(back.stored.t, 12);
  EXPECT_EQ(back.stored.scene_id, "a1");
  EXPECT_EQ(back.stored.database_id, 4);
  EXPECT_TRUE(back.stored.inserted);
  EXPECT_EQ(back.stored.notation, stored.stored.notation);
  EXPECT_EQ(back.stored.liaison_lines, stored.stored.liaison_lines);
  EXPECT_EQ(back.stored.canonical_key, "k");
}

TEST(EventLine, ALineThatIsNoEventSaysWhy) {
  auto parsed = parse_event_line("not json");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message, "not a JSON object");
  parsed = parse_event_line(R"({"t":1,"event":"jump"})");
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("unknown event \"jump\""), std::string::npos);
  parsed = parse_event_line(R"({"event":"reply","text":"hi"})");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message, "a reply line has no numeric \"t\"");
}

}  // namespace
}  // namespace werkbank::pipeline
