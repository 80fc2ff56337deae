// Issue 30, the dialog's part: what a newcomer said in a first hour and got wrong or not at
// all — past questions with relative time ("5 seconds ago", "just", "before that", "first"),
// guided sessions that recover (the wrong part put back, an unscrew, stop / restart), typo
// help that knows the dialog's words and frequent English and German ones, and replies
// without internal identities. Each test is named after what broke.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/dialog/virtual_constructor.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

using pipeline::Conversation;

constexpr const char* kTable = R"json({
  "table":[
    {"id":"p1","part":"red-round-bolt","x":120,"y":300},
    {"id":"p2","part":"yellow-round-bolt","x":220,"y":310},
    {"id":"p4","part":"wood-bar3","x":420,"y":200},
    {"id":"p5","part":"yellow-cube","x":520,"y":150},
    {"id":"p6","part":"blue-cube","x":600,"y":150},
    {"id":"p7","part":"purple-ring","x":80,"y":120}],
  "hands":{"left":null,"right":null}})json";

reasoning::SceneState table() {
  auto scene = reasoning::parse_scene(kTable, "newcomer");
  EXPECT_TRUE(scene) << scene.error().message;
  return scene.value();
}

void observe(Conversation& talk, const std::string& line) {
  auto observed = talk.observe(line);
  ASSERT_TRUE(observed) << line << ": " << observed.error().message;
}

// The regression the issue filed first: after picking the cube and placing it, "what was in
// my right hand 5 seconds ago?" answered "Your right hand is empty." — about now.
TEST(NewcomerPast, FiveSecondsAgoIsAnsweredAboutThatTimeNotNow) {
  Conversation talk(table());
  observe(talk, R"({"t":2,"event":"pick","hand":"right","id":"p5"})");
  observe(talk, R"({"t":8,"event":"place","hand":"right","x":500,"y":150})");
  auto r = talk.respond("what was in my right hand 5 seconds ago?", 10);
  EXPECT_EQ(r.act, Act::answer);
  EXPECT_EQ(r.text,
            "5 seconds ago, your right hand held the yellow cube. Then you placed the yellow cube "
            "on the table (2 seconds ago).");
  // Now it is empty, and 1 second ago it was too.
  EXPECT_EQ(talk.respond("what was in my right hand 1 second ago?", 10).text,
            "1 second ago, your right hand was empty.");
  // Before the session began: it says it cannot know.
  EXPECT_EQ(talk.respond("what was in my right hand a minute ago?", 10).text,
            "A minute ago is before I began watching (10 seconds ago), so I cannot say what your "
            "right hand held then.");
  // The same moment, the other hand (an elliptic follow-up).
  EXPECT_EQ(talk.respond("what was in my right hand 5 seconds ago?", 10).act, Act::answer);
  EXPECT_EQ(talk.respond("left hand?", 10).text, "5 seconds ago, your left hand was empty.");
}

TEST(NewcomerPast, JustLastFirstAndBeforeThatFollowTheEventHistory) {
  Conversation talk(table());
  for (const char* line : {R"({"t":1,"event":"pick","hand":"left","id":"p1"})",
                           R"({"t":4,"event":"pick","hand":"right","id":"p4"})",
                           R"({"t":6,"event":"put","hand":"left"})",
                           R"({"t":9,"event":"pick","hand":"right","id":"p5"})",
                           R"({"t":12,"event":"screw","hand":"left"})",
                           R"({"t":15,"event":"place","hand":"left","x":300,"y":300})"})
    observe(talk, line);
  struct Row {
    const char* line;
    const char* reply;
  };
  const std::vector<Row> rows{
      {"what did I just pick up?", "You took the yellow cube with your right hand 11 seconds ago."},
      {"what did I just take?", "You took the yellow cube with your right hand 11 seconds ago."},
      {"what did I pick up last?", "You took the yellow cube with your right hand 11 seconds ago."},
      {"what did I put down?",
       "You placed the assembly (red-round-bolt wood-bar3 yellow-cube) on the table 5 seconds "
       "ago."},
      {"what did I do before that?",
       "Before that, you screwed the yellow cube onto the partial assembly [red-round-bolt "
       "wood-bar3], 8 seconds ago."},
      {"what did I do before that?",
       "Before that, you took the yellow cube with your right hand, 11 seconds ago."},
      {"what was in my right hand before that?",
       "Before you took the yellow cube with your right hand (11 seconds ago), your right hand "
       "was empty."},
      {"left hand?",
       "Before you took the yellow cube with your right hand (11 seconds ago), your left hand "
       "held the partial assembly [red-round-bolt wood-bar3]."},
      {"what did I pick up first?",
       "First, you took the red round bolt with your left hand, 19 seconds ago."},
      {"which part did I take first?",
       "First, you took the red round bolt with your left hand, 19 seconds ago."},
      {"which cube did I take first?",
       "First, you took the yellow cube with your right hand, 11 seconds ago."},
      {"what did I pick up 12 seconds ago?",
       "12 seconds ago (16 seconds ago), you took the three-hole bar with your right hand."},
      {"what was in my left hand?",
       "Your left hand last held the assembly (red-round-bolt wood-bar3 yellow-cube), until you "
       "placed the assembly (red-round-bolt wood-bar3 yellow-cube) on the table 5 seconds ago."},
  };
  for (const auto& row : rows) {
    SCOPED_TRACE(row.line);
    const auto r = talk.respond(row.line, 20);
    EXPECT_EQ(r.act, Act::answer) << r.text;
    EXPECT_EQ(r.text, row.reply);
  }
}

