// The assembly notation, put/screw and ports: the thesis's examples and every error kind.
#include <gtest/gtest.h>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

Assembly parse_ok(const std::string& text) {
  auto a = parse_assembly(text);
  EXPECT_TRUE(a.ok()) << text << ": " << (a ? "" : a.error().message);
  return a ? *a : *Assembly::of(Part{"", "bolt", ""});
}

Assembly part(const std::string& token) { return *Assembly::of(*parse_part(token)); }

const char* kFig25a = "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
const char* kFig25b = "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))";
const char* kFig25c = "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)";

TEST(Notation, Fig25DescriptionsParseAndPrintBack) {
  for (const char* text : {kFig25a, kFig25b, kFig25c}) {
    Assembly a = parse_ok(text);
    EXPECT_EQ(a.notation(), text);
    EXPECT_TRUE(a.is_complete());
    EXPECT_EQ(a.size(), 6u);
  }
}

TEST(Notation, NormalisesSpacing) {
  EXPECT_EQ(parse_ok("  ( red-round-bolt#1   wood-bar3\n yellow-cube )  ").notation(),
            "(red-round-bolt#1 wood-bar3 yellow-cube)");
  EXPECT_EQ(parse_ok("[ bolt bar3 ]").notation(), "[bolt bar3]");
  EXPECT_EQ(parse_ok("wood-bar5").notation(), "wood-bar5");
}

TEST(Notation, Fig25LiaisonGraphsAreEqual) {
  const LiaisonGraph a = LiaisonGraph::from_assembly(parse_ok(kFig25a));
  EXPECT_EQ(a.print("; "), "bolt#1 - bar3#1 - cube#1; bolt#2 - bar3#1 - cube#2; bolt#3 - cube#2");
  EXPECT_EQ(LiaisonGraph::from_assembly(parse_ok(kFig25b)), a);
  EXPECT_EQ(LiaisonGraph::from_assembly(parse_ok(kFig25c)), a);
}

TEST(Notation, Fig73LiaisonLines) {
  // Fig. 7.3: bolt 3 carries the 5-hole bar, whose subassembly has bolt 1 with the rhomb nut
  // as its bolt part and the assembly (bolt 2 cube 1) as its nut part.
  Assembly a = parse_ok("(bolt#3 misc:(bolt:(bolt#1 rhomb-nut) bar5 nut:(bolt#2 cube#1)) cube#2)");
  EXPECT_EQ(LiaisonGraph::from_assembly(a).print("\n"),
            "bolt#1 - rhomb-nut - bar5#1 - cube#1\nbolt#2 - cube#1\nbolt#3 - bar5#1 - cube#2");
}

TEST(Ports, BoltWithRhombNutKeepsThreadCubeTakesIt) {
  EXPECT_TRUE(parse_ok("(red-round-bolt orange-rhomb-nut)").free_ports().can_be_bolt());
  EXPECT_FALSE(parse_ok("(red-round-bolt yellow-cube)").free_ports().can_be_bolt());
  EXPECT_EQ(parse_ok("(red-round-bolt yellow-cube)").free_ports().threads, 3);
  EXPECT_EQ(parse_ok("(red-round-bolt wood-bar3 yellow-cube)").free_ports().holes, 2);
  EXPECT_EQ(part("wood-bar5").free_ports().holes, 5);
  EXPECT_DOUBLE_EQ(part("red-round-bolt").free_ports().bolt_thread, 6);
}

TEST(PutScrew, BuildsFig76HandStates) {
  // Fig. 7.6: ASSEMBLY 1 = bolt 3 + cube 2; ASSEMBLY 2 = bolt 2, 3-hole bar, ASSEMBLY 1;
  // ASSEMBLY 3 = bolt 1, ASSEMBLY 2, cube 1.
  auto a1 = screw(part("bolt#3"), part("cube#2"));
  ASSERT_TRUE(a1.ok()) << a1.error().message;
  auto a2p = put(part("bolt#2"), part("bar3"));
  ASSERT_TRUE(a2p.ok());
  EXPECT_TRUE(a2p->is_partial());
  auto a2 = screw(*a2p, *a1);
  ASSERT_TRUE(a2.ok()) << a2.error().message;
  auto a3p = put(part("bolt#1"), *a2);
  ASSERT_TRUE(a3p.ok()) << a3p.error().message;
  auto a3 = screw(*a3p, part("cube#1"));
  ASSERT_TRUE(a3.ok()) << a3.error().message;
  EXPECT_EQ(a3->notation(), kFig25c);
  EXPECT_EQ(LiaisonGraph::from_assembly(*a3), LiaisonGraph::from_assembly(parse_ok(kFig25a)));
}

TEST(PutScrew, BoltPartWithRhombNutTakesMore) {
  auto bolt = screw(part("bolt#1"), part("rhomb-nut"));
  ASSERT_TRUE(bolt.ok());
  auto more = put(*bolt, part("bar5"));
  ASSERT_TRUE(more.ok()) << more.error().message;
  EXPECT_EQ(more->notation(), "[bolt:(bolt#1 rhomb-nut) bar5]");
}

struct ErrorCase {
  const char* text;
  const char* message;
};

class NotationErrors : public testing::TestWithParam<ErrorCase> {};

