// Questions about the past against a real database file: a Workbench with the dialog attached
// records a session (its event log in the database), the person asks what happened; then a
// new dialog recalls the session from the file and must answer the same. Plus the salience
// order of pronouns over several turns, sizes and relations in clarification answers, help,
// "what can I build?" and the virtual constructor (enact).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/memory.hpp"
#include "werkbank/dialog/virtual_constructor.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/plan_execution.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

namespace fs = std::filesystem;
using pipeline::Conversation;

constexpr const char* kTable = R"json({
  "table":[
    {"id":"p1","part":"red-round-bolt","x":120,"y":300},
    {"id":"p2","part":"yellow-round-bolt","x":220,"y":310},
    {"id":"p3","part":"wood-bar3","x":420,"y":200},
    {"id":"p4","part":"yellow-cube","x":520,"y":150},
    {"id":"p5","part":"purple-ring","x":80,"y":120},
    {"id":"p6","part":"wood-bar7","x":620,"y":320},
    {"id":"p7","part":"green-cube","x":300,"y":140}],
  "hands":{"left":null,"right":null}})json";

fs::path fresh(const std::string& name) {
  auto path = fs::path(testing::TempDir()) / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path;
}

std::string structure_key_of(const std::string& notation) {
  auto parsed = assembly::parse_assembly(notation);
  return parsed ? assembly::LiaisonGraph::from_assembly(*parsed).canonical_key() : "";
}

// The session: the propeller built in six actions, named, and a second bolt taken.
const std::vector<std::pair<double, std::string>> kSession = {
    {2, R"({"event":"pick","hand":"left","id":"p1"})"},
    {5, R"({"event":"pick","hand":"right","id":"p3"})"},
    {8, R"({"event":"put","hand":"left"})"},
    {11, R"({"event":"pick","hand":"right","id":"p4"})"},
    {14, R"({"event":"screw","hand":"left"})"},
    {17, R"({"event":"place","hand":"left","x":300,"y":450})"},
    {20, "this is the propeller"},
    {25, R"({"event":"pick","hand":"left","id":"p2"})"},
};

struct Question {
  std::string text;
  std::string reply;  // exactly
};

// Asked at t = 30, in this order (pronouns refer back).
const std::vector<Question> kQuestions = {
    {"what did I do last?", "You took the yellow round bolt with your left hand 5 seconds ago."},
    {"when did I take the red bolt?",
     "You took the red round bolt with your left hand 28 seconds ago."},
    {"when did I put the bar on the red bolt?",
     "You put the three-hole bar on the red round bolt 22 seconds ago."},
    {"when did I take the green cube?", "I have not seen you take the green cube."},
    {"what was in my left hand before I screwed?",
     "Before you screwed the yellow cube onto the partial assembly [red-round-bolt wood-bar3] (16 "
     "seconds ago), your left hand held the partial assembly [red-round-bolt wood-bar3]."},
    {"what was in my hands before I took the yellow cube?",
     "Before you took the yellow cube with your right hand (19 seconds ago), your left hand held "
     "the partial assembly [red-round-bolt wood-bar3] and your right hand was empty."},
    {"how did I build the propeller?",
     "You built the propeller in six steps, from 28 seconds ago to 13 seconds ago: you took the "
     "red round bolt with your left hand, took the three-hole bar with your right hand, put the "
     "three-hole bar on the bolt, took the yellow cube with your right hand, screwed the yellow "
     "cube on and placed it on the table. As a plan: pick red-round-bolt; pick wood-bar3; put; "
     "pick yellow-cube; screw; place."},
    {"how many parts have I used?",
     "You have used four parts: a red round bolt, a three-hole bar, a yellow cube and a yellow "
     "round bolt."},
    {"how many bolts did I use",
     "You have used two bolts: a red round bolt and a yellow round bolt."},
    {"how many rings have I used so far?", "You have not used any rings yet."},
    {"why is the bolt in my hand?",
     "The yellow round bolt is in your left hand because you took the yellow round bolt with your "
     "left hand 5 seconds ago. The event: Pick(yellow-round-bolt) by left: observed: the left "
     "hand picked yellow-round-bolt from the table (Fig. 2.12 Pick)."},
    {"when did I take it?", "You took the yellow round bolt with your left hand 5 seconds ago."},
    {"why is the propeller on the table?",
     "The propeller is on the table because you placed the propeller on the table 13 seconds ago. "
     "The event: Place((red-round-bolt wood-bar3 yellow-cube)) by left: observed: the left hand "
     "placed (red-round-bolt wood-bar3 yellow-cube) on the table (Fig. 2.12 Place)."},
    {"why is the ring on the table", "The ring has been on the table since I started watching."},
};

