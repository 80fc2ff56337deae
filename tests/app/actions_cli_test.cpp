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