TEST_P(NotationErrors, GiveColumnAndReason) {
  auto a = parse_assembly(GetParam().text);
  ASSERT_FALSE(a.ok()) << GetParam().text;
  EXPECT_EQ(a.error().message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NotationErrors,
    testing::Values(
        ErrorCase{"(bolt sprocket cube)",
                  "error at column 7: unknown part type \"sprocket\" (types: bolt, round-bolt, "
                  "hexagon-bolt, bar3, bar5, bar7, felly, socket, ring, cube, rhomb-nut)"},
        ErrorCase{"(pink-round-bolt cube)",
                  "error at column 2: unknown colour \"pink\" (colours: blue, green, ivory, "
                  "orange, purple, red, wood, yellow)"},
        ErrorCase{"(bolt wood-cube)",
                  "error at column 7: a cube does not come in wood (its colours: red, yellow, "
                  "blue, green)"},
        ErrorCase{"(bolt bar3 cube", "error at column 1: missing ')' to close the '(' at column 1"},
        ErrorCase{"(bolt bar3 cube]",
                  "error at column 16: ']' does not close the '(' at column 1; write ')'"},
        ErrorCase{"(bolt cube))", "error at column 12: unexpected ')' without an opening bracket"},
        ErrorCase{"(bolt (bolt bar3 cube) cube)",
                  "error at column 7: a nested assembly needs a role: write misc:(…), nut:(…) "
                  "or bolt:(…)"},
        ErrorCase{"(bolt misc:(bolt cube) cube)",
                  "error at column 7: misc:(bolt cube) has no free hole to act as a misc part"},
        ErrorCase{"(bolt nut:(bolt bar3 ring))",
                  "error at column 22: the assembly is complete but its last element ring is not "
                  "a nut part; write [ … ] for a partial assembly"},
        ErrorCase{"(bolt bar3 bar3 bar3 ring cube)",
                  "error at column 22: bolt has no thread left for ring (thread 6, used 6, needs "
                  "1)"},
        ErrorCase{"(bolt bar3 ring)",
                  "error at column 12: the assembly is complete but its last element ring is not "
                  "a nut part; write [ … ] for a partial assembly"},
        ErrorCase{"(bolt cube bar3)",
                  "error at column 7: cube is a nut part; only the last element of an assembly "
                  "can be one"},
        ErrorCase{"(bar3 bolt cube)",
                  "error at column 2: an assembly starts with its bolt part; bar3 is a misc part"},
        ErrorCase{"(bolt#1 bar3 nut:(bolt#1 cube))",
                  "error at column 14: bolt#1 occurs twice; an identity names one part"},
        ErrorCase{"[bolt]",
                  "error at column 1: a partial assembly needs at least one misc part after its "
                  "bolt part"},
        ErrorCase{"(bolt misc:[bolt bar3] cube)",
                  "error at column 7: a partial assembly can only be the bolt part; [bolt bar3] "
                  "must be tightened with a nut part first"},
        ErrorCase{"(bolt nut:(bolt cube) bar3 cube)",
                  "error at column 7: nut:(…) cannot stand here; an element between the bolt "
                  "part and the nut part is a misc part, write misc:(…)"},
        ErrorCase{"(bolt misc@cube:(bolt bar3 cube) cube)",
                  "error at column 7: cube in (bolt bar3 cube) has no free hole to act as a misc "
                  "part"},
        ErrorCase{"misc:(bolt cube)",
                  "error at column 1: a role (\"misc\") belongs to a nested assembly, not to the "
                  "whole; leave it out"},
        ErrorCase{"", "error at column 1: empty notation; write a part token or ( bolt … nut )"},
        ErrorCase{"(bolt cube) bar3",
                  "error at column 13: unexpected text after the assembly; write one assembly"},
        ErrorCase{"(bolt#x! cube)",
                  "error at column 2: \"bolt#x!\": the identity after '#' must be letters or "
                  "digits"},
        ErrorCase{"(bolt rhomb-nut bar3 cube)",
                  "error at column 7: rhomb-nut is a nut part; only the last element of an "
                  "assembly can be one (a bolt with a rhomb-nut that carries more parts is "
                  "written bolt:(bolt rhomb-nut) …)"}));

struct PutCase {
  const char* bolt;
  const char* other;
  bool screw;
  const char* message;
};

class PutScrewErrors : public testing::TestWithParam<PutCase> {};

TEST_P(PutScrewErrors, SayWhyNot) {
  Assembly b = parse_ok(GetParam().bolt);
  Assembly o = parse_ok(GetParam().other);
  auto r = GetParam().screw ? screw(b, o) : put(b, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PutScrewErrors,
    testing::Values(
        PutCase{"red-round-bolt", "yellow-cube", false,
                "a yellow-cube is a nut part; it cannot be put onto a bolt like a bar (screw it "
                "on)"},
        PutCase{"red-round-bolt", "wood-bar3", true,
                "a wood-bar3 is a misc part; it has no thread to screw a bolt into (put it on)"},
        PutCase{"wood-bar3", "wood-bar5", false,
                "a wood-bar3 is not a bolt part; put needs a bolt or an assembly with a bolt "
                "that has thread left"},
        PutCase{"red-round-bolt", "(blue-round-bolt yellow-cube)", false,
                "(blue-round-bolt yellow-cube) has no free hole left"},
        PutCase{"(red-round-bolt yellow-cube)", "wood-bar3", false,
                "(red-round-bolt yellow-cube) has no bolt with thread left to take more parts"},
        PutCase{"[red-round-bolt wood-bar3 wood-bar3 wood-bar3]", "wood-bar3", false,
                "red-round-bolt has no thread left for wood-bar3 (thread 6, used 6, needs 2)"},
        PutCase{"red-round-bolt", "[blue-round-bolt wood-bar3]", false,
                "the partial assembly [blue-round-bolt wood-bar3] must be tightened with a nut "
                "part before it can be put onto a bolt"},
        PutCase{"red-round-bolt", "blue-round-bolt", false,
                "a blue-round-bolt is a bolt; it cannot be put onto another bolt"}));

}  // namespace
}  // namespace werkbank::assembly