TEST(DialogMemory, QuestionsAboutThePastFromARecordedSessionInTheDatabase) {
  const auto database_file = fresh("dialog_memory.db");
  const auto scene_file = fresh("dialog_memory_scene.json");
  std::ofstream(scene_file) << kTable;
  pipeline::WorkbenchOptions options;
  options.database = database_file;
  options.scene = scene_file;
  options.session_title = "the propeller";
  options.session_started_at = "2026-12-16T10:00:00Z";
  auto names = db::Database::open(database_file);
  ASSERT_TRUE(names.ok()) << names.error().message;
  db::DatabaseAssemblyStore store(names.value());

  std::vector<std::string> live;
  reasoning::SceneState end;
  db::SessionId session = 0;
  {
    auto workbench = pipeline::Workbench::create(options);
    ASSERT_TRUE(workbench.ok()) << workbench.error().message;
    Dialog dialog(&store);
    std::vector<Reply> replies;
    pipeline::attach_dialog(workbench.value(), dialog,
                            [&](const Reply& r) { replies.push_back(r); });
    auto say = [&](double t, const std::string& line) {
      auto o = pipeline::dialog_line_observation(line, t);
      ASSERT_TRUE(o.has_value());
      replies.clear();
      ASSERT_TRUE(workbench.value().push(pipeline::Packet(*o)).ok());
      ASSERT_EQ(workbench.value().problems().size(), 0u) << workbench.value().problems().back();
    };
    for (const auto& [t, line] : kSession) say(t, line);
    for (const auto& q : kQuestions) {
      SCOPED_TRACE(q.text);
      say(30, q.text);
      ASSERT_EQ(replies.size(), 1u);
      EXPECT_EQ(replies[0].text, q.reply);
      live.push_back(replies[0].text);
    }
    end = workbench.value().scene();
    session = *workbench.value().session_id();
  }
  // The recovered plan builds the propeller again (reasoning's one interpreter of plans).
  const std::string how = kQuestions[6].reply;
  std::string plan_text = how.substr(how.find("As a plan: ") + 11);
  plan_text.pop_back();
  for (std::size_t at; (at = plan_text.find("; ")) != std::string::npos;)
    plan_text.replace(at, 2, "\n");
  auto plan = assembly::parse_plan(plan_text, "recovered plan");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  auto run = reasoning::run_plan(*plan);
  ASSERT_TRUE(run.ok()) << run.failure;
  ASSERT_TRUE(run.result.has_value());
  EXPECT_EQ(assembly::LiaisonGraph::from_assembly(*run.result).canonical_key(),
            structure_key_of("(red-round-bolt wood-bar3 yellow-cube)"));

  // The same questions to a new dialog that recalls the session from the file.
  auto reopened = db::Database::open(database_file);
  ASSERT_TRUE(reopened.ok());
  auto recalled = recall_session(reopened.value(), session, 30.0);
  ASSERT_TRUE(recalled.ok()) << recalled.error().message;
  EXPECT_EQ(recalled->title, "the propeller");
  EXPECT_EQ(recalled->started_at, "2026-12-16T10:00:00Z");
  EXPECT_TRUE(recalled->problems.empty());
  ASSERT_GE(recalled->memory.events.size(), 7u);  // six actions and a pick (and fusion's)
  EXPECT_EQ(recalled->memory.events.front().kind, reasoning::ActionKind::pick);
  EXPECT_DOUBLE_EQ(recalled->memory.events.front().t, 2);
  Dialog later(&store);
  later.recall(recalled->memory);
  for (std::size_t i = 0; i < kQuestions.size(); ++i) {
    SCOPED_TRACE(kQuestions[i].text);
    EXPECT_EQ(later.respond(kQuestions[i].text, end).text, live[i]);
  }
  // Without a time: the wall clock since the session began (months or more, not seconds).
  auto now = recall_session(reopened.value(), session);
  ASSERT_TRUE(now.ok());
  EXPECT_GT(now->memory.now, 3600.0);
  EXPECT_FALSE(recall_session(reopened.value(), session + 7).ok());
}

