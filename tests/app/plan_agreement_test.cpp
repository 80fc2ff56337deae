// One two-hand semantics (issue 11): the same plans through `werkbank db add NOTATION --plan
// P`, `werkbank plan verify P --against NAME` and the dialog's guide (a guided rebuild that
// observes the plan's actions as event lines), run as a user types them, through the real
// binary and temporary database files. All three run the plan on reasoning's TwoHandModel,
// so they must agree on accepted/refused and on the assembly built.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_werkbank.hpp"

namespace {

using werkbank::testing_support::CommandRun;
using werkbank::testing_support::slurp;
using werkbank::testing_support::werkbank;

struct Case {
  std::string name;
  std::string plan;    // a file under data/plans, or the plan text
  std::string target;  // the notation stored as "target"
  bool accepted;
  std::string built;        // the assembly built when the plan can be done but differs
  int impossible_line = 0;  // the line of the step that cannot be done
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string temp(const std::string& file) {
  return (std::filesystem::path(testing::TempDir()) / ("agreement_" + file)).string();
}

std::string fresh_database(const std::string& name) {
  const std::string path = temp(name + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return path;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string shell_quoted(const std::string& s) { return "'" + s + "'"; }

// The plan's actions as the person would do them, as event lines: each part a plan picks is
// first added to the table (`new`), then picked; joins get fresh result ids; a `place NAME`
// names the last thing picked or made, and a later `pick NAME` picks that table item.
std::vector<std::string> event_lines(const std::string& plan_text) {
  std::vector<std::string> lines;
  std::map<std::string, std::string> placed;
  std::string last;
  int n = 0;
  std::istringstream in(plan_text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    const std::string step = line.substr(0, space);
    const std::string argument = space == std::string::npos ? "" : line.substr(space + 1);
    nlohmann::json e;
    if (step == "pick") {
      if (auto it = placed.find(argument); it != placed.end()) {
        last = it->second;
      } else {
        last = "p" + std::to_string(++n);
        lines.push_back(nlohmann::json{{"event", "new"}, {"id", last}, {"part", argument}}.dump());
      }
      e = {{"event", "pick"}, {"id", last}};
    } else if (step == "put" || step == "screw") {
      last = "a" + std::to_string(++n);
      e = {{"event", step}, {"id", last}};
    } else if (step == "place") {
      if (!argument.empty()) placed[argument] = last;
      e = {{"event", "place"}};
    } else {
      e = {{"event", "new"}, {"id", "p" + std::to_string(++n)}, {"part", argument}};
    }
    lines.push_back(e.dump());
  }
  return lines;
}

struct Outcome {
  bool accepted = false;
  std::string text;  // what the command said (stdout + stderr, or the replies)
};

class PlanAgreement : public testing::TestWithParam<Case> {};

TEST_P(PlanAgreement, DbAddPlanVerifyAndTheGuideAgree) {
  const Case& c = GetParam();
  std::string plan_text = c.plan;
  std::string plan_file = temp(c.name + ".plan");
  if (c.plan.find('\n') == std::string::npos) {
    plan_file = std::string(WERKBANK_SOURCE_DIR) + "/data/plans/" + c.plan;
    plan_text = slurp(plan_file);
    ASSERT_FALSE(plan_text.empty()) << plan_file;
  } else {
    write(plan_file, plan_text);
  }

  // 1. werkbank db add NOTATION --name target --plan P: stored only if the plan builds it.
  const std::string added_db = fresh_database(c.name + "_add");
  const CommandRun add = werkbank("db add " + shell_quoted(c.target) + " --name target --plan " +
                                  shell_quoted(plan_file) + " --db " + shell_quoted(added_db));
  const Outcome by_add{add.exit_code == 0, add.out + add.err};
  ASSERT_TRUE(add.exit_code == 0 || add.exit_code == 1) << add.err;

  // 2. werkbank plan verify P --against target, the target stored without a plan.
  const std::string verify_db = fresh_database(c.name + "_verify");
  ASSERT_EQ(werkbank("db add " + shell_quoted(c.target) + " --name target --db " +
                     shell_quoted(verify_db))
                .exit_code,
            0);
  const CommandRun verify = werkbank("plan verify " + shell_quoted(plan_file) +
                                     " --against target --db " + shell_quoted(verify_db));
  ASSERT_TRUE(verify.exit_code == 0 || verify.exit_code == 1) << verify.err;
  const Outcome by_verify{verify.exit_code == 0, verify.out};

  // 3. The guide along P: the target with P as its plan (imported as a user would bring a
  //    database from elsewhere, since `db add --plan` refuses a plan that does not build it),
  //    then `let's build the target` and P's actions as observed event lines.
  auto exported = werkbank("db export --json --db " + shell_quoted(verify_db));
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  auto doc = nlohmann::json::parse(exported.out);
  nlohmann::json target_id;
  for (const auto& a : doc["assemblies"])
    if (a["names"] == nlohmann::json::array({"target"})) target_id = a["id"];
  ASSERT_FALSE(target_id.is_null()) << exported.out;
  doc["plans"] = nlohmann::json::array({{{"id", 1},
                                         {"assembly", target_id},
                                         {"title", c.name},
                                         {"steps", plan_text},
                                         {"recorded_at", "2026-12-16T00:00:00Z"}}});
  const std::string guide_db = fresh_database(c.name + "_guide");
  write(temp(c.name + ".json"), doc.dump());
  ASSERT_EQ(werkbank("db import " + shell_quoted(temp(c.name + ".json")) + " --db " +
                     shell_quoted(guide_db))
                .exit_code,
            0);
  write(temp(c.name + "_scene.json"), R"({"table":[],"hands":{"left":null,"right":null}})");
  std::string input = "let's build the target\n";
  for (const auto& line : event_lines(plan_text)) input += line + "\n";
  input += "what is on the table?\n";
  write(temp(c.name + ".in"), input);
  const CommandRun guide =
      werkbank("dialog --json --scene " + shell_quoted(temp(c.name + "_scene.json")) + " --db " +
               shell_quoted(guide_db) + " < " + shell_quoted(temp(c.name + ".in")));
  ASSERT_EQ(guide.exit_code, 0) << guide.err;
  std::vector<nlohmann::json> replies;
  std::istringstream lines(guide.out);
  for (std::string line; std::getline(lines, line);) replies.push_back(nlohmann::json::parse(line));
  ASSERT_GE(replies.size(), 2u) << guide.out;
  EXPECT_EQ(replies.front()["act"], "guide") << guide.out;
  // It guides along P itself (not a plan made from the target's structure).
  int steps = 0;
  for (const auto& line : event_lines(plan_text))
    steps += line.find("\"new\"") == std::string::npos;
  EXPECT_NE(
      replies.front()["reply"].get<std::string>().find("(" + std::to_string(steps) + " steps)"),
      std::string::npos)
      << replies.front()["reply"];
  Outcome by_guide;
  std::string rejected;
  for (const auto& r : replies) {
    const std::string text = r["reply"];
    by_guide.text += text + "\n";
    if (text.find("That was the last step: you have built the target.") != std::string::npos)
      by_guide.accepted = true;
    if (r["act"] == "reject" && rejected.empty()) rejected = text;
  }
  const std::string table = replies.back()["reply"];

  SCOPED_TRACE("db add: " + by_add.text + "plan verify: " + by_verify.text + "guide:\n" +
               by_guide.text);
  // They agree on accepted / refused ...
  EXPECT_EQ(by_add.accepted, c.accepted);
  EXPECT_EQ(by_verify.accepted, c.accepted);
  EXPECT_EQ(by_guide.accepted, c.accepted);
  // ... and on what was built, or on the step that cannot be done and why.
  if (c.accepted) {
    EXPECT_EQ(by_verify.text, "match\n");
    EXPECT_NE(table.find("the target at"), std::string::npos) << table;
    EXPECT_TRUE(rejected.empty()) << rejected;
  } else if (!c.built.empty()) {
    EXPECT_NE(by_add.text.find("the plan builds " + c.built + ", not "), std::string::npos);
    EXPECT_NE(table.find("the assembly " + c.built + " at"), std::string::npos) << table;
    EXPECT_TRUE(rejected.empty()) << rejected;
    // Every difference verify lists, the guide says at the last step.
    std::istringstream differences(by_verify.text);
    for (std::string d; std::getline(differences, d);)
      EXPECT_NE(by_guide.text.find(d), std::string::npos) << d;
    EXPECT_NE(by_guide.text.find("That was the last step, but the result is not the target"),
              std::string::npos);
  } else {
    const std::string at = "line " + std::to_string(c.impossible_line) + ": ";
    EXPECT_NE(by_add.text.find(at), std::string::npos);
    ASSERT_EQ(by_verify.text.rfind("impossible step: " + at, 0), 0u);
    EXPECT_FALSE(rejected.empty()) << "the guide accepted every observed action";
    // The same reason, unless the guide's event names a table item that is gone.
    const std::string why = by_verify.text.substr(by_verify.text.find(": ", at.size() + 17) + 2);
    if (rejected.find("no table item has the id") == std::string::npos) {
      EXPECT_NE(rejected.find(why.substr(0, why.size() - 1)), std::string::npos)
          << rejected << " vs " << why;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Plans, PlanAgreement,
    testing::Values(
        Case{"demo_propeller", "demo-propeller.plan", "(red-round-bolt wood-bar3 yellow-cube)",
             true, "", 0},
        Case{"with_ring", "demo-propeller-with-ring.plan", "(red-round-bolt wood-bar3 yellow-cube)",
             false, "(red-round-bolt purple-ring wood-bar3 yellow-cube)", 0},
        Case{"impossible", "demo-propeller-impossible.plan",
             "(red-round-bolt wood-bar3 yellow-cube)", false, "", 4},
        // Fig. 7.6: subassemblies built and placed first, picked again by name.
        Case{"fig_7_6",
             "pick bolt#3\npick cube#2\nscrew\nplace ASSEMBLY 1\npick bolt#2\npick bar3\nput\n"
             "pick ASSEMBLY 1\nscrew\nplace ASSEMBLY 2\npick bolt#1\npick ASSEMBLY 2\nput\n"
             "pick cube#1\nscrew\nplace\n",
             "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)", true, "", 0},
        // A wrong part: a blue bolt where the red one belongs.
        Case{"wrong_part",
             "pick blue-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n",
             "(red-round-bolt wood-bar3 yellow-cube)", false,
             "(blue-round-bolt wood-bar3 yellow-cube)", 0},
        // An impossible step: a bar screwed like a nut.
        Case{"impossible_screw", "pick red-round-bolt\npick wood-bar3\nscrew\nplace\n",
             "(red-round-bolt wood-bar3 yellow-cube)", false, "", 3},
        // Placing a partial assembly (p. 44, footnote 3), then finishing it.
        Case{"place_partial",
             "pick red-round-bolt\npick wood-bar3\nput\nplace P\npick P\npick yellow-cube\n"
             "screw\nplace\n",
             "(red-round-bolt wood-bar3 yellow-cube)", false, "", 4},
        // A name placed earlier picked twice: A went into B, it is no longer on the table
        // (the target is what a copy of A would have built).
        Case{"pick_placed_twice",
             "pick red-round-bolt#1\npick yellow-cube#1\nscrew\nplace A\npick blue-round-bolt#2\n"
             "pick wood-bar5#3\nput\npick A\nscrew\nplace B\npick green-round-bolt#4\npick A\n"
             "screw\nplace\n",
             "(green-round-bolt#4 nut:(red-round-bolt#1 yellow-cube#1))", false, "", 12}),
    [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
