// `werkbank actions …` as a user runs it: errors name what is wrong, a generated sequence gives
// event lines with objects, a malformed line is reported with its line number and skipped.
#include <gtest/gtest.h>

#include <fstream>

#include "run_werkbank.hpp"

namespace {
auto run(const std::string& args) { return werkbank::testing_support::werkbank(args); }
}  // namespace

TEST(ActionsCli, UnknownDomainIsAnError) {
  const auto r = run("actions recognize --domain nowhere -");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no action domain 'nowhere'"), std::string::npos) << r.err;
}

TEST(ActionsCli, GeneratedSequenceGivesPickEventsWithObjects) {
  const std::string file = ::testing::TempDir() + "actions_cli_sequence.jsonl";
  const auto g = run("actions generate --person 101 --out " + file);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.err.find("truth: pick right"), std::string::npos) << g.err;
  {
    std::ofstream append(file, std::ios::app);
    append
        << "{\"t\":0.5,\"stream\":\"objects\",\"objects\":[{\"type\":\"cube\",\"x\":1,\"y\":2}]}\n";
  }
  const auto r = run("actions recognize --domain construction " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 366 frames of objects and hands lines; the appended line is line 733.
  EXPECT_NE(r.err.find(file + ":733: object 1 has no \"id\""), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("{\"t\":1.8,\"event\":\"pick\",\"hand\":\"right\",\"object\":\"o"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"event\":\"connect\""), std::string::npos) << r.out;
}

// The demo section runs the recogniser on validation person 202's sequence 1 (seeded): the red
// round bolt o3 is picked by the right hand with the largest P_O, the bar o7 by the left, each
// Connect makes both hands unknown, and the next pick (the nut) or place resolves them.
TEST(ActionsCli, DemoShowsRecognisedPickPlaceConnectWithObjectProbabilities) {
  const auto r = run("demo --only \"object context\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every action of the truth, each pick with its object (P_O shares of Eq. 6.9), the hand
  // contents unknown after each Connect until the next Pick / Place resolves them.
  const char* const lines[] = {
      "t =  1.84 s  pick    right o3 red round-bolt     P_O: o3 1.00\n"
      "      hands now: left empty, right o3",
      "t =  4.16 s  pick    left  o7 wood bar5          P_O: o7 1.00 o5 0.00\n",
      "t =  6.52 s  connect       o7+o3                 Put\n"
      "      hands now: left unknown, right unknown",
      "t =  8.84 s  pick    left  o1 orange rhomb-nut   P_O: o1 0.99 o2 0.01 o5 0.00\n"
      "      hands now: left o1, right o7+o3  (the hand contents were unknown after the connect; "
      "this pick shows the right hand holds o7+o3)",
      "t = 12.88 s  connect       o1+o7+o3              Screw L\n",
      "t = 15.04 s  place   right o1+o7+o3\n"
      "      hands now: left empty, right empty  (the hand contents were unknown after the "
      "connect; this place shows this hand held the connected parts"};
  for (const char* line : lines)
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  EXPECT_NE(r.out.find("Truth: pick right o3 (red round-bolt); pick left o7 (wood bar5); connect;"),
            std::string::npos)
      << r.out;
}