TEST(NewcomerPast, NothingSeenYetIsSaidSo) {
  Conversation talk(table());
  EXPECT_EQ(talk.respond("what did I just pick up?").text, "I have not seen you do anything yet.");
  EXPECT_EQ(talk.respond("what was in my right hand before that?").text,
            "I have not seen you do anything yet.");
  observe(talk, R"({"t":1,"event":"pick","hand":"left","id":"p1"})");
  EXPECT_EQ(talk.respond("what did I put down?", 3).text,
            "I have not seen you put down anything yet.");
}

// A propeller with a ring: pick bolt, bar, put, ring, put, cube, screw, place.
void add_propeller(assembly::InMemoryAssemblyStore& store) {
  store.add("propeller",
            assembly::parse_assembly("(red-round-bolt wood-bar3 purple-ring yellow-cube)").value());
  ASSERT_TRUE(store.add_plan("propeller",
                             "pick red-round-bolt\npick wood-bar3\nput\npick purple-ring\nput\n"
                             "pick yellow-cube\nscrew\nplace\n"));
}

struct Turn {
  std::string line;  // an utterance, or an event line ('{')
  std::string reply;
  std::string mistake = "";
};

void run(Conversation& talk, const std::vector<Turn>& turns) {
  for (const auto& turn : turns) {
    SCOPED_TRACE(turn.line);
    auto r = talk.line(turn.line);
    ASSERT_TRUE(r) << "no reply";
    EXPECT_EQ(r->text, turn.reply);
    EXPECT_EQ(r->mistake, turn.mistake);
  }
}

// Putting the wrong part back, as advised, counted as a new mistake ("That was place, but
// step 1 asks you to pick up …"); after a wrong screw there was no way to unscrew, so the
// session was stuck.
TEST(NewcomerGuide, TheWrongPartPutBackAndTheWrongNutUnscrewedBringTheSessionBack) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  run(talk,
      {{"let's build the propeller",
        "Let's build the propeller (8 steps). Step 1 of 8: pick up a red round bolt."},
       {R"({"t":1,"event":"pick","hand":"left","id":"p1"})",
        "Good. Step 2 of 8: pick up a three-hole bar."},
       {R"({"t":2,"event":"pick","hand":"right","id":"p6"})",
        "That is a blue cube, but step 2 asks for a three-hole bar. Put it back and take a "
        "three-hole bar.",
        "wrong-type"},
       {R"({"t":3,"event":"place","hand":"right","x":600,"y":150})",
        "Good, that is back on the table. Step 2 of 8: pick up a three-hole bar."},
       {R"({"t":4,"event":"pick","hand":"right","id":"p4"})",
        "Good. Step 3 of 8: put the part in one hand onto the bolt in the other."},
       {R"({"t":5,"event":"put","hand":"left"})", "Good. Step 4 of 8: pick up a ring."},
       {R"({"t":6,"event":"pick","hand":"right","id":"p5"})",
        "The yellow cube closes the bolt, but a ring is not on it yet (step 4). Put it back "
        "and take a ring first.",
        "missing-part"},
       {R"({"t":7,"event":"screw","hand":"left"})",
        "The bolt is closed without a ring. Unscrew the nut part, put a ring on the "
        "bolt, then screw the nut part back on.",
        "missing-part"},
       {"what next?",
        "First put the last action right: The bolt is closed without a ring. Unscrew the "
        "nut part, put a ring on the bolt, then screw the nut part back on. Then: Step 4 "
        "of 8: pick up a ring."},
       {"unscrew the cube",
        "Unscrew the yellow cube from the assembly (red-round-bolt wood-bar3 yellow-cube): it "
        "goes into your right hand."},
       {R"({"t":8,"event":"unscrew","hand":"left"})",
        "Good, that is undone. The yellow cube closes the bolt, but a ring is not on it "
        "yet (step 4). Put it back and take a ring first."},
       {R"({"t":9,"event":"place","hand":"right","x":520,"y":150})",
        "Good, that is back on the table. Step 4 of 8: pick up a ring."},
       {R"({"t":10,"event":"pick","hand":"right","id":"p7"})",
        "Good. Step 5 of 8: put the part in one hand onto the bolt in the other."},
       {"what did I do wrong?",
        "You made three mistakes. 8 seconds ago: That is a blue cube, but step 2 asks for a "
        "three-hole bar. Put it back and take a three-hole bar. You put that right. 4 seconds "
        "ago: The yellow cube closes the bolt, but a ring is not on it yet (step 4). Put it back "
        "and take a ring first. You put that right. 3 seconds ago: The bolt is closed without a "
        "ring. Unscrew the nut part, put a ring on the bolt, then screw the nut part back on. You "
        "put that right."}});
  EXPECT_EQ(talk.dialog().guide_state()->current, 4u);
}

