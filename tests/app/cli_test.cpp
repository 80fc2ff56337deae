// The werkbank command line: help, version, unknown subcommands and flags, the demo.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

struct CommandRun {
  int exit_code;
  std::string out;  // stdout and stderr, in that order
  std::string err;
};

// Runs the werkbank binary with `args` (a shell-quoted string).
CommandRun werkbank(const std::string& args) {
  // ctest runs tests in parallel: one pair of files per test.
  const std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out_file = testing::TempDir() + "werkbank_cli_" + name + ".out";
  const std::string err_file = testing::TempDir() + "werkbank_cli_" + name + ".err";
  const std::string command =
      std::string(WERKBANK_BINARY) + " " + args + " >" + out_file + " 2>" + err_file;
  const int status = std::system(command.c_str());
  auto slurp = [](const std::string& path) {
    std::string text;
    if (FILE* f = std::fopen(path.c_str(), "rb")) {
      std::array<char, 4096> buf{};
      std::size_t n = 0;
      while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) text.append(buf.data(), n);
      std::fclose(f);
    }
    return text;
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out_file), slurp(err_file)};
}

TEST(Cli, HelpListsSubcommands) {
  const CommandRun r = werkbank("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("demo"), std::string::npos);
  EXPECT_NE(r.out.find("catalogue"), std::string::npos);
}

TEST(Cli, VersionPrintsTheVersion) {
  const CommandRun r = werkbank("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("werkbank 0.", 0), 0u) << r.out;
}

TEST(Cli, UnknownSubcommandIsNamedAndExitsWith2) {
  const CommandRun r = werkbank("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST(Cli, UnknownFlagIsNamedAndExitsWith2) {
  const CommandRun r = werkbank("catalogue --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
}

TEST(Cli, EverySubcommandHasHelp) {
  for (const char* sub : {"demo", "catalogue"}) {
    const CommandRun r = werkbank(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

TEST(Cli, CatalogueListsEveryTypeOfTheThesis) {
  const CommandRun r = werkbank("catalogue");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* type : {"round-bolt", "hexagon-bolt", "bar3", "bar5", "bar7", "felly", "socket",
                           "ring", "cube", "rhomb-nut"}) {
    EXPECT_NE(r.out.find(type), std::string::npos) << type;
  }
}

TEST(Cli, BrokenCatalogueFileNamesEntryAndField) {
  const std::string path = testing::TempDir() + "broken_parts.json";
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs(R"({"types":[{"type":"bar3","function":"misc","holes":-1,"threads":0,)"
             R"("thickness":2,"colours":["wood"]}]})",
             f);
  std::fclose(f);
  const CommandRun r = werkbank("catalogue --file " + path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("types[0] (bar3): holes must be an integer in [0,100], got -1"),
            std::string::npos)
      << r.err;
}

TEST(Cli, DemoRuns) {
  const std::string db = testing::TempDir() + "werkbank_demo_test.db";
  std::remove(db.c_str());
  const CommandRun r = werkbank("demo --db " + db);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("The part catalogue"), std::string::npos);
}

}  // namespace
