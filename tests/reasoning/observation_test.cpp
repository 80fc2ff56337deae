// Observation stream reader: line-numbered problems, nothing else lost, fuzzing.
#include "werkbank/reasoning/observation.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "werkbank/reasoning/part_memory.hpp"

namespace werkbank::reasoning {
namespace {

TEST(ObservationStream, ReadsTheStreamsOfDesignMd) {
  std::istringstream in(
      R"j({"t":12.40,"stream":"table","objects":[{"type":"round-bolt","colour":"red","x":312,"y":201,"conf":0.9},{"assembly":"(blue-round-bolt green-cube)","x":420,"y":180}]})j"
      "\n"
      R"({"t":12.44,"stream":"hands","hands":[{"hand":"left","x":200,"y":310},{"hand":"right","x":420,"y":305}]})"
      "\n"
      R"({"t":13.00,"stream":"text","text":"take the red bolt"})"
      "\n"
      R"({"t":12.90,"event":"pick","hand":"left","part":"red-round-bolt#3"})"
      "\n");
  auto stream = read_observations(in, "s.jsonl");
  EXPECT_TRUE(stream.problems.empty());
  ASSERT_EQ(stream.observations.size(), 4u);
  const auto& table = stream.observations[0];
  EXPECT_EQ(table.stream, StreamKind::table);
  ASSERT_EQ(table.table.objects.size(), 2u);
  EXPECT_EQ(table.table.objects[0].label(), "red-round-bolt");
  EXPECT_DOUBLE_EQ(table.table.objects[0].confidence, 0.9);
  EXPECT_TRUE(table.table.objects[1].is_assembly());
  EXPECT_EQ(stream.observations[1].hands[1].hand, Hand::right);
  EXPECT_DOUBLE_EQ(stream.observations[1].hands[1].position.x, 420);
  EXPECT_EQ(stream.observations[2].text, "take the red bolt");
  EXPECT_EQ(stream.observations[3].stream, StreamKind::other);
  EXPECT_EQ(stream.observations[3].line, 4);
}

TEST(ObservationStream, ReadsAndWritesRecognisedActivities) {
  ActivityObservation a;
  a.model = "Pick/Place R";
  a.p_end = 0.25;
  a.hand = Hand::right;
  a.action = "pick_or_place";
  const std::string line = to_json_line(2.64, a);
  EXPECT_EQ(line, R"({"action":"pick_or_place","event":"activity","hand":"right","p_end":0.25,)"
                  R"("parent":"Pick/Place R","t":2.64})");
  auto parsed = parse_observation_line(line);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->stream, StreamKind::activity);
  EXPECT_DOUBLE_EQ(parsed->t, 2.64);
  EXPECT_EQ(parsed->activity.model, "Pick/Place R");
  EXPECT_EQ(parsed->activity.hand, Hand::right);
  EXPECT_DOUBLE_EQ(parsed->activity.p_end, 0.25);
  auto connect = parse_observation_line(
      R"({"t":7.1,"event":"activity","parent":"Connect","p_end":0.2,"connect":"Put"})");
  ASSERT_TRUE(connect) << connect.error().message;
  EXPECT_FALSE(connect->activity.hand.has_value());
  EXPECT_EQ(connect->activity.connect, "Put");
  auto bad = parse_observation_line(R"({"t":1,"event":"activity","parent":"X","p_end":1.5})");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "the activity has \"p_end\" 1.500000, expected a number in [0,1]");
  EXPECT_FALSE(parse_observation_line(R"({"t":1,"event":"activity"})"));
}

TEST(ObservationStream, ReadsAndWritesTheObjectsStream) {
  // The objects line of docs/streams.md: the symbolic scene Θ_t of the integrated recogniser
  // (Eq. 6.13).
  std::istringstream in(
      R"({"t":0.04,"stream":"objects","objects":[{"id":"o3","type":"round-bolt","colour":"red","x":111.0,"y":100.1},{"id":"o4","type":"cube","x":90,"y":98}]})"
      "\n"
      R"({"t":0.08,"stream":"objects","objects":[{"type":"cube","x":90,"y":98}]})"
      "\n"
      R"({"t":0.12,"stream":"objects","objects":[{"id":"o4","type":"cube","x":"far"}]})"
      "\n");
  const auto stream = read_observations(in, "scene.jsonl");
  ASSERT_EQ(stream.observations.size(), 1u);
  const auto& o = stream.observations[0];
  EXPECT_EQ(o.stream, StreamKind::objects);
  ASSERT_EQ(o.objects.size(), 2u);
  EXPECT_EQ(o.objects[0].id, "o3");
  EXPECT_EQ(o.objects[0].type, "round-bolt");
  EXPECT_EQ(o.objects[0].colour, "red");
  EXPECT_DOUBLE_EQ(o.objects[0].position.y, 100.1);
  EXPECT_EQ(o.objects[1].colour, "");
  ASSERT_EQ(stream.problems.size(), 2u);
  EXPECT_NE(stream.problems[0].message.find("scene.jsonl:2: object 1 has no \"id\""),
            std::string::npos)
      << stream.problems[0].message;
  EXPECT_NE(stream.problems[1].message.find("scene.jsonl:3: object 1 has no numeric \"x\""),
            std::string::npos)
      << stream.problems[1].message;
  // Written back, it reads the same.
  const auto again = parse_observation_line(to_json_line(o));
  ASSERT_TRUE(again) << again.error().message;
  ASSERT_EQ(again->objects.size(), 2u);
  EXPECT_EQ(again->objects[1].id, "o4");
  EXPECT_DOUBLE_EQ(again->objects[1].position.x, 90.0);
  EXPECT_DOUBLE_EQ(again->t, 0.04);
}

