// A scripted session in the spirit of Winograd's SHRDLU transcript: the person builds a small
// assembly while asking about the hands and the table, names it (stored in a real temporary
// database), verifies plans against it and is guided through building it again.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

// The dialog on the Workbench's scene, line by line (the scene's one owner).
using pipeline::Conversation;

constexpr const char* kTable = R"json({
  "table":[
    {"id":"p1","part":"red-round-bolt","x":120,"y":300},
    {"id":"p2","part":"yellow-round-bolt","x":220,"y":310},
    {"id":"p3","part":"wood-bar3","x":420,"y":200},
    {"id":"p4","part":"yellow-cube","x":520,"y":150},
    {"id":"p5","part":"purple-ring","x":80,"y":120}],
  "hands":{"left":null,"right":null}})json";

// The canonical key of a notation's liaison graph ("" when it does not parse).
std::string structure_key(const std::string& notation) {
  auto parsed = assembly::parse_assembly(notation);
  if (!parsed) return "";
  return assembly::LiaisonGraph::from_assembly(*parsed).canonical_key();
}

struct Turn {
  std::string line;
  std::string act;  // "" for events outside guidance
  std::string reply;
};

std::filesystem::path temp_database(const std::string& name) {
  auto path = std::filesystem::path(testing::TempDir()) / (name + ".db");
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
  return path;
}

void run(Conversation& dialog, const std::vector<Turn>& turns) {
  for (const auto& turn : turns) {
    SCOPED_TRACE(turn.line);
    if (turn.line[0] == '{') {
      auto observed = dialog.observe(turn.line);
      ASSERT_TRUE(observed) << observed.error().message;
      if (turn.act.empty()) {
        EXPECT_FALSE(observed->has_value()) << (*observed)->text;
      } else {
        ASSERT_TRUE(observed->has_value());
        EXPECT_EQ(to_string((*observed)->act), turn.act);
        EXPECT_EQ((*observed)->text, turn.reply);
      }
      continue;
    }
    const Reply r = dialog.respond(turn.line);
    EXPECT_EQ(to_string(r.act), turn.act) << r.text;
    EXPECT_EQ(r.text, turn.reply);
  }
}

