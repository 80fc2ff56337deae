// `werkbank dialog --scene S --db D --json` as a user types it: utterance lines and event
// lines on stdin, one JSON reply per line; the scene is the Workbench's (the command is a
// configuration of it), so observed events obey the two-hand semantics and a refused event
// changes nothing — and a Workbench with the dialog attached by hand replies the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_werkbank.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace {

using werkbank::testing_support::CommandRun;
using werkbank::testing_support::werkbank;

std::string fresh_database(const std::string& name) {
  const std::string db = testing::TempDir() + "dialog_cli_" + name + ".db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
  return db;
}

std::vector<nlohmann::json> dialog(const std::string& name, const std::string& input) {
  const std::string dir = testing::TempDir();
  const std::string db = fresh_database(name);
  std::ofstream(dir + "dialog_cli_" + name + ".in") << input;
  const CommandRun r = werkbank("dialog --json --scene " + std::string(WERKBANK_SOURCE_DIR) +
                                "/data/dialog/demo_scene.json --db " + db + " < " + dir +
                                "dialog_cli_" + name + ".in");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> replies;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) replies.push_back(nlohmann::json::parse(line));
  return replies;
}

TEST(DialogCli, UtterancesAndEventLinesOnStdin) {
  const auto r = dialog("session",
                        "take the bolt\n"
                        "the red one\n"
                        "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p1\"}\n"
                        "\n"
                        "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p4\"}\n"
                        "{\"event\":\"pick\",\"id\":\"p4\"}\n"
                        "{\"event\":\"put\"}\n"
                        "{\"event\":\"place\",\"x\":10,\"y\":10}\n"
                        "what is in my hands?\n"
                        "{\"event\":\"jump\"}\n");
  ASSERT_EQ(r.size(), 6u);  // the first pick and the blank line say nothing
  EXPECT_EQ(r[0]["act"], "clarify");
  EXPECT_EQ(r[0]["candidates"], nlohmann::json::array({"p1", "p2", "p3"}));
  EXPECT_EQ(r[1]["act"], "instruction");
  EXPECT_EQ(r[1]["action"]["verb"], "take");
  EXPECT_EQ(r[1]["action"]["object"], "p1");
  // An event outside guidance says nothing; a refused one says why and changes nothing.
  EXPECT_EQ(r[2]["act"], "reject");
  EXPECT_EQ(r[2]["input"], "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p4\"}");
  EXPECT_EQ(r[2]["reply"], "event pick: the left hand already holds red-round-bolt");
  // A partial assembly is not placed (thesis p. 44, footnote 3), said in plain words (issue 30).
  EXPECT_EQ(r[3]["act"], "reject");
  EXPECT_EQ(r[3]["reply"],
            "The partial assembly [red-round-bolt wood-bar3] is not finished: it falls apart "
            "without a nut part. Screw a cube or a rhomb nut onto it.");
  EXPECT_EQ(r[4]["reply"],
            "Your left hand holds the partial assembly [red-round-bolt wood-bar3] and your "
            "right hand is empty.");
  EXPECT_EQ(r[4]["referents"], nlohmann::json::array({"a1"}));
  EXPECT_EQ(r[5]["reply"],
            "event jump: unknown event (events: pick, place, put, screw, unscrew, new)");
}