TEST(ObservationStream, AnAssemblyInTheObjectsStreamIsAnObjectOfKindAssembly) {
  // As in the table stream, a placed assembly gives its notation instead of a type (issue 27:
  // `actions train --examples` stopped at 'object 2 has no "type"').
  const auto o = parse_observation_line(
      R"j({"t":0.04,"stream":"objects","objects":[{"id":"o3","type":"cube","colour":"red","x":1,"y":2},{"id":"o6","assembly":"(blue-round-bolt green-cube)","x":120.5,"y":98}]})j");
  ASSERT_TRUE(o) << o.error().message;
  ASSERT_EQ(o->objects.size(), 2u);
  EXPECT_FALSE(o->objects[0].is_assembly());
  EXPECT_TRUE(o->objects[1].is_assembly());
  EXPECT_EQ(o->objects[1].type, "assembly");
  EXPECT_EQ(o->objects[1].assembly, "(blue-round-bolt green-cube)");
  EXPECT_DOUBLE_EQ(o->objects[1].position.x, 120.5);
  // Written back as it was read.
  const std::string line = to_json_line(*o);
  EXPECT_NE(
      line.find(R"j({"assembly":"(blue-round-bolt green-cube)","id":"o6","x":120.5,"y":98.0})j"),
      std::string::npos)
      << line;
  const auto again = parse_observation_line(line);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->objects[1].assembly, "(blue-round-bolt green-cube)");
  // Neither type nor assembly: the message says both.
  const auto bad =
      parse_observation_line(R"({"t":0,"stream":"objects","objects":[{"id":"o1","x":1,"y":2}]})");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "object 1 has no \"type\" and no \"assembly\"");
}

TEST(ObservationStream, ReportsMalformedLinesWithTheirNumberAndKeepsTheRest) {
  std::istringstream in(
      "{\"t\":1,\"stream\":\"table\",\"objects\":[]}\n"
      "this is not json\n"
      "\n"
      "{\"stream\":\"table\",\"objects\":[]}\n"
      "{\"t\":2,\"stream\":\"table\",\"objects\":[{\"colour\":\"red\",\"x\":1,\"y\":2}]}\n"
      "{\"t\":3,\"stream\":\"hands\",\"hands\":[{\"hand\":\"middle\",\"x\":1,\"y\":2}]}\n"
      "[1,2,3]\n"
      "{\"t\":4,\"stream\":\"table\",\"objects\":[]}\n");
  auto stream = read_observations(in, "s.jsonl");
  ASSERT_EQ(stream.observations.size(), 2u);
  EXPECT_EQ(stream.observations[1].line, 8);
  ASSERT_EQ(stream.problems.size(), 5u);
  EXPECT_EQ(stream.problems[0].message, "s.jsonl:2: not valid JSON - skipped");
  EXPECT_EQ(stream.problems[1].message, "s.jsonl:4: the line has no numeric \"t\" - skipped");
  EXPECT_EQ(stream.problems[2].message,
            "s.jsonl:5: object 1 has no \"type\" and no \"assembly\" - skipped");
  EXPECT_EQ(stream.problems[3].message,
            "s.jsonl:6: hand 1 has hand \"middle\", expected \"left\" or \"right\" - skipped");
  EXPECT_EQ(stream.problems[4].line, 7);
}

TEST(ObservationStream, WritesWhatItReads) {
  TableFrame f;
  f.t = 1.5;
  TableObject o;
  o.type = "bar3";
  o.colour = "wood";
  o.position = {10, 20};
  o.confidence = 0.5;
  f.objects.push_back(o);
  auto parsed = parse_observation_line(to_json_line(f));
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_DOUBLE_EQ(parsed->t, 1.5);
  ASSERT_EQ(parsed->table.objects.size(), 1u);
  EXPECT_EQ(parsed->table.objects[0].label(), "wood-bar3");
  EXPECT_DOUBLE_EQ(parsed->table.objects[0].confidence, 0.5);
}

// Random and hostile lines must never crash the reader or the part memory behind it.
TEST(ObservationStreamFuzz, RandomAndHostileLinesNeverCrash) {
  std::mt19937 rng(4);
  const std::vector<std::string> pieces{"{",
                                        "}",
                                        "[",
                                        "]",
                                        "\"t\":",
                                        "1e308",
                                        "-1",
                                        "\"stream\":",
                                        "\"table\"",
                                        "\"hands\"",
                                        "\"objects\":",
                                        "\"type\":",
                                        "\"x\":",
                                        "\"y\":",
                                        ",",
                                        ":",
                                        "null",
                                        "\"\\u0000\"",
                                        "\"red\"",
                                        "NaN",
                                        "\xff\xfe",
                                        "\"conf\":",
                                        "2",
                                        "true"};
  PartMemory memory;
  int parsed = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string line;
    const int n = static_cast<int>(rng() % 30);
    for (int k = 0; k < n; ++k) line += pieces[rng() % pieces.size()];
    if (i % 7 == 0)
      line = R"({"t":)" + std::to_string(i) + R"(,"stream":"table","objects":[)" + line;
    if (i % 11 == 0) {
      line.clear();
      for (int k = 0; k < 200; ++k) line += static_cast<char>(rng() % 256);
    }
    for (char& c : line)
      if (c == '\n') c = ' ';
    std::istringstream in(line + "\n");
    auto stream = read_observations(in, "fuzz");
    EXPECT_EQ(stream.observations.size() + stream.problems.size(),
              line.find_first_not_of(" \t\r") == std::string::npos ? 0u : 1u);
    for (const auto& o : stream.observations) {
      ++parsed;
      if (o.stream == StreamKind::table) memory.process(o.table);
    }
  }
  SUCCEED() << parsed << " random lines parsed";
}

}  // namespace
}  // namespace werkbank::reasoning