// An undo of steps that were done: "what next?" moves back with it.
TEST(NewcomerGuide, TakingApartADoneStepMovesTheGuideBack) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  run(talk,
      {{"let's build the propeller",
        "Let's build the propeller (8 steps). Step 1 of 8: pick up a red round bolt."},
       {R"({"event":"pick","hand":"left","id":"p1"})",
        "Good. Step 2 of 8: pick up a three-hole bar."},
       {R"({"event":"pick","hand":"right","id":"p4"})",
        "Good. Step 3 of 8: put the part in one hand onto the bolt in the other."},
       {R"({"event":"put","hand":"left"})", "Good. Step 4 of 8: pick up a ring."},
       {"take it apart",
        "Take the three-hole bar off the partial assembly [red-round-bolt wood-bar3]: it goes "
        "into your right hand."},
       {R"({"event":"take-apart","hand":"left"})",
        "That undoes step 3. Step 3 of 8: put the part in one hand onto the bolt in the "
        "other."},
       {"what next?", "Step 3 of 8: put the part in one hand onto the bolt in the other."}});
  // The two-hand model gave the parts back their scene ids.
  EXPECT_EQ(talk.scene().hand(reasoning::Hand::left).id, "p1");
  EXPECT_EQ(talk.scene().hand(reasoning::Hand::right).id, "p4");
}

// Only putting down or taking apart undoes done steps: a wrong pick that leaves the hands as
// an earlier step had them is still a mistake (`werkbank eval mistakes` found four such
// wrong-colour picks taken as undos).
TEST(NewcomerGuide, AWrongPickIsNoUndoEvenWhenTheHandsLookLikeAnEarlierStep) {
  assembly::InMemoryAssemblyStore store;
  store.add("pair", assembly::parse_assembly("(yellow-round-bolt wood-bar3 yellow-cube)").value());
  ASSERT_TRUE(store.add_plan("pair", "pick red-round-bolt\nplace\npick yellow-round-bolt\n"));
  Conversation talk(table(), &store);
  run(talk,
      {{"let's build the pair",
        "Let's build the pair (3 steps). Step 1 of 3: pick up a red round bolt."},
       {R"({"event":"pick","hand":"left","id":"p1"})",
        "Good. Step 2 of 3: place the assembly on the table."},
       {R"({"event":"place","hand":"left","x":120,"y":300})",
        "Good. Step 3 of 3: pick up a yellow round bolt."},
       {R"({"event":"pick","hand":"left","id":"p1"})",
        "That is a red round bolt: the right part, but step 3 asks for a yellow round bolt. Put it "
        "back and take a yellow round bolt.",
        "wrong-colour"}});
}

