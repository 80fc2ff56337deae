// `werkbank actions …` as a user runs it: errors name what is wrong, a generated sequence gives
// event lines with objects, a malformed line is reported with its line number and skipped.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

// The office domain (thesis 6.6-6.7) through the same commands: a generated person's stream
// gives the office actions with their objects, the areas command writes an areas stream and a
// picture, and the demo section shows person 201's seven actions, all of them right.
TEST(ActionsCli, OfficeStreamsGiveActionsAndUnifiedAreas) {
  const std::string dir = ::testing::TempDir();
  const auto t =
      run("actions train --domain office --generated --out " + dir + "office_models.json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto g = run("actions generate --domain office --person 201 --repetitions 1 --out " + dir +
                     "office.jsonl");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.err.find("truth: take cup: pick right o1 (cup)"), std::string::npos) << g.err;
  const auto r = run("actions recognize --domain office --models " + dir + "office_models.json " +
                     dir + "office.jsonl");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("{\"t\":2.96,\"event\":\"pick\",\"action\":\"take cup\",\"hand\":\"right\","
                       "\"object\":\"o1\",\"type\":\"cup\""),
            std::string::npos)
      << r.out;
  const auto a =
      run("actions areas --domain office --models " + dir + "office_models.json --at 2 " +
          "--svg " + dir + "office.svg --out " + dir + "areas.jsonl " + dir + "office.jsonl");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("picture of t = 2 s"), std::string::npos) << a.err;
  std::ifstream svg(dir + "office.svg");
  const std::string picture((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(picture.find("<polygon fill="), std::string::npos);
  EXPECT_NE(picture.find(">cup "), std::string::npos);  // the cup's area or the cup
}

TEST(ActionsCli, OfficeDemoShowsTheSevenActionsAndThePicture) {
  const auto r = run("demo --only office");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line :
       {"s  take cup         pick  o1 cup  p = 1.00", "s  stop drinking    place o1 cup",
        "s  pick up phone    pick  o5 phone", "s  hang up phone    place o5 phone",
        "s  pick book        pick  o2 book", "s  stop reading     place o2 book",
        "s  type on keyboard touch o4 keyboard"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  EXPECT_NE(r.out.find("Picture of the areas at t = "), std::string::npos) << r.out;
}

// `actions generate --labelled` writes a labelled stream that `actions train --examples` takes;
// a broken label line stops the training with its file and line; the real-clip evaluation of a
// missing folder is skipped with a message.
TEST(ActionsCli, LabelledStreamsTrainAndBadLabelLinesNameFileAndLine) {
  const std::string file = ::testing::TempDir() + "actions_cli_labelled.jsonl";
  const auto g = run("actions generate --labelled --person 1 --seed 1 --out " + file);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const std::string models = ::testing::TempDir() + "actions_cli_labelled_models.json";
  const auto t = run("actions train --examples " + file + " --out " + models);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  // p. 105's sequence: 3 Picks + 1 Place of 2 children, 2 Connects of 2; both Connects typed.
  EXPECT_NE(
      t.err.find(
          "on 12 child segments (0 found in parent labels) and 2 Connects of 1 labelled streams"),
      std::string::npos)
      << t.err;
  EXPECT_NE(t.err.find("trained 8 trajectory models and 2 Put/Screw references"), std::string::npos)
      << t.err;
  {
    std::ofstream append(file, std::ios::app);
    append << "{\"t\":0.5,\"stream\":\"label\",\"end\":0.9,\"hand\":\"left\",\"child\":\"Grab\","
              "\"parent\":\"Pick\"}\n";
  }
  const auto bad = run("actions train --examples " + file + " --out " + models);
  EXPECT_EQ(bad.exit_code, 1);
  // 382 frames of objects and hands lines and 18 label lines; the appended line is line 783.
  EXPECT_NE(bad.err.find(file + ":783: unknown child model \"Grab\""), std::string::npos)
      << bad.err;
  const auto both = run("actions train --generated --examples " + file + " --out " + models);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("give either --generated or --examples FILE..."), std::string::npos)
      << both.err;

  const auto real = run("eval actions --something-else /nonexistent/something-else");
  EXPECT_EQ(real.exit_code, 0) << real.err;
  EXPECT_NE(real.err.find("skipped: no Something-Else clips in /nonexistent/something-else"),
            std::string::npos)
      << real.err;
}

namespace {

// The lines of `from` without the child label lines: a stream labelled at the parent level.
void write_parent_labels_only(const std::string& from, const std::string& to) {
  std::ifstream in(from);
  std::ofstream out(to);
  for (std::string line; std::getline(in, line);)
    if (line.find("\"child\":") == std::string::npos) out << line << "\n";
}

}  // namespace

// Issue 27: `--domain NAME|FILE` means the same in every command, a name (data/domains/NAME)
// and the domain's file give the same result.
TEST(ActionsCli, EveryActionsCommandTakesADomainByNameAndByFile) {
  const std::string dir = ::testing::TempDir() + "actions_cli_domain_";
  const std::string file =
      std::string(WERKBANK_SOURCE_DIR) + "/data/domains/construction/actions.json";
  const auto g = run("actions generate --labelled --person 1 --seed 1 --domain " + file +
                     " --out " + dir + "labelled.jsonl");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.err.find("truth: pick right"), std::string::npos) << g.err;
  for (const std::string& domain : {std::string("construction"), file}) {
    SCOPED_TRACE(domain);
    const auto t = run("actions train --domain " + domain + " --examples " + dir +
                       "labelled.jsonl --out " + dir + "models.json");
    ASSERT_EQ(t.exit_code, 0) << t.err;
    EXPECT_NE(t.err.find("trained 8 trajectory models"), std::string::npos) << t.err;
    const auto r = run("actions recognize --domain " + domain + " --models " + dir +
                       "models.json " + dir + "labelled.jsonl");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"event\":\"pick\""), std::string::npos) << r.out;
    const auto a = run("actions areas --domain " + domain + " --models " + dir + "models.json " +
                       "--out " + dir + "areas.jsonl " + dir + "labelled.jsonl");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto e = run("eval actions --domain " + domain + " --models " + dir +
                       "models.json --persons 1 --sequences 1 --no-activities --samples 300");
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_NE(e.out.find("Pick"), std::string::npos) << e.out;
    const auto u = run("eval areas --domain " + domain + " --models " + dir +
                       "models.json --persons 1 --sequences 1 --samples 300 --min-weight 0.1");
    ASSERT_EQ(u.exit_code, 0) << u.err;
    EXPECT_NE(u.out.find("Unified context areas (construction"), std::string::npos) << u.out;
  }
  const auto bad = run("actions train --domain nowhere --examples " + dir +
                       "labelled.jsonl --out " + dir + "models.json");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("no action domain 'nowhere': no "), std::string::npos) << bad.err;
}

