// `werkbank assembly …` as a user runs it: outputs, error messages and exit codes.
#include <gtest/gtest.h>

#include <string>

#include "run_werkbank.hpp"

namespace {

using werkbank::testing_support::CommandRun;
using werkbank::testing_support::werkbank;

const std::string kFig25a = "'(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))'";
const std::string kFig25b = "'(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))'";
const std::string kFig25c = "'(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)'";

TEST(AssemblyCli, ParsePrintsTheNormalisedNotation) {
  const CommandRun r = werkbank("assembly parse " + kFig25a);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))\n");
}

TEST(AssemblyCli, ParseErrorGivesColumnAndExits1) {
  const CommandRun r = werkbank("assembly parse '(red-round-bolt wood-bar3 green-sprocket)'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("error at column 27: ", 0), 0u) << r.err;
}

TEST(AssemblyCli, TheThreeDescriptionsOfFig25AreTheSame) {
  EXPECT_EQ(werkbank("assembly same " + kFig25a + " " + kFig25b).out, "same\n");
  EXPECT_EQ(werkbank("assembly same " + kFig25b + " " + kFig25c).out, "same\n");
  const CommandRun r = werkbank("assembly same " + kFig25a + " '(bolt#1 bar3 cube#1)'");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "different\n");
}

TEST(AssemblyCli, LiaisonLinesOfFig25) {
  const CommandRun r = werkbank("assembly liaison " + kFig25a);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The bar is on two bolts, so it gets an identity that both lines share.
  EXPECT_EQ(r.out, "bolt#1 - bar3#1 - cube#1\nbolt#2 - bar3#1 - cube#2\nbolt#3 - cube#2\n");
}

TEST(AssemblyCli, DescribeListsTheThesisDescriptions) {
  const CommandRun r = werkbank("assembly describe " + kFig25a);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& d : {kFig25a, kFig25b, kFig25c}) {
    EXPECT_NE(r.out.find(d.substr(1, d.size() - 2) + "\n"), std::string::npos) << d << r.out;
  }
}

TEST(AssemblyCli, FusionOfFig74GivesA2Star) {
  const std::string dir = std::string(WERKBANK_SOURCE_DIR) + "/data/examples/";
  const CommandRun r = werkbank("assembly fuse --visual " + dir + "fig74_visual.txt --process " +
                                dir + "fig74_process.txt");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("bolt#b - rhomb-nut - bar5#x - cube#b\n"), std::string::npos) << r.out;
}

TEST(AssemblyCli, MissingFileIsNamed) {
  const CommandRun r = werkbank("assembly fuse --visual /nonexistent/v.txt --process /x/p.txt");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/v.txt"), std::string::npos) << r.err;
}

TEST(AssemblyCli, UnknownAssemblySubcommandExits2) {
  const CommandRun r = werkbank("assembly explode '(bolt cube)'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("explode"), std::string::npos) << r.err;
}

}  // namespace
