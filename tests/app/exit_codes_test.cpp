// One exit-code rule for every command (issue 30): 0 ok, 1 a bad or missing input file or a
// failure the command reports, 2 a usage error. Every subcommand of `werkbank --help` is in
// the table below (a new one fails the test until it is added), and each is run with a flag it
// does not have, with a missing input file and with a binary one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_werkbank.hpp"

namespace werkbank {
namespace {

namespace fs = std::filesystem;
using testing_support::CommandRun;
using testing_support::listed_subcommands;

// One subcommand's invocation with an input file: `args` with {} for the file. "" = the
// command reads no input file (`why` says so).
struct InputCase {
  std::string args;
  std::string why;
};

// Every leaf subcommand: how it takes an input file.
const std::map<std::string, InputCase>& input_cases() {
  static const std::map<std::string, InputCase> cases = {
      {"demo", {"", "writes into a temporary folder of its own"}},
      {"help", {"", "prints help"}},
      {"catalogue", {"--file {}", ""}},
      {"assembly parse", {"", "reads its TEXT argument"}},
      {"assembly liaison", {"", "reads its TEXT argument"}},
      {"assembly canon", {"", "reads its TEXT argument"}},
      {"assembly same", {"", "reads its A and B arguments"}},
      {"assembly describe", {"", "reads its TEXT argument"}},
      {"assembly plan", {"", "reads its TEXT argument"}},
      {"assembly fuse", {"--visual {} --process {}", ""}},
      {"assembly recognise", {"{}", ""}},
      {"db init", {"", "creates the database it names"}},
      {"db list", {"--db {}", ""}},
      {"db show", {"'#1' --db {}", ""}},
      {"db name", {"'#1' propeller --db {}", ""}},
      {"db unname", {"propeller --db {}", ""}},
      {"db add", {"'(red-round-bolt wood-bar3 yellow-cube)' --plan {} --db {}.db", ""}},
      {"db plans", {"'#1' --db {}", ""}},
      {"db export", {"--db {}", ""}},
      {"db sessions", {"--db {}", ""}},
      {"db import", {"{} --db {}.db", ""}},
      {"plan verify", {"{} --against propeller --db {}", ""}},
      {"dialog", {"--scene {} --db {}.db </dev/null", ""}},
      {"replay", {"{}", ""}},
      {"run", {"--observations {}", ""}},
      {"serve", {"--observations {} --port 0", ""}},
      {"report", {"{} --out {}.html", ""}},
      {"skin run", {"{} --init global", ""}},
      {"skin eval", {"--images {} --masks {}", ""}},
      {"skin pixels", {"{}", ""}},
      {"skin fit", {"{}", ""}},
      {"skin locus", {"--locus {}", ""}},
      {"track", {"{}", ""}},
      {"gestures import", {"dollar1 {}", ""}},
      {"gestures train", {"{} --out {}.json", ""}},
      {"gestures eval", {"--models {} --test {}", ""}},
      {"gestures recognise", {"{} --models {}", ""}},
      {"actions recognize", {"{} --models {}", ""}},
      {"actions areas", {"{} --models {}", ""}},
      {"actions train", {"--examples {} --out {}.json", ""}},
      {"actions generate", {"", "writes generated streams"}},
      {"objects train", {"--images {} --out {}.yml.gz", ""}},
      {"objects detect", {"{}", ""}},
      {"objects eval", {"--images {}", ""}},
      {"speech grammar", {"--db {}", ""}},
      {"speech recognise", {"{}", ""}},
      {"speech say", {"", "speaks its text argument"}},
      {"sim person", {"", "writes generated frames"}},
      {"sim table", {"", "writes generated scenes"}},
      {"sim session", {"--plan {} --out {}.d", ""}},
      {"eval symbolic", {"--options {} --sessions 1", ""}},
      {"eval mistakes", {"", "generates its plans"}},
      {"eval session", {"--models {} --sessions 1", ""}},
      {"eval hands", {"--data {}", ""}},
      {"eval actions", {"--models {} --persons 1", ""}},
      {"eval areas", {"--models {} --persons 1", ""}},
      {"eval activities", {"--spec {} --persons 1", ""}},
      {"eval speech", {"--table {} --quick", ""}},
      {"soak", {"--models {} --minutes 1", ""}},
  };
  return cases;
}

// Every leaf subcommand ("db list", "run"), from the help texts.
std::vector<std::string> leaf_subcommands() {
  std::vector<std::string> leaves, todo = {""};
  while (!todo.empty()) {
    const std::string path = todo.back();
    todo.pop_back();
    const auto subs = listed_subcommands(testing_support::werkbank(path + " --help").out);
    if (subs.empty() && !path.empty()) leaves.push_back(path.substr(1));
    for (const auto& sub : subs) todo.push_back(path + " " + sub);
  }
  return leaves;
}

std::string with_file(const std::string& args, const fs::path& file) {
  std::string out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args.compare(i, 2, "{}") == 0) {
      out += "'" + file.string() + "'";
      ++i;
    } else {
      out += args[i];
    }
  }
  return out;
}