// Issue 27, "Done when": parent-level labels alone train the models (their child segments
// found), and recognise names the picked objects of another sequence, through real files.
TEST(ActionsCli, ParentLabelsAloneTrainModelsThatRecogniseANewSequence) {
  const std::string dir = ::testing::TempDir() + "actions_cli_parents_";
  std::vector<std::string> files;
  for (int person = 1; person <= 2; ++person) {
    const std::string full = dir + "p" + std::to_string(person) + "-full.jsonl";
    const auto g = run("actions generate --labelled --seed 1 --person " + std::to_string(person) +
                       " --out " + full);
    ASSERT_EQ(g.exit_code, 0) << g.err;
    files.push_back(dir + "p" + std::to_string(person) + ".jsonl");
    write_parent_labels_only(full, files.back());
  }
  const auto t = run("actions train --domain construction --examples " + files[0] + " " + files[1] +
                     " --out " + dir + "models.json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  // Two sequences of p. 105's plan: 2 x (4 Picks/Places + 2 Connects), 2 children each.
  EXPECT_NE(t.err.find("on 24 child segments (24 found in parent labels) and 4 Connects"),
            std::string::npos)
      << t.err;
  const auto g = run("actions generate --person 101 --out " + dir + "test.jsonl");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto r = run("actions recognize --domain construction --models " + dir + "models.json " +
                     dir + "test.jsonl");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"event\":\"pick\",\"hand\":\"right\",\"object\":\"o"), std::string::npos)
      << r.out;
  // Run with the areas learned from the two files (saved in models.json): the left hand's picks
  // with their objects too; the Connects these two recordings do not teach (docs/guide.md).
  EXPECT_NE(r.out.find("\"event\":\"pick\",\"hand\":\"left\",\"object\":\"o"), std::string::npos)
      << r.out;
}