// "unscrew the cube" became "Did you mean 'screw'?": it is an instruction now, and the
// virtual constructor (`werkbank dialog --act`) carries it out as an unscrew event.
TEST(NewcomerGuide, UnscrewIsAnInstructionTheVirtualConstructorCarriesOut) {
  Conversation talk(table());
  for (const char* line :
       {R"({"event":"pick","hand":"left","id":"p1"})",
        R"({"event":"pick","hand":"right","id":"p5"})", R"({"event":"screw","hand":"left"})",
        R"({"event":"place","hand":"left","x":300,"y":300})"})
    observe(talk, line);
  // On the table: take it first.
  auto first = talk.respond("unscrew the cube");
  EXPECT_EQ(first.act, Act::instruction);
  EXPECT_EQ(first.text,
            "Take the assembly (red-round-bolt yellow-cube) first; then unscrew the yellow cube "
            "from it.");
  ASSERT_TRUE(first.action);
  EXPECT_EQ(first.action->verb, "take");
  observe(talk, R"({"event":"pick","hand":"left","id":"a1"})");
  auto r = talk.respond("unscrew the cube");
  ASSERT_TRUE(r.action);
  EXPECT_EQ(r.action->verb, "unscrew");
  const auto lines = enact(*r.action, talk.scene());
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], R"({"event":"unscrew","hand":"left"})");
  observe(talk, lines[0]);
  EXPECT_EQ(talk.scene().hand(reasoning::Hand::right).notation, "yellow-cube");
  EXPECT_EQ(talk.respond("unscrew the red bolt").text,
            "The red round bolt is a single part: there is nothing to unscrew.");
}

TEST(NewcomerGuide, StopCancelForgetAndRestart) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  run(talk, {{"let's build the propeller",
              "Let's build the propeller (8 steps). Step 1 of 8: pick up a red round bolt."},
             {R"({"event":"pick","hand":"left","id":"p1"})",
              "Good. Step 2 of 8: pick up a three-hole bar."},
             {"stop",
              "OK, I stopped guiding you through the propeller at step 2 of 8. Say 'restart' or "
              "'let's build the propeller' to begin again."},
             {"what next?",
              "We are not building anything. Say, for example, 'let's build the "
              "propeller'."},
             {"cancel", "We are not building anything, so there is nothing to stop."},
             {"restart",
              "From the beginning: Let's build the propeller (8 steps). Step 1 of 8: pick up a red "
              "round bolt. First put down the red round bolt."},
             {R"({"event":"place","hand":"left","x":120,"y":300})",
              "Good, that is back on the table. Step 1 of 8: pick up a red round bolt."},
             {"forget the plan",
              "OK, I stopped guiding you through the propeller at step 1 of 8. Say 'restart' or "
              "'let's build the propeller' to begin again."}});
  EXPECT_FALSE(talk.dialog().guiding());
}

