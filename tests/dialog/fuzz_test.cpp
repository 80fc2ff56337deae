// Nothing the person types crashes the dialog or corrupts the database: random and hostile
// lines (very long, binary, unbalanced quotes, SQL fragments, word salad from the lexicon,
// broken event lines) against a dialog over a real temporary database.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

// The dialog on the Workbench's scene, line by line (the scene's one owner).
using pipeline::Conversation;

constexpr const char* kScene = R"json({
  "table":[
    {"id":"p1","part":"red-round-bolt","x":120,"y":300},
    {"id":"p2","part":"yellow-round-bolt","x":220,"y":310},
    {"id":"p3","part":"wood-bar3","x":420,"y":200},
    {"id":"p4","part":"yellow-cube","x":520,"y":150},
    {"id":"a1","assembly":"(blue-round-bolt green-cube)","x":400,"y":200}],
  "hands":{"left":{"id":"h1","part":"blue-hexagon-bolt"},"right":null}})json";

const std::vector<std::string> kWords = {
    "take", "put", "on", "the", "red", "bolt", "bar", "cube", "this", "is", "call", "it", "what",
    "in", "my", "left", "hand", "how", "many", "where", "let's", "build", "\"", "'", "other", "one",
    "of", "next", "to", "screw", "into", "place", "down", "connect", "and", "three-hole",
    "leftmost", "behind", "?", "!", "propeller", "does", "match", "with", "holes", "7", "named",
    "called", "is", "complete", "made", "DROP", "TABLE", ";--",
    // issue 18: sizes, relations, ordinals, pronouns, the past, help
    "longest", "short", "big", "closest", "farthest", "from", "between", "second", "both", "them",
    "together", "when", "did", "why", "before", "took", "screwed", "used", "done", "help", "can",
    "you", "build", "last",
    // German (dialog/german.hpp; the dialog picks the language per line): cases, umlauts, ß,
    // separable particles, clause-final verbs, broken UTF-8
    "nimm", "die", "der", "den", "dem", "rote", "roten", "Schraube", "Würfel", "WÜRFEL", "Leiste",
    "Rautenmutter", "auf", "in", "an", "fest", "ab", "schraub", "leg", "steck", "was", "habe",
    "ich", "linken", "Hand", "wann", "genommen", "geschraubt", "bevor", "das", "ist", "Flugzeug",
    "am", "nächsten", "zur", "zwischen", "größte", "Maß", "Fuß", "ß", "ÄÖÜ", "\xc3", "\xc3\x28",
    "lass", "uns", "bauen", "warum", "wie", "viele", "gibt", "es", "„", "“"};

std::string long_name() {
  std::string name(3008, 'x');
  name.replace(0, 8, "call it ");
  return name;
}

std::string deep_event() {
  std::string event(501, '[');
  event[0] = '{';
  return event;
}

std::string random_line(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string line;
  switch (kind(rng)) {
    case 0: {  // binary
      const int n = std::uniform_int_distribution<int>(1, 200)(rng);
      for (int i = 0; i < n; ++i) line += static_cast<char>(byte(rng));
      break;
    }
    case 1: {  // very long
      const int n = std::uniform_int_distribution<int>(1000, 5000)(rng);
      for (int i = 0; i < n; ++i) line += kWords[rng() % kWords.size()] + " ";
      break;
    }
    case 2:  // SQL fragments, quotes
      line = std::vector<std::string>{"call it Robert'); DROP TABLE assemblies;--",
                                      "this is the \"airplane",
                                      "call it \"\"\"",
                                      "this is ' OR '1'='1",
                                      "call the assembly \"; DELETE FROM names; --\"",
                                      "name it %s%s%s%n",
                                      "this is the \xff\xfe\x00 plane",
                                      "let's build '; DROP TABLE plans",
                                      "does this match the \" OR 1=1 --",
                                      long_name(),
                                      "das ist das \"Flugzeug",
                                      "nenne es Größer Würfel'); DROP TABLE assemblies;--",
                                      "nimm die W\xc3\xbcr\xc3 Schraube \xff"}[rng() % 13];
      break;
    case 3: {  // a broken or random event
      const std::vector<std::string> events{
          R"({"event":"pick","hand":"left","id":"p1"})",
          R"({"event":"pick","hand":"right","id":"p2"})",
          R"({"event":"put"})",
          R"({"event":"screw","hand":"left"})",
          R"({"event":"place","hand":"left","x":1e308,"y":-1e308})",
          R"({"event":"place","hand":"right"})",
          R"({"event":"new","id":"p9","part":"red-cube"})",
          R"({"event":"new","id":"p1","part":"sprocket"})",
          R"({"event":"pick","hand":"middle"})",
          R"({"event":)",
          R"({"event":"pick","id":null})",
          R"({})",
          deep_event()};
      line = events[rng() % events.size()];
      break;
    }
    default: {  // word salad
      const int n = std::uniform_int_distribution<int>(1, 12)(rng);
      for (int i = 0; i < n; ++i) line += kWords[rng() % kWords.size()] + " ";
    }
  }
  return line;
}