TEST(DialogMemory, NothingToRememberYet) {
  auto scene = reasoning::parse_scene(kTable, "table");
  ASSERT_TRUE(scene.ok());
  Conversation talk(*scene);
  EXPECT_EQ(talk.respond("what did I do last?").text, "I have not seen you do anything yet.");
  EXPECT_EQ(talk.respond("how did I build the propeller?").text,
            "I don't know an assembly called 'propeller'.");
  EXPECT_EQ(talk.respond("when did I take the red bolt?").text,
            "I have not seen you take the red bolt.");
  EXPECT_EQ(talk.respond("why is the red bolt on the table?").text,
            "The red round bolt has been on the table since I started watching.");
}

TEST(DialogMemory, SecondsSinceReadsIsoTimes) {
  EXPECT_FALSE(seconds_since("yesterday").has_value());
  EXPECT_FALSE(seconds_since("2026-12-16T10:00:00").has_value());  // no zone
  auto since = seconds_since("2000-01-01T00:00:00Z");
  ASSERT_TRUE(since.has_value());
  EXPECT_GT(*since, 26.0 * 365 * 86400);
}

// --- pronouns: the documented salience order (dialog.hpp) over several turns ---

struct Turn {
  std::string line;
  std::string act;       // of the reply ("" for an event line outside guidance)
  std::string referent;  // its first referent, or the action's object
  std::string contains = "";
};

void run(Conversation& talk, const std::vector<Turn>& turns) {
  for (const auto& turn : turns) {
    SCOPED_TRACE(turn.line);
    if (turn.line[0] == '{') {
      auto observed = talk.observe(turn.line);
      ASSERT_TRUE(observed.ok()) << observed.error().message;
      continue;
    }
    const Reply r = talk.respond(turn.line);
    SCOPED_TRACE(to_json(r));
    EXPECT_EQ(to_string(r.act), turn.act);
    const std::string first = r.action              ? r.action->object
                              : r.referents.empty() ? ""
                                                    : r.referents.front();
    EXPECT_EQ(first, turn.referent);
    if (!turn.contains.empty()) {
      EXPECT_NE(r.text.find(turn.contains), std::string::npos);
    }
  }
}

Conversation table(assembly::AssemblyStore* store = nullptr) {
  auto scene = reasoning::parse_scene(kTable, "table");
  EXPECT_TRUE(scene.ok());
  return Conversation(*scene, store);
}

TEST(DialogSalience, ThePartJustTakenBeatsThePartJustMentioned) {
  auto talk = table();
  run(talk, {
                {"where is the yellow cube?", "answer", "p4"},
                {R"({"event":"pick","hand":"left","id":"p1"})", "", ""},
                // The pick came after the mention: "it" is the red bolt just taken.
                {"what is it made of?", "answer", "p1", "The red round bolt is a single part."},
                {"where is the purple ring?", "answer", "p5"},
                // An answer does not displace the thing of the last action.
                {"put it on the ring", "reject", "p1"},
                {"put the ring on it", "instruction", "p5", "Put the ring on the red round bolt."},
            });
}

TEST(DialogSalience, TheObjectOfTheLastInstructionThenTheAnswerThenTheHands) {
  auto talk = table();
  run(talk, {
                // (3) nothing said or done: what the person holds — nothing; then the table.
                {R"({"event":"pick","hand":"right","id":"p6"})", "", ""},
                {"what is this?", "answer", "p6", "seven-hole bar"},
                {"take the green cube", "instruction", "p7"},
                // (1) the object of the last instruction, though a question came between.
                {"how many bars are there?", "answer", "p3"},
                {"where is it?", "answer", "p7", "on the table at (300, 140)"},
                {"take that one", "instruction", "p7", "Take the green cube with your left hand."},
            });
}

TEST(DialogSalience, TheAnswersReferentWhenNothingWasInstructed) {
  auto talk = table();
  run(talk, {
                {"where is the ring?", "answer", "p5"},
                {"take it", "instruction", "p5"},
            });
}