TEST(DialogCli, GuidedRebuildGivesFeedbackOnEachObservedAction) {
  const auto r = dialog("guide",
                        "{\"event\":\"pick\",\"id\":\"p1\"}\n"
                        "{\"event\":\"pick\",\"id\":\"p4\"}\n"
                        "{\"event\":\"put\"}\n"
                        "{\"event\":\"pick\",\"id\":\"p5\"}\n"
                        "{\"event\":\"screw\"}\n"
                        "{\"event\":\"place\",\"x\":250,\"y\":320}\n"
                        "this is the propeller\n"
                        "let's build the propeller\n"
                        "{\"event\":\"new\",\"id\":\"p8\",\"part\":\"red-round-bolt\"}\n"
                        "{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p8\"}\n"
                        "{\"event\":\"place\"}\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0]["act"], "naming");
  EXPECT_EQ(r[0]["referents"], nlohmann::json::array({"a1"}));  // Fig. 2.13: a1 throughout
  EXPECT_EQ(r[1]["reply"],
            "Let's build the propeller (6 steps). Step 1 of 6: pick up a red round bolt.");
  EXPECT_EQ(r[2]["act"], "guide");
  EXPECT_EQ(r[2]["input"], "{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p8\"}");
  EXPECT_EQ(r[2]["reply"], "Good. Step 2 of 6: pick up a three-hole bar.");
  // Putting the bolt down again undoes step 1 (issue 30: no new mistake).
  EXPECT_EQ(r[3]["reply"], "That undoes step 1. Step 1 of 6: pick up a red round bolt.");
}

// Issue 11: the command and a Workbench configured by hand (the scene file, the database as
// the store, the lines as a source, attach_dialog) give the same replies, refusals and the
// guide's feedback included.
TEST(DialogCli, TheCommandRepliesAsAWorkbenchWithTheDialogAttached) {
  const std::string input =
      "what is on the table?\n"
      "take the bolt\n"
      "the red one\n"
      "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p1\"}\n"
      "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p4\"}\n"
      "{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p4\"}\n"
      "{\"event\":\"put\",\"hand\":\"left\"}\n"
      "{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p5\"}\n"
      "{\"event\":\"screw\",\"hand\":\"left\"}\n"
      "{\"event\":\"place\",\"hand\":\"left\",\"x\":250,\"y\":320}\n"
      "this is the propeller\n"
      "let's build the propeller\n"
      "{\"event\":\"new\",\"id\":\"p8\",\"part\":\"red-round-bolt\"}\n"
      "{\"event\":\"pick\",\"hand\":\"right\",\"id\":\"p8\"}\n"
      "what next?\n"
      "{\"event\":\"place\"}\n"
      "{\"event\":\"jump\"}\n";
  const auto command = dialog("same", input);

  auto database = werkbank::db::Database::open(fresh_database("same_bench"));
  ASSERT_TRUE(database) << database.error().message;
  werkbank::db::DatabaseAssemblyStore store(database.value());
  werkbank::dialog::Dialog dialog(&store);
  werkbank::pipeline::WorkbenchOptions options;
  options.scene = std::string(WERKBANK_SOURCE_DIR) + "/data/dialog/demo_scene.json";
  auto workbench = werkbank::pipeline::Workbench::create(options);
  ASSERT_TRUE(workbench) << workbench.error().message;
  std::vector<nlohmann::json> bench;
  werkbank::pipeline::attach_dialog(workbench.value(), dialog, [&](const auto& reply) {
    bench.push_back(nlohmann::json::parse(werkbank::dialog::to_json(reply)));
  });
  std::istringstream lines(input);
  workbench.value().add_source(werkbank::pipeline::dialog_line_source(lines, "lines"));
  ASSERT_TRUE(workbench.value().run().ok());

  // Utterances, the refused pick, the guide's two feedbacks and the unknown event reply.
  ASSERT_EQ(command.size(), 10u);
  EXPECT_EQ(command, bench);
  EXPECT_EQ(command[3]["act"], "reject");
  EXPECT_EQ(command[6]["act"], "guide");
  EXPECT_EQ(command[6]["reply"], "Good. Step 2 of 6: pick up a three-hole bar.");
  EXPECT_EQ(command[9]["act"], "reject");
}

// Issue 18: the virtual constructor carries each instruction out (its event lines are applied
// and printed as action events), and --session refuses what it cannot recall.
TEST(DialogCli, ActCarriesInstructionsOutAndSessionNeedsARecordedSession) {
  const std::string dir = testing::TempDir();
  const std::string db = fresh_database("act");
  std::ofstream(dir + "dialog_cli_act.in") << "take the red bolt\nwhat is in my left hand?\n";
  const std::string scene = std::string(WERKBANK_SOURCE_DIR) + "/data/dialog/demo_scene.json";
  const CommandRun r = werkbank("dialog --json --act --scene " + scene + " --db " + db + " < " +
                                dir + "dialog_cli_act.in");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> lines;
  std::istringstream out(r.out);
  for (std::string line; std::getline(out, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0]["action"]["hand"], "left");
  EXPECT_EQ(lines[1]["event"], "pick");
  EXPECT_EQ(lines[1]["id"], "p1");
  EXPECT_EQ(lines[2]["reply"], "Your left hand holds the red round bolt.");
  for (const auto& [flag, message] : std::vector<std::pair<std::string, std::string>>{
           {"--session 7", "no session 7 in the database"},
           {"--session last", "the database has no recorded session"},
           {"--session seven", "--session must be a session number or 'last', got 'seven'"}}) {
    const CommandRun refused = werkbank("dialog " + flag + " --scene " + scene + " --db " + db +
                                        " < " + dir + "dialog_cli_act.in");
    EXPECT_EQ(refused.exit_code, 1) << flag;
    EXPECT_NE(refused.err.find(message), std::string::npos) << refused.err;
  }
}

}  // namespace

