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
// round bolt o3 is picked by the right hand with the largest P_O, the bar o7 by the left, the
// Connect makes both hands unknown, and the next place resolves them.
TEST(ActionsCli, DemoShowsRecognisedPickPlaceConnectWithObjectProbabilities) {
  const auto r = run("demo --only \"object context\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("t =  1.84 s  pick    right o3 red round-bolt     P_O: o3 0.50 o8 0.29 "
                       "o14 0.12\n      hands now: left empty, right o3"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("t =  4.16 s  pick    left  o7 wood bar5          P_O: o7 0.29"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("t =  6.48 s  connect       o7+o3                 Put\n      hands now: "
                       "left unknown, right unknown"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("t =  8.84 s  place   left  o7+o3\n      hands now: left empty, right "
                       "empty  (the hand contents were unknown after the connect"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Truth: pick right o3 (red round-bolt); pick left o7 (wood bar5); connect;"),
            std::string::npos)
      << r.out;
}