TEST(DialogSalience, BothAndTheOtherOne) {
  auto talk = table();
  run(talk,
      {
          {R"({"event":"pick","hand":"left","id":"p2"})", "", ""},
          {R"({"event":"pick","hand":"right","id":"p3"})", "", ""},
          // both hands full: "both" is the two held things.
          {"connect both", "instruction", "p3", "Put the three-hole bar on the yellow round bolt."},
          {"put them together", "instruction", "p3"},
          {"take both", "reject", "p2", "One thing at a time"},
          {"where is the yellow cube?", "answer", "p4"},
          {"what about the other one", "unknown", ""},
          {"where is the other cube?", "answer", "p7"},
      });
}

TEST(DialogSalience, BothWithoutTwoThingsIsAskedBack) {
  auto talk = table();
  run(talk, {{"connect both", "reject", "", "I don't know which two things 'both' means."}});
}

// --- sizes and relations, also as answers to a clarification question ---

TEST(DialogSizes, SizeWordsAnswerAClarificationQuestion) {
  auto talk = table();
  run(talk,
      {
          {"take the bar", "clarify", "", "Which bar: the three-hole bar or the seven-hole bar?"},
          {"the short one", "instruction", "p3"},
      });
  auto again = table();
  run(again, {
                 {"take the bar", "clarify", ""},
                 {"the longer one", "instruction", "p6"},
             });
  auto cube = table();
  run(cube, {
                {"take the cube", "clarify", ""},
                {"the one closest to the yellow bolt", "instruction", "p7"},
            });
  auto far = table();
  run(far, {
               {"take the cube", "clarify", ""},
               {"the one farthest from the ring", "instruction", "p4"},
           });
  auto second = table();
  run(second, {
                  {"take the bolt", "clarify", ""},
                  {"the second one from the left", "instruction", "p2"},
              });
  auto between = table();
  run(between, {
                   {"take the bar", "clarify", ""},
                   // neither bar lies between the ring and the red bolt: asked again
                   {"the one between the ring and the red bolt", "clarify", ""},
                   {"the long one", "instruction", "p6"},
               });
}

TEST(DialogSizes, EqualSizesLeaveTheQuestionOpen) {
  auto talk = table();
  run(talk, {
                {"take the big cube", "clarify", "", "Which cube"},
                {"the green one", "instruction", "p7"},
            });
}

// --- a newcomer's first minutes ---

TEST(DialogNewcomer, HelpAndWhatCanIBuild) {
  assembly::InMemoryAssemblyStore store;
  ASSERT_TRUE(store.give_name(*assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)"),
                              "propeller"));
  ASSERT_TRUE(store.give_name(
      *assembly::parse_assembly("(blue-round-bolt wood-bar5 orange-rhomb-nut)"), "wing"));
  auto talk = table(&store);
  for (const char* help : {"help", "what can you do?", "Help me!", "how does this work"}) {
    SCOPED_TRACE(help);
    const Reply r = talk.respond(help);
    EXPECT_EQ(to_string(r.act), "answer");
    // Examples from the lexicon (its synonyms of take) and from the table (its first part).
    EXPECT_NE(r.text.find("'take the red round bolt' (also 'pick up', 'pick' or 'grab')"),
              std::string::npos)
        << r.text;
  }
  EXPECT_EQ(talk.respond("what can I build?").text,
            "With the parts here you can build the propeller. Not the wing (it needs a blue "
            "round bolt, a five-hole bar and a rhomb nut more).");
  // A part in a hand is still free to use.
  ASSERT_TRUE(talk.observe(R"({"event":"pick","hand":"left","id":"p4"})").ok());
  EXPECT_EQ(talk.respond("what could I build").text,
            "With the parts here you can build the propeller. Not the wing (it needs a blue "
            "round bolt, a five-hole bar and a rhomb nut more).");
}