// Placing an unfinished assembly answered with the thesis: "… not tightened with a nut part:
// only a part or a complete assembly is placed (p. 44, footnote 3)".
TEST(NewcomerGuide, PlacingAnUnfinishedAssemblyIsRefusedInPlainWords) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  for (const char* line :
       {R"({"event":"pick","hand":"left","id":"p1"})",
        R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"})
    observe(talk, line);
  auto r = talk.line(R"({"event":"place","hand":"left","x":300,"y":300})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->text,
            "The partial assembly [red-round-bolt wood-bar3] is not finished: it falls apart "
            "without a nut part. Screw a cube or a rhomb nut onto it.");
  EXPECT_EQ(r->text.find("footnote"), std::string::npos);
  EXPECT_NE(r->reason.find("footnote 3"), std::string::npos);  // the reason keeps the source
}

// Outside a session "what do I do next?" suggested "the airplane", which that database did
// not have.
TEST(NewcomerGuide, WhatNextOutsideASessionNamesOnlyWhatTheDatabaseHas) {
  assembly::InMemoryAssemblyStore store;
  Conversation empty(table(), &store);
  EXPECT_EQ(empty.respond("what do I do next?").text,
            "We are not building anything, and the database has no assemblies to build yet: build "
            "one, name it ('this is the tower'), and I can guide you through it.");
  add_propeller(store);
  store.add("wing", assembly::parse_assembly("(yellow-round-bolt wood-bar3 blue-cube)").value());
  Conversation two(table(), &store);
  EXPECT_EQ(two.respond("what do I do next?").text,
            "We are not building anything. Say, for example, 'let's build the propeller'. "
            "Assemblies I can guide you through: propeller, wing.");
  Conversation none(table());
  EXPECT_EQ(none.respond("what do I do next?").text,
            "We are not building anything, and I have no assembly database, so I know no plans.");
}

// rigth -> "fifth", hepl -> "head", Waht -> "want", cna -> "2nd" before.
TEST(NewcomerTypos, TheCorrectorKnowsTheDialogsWordsAndFrequentOnes) {
  const auto& lexicon = Lexicon::standard();
  struct Row {
    const char* typed;
    const char* meant;
  };
  for (const auto& row : std::vector<Row>{{"rigth", "right"},
                                          {"hepl", "help"},
                                          {"waht", "what"},
                                          {"cna", "can"},
                                          {"lft", "left"},
                                          {"bulid", "build"},
                                          {"sprocket", "socket"},
                                          {"tabel", "table"},
                                          {"yesterday", ""}}) {
    SCOPED_TRACE(row.typed);
    EXPECT_EQ(lexicon.closest_word(row.typed), row.meant);
  }
  EXPECT_EQ(edit_distance("rigth", "right"), 1);
  EXPECT_EQ(edit_distance("rigth", "fifth"), 2);
  Conversation talk(table());
  EXPECT_EQ(talk.respond("what is in my rigth hand?").text,
            "I don't know the word 'rigth'. Did you mean 'right'?");
  EXPECT_EQ(talk.respond("Waht is on the table?").text,
            "I don't know the word 'waht'. Did you mean 'what'?");
  EXPECT_EQ(talk.respond("hepl").text, "I don't know the word 'hepl'. Did you mean 'help'?");
}

// `run` showed "[red-hexagon-bolt#1 wood-bar5#2]" in replies: identities are internal.
TEST(NewcomerReplies, NoInternalIdentitiesInReplies) {
  auto scene =
      reasoning::parse_scene(R"json({"table":[{"id":"p3","part":"blue-cube#3","x":1,"y":1}],
    "hands":{"left":{"id":"a1","assembly":"[red-hexagon-bolt#1 wood-bar5#2]"},
             "right":{"id":"p9","part":"yellow-cube#4"}}})json",
                             "ids");
  ASSERT_TRUE(scene) << scene.error().message;
  Conversation talk(scene.value());
  const auto hands = talk.respond("what is in my hands?");
  EXPECT_EQ(hands.text,
            "Your left hand holds the partial assembly [red-hexagon-bolt wood-bar5] and your right "
            "hand holds the yellow cube.");
  auto refused = talk.line(R"({"event":"pick","hand":"right","id":"p3"})");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->text, "event pick: the right hand already holds yellow-cube");
  EXPECT_EQ(refused->text.find('#'), std::string::npos);
}

// Every utterance the issue quotes, in one session as a newcomer would say them (English,
// then German where it is natural): each is understood and answered with what it asks for.
struct Said {
  const char* line;
  const char* act;       // the reply's act
  const char* contains;  // a part of the reply that shows it was understood
};

void run_table(Conversation& talk, const std::vector<Said>& rows, double& t) {
  for (const auto& row : rows) {
    SCOPED_TRACE(row.line);
    std::string line = row.line;
    t += 1;
    if (line[0] == '{') line.insert(1, "\"t\":" + std::to_string(static_cast<int>(t)) + ",");
    auto r = line[0] == '{' ? talk.line(line) : std::optional<Reply>(talk.respond(line, t));
    ASSERT_TRUE(r) << "no reply";
    EXPECT_EQ(to_string(r->act), row.act) << r->text;
    EXPECT_NE(r->text.find(row.contains), std::string::npos) << r->text;
    EXPECT_EQ(r->text.find("footnote"), std::string::npos) << r->text;
    EXPECT_EQ(r->text.find('#'), std::string::npos) << r->text;
  }
}