fs::path scratch() {
  const fs::path dir = fs::path(testing::TempDir()) / "werkbank_exit_codes";
  fs::create_directories(dir);
  return dir;
}

// `werkbank ARGS` with a minute's limit (a command that does not stop at a bad input would
// otherwise run an evaluation), HOME in the scratch folder (no default database touched).
CommandRun werkbank_limited(const std::string& args) {
  return testing_support::werkbank("--version >/dev/null; HOME='" + scratch().string() +
                                   "' timeout 60 " + std::string(WERKBANK_BINARY) + " " + args);
}

TEST(ExitCodes, EverySubcommandIsInTheTable) {
  const auto leaves = leaf_subcommands();
  EXPECT_GE(leaves.size(), 50u);
  for (const auto& leaf : leaves) EXPECT_TRUE(input_cases().count(leaf)) << leaf;
  std::set<std::string> listed(leaves.begin(), leaves.end());
  for (const auto& [name, c] : input_cases())
    EXPECT_TRUE(listed.count(name)) << name << " is in the table but not a subcommand";
}

class EverySubcommand : public testing::TestWithParam<std::string> {};

TEST_P(EverySubcommand, AnUnknownFlagIsAUsageErrorThatSaysWhatToRead) {
  const CommandRun r = testing_support::werkbank(GetParam() + " --frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("werkbank " + GetParam() + ": unknown flag \"--frobnicate\""),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("Run 'werkbank " + GetParam() + " --help'"), std::string::npos) << r.err;
}

TEST_P(EverySubcommand, AMissingInputFileExits1) {
  const auto& c = input_cases().at(GetParam());
  if (c.args.empty()) GTEST_SKIP() << c.why;
  const CommandRun r =
      werkbank_limited(GetParam() + " " + with_file(c.args, scratch() / "no-such-file"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("werkbank "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no-such-file"), std::string::npos) << "the file is not named: " << r.err;
}

TEST_P(EverySubcommand, ABinaryInputFileExits1WithAMessageOfItsOwn) {
  const auto& c = input_cases().at(GetParam());
  if (c.args.empty()) GTEST_SKIP() << c.why;
  const fs::path file =
      scratch() / ("binary-" + std::to_string(std::hash<std::string>{}(GetParam())) + ".bin");
  {
    std::mt19937 rng(30);
    std::ofstream out(file, std::ios::binary);
    out << '\x7f' << "ELF";
    for (int i = 0; i < 3000; ++i) out.put(static_cast<char>(rng() % 256));
  }
  const CommandRun r = werkbank_limited(GetParam() + " " + with_file(c.args, file));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("werkbank "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  // A few lines, never a flood (streams: the first five problems, a count, a verdict).
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 8) << r.err;
}

std::vector<std::string> all_subcommands() {
  std::vector<std::string> names;
  for (const auto& [name, c] : input_cases()) names.push_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Werkbank, EverySubcommand, testing::ValuesIn(all_subcommands()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& ch : name)
                             if (ch == ' ') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace werkbank