TEST(DialogNewcomer, RepliesSpeakFromTheSystemsSide) {
  auto talk = table();
  EXPECT_EQ(talk.respond("where is the blue bolt in my left hand?").text,
            "There is no blue bolt in your left hand.");
  EXPECT_EQ(talk.respond("put the short bar on what I am holding").text,
            "You are not holding anything.");
  EXPECT_EQ(talk.respond("put the short bar on what I have in my right hand").text,
            "Your right hand is empty.");
  run(talk, {{"take the bolt", "clarify", ""}});
  EXPECT_EQ(talk.respond("the one in my right hand")
                .text.rfind("None of them is the one in your "
                            "right hand.",
                            0),
            0u);
}

// --- the virtual constructor: instructions carried out through the two-hand model ---

TEST(DialogVirtualConstructor, InstructionsChangeTheHandsAndTheTable) {
  auto talk = table();
  auto act = [&](const std::string& utterance) {
    const Reply r = talk.respond(utterance);
    EXPECT_EQ(to_string(r.act), "instruction") << to_json(r);
    std::vector<std::string> lines =
        r.action ? enact(*r.action, talk.scene()) : std::vector<std::string>{};
    for (const auto& line : lines) {
      auto observed = talk.observe(line);
      EXPECT_TRUE(observed.ok()) << line << ": " << observed.error().message;
    }
    return lines;
  };
  EXPECT_EQ(act("take the red bolt with my right hand"),
            (std::vector<std::string>{R"({"event":"pick","hand":"right","id":"p1"})"}));
  EXPECT_EQ(talk.scene().hand(Hand::right).id, "p1");
  // Both things of a Put into the hands first, then the Put.
  EXPECT_EQ(act("put the short bar on the red bolt"),
            (std::vector<std::string>{R"({"event":"pick","hand":"left","id":"p3"})",
                                      R"({"event":"put"})"}));
  EXPECT_EQ(talk.scene().hand(Hand::right).notation.rfind("[red-round-bolt", 0), 0u)
      << talk.scene().hand(Hand::right).notation;
  EXPECT_TRUE(talk.scene().hand(Hand::left).empty());
  EXPECT_EQ(act("screw the yellow cube onto it").size(), 2u);
  EXPECT_EQ(talk.scene().hand(Hand::right).kind, reasoning::HandKind::complete_assembly);
  const std::string made = talk.scene().hand(Hand::right).id;
  EXPECT_EQ(act("put it down"),
            (std::vector<std::string>{R"({"event":"place","hand":"right","id":")" + made +
                                      R"(","x":720,"y":320})"}));
  ASSERT_NE(talk.scene().find(made), nullptr);
  EXPECT_TRUE(talk.scene().hand(Hand::right).empty());
  EXPECT_EQ(talk.respond("what did I do last?").text.rfind("You placed the assembly", 0), 0u);
  // Nothing to do for a thing that is not there.
  EXPECT_TRUE(enact(Action{"take", "p99", "", ""}, talk.scene()).empty());
}

}  // namespace
}  // namespace werkbank::dialog

// --- mistakes in guided building, by kind, with what to do ---