TEST(NewcomerTable, EveryUtteranceOfTheIssueIsAnsweredSensibly) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  double t = 0;
  run_table(
      talk,
      {
          {"help", "answer", "I understand instructions"},
          {"what can I build?", "answer", "propeller"},
          {"what do I do next?", "answer", "'let's build the propeller'"},
          {"let's build the propeller", "guide", "Step 1 of 8: pick up a red round bolt"},
          {R"({"event":"pick","hand":"left","id":"p1"})", "guide", "Good. Step 2 of 8"},
          {R"({"event":"pick","hand":"right","id":"p6"})", "guide", "Put it back"},
          {"put it back", "instruction", "Place the blue cube on the table"},
          {R"({"event":"place","hand":"right","x":600,"y":150})", "guide",
           "Good, that is back on the table. Step 2 of 8"},
          {R"({"event":"pick","hand":"right","id":"p4"})", "guide", "Good. Step 3 of 8"},
          {R"({"event":"put","hand":"left"})", "guide", "Good. Step 4 of 8"},
          {R"({"event":"pick","hand":"right","id":"p5"})", "guide", "closes the bolt"},
          {R"({"event":"screw","hand":"left"})", "guide", "Unscrew the nut part"},
          {"what next?", "guide", "Step 4 of 8"},
          {"unscrew the cube", "instruction", "Unscrew the yellow cube from the assembly"},
          {R"({"event":"unscrew","hand":"left"})", "guide", "Good, that is undone."},
          {"take apart", "reject", "Put it down first"},
          {R"({"event":"place","hand":"right","x":520,"y":150})", "guide",
           "back on the table. Step 4 of 8"},
          {"what did I do wrong?", "answer", "You made three mistakes."},
          {"what was in my right hand 5 seconds ago?", "answer",
           "5 seconds ago, your right hand was empty. Then you took the yellow cube off"},
          {"what did I hold in my right hand 4 seconds ago?", "answer",
           "4 seconds ago, your right hand held the yellow cube."},
          {"what did I just pick up?", "answer", "You took the yellow cube"},
          {"what did I just take?", "answer", "You took the yellow cube"},
          {"what did I pick up last?", "answer", "You took the yellow cube"},
          {"what did I put down?", "answer", "You placed the yellow cube on the table"},
          {"what did I do before that?", "answer", "Before that, you took the yellow cube off"},
          {"what did I pick up first?", "answer", "First, you took the red round bolt"},
          {"which part did I take first?", "answer", "First, you took the red round bolt"},
          {"what was in my right hand before that?", "answer", "your right hand was empty"},
          {"left hand?", "answer", "your left hand was empty"},
          {"stop", "guide", "I stopped guiding you through the propeller at step 4 of 8"},
          {"what do I do next?", "answer", "'let's build the propeller'"},
          {"restart", "guide", "From the beginning"},
          {"cancel", "guide", "I stopped guiding you"},
          {"forget the plan", "answer", "nothing to stop"},
          {"what is in my rigth hand?", "unknown", "Did you mean 'right'?"},
          {"hepl", "unknown", "Did you mean 'help'?"},
          {"Waht is on the table?", "unknown", "Did you mean 'what'?"},
          {"cna you help me?", "unknown", "Did you mean 'can'?"},
          {"what is in my lft hand?", "unknown", "Did you mean 'left'?"},
          {"bulid the propeller", "unknown", "Did you mean 'build'?"},
      },
      t);
}

TEST(NewcomerTable, TheSameInGerman) {
  assembly::InMemoryAssemblyStore store;
  add_propeller(store);
  Conversation talk(table(), &store);
  double t = 0;
  run_table(
      talk,
      {
          {"lass uns den propeller bauen", "guide", "Schritt 1 von 8"},
          {R"({"event":"pick","hand":"left","id":"p1"})", "guide", "Schritt 2 von 8"},
          {R"({"event":"pick","hand":"right","id":"p6"})", "guide", "Leg es zurück"},
          {R"({"event":"place","hand":"right","x":600,"y":150})", "guide",
           "Gut, das liegt wieder auf dem Tisch."},
          {R"({"event":"pick","hand":"right","id":"p4"})", "guide", "Schritt 3 von 8"},
          {R"({"event":"put","hand":"left"})", "guide", "Schritt 4 von 8"},
          {"was habe ich zuletzt genommen?", "answer", "Du hast die Dreilochleiste"},
          {"was habe ich zuerst genommen?", "answer", "Zuerst hast du die rote Rundkopfschraube"},
          {"was war in meiner rechten hand?", "answer", "Deine rechte Hand hielt zuletzt"},
          {"was habe ich falsch gemacht?", "answer", "Du hast einen Fehler gemacht."},
          {"nimm es auseinander", "instruction", ""},
          {"stopp", "guide", "nicht mehr"},
          {"neu anfangen", "guide", "Von vorn"},
          {"abbrechen", "guide", "nicht mehr"},
          {"vergiss den plan", "answer", "nichts abzubrechen"},
      },
      t);
}

}  // namespace
}  // namespace werkbank::dialog