TEST(DialogFuzz, RandomAndHostileLinesNeitherCrashNorCorruptTheDatabase) {
  const auto path = std::filesystem::path(testing::TempDir()) / "dialog_fuzz.db";
  std::filesystem::remove(path);
  auto database = db::Database::open(path);
  ASSERT_TRUE(database) << database.error().message;
  db::DatabaseAssemblyStore names(database.value());
  auto scene = reasoning::parse_scene(kScene, "fuzz");
  ASSERT_TRUE(scene);
  Conversation dialog(*scene, &names);
  std::mt19937 rng(20031);  // seeded: the same lines every run
  int replies = 0, events = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::string line = random_line(rng);
    if (!line.empty() && line[0] == '{') {
      auto observed = dialog.observe(line);
      ++events;
      continue;
    }
    const Reply r = dialog.respond(line);
    ++replies;
    EXPECT_FALSE(r.text.empty()) << line;
    // Every reply is one valid JSON line, whatever bytes came in.
    const std::string json = to_json(r);
    EXPECT_EQ(json.find('\n'), std::string::npos);
    EXPECT_TRUE(nlohmann::json::accept(json)) << json;
  }
  EXPECT_GT(replies, 1000);
  EXPECT_GT(events, 100);
  EXPECT_TRUE(database.value().check_integrity());
  // Every stored name reads back and belongs to an assembly that parses.
  auto all = database.value().list_assemblies();
  ASSERT_TRUE(all) << all.error().message;
  for (const auto& a : *all) {
    EXPECT_TRUE(assembly::parse_assembly(a.notation).ok()) << a.notation;
    for (const auto& n : a.names) {
      auto found = database.value().find_by_name(n);
      ASSERT_TRUE(found && found->has_value()) << n;
      EXPECT_EQ((*found)->id, a.id);
    }
  }
}

TEST(DialogFuzz, HostileNamesRoundTripAsText) {
  auto database = db::Database::open_in_memory();
  ASSERT_TRUE(database);
  db::DatabaseAssemblyStore names(database.value());
  auto scene = reasoning::parse_scene(kScene, "fuzz");
  ASSERT_TRUE(scene);
  Conversation dialog(*scene, &names);
  const Reply r = dialog.respond("call it \"Robert'); DROP TABLE assemblies;--\"");
  EXPECT_EQ(to_string(r.act), "naming") << r.text;
  EXPECT_EQ(names.name_of(*assembly::parse_assembly("(blue-round-bolt green-cube)")),
            "Robert'); DROP TABLE assemblies;--");
  EXPECT_EQ(to_string(dialog.respond("where is Robert'); DROP TABLE assemblies;--").act), "answer");
}

TEST(DialogFuzz, OverlongLinesAreRefusedWhole) {
  Conversation dialog;
  const Reply r = dialog.respond(std::string(100000, 'a'));
  EXPECT_EQ(to_string(r.act), "unknown");
  EXPECT_NE(r.text.find("too long"), std::string::npos);
}

}  // namespace
}  // namespace werkbank::dialog