namespace werkbank::dialog {
namespace {

struct Mistake {
  std::vector<std::string> before;  // event lines done right
  std::string wrong;                // the wrong event line
  std::string kind;
  std::string reply;
};

TEST(DialogMistakes, EachKindIsExplainedWithWhatToDo) {
  constexpr const char* kParts = R"json({
    "table":[
      {"id":"p1","part":"blue-round-bolt","x":100,"y":300},
      {"id":"p2","part":"red-round-bolt","x":200,"y":300},
      {"id":"p3","part":"wood-bar5","x":300,"y":300},
      {"id":"p4","part":"purple-ring","x":400,"y":300},
      {"id":"p5","part":"red-cube","x":500,"y":300},
      {"id":"p6","part":"yellow-cube","x":600,"y":300},
      {"id":"p7","part":"green-round-bolt","x":700,"y":300},
      {"id":"a9","assembly":"(green-hexagon-bolt green-cube)","x":800,"y":300}],
    "hands":{"left":null,"right":null}})json";
  // A bolt through a bar and a ring into a cube, put aside as "ASSEMBLY 1", then a second
  // bolt screwed into it.
  const std::string plan =
      "pick blue-round-bolt\npick wood-bar5\nput\npick purple-ring\nput\npick red-cube\nscrew\n"
      "place ASSEMBLY 1\npick green-round-bolt\npick ASSEMBLY 1\nscrew\nplace\n";
  const std::vector<Mistake> cases = {
      {{},
       R"({"event":"pick","id":"p2"})",
       "wrong-colour",
       "That is a red round bolt: the right part, but step 1 asks for a blue round bolt. Put it "
       "back and take a blue round bolt."},
      {{},
       R"({"event":"pick","id":"p6"})",
       "wrong-type",
       "That is a yellow cube, but step 1 asks for a blue round bolt. Put it back and take a "
       "blue round bolt."},
      // A part of a later step: the steps between are skipped.
      {{},
       R"({"event":"pick","id":"p3"})",
       "step-skipped",
       "That is step 2; you skipped step 1 (pick up a blue round bolt). Put the five-hole bar "
       "back and take a blue round bolt first."},
      {{R"({"event":"pick","id":"p1"})"},
       R"({"event":"pick","id":"p4"})",
       "wrong-order",
       "The ring goes on after a five-hole bar (step 4). Put it back and take a five-hole bar "
       "first."},
      {{R"({"event":"pick","id":"p1"})"},
       R"({"event":"pick","id":"p5"})",
       "missing-part",
       "The red cube closes the bolt, but a five-hole bar is not on it yet (step 2). Put it back "
       "and take a five-hole bar first."},
      // The advice ignored (the cube was picked while the ring was due), the bolt closed.
      {{R"({"event":"pick","id":"p1"})", R"({"event":"pick","id":"p3"})", R"({"event":"put"})",
        R"({"event":"pick","id":"p5"})"},
       R"({"event":"screw"})",
       "missing-part",
       "The bolt is closed without a ring. Unscrew the nut part, put a ring on the bolt, then "
       "screw the nut part back on."},
      {{R"({"event":"pick","id":"p1"})", R"({"event":"pick","id":"p3"})", R"({"event":"put"})",
        R"({"event":"pick","id":"p4"})", R"({"event":"put"})", R"({"event":"pick","id":"p5"})",
        R"({"event":"screw"})"},
       R"({"event":"pick","id":"p7"})",
       "step-skipped",
       "You picked up the green round bolt too early: step 8 asks you to place the assembly on "
       "the table (it is ASSEMBLY 1). Put it back and place the assembly on the table (it is "
       "ASSEMBLY 1) first."},
      {{R"({"event":"pick","id":"p1"})", R"({"event":"pick","id":"p3"})", R"({"event":"put"})",
        R"({"event":"pick","id":"p4"})", R"({"event":"put"})", R"({"event":"pick","id":"p5"})",
        R"({"event":"screw"})", R"({"event":"place","x":300,"y":600})",
        R"({"event":"pick","id":"p7"})"},
       R"({"event":"pick","id":"a9"})",
       "wrong-target",
       "That is that assembly, but step 10 asks you to pick up ASSEMBLY 1. Put it back and take "
       "ASSEMBLY 1."},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.kind + ": " + c.wrong);
    auto scene = reasoning::parse_scene(kParts, "parts");
    ASSERT_TRUE(scene.ok());
    assembly::InMemoryAssemblyStore store;
    auto built = reasoning::run_plan(*assembly::parse_plan(plan));
    ASSERT_TRUE(built.ok()) << built.failure;
    store.add("tower", *built.result);
    ASSERT_TRUE(store.add_plan("tower", plan));
    Conversation talk(*scene, &store);
    ASSERT_EQ(to_string(talk.respond("let's build the tower").act), "guide");
    for (const auto& line : c.before) {
      auto observed = talk.observe(line);
      ASSERT_TRUE(observed.ok()) << line << ": " << observed.error().message;
      ASSERT_TRUE(observed->has_value());
    }
    auto observed = talk.observe(c.wrong);
    ASSERT_TRUE(observed.ok()) << observed.error().message;
    ASSERT_TRUE(observed->has_value());
    EXPECT_EQ((*observed)->mistake, c.kind);
    EXPECT_EQ((*observed)->text, c.reply);
    EXPECT_NE(to_json(**observed).find("\"mistake\":\"" + c.kind + "\""), std::string::npos);
    // The same in German: the guide started in German explains in German.
    Conversation german(*scene, &store);
    ASSERT_EQ(to_string(german.respond("bauen wir den tower").act), "guide");
    for (const auto& line : c.before) ASSERT_TRUE(german.observe(line).ok()) << line;
    auto explained = german.observe(c.wrong);
    ASSERT_TRUE(explained.ok() && explained->has_value());
    EXPECT_EQ((*explained)->mistake, c.kind);
    for (const char* word : {" the ", "The ", "Put ", " put ", "Take ", " take ", " step ", " but ",
                             " you ", " it ", " and ", " that "})
      EXPECT_EQ((*explained)->text.find(word), std::string::npos) << (*explained)->text;
  }
}