// Issue 27 item 2: the learned context areas are saved in the model file's context section,
// and recognize runs them: a section that names no child of the domain stops it, and an area
// too small to hold any object takes the objects out of its picks.
TEST(ActionsCli, TrainSavesTheLearnedAreasAndRecognizeRunsThem) {
  const std::string dir = ::testing::TempDir() + "actions_cli_saved_";
  const auto g1 = run("actions generate --labelled --seed 1 --person 1 --out " + dir + "p1.jsonl");
  ASSERT_EQ(g1.exit_code, 0) << g1.err;
  const auto t = run("actions train --examples " + dir + "p1.jsonl --out " + dir + "models.json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  nlohmann::json models;
  std::ifstream(dir + "models.json") >> models;
  ASSERT_TRUE(models.contains("context")) << models.dump();
  const auto& section = models.at("context");
  EXPECT_EQ(section.at("learned_from"), "1 labelled streams");
  EXPECT_EQ(section.at("factors").at("necessary"), 2.0);
  const auto& pick_down = section.at("children").at(0);
  ASSERT_EQ(pick_down.at("name"), "Pick down");
  ASSERT_EQ(pick_down.at("context").size(), 3u);
  // The radius the training reported is the one in the file, in place of the hand-set 8 px.
  const double radius = pick_down.at("context").at(2).at("radius").get<double>();
  std::ostringstream reported;
  reported.setf(std::ios::fixed);
  reported.precision(1);
  reported << "context learned: Pick down step 2: absolute -180.0..180.0 deg, radius " << radius
           << " px";
  EXPECT_NE(t.err.find(reported.str()), std::string::npos) << reported.str() << "\n" << t.err;
  EXPECT_NE(radius, 8.0);
  EXPECT_TRUE(section.at("children").at(1).at("context").empty());  // Pick up: none

  const auto g = run("actions generate --person 101 --out " + dir + "test.jsonl");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto recognise = [&](const nlohmann::json& m) {
    std::ofstream(dir + "edited.json") << m.dump(1);
    return run("actions recognize --models " + dir + "edited.json " + dir + "test.jsonl");
  };
  const auto as_trained = recognise(models);
  ASSERT_EQ(as_trained.exit_code, 0) << as_trained.err;
  EXPECT_NE(as_trained.out.find("\"event\":\"pick\",\"hand\":\"right\",\"object\":\"o"),
            std::string::npos)
      << as_trained.out;
  auto tiny = models;
  for (auto& step : tiny["context"]["children"][0]["context"])
    if (step.contains("radius")) step["radius"] = 0.01;
  const auto no_objects = recognise(tiny);
  ASSERT_EQ(no_objects.exit_code, 0) << no_objects.err;
  EXPECT_EQ(no_objects.out.find("\"object\":\"o"), std::string::npos) << no_objects.out;
  EXPECT_NE(no_objects.out.find("{\"t\":1.8,\"event\":\"pick\",\"hand\":\"right\",\"p\":0.0"),
            std::string::npos)
      << no_objects.out;  // the pick is still there, with no object bound
  auto other = models;
  other["context"]["children"][0]["name"] = "Pick sideways";
  const auto wrong = recognise(other);
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("context.children[0].name 'Pick sideways' is not a child model of "
                           "domain construction"),
            std::string::npos)
      << wrong.err;
}