TEST(DialogSession, BuildAskNameVerifyAndRebuild) {
  const auto path = temp_database("dialog_session");
  auto database = db::Database::open(path);
  ASSERT_TRUE(database) << database.error().message;
  db::DatabaseAssemblyStore names(database.value());
  auto scene = reasoning::parse_scene(kTable, "session");
  ASSERT_TRUE(scene) << scene.error().message;
  Conversation dialog(*scene, &names);
  run(dialog,
      {
          {"what is in my hands?", "answer", "Both your hands are empty."},
          {"take the bolt", "clarify", "Which bolt: the red one or the yellow one?"},
          {"the red one", "instruction", "Take the red round bolt with your left hand."},
          {R"({"event":"pick","hand":"left","id":"p1"})", "", ""},
          {"what is in my left hand?", "answer", "Your left hand holds the red round bolt."},
          {"put the cube on the bar", "reject",
           "A yellow cube is screwed onto a bolt; it cannot be put on a three-hole bar."},
          {"put the bar on the red bolt", "instruction",
           "Put the three-hole bar on the red round bolt."},
          {R"({"event":"pick","hand":"right","id":"p3"})", "", ""},
          {R"({"event":"put","hand":"left"})", "", ""},
          {"is it complete?", "answer",
           "No, the partial assembly [red-round-bolt wood-bar3] is not complete yet: it needs a "
           "nut part (a cube or a rhomb nut) screwed on."},
          {"what can I put on it?", "answer",
           "You can put the ring on the partial assembly [red-round-bolt wood-bar3], and screw "
           "the yellow cube onto it."},
          {"screw the cube onto it", "instruction",
           "Screw the yellow cube onto the partial assembly [red-round-bolt wood-bar3]."},
          {R"({"event":"pick","hand":"right","id":"p4"})", "", ""},
          {R"({"event":"screw","hand":"left"})", "", ""},
          {R"({"event":"place","hand":"left","x":300,"y":250})", "", ""},
          {"how many bolts are there?", "answer", "There is one bolt on the table."},
          {"this is the propeller", "naming",
           "OK: the assembly (red-round-bolt wood-bar3 yellow-cube) is the propeller."},
          {"where is the propeller?", "answer",
           "The propeller is on the table at (300, 250), right of the yellow round bolt."},
          {"does this match the propeller?", "answer", "Yes, it matches the propeller."},
          {"take the sprocket", "unknown",
           "I don't know the word 'sprocket'. Did you mean 'socket'?"},
      });
  // The name is in the database, under the structure that was built.
  auto stored = database.value().find_by_name("Propeller");
  ASSERT_TRUE(stored && stored->has_value());
  EXPECT_EQ(structure_key((*stored)->notation),
            structure_key("(red-round-bolt wood-bar3 yellow-cube)"));

  // Plan verification against the stored propeller: a right plan, a wrong one, an
  // impossible one.
  auto right = verify_plan_against(
      "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n", "right.plan",
      "propeller", names);
  ASSERT_TRUE(right) << right.error().message;
  EXPECT_TRUE(right->match);
  EXPECT_EQ(right->report(), "match");
  auto wrong = verify_plan_against(
      "pick red-round-bolt\npick purple-ring\nput\npick yellow-cube\nscrew\nplace\n", "wrong.plan",
      "propeller", names);
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->match);
  EXPECT_EQ(wrong->report(), "missing: wood-bar3\nextra: purple-ring");
  auto impossible = verify_plan_against("pick red-round-bolt\npick yellow-cube\nput\nplace\n",
                                        "impossible.plan", "propeller", names);
  ASSERT_TRUE(impossible);
  EXPECT_FALSE(impossible->match);
  ASSERT_EQ(impossible->differences.size(), 1u);
  EXPECT_NE(impossible->differences[0].find("impossible step: line 3"), std::string::npos)
      << impossible->differences[0];
  EXPECT_FALSE(verify_plan_against("pick red-round-bolt\n", "x", "spaceship", names));
  EXPECT_FALSE(verify_plan_against("grab red-round-bolt\n", "x", "propeller", names));

  // Guided rebuild with new parts: one wrong pick, then every step right.
  run(dialog,
      {
          {R"({"event":"new","id":"p6","part":"red-round-bolt","x":100,"y":100})", "", ""},
          {R"({"event":"new","id":"p7","part":"wood-bar3","x":200,"y":100})", "", ""},
          {R"({"event":"new","id":"p8","part":"yellow-cube","x":300,"y":100})", "", ""},
          {"let's build the propeller", "guide",
           "Let's build the propeller (6 steps). Step 1 of 6: pick up a red round bolt."},
          {R"({"event":"pick","hand":"left","id":"p5"})", "guide",
           "That is a ring, but step 1 asks for a red round bolt. Put it back and take a red "
           "round bolt."},
          {R"({"event":"place","hand":"left","x":80,"y":120})", "guide",
           "Good, that is back on the table. Step 1 of 6: pick up a red round bolt."},
          {R"({"event":"pick","hand":"left","id":"p6"})", "guide",
           "Good. Step 2 of 6: pick up a three-hole bar."},
          {"what next?", "guide", "Step 2 of 6: pick up a three-hole bar."},
          {R"({"event":"pick","hand":"right","id":"p7"})", "guide",
           "Good. Step 3 of 6: put the part in one hand onto the bolt in the other."},
          {R"({"event":"put","hand":"left"})", "guide",
           "Good. Step 4 of 6: pick up a yellow cube."},
          {R"({"event":"pick","hand":"right","id":"p8"})", "guide",
           "Good. Step 5 of 6: screw the nut part onto the bolt."},
          {R"({"event":"screw","hand":"left"})", "guide",
           "Good. Step 6 of 6: place the assembly on the table."},
          {R"({"event":"place","hand":"left","x":500,"y":300})", "guide",
           "Good. That was the last step: you have built the propeller."},
          {"how many propellers are there?", "answer", "There are two propellers on the table."},
          {"what next?", "answer",
           "We are not building anything. Say, for example, 'let's build the propeller'."},
      });
  EXPECT_TRUE(database.value().check_integrity());
}

TEST(DialogSession, PlanVerificationFindsADifferentOrderOnABolt) {
  auto want = assembly::parse_assembly("(red-round-bolt wood-bar3 purple-ring yellow-cube)");
  auto built = assembly::parse_assembly("(red-round-bolt purple-ring wood-bar3 yellow-cube)");
  ASSERT_TRUE(want && built);
  EXPECT_EQ(compare_assemblies(*built, *want),
            std::vector<std::string>{"different order on red-round-bolt: built red-round-bolt - "
                                     "purple-ring - wood-bar3 - yellow-cube, stored "
                                     "red-round-bolt - wood-bar3 - purple-ring - yellow-cube"});
  EXPECT_TRUE(compare_assemblies(*want, *want).empty());
}

TEST(DialogSession, TheThreeDescriptionsOfFig25AreOneNamedAssembly) {
  // A freshly built copy in another description is "the propeller" too (canonical key).
  assembly::InMemoryAssemblyStore names;
  ASSERT_TRUE(names.give_name(
      *assembly::parse_assembly("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))"), "wing"));
  EXPECT_EQ(names.name_of(*assembly::parse_assembly(
                "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))")),
            "wing");
  EXPECT_EQ(names.name_of(*assembly::parse_assembly(
                "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)")),
            "wing");
  EXPECT_EQ(names.name_of(*assembly::parse_assembly("(bolt#1 bar3 cube#1)")), std::nullopt);
}

}  // namespace
}  // namespace werkbank::dialog