// The wrong hand: the two-hand model refuses the action (nothing changes), and the guide says
// which hand to use instead; the step stays due. Without a guide the refusal's reason is the
// reply.
TEST(DialogMistakes, TheWrongHandIsRefusedAndExplained) {
  auto scene = reasoning::parse_scene(
      R"({"table":[{"id":"p1","part":"red-round-bolt","x":100,"y":300},
                   {"id":"p2","part":"wood-bar3","x":200,"y":300},
                   {"id":"p3","part":"yellow-cube","x":300,"y":300}],
          "hands":{"left":null,"right":null}})",
      "parts");
  ASSERT_TRUE(scene.ok());
  const std::string plan =
      "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n";
  assembly::InMemoryAssemblyStore store;
  auto built = reasoning::run_plan(*assembly::parse_plan(plan));
  ASSERT_TRUE(built.ok()) << built.failure;
  store.add("propeller", *built.result);
  ASSERT_TRUE(store.add_plan("propeller", plan));
  Conversation talk(*scene, &store);
  talk.respond("let's build the propeller");
  ASSERT_TRUE(talk.observe(R"({"event":"pick","hand":"left","id":"p1"})").ok());
  const auto held = reasoning::to_json(talk.scene());
  auto reply = talk.line(R"({"event":"pick","hand":"left","id":"p2"})");
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->mistake, "wrong-hand");
  EXPECT_EQ(to_string(reply->act), "reject");
  EXPECT_EQ(reply->text,
            "Your left hand already holds the red round bolt: take the three-hole bar with your "
            "right hand.");
  EXPECT_EQ(reasoning::to_json(talk.scene()), held);
  ASSERT_TRUE(talk.dialog().guide_state().has_value());
  EXPECT_EQ(talk.dialog().guide_state()->current, 1u);
  EXPECT_EQ(talk.dialog().guide_state()->mistake, "wrong-hand");
  // Done right, the guide goes on (and forgets the mistake).
  auto good = talk.observe(R"({"event":"pick","hand":"right","id":"p2"})");
  ASSERT_TRUE(good.ok() && good->has_value());
  EXPECT_EQ((*good)->mistake, "");
  for (const char* line :
       {R"({"event":"put"})", R"({"event":"pick","id":"p3"})", R"({"event":"screw"})"})
    ASSERT_TRUE(talk.observe(line).ok()) << line;
  const bool left_holds = !talk.scene().hand(Hand::left).empty();
  const std::string empty_hand = left_holds ? "right" : "left";
  const std::string full_hand = left_holds ? "left" : "right";
  reply = talk.line(R"({"event":"place","hand":")" + empty_hand + R"(","x":500,"y":500})");
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->mistake, "wrong-hand");
  EXPECT_EQ(reply->text, "Your " + empty_hand + " hand is empty: place the propeller with your " +
                             full_hand + " hand.");
  // German feedback after a German utterance.
  talk.respond("was ist auf dem Tisch?");
  reply = talk.line(R"({"event":"place","hand":")" + empty_hand + R"(","x":500,"y":500})");
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->text.rfind("Deine " + std::string(empty_hand == "left" ? "linke" : "rechte") +
                                  " Hand ist leer: leg ",
                              0),
            0u)
      << reply->text;
  // No guide: the two-hand model's reason.
  Conversation plain(*scene, &store);
  ASSERT_TRUE(plain.observe(R"({"event":"pick","hand":"left","id":"p1"})").ok());
  reply = plain.line(R"({"event":"pick","hand":"left","id":"p2"})");
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->mistake, "");
  EXPECT_NE(reply->text.find("already holds"), std::string::npos) << reply->text;
}

}  // namespace
}  // namespace werkbank::dialog