namespace {

// --lang: auto (the default) answers each line in its own language; de reads every line as
// German; a language werkbank does not speak is refused.
TEST(DialogCli, LangChoosesTheLanguageOfEachReply) {
  const auto r = dialog("lang",
                        "nimm die Schraube\n"
                        "die rote\n"
                        "{\"event\":\"pick\",\"hand\":\"left\",\"id\":\"p1\"}\n"
                        "what is in my left hand?\n"
                        "was habe ich in der linken Hand?\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0]["reply"], "Welche Schraube: die rote, die gelbe oder die blaue?");
  EXPECT_EQ(r[1]["action"]["object"], "p1");
  EXPECT_EQ(r[1]["reply"], "Nimm die rote Rundkopfschraube mit deiner linken Hand.");
  EXPECT_EQ(r[2]["reply"], "Your left hand holds the red round bolt.");
  EXPECT_EQ(r[3]["reply"], "Deine linke Hand hält die rote Rundkopfschraube.");
  const std::string db = fresh_database("lang_fr");
  const CommandRun fr = werkbank("dialog --lang fr --db " + db + " < /dev/null");
  EXPECT_NE(fr.exit_code, 0);
  EXPECT_NE(fr.err.find("--lang"), std::string::npos) << fr.err;
}

// The chain a user types: `werkbank run … | tail -1 > scene.json`, then `werkbank dialog --scene
// scene.json` talks about what the run left on the table.
TEST(DialogCli, TheSceneARunEndsWithIsTheDialogsScene) {
  const std::string dir = testing::TempDir();
  const std::string scene = dir + "dialog_cli_run_scene.json";
  const CommandRun run = werkbank("run --generate 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto last = run.out.find_last_of('\n', run.out.size() - 2);
  std::ofstream(scene) << run.out.substr(last + 1);
  std::ofstream(dir + "dialog_cli_run_scene.in") << "what is on the table?\n";
  const std::string db = fresh_database("run_scene");
  const CommandRun r = werkbank("dialog --json --scene " + scene + " --db " + db + " < " + dir +
                                "dialog_cli_run_scene.in");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto reply = nlohmann::json::parse(r.out);
  EXPECT_EQ(reply["reply"],
            "On the table: the assembly (yellow-hexagon-bolt red-felly orange-rhomb-nut) at "
            "(151, 760).");  // no internal identities (issue 30)
  std::ofstream(dir + "dialog_cli_bad_scene.json") << R"({"tabel":[]})";
  const CommandRun bad =
      werkbank("dialog --scene " + dir + "dialog_cli_bad_scene.json --db " + db + " < /dev/null");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("dialog_cli_bad_scene.json: unknown key \"tabel\""), std::string::npos)
      << bad.err;
}

}  // namespace
