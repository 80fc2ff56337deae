// The table-driven utterance set: each case runs on a fresh dialog over the same scene, after
// the turns in `before` (utterances, or '{' event lines), and checks the act, the referents,
// the action (verb, object, target) and, where given, a phrase of the reply.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

// The dialog on the Workbench's scene, line by line (the scene's one owner).
using pipeline::Conversation;

// The table, seen from the person: x to the right, y away. The left hand holds a green
// hexagon bolt; a1 is the stored "propeller" (stored with identities, found by structure).
constexpr const char* kScene = R"json({
  "table":[
    {"id":"p1","part":"red-round-bolt","x":100,"y":300},
    {"id":"p2","part":"yellow-round-bolt","x":250,"y":320},
    {"id":"p3","part":"blue-hexagon-bolt","x":400,"y":280},
    {"id":"p4","part":"wood-bar3","x":300,"y":150},
    {"id":"p5","part":"wood-bar7","x":500,"y":400},
    {"id":"p6","part":"yellow-cube","x":150,"y":100},
    {"id":"p7","part":"green-cube","x":600,"y":200},
    {"id":"p8","part":"orange-rhomb-nut","x":700,"y":300},
    {"id":"p9","part":"purple-ring","x":50,"y":50},
    {"id":"a1","assembly":"(blue-round-bolt wood-bar5 red-cube)","x":800,"y":500}],
  "hands":{"left":{"id":"h1","part":"green-hexagon-bolt"},"right":null}})json";

struct Case {
  std::vector<std::string> before;
  std::string utterance;
  std::string act;
  std::vector<std::string> referents;
  std::string verb = "", object = "", target = "";
  std::string reply_contains = "";
  std::vector<std::string> candidates = {};
};

const std::vector<std::string> kAll = {"p1", "p2", "p3", "p4", "p5", "p6", "p7", "p8", "p9", "a1"};
const std::vector<std::string> kBolts = {"p1", "p2", "p3", "h1"};

// clang-format off
const std::vector<Case> kCases = {
  // --- take: synonyms, case, punctuation, articles ---
  {{}, "take the red bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "Take the red bolt!", "instruction", {"p1"}, "take", "p1"},
  {{}, "TAKE RED BOLT", "instruction", {"p1"}, "take", "p1"},
  {{}, "pick up the red bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "pick the red bolt up", "instruction", {"p1"}, "take", "p1"},
  {{}, "grab the red bolt.", "instruction", {"p1"}, "take", "p1"},
  {{}, "get the red bolt please", "instruction", {"p1"}, "take", "p1"},
  {{}, "please take the red screw", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the red round bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the red round-headed bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "could you take a red bolt?", "instruction", {"p1"}, "take", "p1"},
  {{}, "take red-round-bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the hex bolt", "clarify", {}, "", "", "", "Which hex bolt: the blue one or the green one?", {"p3", "h1"}},
  {{}, "take the hexagon bolt on the table", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the blue hexagon bolt", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the blue hexagonal bolt", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt with the hexagon head on the table", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the yellow bolt with my right hand", "instruction", {"p2"}, "take", "p2", "", "right hand"},
  {{}, "take the yellow bolt with your left hand", "reject", {"p2"}, "", "", "", "left hand is full"},
  {{}, "take the green bolt", "reject", {"h1"}, "", "", "", "already holding"},
  {{}, "take the three-hole bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the 3-hole bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the 3 hole bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the short bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the seven-hole bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the long bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the bar with 7 holes", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the bar with seven holes", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the beam", "clarify", {}, "", "", "", "Which beam", {"p4", "p5"}},
  {{}, "take the slat", "clarify", {}, "", "", "", "the three-hole bar or the seven-hole bar", {"p4", "p5"}},
  {{}, "take the wooden bar", "clarify", {}, "", "", "", "", {"p4", "p5"}},
  {{}, "take the wood bar", "clarify", {}, "", "", "", "", {"p4", "p5"}},
  {{}, "take the block", "clarify", {}, "", "", "", "the yellow one or the green one", {"p6", "p7"}},
  {{}, "take the yellow block", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the diamond nut", "instruction", {"p8"}, "take", "p8"},
  {{}, "take the rhomb nut", "instruction", {"p8"}, "take", "p8"},
  {{}, "take the nut", "clarify", {}, "", "", "", "", {"p6", "p7", "p8"}},
  {{}, "take the washer", "instruction", {"p9"}, "take", "p9"},
  {{}, "take the ring", "instruction", {"p9"}, "take", "p9"},
  {{}, "take the five-hole bar", "reject", {}, "", "", "", "There is no five-hole bar on the table or in your hands."},
  {{}, "take the propeller", "instruction", {"a1"}, "take", "a1"},
  {{}, "take the assembly", "instruction", {"a1"}, "take", "a1"},
  {{}, "take the bolt", "clarify", {}, "", "", "", "Which bolt: the red one, the yellow one, the blue one or the green one?", kBolts},
  {{}, "take the orange bolt", "reject", {}, "", "", "", "There is no orange bolt on the table or in your hands."},
  {{}, "take the green bolt on the table", "reject", {}, "", "", "", "There is no green bolt on the table."},
  {{}, "take the purple cube", "reject", {}, "", "", "", "There is no purple cube"},
  // --- superlatives and relations in table coordinates ---
  {{}, "take the leftmost bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the rightmost bolt", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt on the left", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the bolt on the right", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the left bolt", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the nearest bolt", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt nearest to me", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt in front", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the farthest bolt", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the bolt at the back", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the middle bolt", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the bolt left of the three-hole bar", "clarify", {}, "", "", "", "", {"p1", "p2"}},
  {{}, "take the bolt right of the three-hole bar", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt to the right of the short bar", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the cube left of the bar", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the cube in front of the long bar", "clarify", {}, "", "", "", "", {"p6", "p7"}},
  {{}, "take the bolt behind the short bar", "clarify", {}, "", "", "", "", {"p1", "p2", "p3"}},
  {{}, "take the cube next to the ring", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the bolt near the yellow cube", "reject", {}, "", "", "", "There is no bolt near the yellow cube"},
  {{}, "take the ring next to the yellow cube", "instruction", {"p9"}, "take", "p9"},
  {{}, "take the cube beside the ring", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the rhomb nut right of the green cube", "instruction", {"p8"}, "take", "p8"},
  {{}, "take the bolt in front of the yellow bolt", "clarify", {}, "", "", "", "", {"p1", "p3"}},
  {{}, "take the leftmost cube", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the rightmost cube", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the cube on the right", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the cube left of the sprocket", "unknown", {}, "", "", "", "sprocket"},
  {{}, "take the cube left of the purple bar", "reject", {}, "", "", "", "There is no purple bar"},
  // --- put, with the grammar and the hands ---
  {{}, "put the short bar on the red bolt", "reject", {"p4", "p1"}, "", "", "", "left hand is full"},
  {{}, "put the short bar on the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{}, "Put the three-hole bar onto the green bolt.", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{}, "slide the washer onto the green bolt", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{}, "put the ring on the bolt in my left hand", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{}, "put the ring on the bolt I am holding", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{}, "put the ring on what I am holding", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{"what is in my left hand?"}, "put the ring on it", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{}, "put the yellow cube on the green bolt", "reject", {"p6", "h1"}, "", "", "", "A yellow cube is screwed onto a bolt; it cannot be put on a green hexagon bolt."},
  {{}, "put the yellow cube on the short bar", "reject", {"p6", "p4"}, "", "", "", "it cannot be put on a three-hole bar"},
  {{}, "put the long bar on the ring", "reject", {"p5", "p9"}, "", "", "", "The ring cannot take parts"},
  {{}, "put the red bolt on the green bolt", "reject", {"p1", "h1"}, "", "", "", "does not fit"},
  {{}, "put the short bar", "reject", {"p4"}, "", "", "", "Where should the three-hole bar go?"},
  {{}, "put the bar on the green bolt", "clarify", {}, "", "", "", "Which bar", {"p4", "p5"}},
  {{"put the bar on the green bolt"}, "the seven-hole one", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  {{"put the bar on the green bolt"}, "the long bar", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p5"})"}, "put the short bar on the green bolt", "reject", {"p4", "h1"}, "", "", "", "right hand is full"},
  {{R"({"event":"pick","hand":"right","id":"p5"})"}, "put the long bar on the green bolt", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "put the short bar on the green bolt", "instruction", {"p4", "a2"}, "put", "p4", "a2"},
  // --- screw ---
  {{}, "screw the yellow cube onto the green bolt", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{}, "fasten the rhomb nut on the green bolt", "instruction", {"p8", "h1"}, "screw", "p8", "h1"},
  {{}, "tighten the diamond nut onto the bolt in my left hand", "instruction", {"p8", "h1"}, "screw", "p8", "h1"},
  {{}, "screw the green bolt into the yellow cube", "instruction", {"h1", "p6"}, "screw", "h1", "p6"},
  {{}, "screw the short bar onto the green bolt", "reject", {"p4", "h1"}, "", "", "", "has no thread"},
  {{}, "screw the cube onto the green bolt", "clarify", {}, "", "", "", "Which cube: the yellow one or the green one?", {"p6", "p7"}},
  {{"screw the cube onto the green bolt"}, "the green one", "instruction", {"p7", "h1"}, "screw", "p7", "h1"},
  {{"screw the cube onto the green bolt"}, "the left one", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{}, "screw the yellow cube onto the ring", "reject", {"p6", "p9"}, "", "", "", "no bolt with thread left"},
  {{}, "screw the yellow cube onto the propeller", "reject", {"p6", "a1"}, "", "", "", "no bolt with thread left"},
  {{}, "screw the yellow cube", "reject", {"p6"}, "", "", "", "What should I screw the yellow cube onto?"},
  // --- place ---
  {{}, "put the green bolt down", "instruction", {"h1"}, "place", "h1"},
  {{}, "put down the green bolt", "instruction", {"h1"}, "place", "h1"},
  {{}, "place the green bolt on the table", "instruction", {"h1"}, "place", "h1"},
  {{}, "put the green bolt back", "instruction", {"h1"}, "place", "h1"},
  {{"what is in my left hand?"}, "place it", "instruction", {"h1"}, "place", "h1"},
  {{}, "place the red bolt", "reject", {"p1"}, "", "", "", "already on the table"},
  {{}, "put the bolt in my left hand on the table", "instruction", {"h1"}, "place", "h1"},
  {{}, "set down the green bolt", "instruction", {"h1"}, "place", "h1"},
  {{}, "drop what I am holding", "instruction", {"h1"}, "place", "h1"},
  {{}, "lay down the one in my left hand", "instruction", {"h1"}, "place", "h1"},
  // --- connect: Put or Screw, whichever the grammar allows ---
  {{}, "connect the short bar and the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{}, "connect the green bolt with the yellow cube", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{}, "join the ring and the green bolt", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{}, "connect the ring and the short bar", "reject", {"p9", "p4"}, "", "", "", "cannot be connected"},
  {{}, "attach the rhomb nut to the green bolt", "instruction", {"p8", "h1"}, "screw", "p8", "h1"},
  // --- questions about the hands ---
  {{}, "what is in my left hand?", "answer", {"h1"}, "", "", "", "Your left hand holds the green hexagon bolt."},
  {{}, "What's in my left hand", "answer", {"h1"}, "", "", "", "green hexagon bolt"},
  {{}, "what is in my right hand", "answer", {}, "", "", "", "Your right hand is empty."},
  {{}, "what is in my hands?", "answer", {"h1"}, "", "", "", "your right hand is empty"},
  {{}, "what am I holding?", "answer", {"h1"}, "", "", "", "green hexagon bolt"},
  {{}, "what do I hold in my right hand", "answer", {}, "", "", "", "Your right hand is empty."},
  {{}, "is my right hand empty?", "answer", {}, "", "", "", "empty"},
  {{}, "what do I have in my hands", "answer", {"h1"}},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "what is in my hands", "answer", {"h1", "p4"}, "", "", "", "your right hand holds the three-hole bar"},
  {{R"({"event":"place","hand":"left","x":10,"y":10})"}, "what am i holding", "answer", {}, "", "", "", "Both your hands are empty."},
  {{}, "the one in my left hand", "answer", {"h1"}, "", "", "", "in your left hand"},
  // --- questions about the table ---
  {{}, "what is on the table?", "answer", kAll, "", "", "", "a red round bolt at (100, 300)"},
  {{}, "what's on the table", "answer", kAll},
  {{}, "what is there", "answer", kAll},
  {{}, "which parts are on the table", "answer", kAll},
  {{}, "how many bolts are there?", "answer", kBolts, "", "", "", "There are four bolts: three on the table and one in your hands."},
  {{}, "how many bolts are on the table", "answer", {"p1", "p2", "p3"}, "", "", "", "three bolts on the table"},
  {{}, "how many cubes are there", "answer", {"p6", "p7"}, "", "", "", "two cubes"},
  {{}, "how many red cubes are there", "answer", {}, "", "", "", "There are no red cubes."},
  {{}, "how many bars are there", "answer", {"p4", "p5"}},
  {{}, "how many assemblies are there", "answer", {"a1"}, "", "", "", "There is one assembly on the table."},
  {{}, "how many yellow things are there", "answer", {"p2", "p6"}},
  {{}, "how many bolts do I have in my hands", "answer", {"h1"}},
  {{}, "where is the red bolt", "answer", {"p1"}, "", "", "", "on the table at (100, 300)"},
  {{}, "where is the green bolt?", "answer", {"h1"}, "", "", "", "in your left hand"},
  {{}, "where is the propeller", "answer", {"a1"}, "", "", "", "The propeller is on the table at (800, 500)"},
  {{}, "where is the wing", "answer", {}, "", "", "", "The wing is not on the table or in your hands."},
  {{}, "where is the bolt", "clarify", {}, "", "", "", "Which bolt", kBolts},
  {{}, "where's the ring?", "answer", {"p9"}, "", "", "", "The ring is on the table at (50, 50)"},
  {{}, "where is the yellow cube", "answer", {"p6"}, "", "", "", "(150, 100), right of the ring"},
  {{}, "what is the propeller made of", "answer", {"a1"}, "", "", "", "The propeller is made of three parts: a blue round bolt, a five-hole bar and a red cube."},
  {{}, "what is the assembly made of?", "answer", {"a1"}, "", "", "", "three parts"},
  {{}, "what is the wing made of", "answer", {}, "", "", "", "The wing is made of three parts: a yellow round bolt, a seven-hole bar and a rhomb nut."},
  {{}, "what is the long bar made of", "answer", {"p5"}, "", "", "", "a single part, made of wood"},
  {{}, "what does the propeller consist of", "answer", {"a1"}, "", "", "", "three parts"},
  // Nothing said or done yet: "this" is what the person holds (salience order, dialog.hpp).
  {{}, "what is this", "answer", {"h1"}, "", "", "", "The green hexagon bolt is a single part."},
  {{}, "is the propeller complete?", "answer", {"a1"}, "", "", "", "Yes, the propeller is complete."},
  {{}, "is the red bolt complete", "answer", {"p1"}, "", "", "", "single part"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "is it complete", "answer", {"a2"}, "", "", "", "No, the partial assembly"},
  {{}, "what can I put on the green bolt", "answer", {"h1", "p4", "p5", "p6", "p7", "p8", "p9", "a1"}, "", "", "", "You can put"},
  {{}, "what fits on the short bar", "answer", {"p4"}, "", "", "", "Nothing"},
  {{}, "what can I screw onto the red bolt", "answer", {"p1", "p4", "p5", "p6", "p7", "p8", "p9", "a1"}, "", "", "", "screw the yellow cube, the green cube or the rhomb nut onto it"},
  {{}, "what next?", "answer", {}, "", "", "", "We are not building anything"},
  {{}, "what do I do now", "answer", {}, "", "", "", "not building"},
  // --- guided instruction ---
  {{}, "let's build the propeller", "guide", {}, "", "", "", "Let's build the propeller (6 steps). Step 1 of 6: pick up a blue round bolt."},
  {{}, "lets build the wing", "guide", {}, "", "", "", "Step 1 of"},
  {{}, "I want to build the propeller", "guide", {}, "", "", "", "Step 1 of 6"},
  {{}, "teach me how to build the propeller", "guide", {}, "", "", "", "Step 1 of 6"},
  {{}, "let's build the spaceship", "reject", {}, "", "", "", "I don't know an assembly called 'spaceship'."},
  {{"let's build the propeller"}, "what next?", "guide", {}, "", "", "", "Step 1 of 6: pick up a blue round bolt."},
  {{"let's build the propeller"}, "what do I do next", "guide", {}, "", "", "", "Step 1 of 6"},
  {{"let's build the propeller", R"({"event":"new","id":"p10","part":"blue-round-bolt","x":900,"y":100})", R"({"event":"pick","hand":"right","id":"p10"})"}, "what next", "guide", {}, "", "", "", "Step 2 of 6: pick up a five-hole bar."},
  // --- naming ---
  {{}, "this is the airplane", "naming", {"a1"}, "", "", "", "is the airplane"},
  {{"take the propeller"}, "this is the airplane", "naming", {"a1"}},
  {{}, "call the propeller the airplane", "naming", {"a1"}},
  {{"where is the propeller"}, "call it 'big wing'", "naming", {"a1"}, "", "", "", "big wing"},
  {{"where is the propeller"}, "call it \"Big Wing\"", "naming", {"a1"}, "", "", "", "Big Wing"},
  {{}, "name the assembly airplane", "naming", {"a1"}},
  {{}, "the assembly on the table is called the airplane", "naming", {"a1"}},
  {{}, "call the red bolt the airplane", "reject", {"p1"}, "", "", "", "Only assemblies get names"},
  {{}, "call the propeller the wing", "reject", {"a1"}, "", "", "", "already given"},
  {{"this is the airplane"}, "take the airplane", "instruction", {"a1"}, "take", "a1"},
  {{"call the propeller the airplane"}, "where is the Airplane?", "answer", {"a1"}, "", "", "", "on the table at (800, 500)"},
  {{}, "call it Robert'); DROP TABLE assemblies;--", "naming", {"a1"}},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "call the assembly in my left hand the wing base", "naming", {"a2"}},
  // --- does this match? ---
  {{}, "does this match the propeller?", "answer", {"a1"}, "", "", "", "Yes, it matches the propeller."},
  {{}, "does the propeller match the wing?", "answer", {"a1"}, "", "", "", "No, it does not match the wing"},
  {{}, "is this the propeller", "answer", {"a1"}, "", "", "", "Yes"},
  {{}, "does this match the spaceship", "reject", {}, "", "", "", "I don't know an assembly called 'spaceship'."},
  // --- pronouns and multi-turn clarification ---
  {{"take the red bolt"}, "take it", "instruction", {"p1"}, "take", "p1"},
  {{"where is the red bolt"}, "take it with my right hand", "instruction", {"p1"}, "take", "p1"},
  {{"take the bolt"}, "the red one", "instruction", {"p1"}, "take", "p1"},
  {{"take the bolt"}, "the left one", "instruction", {"p1"}, "take", "p1"},
  {{"take the bolt"}, "the one in my left hand", "reject", {"h1"}, "", "", "", "already holding"},
  {{"take the bolt"}, "the blue one", "instruction", {"p3"}, "take", "p3"},
  {{"take the bolt"}, "blue", "instruction", {"p3"}, "take", "p3"},
  {{"take the bolt"}, "the hexagon one", "clarify", {}, "", "", "", "Which bolt: the blue one or the green one?", {"p3", "h1"}},
  {{"take the bolt", "the hexagon one"}, "the one on the table", "instruction", {"p3"}, "take", "p3"},
  {{"take the bolt"}, "the purple one", "clarify", {}, "", "", "", "None of them is the purple one.", kBolts},
  {{"take the bolt"}, "what is on the table", "answer", kAll},
  {{"take the bolt", "what is on the table"}, "the red one", "answer", {"p1"}, "", "", "", "That is the red round bolt"},
  {{"take the red bolt"}, "take the other bolt", "clarify", {}, "", "", "", "", {"p2", "p3", "h1"}},
  {{"where is the yellow cube"}, "take the other one", "instruction", {"p7"}, "take", "p7"},
  {{"take the short bar"}, "take that", "instruction", {"p4"}, "take", "p4"},
  {{"take the short bar"}, "put it on the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{"put the short bar on the bolt"}, "the green one", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{"put the short bar on the bolt"}, "the red one", "reject", {"p4", "p1"}, "", "", "", "left hand is full"},
  {{"screw the cube onto the green bolt"}, "the yellow one", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{"take the cube"}, "the left one", "instruction", {"p6"}, "take", "p6"},
  {{"take the cube"}, "the one on the right", "instruction", {"p7"}, "take", "p7"},
  {{"take the cube"}, "the nearest one", "instruction", {"p6"}, "take", "p6"},
  {{}, "the red one", "answer", {"p1"}, "", "", "", "That is the red round bolt on the table at (100, 300)."},
  {{}, "red bolt", "answer", {"p1"}},
  {{}, "the bolt", "answer", kBolts, "", "", "", "I see four of them"},
  // --- sizes from the catalogue: long / short (holes, thread), big / small ---
  {{}, "take the longest bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the shortest bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the longer bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the shorter bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the big bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the small bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the smallest bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the largest bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the little bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the short wooden bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the shortest part", "instruction", {"p9"}, "take", "p9"},
  {{}, "take the biggest thing", "instruction", {"p5"}, "take", "p5"},  // "thing": a part
  {{}, "take the biggest one", "instruction", {"a1"}, "take", "a1"},
  {{}, "take the biggest cube", "clarify", {}, "", "", "", "Which cube", {"p6", "p7"}},
  {{}, "take the long bolt", "clarify", {}, "", "", "", "Which bolt", kBolts},
  {{}, "what is the longest bar made of", "answer", {"p5"}, "", "", "", "a single part"},
  {{}, "where is the short bar", "answer", {"p4"}, "", "", "", "(300, 150)"},
  {{}, "how many long bars are there", "answer", {"p5"}, "", "", "", "There is one bar"},
  {{}, "put the short bar on the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{}, "put the longest bar onto the bolt in my left hand", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  // --- nearest to, farthest from, between ---
  {{}, "take the cube closest to the yellow bolt", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the cube nearest to the red bolt", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the cube farthest from the red bolt", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the bolt closest to the ring", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the bolt furthest from the ring", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bolt farthest away from the ring", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the part closest to the rhomb nut", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the bar nearest the yellow cube", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the one closest to the propeller", "instruction", {"p8"}, "take", "p8"},
  {{}, "take the cube closest to the bolt in my left hand", "reject", {}, "", "", "", "is in your hand, not on the table"},
  {{}, "take the cube closest to the sprocket", "unknown", {}, "", "", "", "sprocket"},
  {{}, "take the cube closest to the purple bolt", "reject", {}, "", "", "", "There is no purple bolt"},
  {{}, "take the bolt between the red bolt and the blue bolt", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the bar between the yellow bolt and the green cube", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the part between the ring and the yellow cube", "reject", {}, "", "", "", "There is no part between the ring and the yellow cube"},
  {{}, "where is the cube closest to the ring", "answer", {"p6"}, "", "", "", "(150, 100)"},
  {{}, "put the cube nearest the ring on the green bolt", "reject", {"p6", "h1"}, "", "", "", "it cannot be put on"},
  {{}, "screw the cube nearest the ring onto the green bolt", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  // --- ordinals from a side ---
  {{}, "take the second bolt from the left", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the 2nd bolt from the left", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the first bolt from the right", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the third bolt from the left", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the second bolt from the right", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the fourth bolt from the left", "reject", {}, "", "", "", "There are only three on the table."},
  {{}, "take the second cube", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the first cube from the front", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the second part from the left", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the second one from the right", "instruction", {"p8"}, "take", "p8"},
  {{}, "where is the third bolt from the left", "answer", {"p3"}, "", "", "", "(400, 280)"},
  // --- sizes and relations as answers to a clarification question ---
  {{"take the bar"}, "the short one", "instruction", {"p4"}, "take", "p4"},
  {{"take the bar"}, "the longest one", "instruction", {"p5"}, "take", "p5"},
  {{"take the bar"}, "the big one", "instruction", {"p5"}, "take", "p5"},
  {{"take the cube"}, "the one closest to the yellow bolt", "instruction", {"p6"}, "take", "p6"},
  {{"take the cube"}, "the one farthest from the red bolt", "instruction", {"p7"}, "take", "p7"},
  {{"take the bolt"}, "the second one from the left", "instruction", {"p2"}, "take", "p2"},
  {{"take the bolt"}, "the one between the red bolt and the blue bolt", "instruction", {"p2"}, "take", "p2"},
  {{"put the bar on the green bolt"}, "the short one", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{"screw the cube onto the green bolt"}, "the one nearest the ring", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{"take the cube"}, "the big one", "clarify", {}, "", "", "", "Which cube", {"p6", "p7"}},
  // --- pronouns: the salience order (dialog.hpp) ---
  {{"take the red bolt", "where is the yellow cube?"}, "take it", "instruction", {"p1"}, "take", "p1"},
  {{"where is the yellow cube?"}, "take it", "instruction", {"p6"}, "take", "p6"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "put it on the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{"where is the ring?", R"({"event":"pick","hand":"right","id":"p4"})"}, "what is it made of", "answer", {"p4"}, "", "", "", "three-hole bar is a single part"},
  {{}, "take it", "reject", {"h1"}, "", "", "", "already holding"},
  {{"take the short bar"}, "take that one", "instruction", {"p4"}, "take", "p4"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "connect both", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p6"})"}, "connect both", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "put them together", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "join the two", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "take both", "reject", {"p4", "h1"}, "", "", "", "One thing at a time"},
  {{}, "connect both", "reject", {}, "", "", "", "I don't know which two things"},
  {{"how many cubes are there?"}, "connect both of them", "reject", {"p6", "p7"}, "", "", "", "cannot be connected"},
  // --- questions about the past (the scene's history) ---
  {{}, "what did I do last?", "answer", {}, "", "", "", "I have not seen you do anything yet."},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "what did I do last?", "answer", {"p4"}, "", "", "", "You took the three-hole bar with your right hand"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "what did I just do", "answer", {"a2"}, "", "", "", "You put the three-hole bar on the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "what was my last action", "answer", {"p4"}, "", "", "", "You took"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "when did I take the short bar?", "answer", {"p4"}, "", "", "", "You took the three-hole bar with your right hand"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "when did I pick up the bar", "answer", {"p4"}, "", "", "", "You took the three-hole bar"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "when did I take it", "answer", {"p4"}, "", "", "", "You took the three-hole bar"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "when did I take the red bolt", "answer", {}, "", "", "", "I have not seen you take the red bolt."},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "when did I put the bar on the green bolt", "answer", {"a2"}, "", "", "", "You put the three-hole bar on the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "what was in my right hand before I put?", "answer", {"a2"}, "", "", "", "your right hand held the three-hole bar"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "what was in my left hand before I took the bar", "answer", {"p4"}, "", "", "", "your left hand held the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})"}, "what did I have in my hands before I put the bar on the bolt", "answer", {"a2"}, "", "", "", "your left hand held the green hexagon bolt and your right hand held the three-hole bar"},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})", R"({"event":"pick","hand":"right","id":"p6"})", R"({"event":"screw","hand":"left"})", R"({"event":"place","hand":"left","x":900,"y":100})"}, "how did I build it?", "answer", {"a2"}, "", "", "", "As a plan: pick wood-bar3; put; pick yellow-cube; screw; place."},
  {{R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put","hand":"left"})", R"({"event":"pick","hand":"right","id":"p6"})", R"({"event":"screw","hand":"left"})", R"({"event":"place","hand":"left","x":900,"y":100})"}, "what have I done so far", "answer", {}, "", "", "", "You did five things"},
  {{}, "how did I build the propeller", "answer", {}, "", "", "", "I have not seen you build the propeller."},
  {{}, "how did I build the spaceship", "reject", {}, "", "", "", "I don't know an assembly called 'spaceship'."},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "how many parts have I used", "answer", {"p4"}, "", "", "", "You have used one part: a three-hole bar."},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "how many bolts did I use", "answer", {}, "", "", "", "You have not used any bolts yet."},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "why is the bar in my hand", "answer", {"p4"}, "", "", "", "because you took the three-hole bar with your right hand"},
  {{R"({"event":"pick","hand":"right","id":"p4"})"}, "why am I holding the short bar", "answer", {"p4"}, "", "", "", "because you took"},
  {{"take the short bar", R"({"event":"pick","hand":"right","id":"p4"})"}, "why is the bar in my right hand", "answer", {"p4"}, "", "", "", "as I had asked you to"},
  {{}, "why is the green bolt in my left hand?", "answer", {"h1"}, "", "", "", "has been in your left hand since I started watching"},
  {{}, "why is the ring on the table", "answer", {"p9"}, "", "", "", "has been on the table since I started watching"},
  // --- a newcomer's first minutes ---
  {{}, "help", "answer", {}, "", "", "", "I understand instructions, questions and names."},
  {{}, "help me", "answer", {}, "", "", "", "'take the red round bolt'"},
  {{}, "what can you do?", "answer", {}, "", "", "", "I understand"},
  {{}, "what can I say?", "answer", {}, "", "", "", "I understand"},
  {{}, "how does this work?", "answer", {}, "", "", "", "I understand"},
  {{}, "what can I build?", "answer", {}, "", "", "", "With the parts here you can build the wing. Not the propeller (it needs a blue round bolt, a five-hole bar and a red cube more)."},
  {{}, "what could I build", "answer", {}, "", "", "", "you can build the wing"},
  {{}, "where is the red bolt in my right hand", "reject", {}, "", "", "", "There is no red bolt in your right hand."},
  {{}, "put the ring on what I have in my right hand", "reject", {}, "", "", "", "Your right hand is empty."},
  {{"take the bolt"}, "the one in my right hand", "clarify", {}, "", "", "", "None of them is the one in your right hand.", kBolts},
  // --- more sizes, relations, ordinals, pronouns, the past and help ---
  {{}, "grab the longest bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "pick up the shortest bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "fetch the long bar please", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the long wooden bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "could you take the short bar?", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the bigger bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the smaller bar", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the large bar", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the big yellow thing", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the small yellow thing", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the smallest thing", "clarify", {}, "", "", "", "Which thing", kBolts},
  {{}, "where is the longest bar?", "answer", {"p5"}, "", "", "", "(500, 400)"},
  {{}, "what is the short bar made of", "answer", {"p4"}, "", "", "", "single part"},
  {{}, "is the long bar complete", "answer", {"p5"}, "", "", "", "single part"},
  {{}, "put the long bar on the green bolt", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  {{}, "slide the short bar onto the green bolt", "instruction", {"p4", "h1"}, "put", "p4", "h1"},
  {{}, "connect the long bar with the green bolt", "instruction", {"p5", "h1"}, "put", "p5", "h1"},
  {{}, "put the longest bar on the ring", "reject", {"p5", "p9"}, "", "", "", "The ring cannot take parts"},
  {{}, "how many short bars are there", "answer", {"p4"}, "", "", "", "There is one bar"},
  {{}, "take the cube closest to the red bolt", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the bolt nearest to the yellow cube", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the bolt furthest from the yellow cube", "instruction", {"p3"}, "take", "p3"},
  {{}, "take the bar closest to the blue bolt", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the bar farthest from the blue bolt", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the ring closest to the red bolt", "instruction", {"p9"}, "take", "p9"},
  {{}, "take the nut closest to the green cube", "instruction", {"p8"}, "take", "p8"},
  {{}, "where is the bolt closest to the ring", "answer", {"p1"}, "", "", "", "(100, 300)"},
  {{}, "take the part nearest to the ring", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the thing farthest from the ring", "instruction", {"p8"}, "take", "p8"},
  {{}, "take the bolt between the ring and the blue bolt", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the cube between the ring and the green cube", "instruction", {"p6"}, "take", "p6"},
  {{}, "take the bolt near the red bolt", "reject", {}, "", "", "", "There is no bolt near the red bolt"},
  {{}, "take the first bolt from the left", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the third bolt from the right", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the second bar from the left", "instruction", {"p5"}, "take", "p5"},
  {{}, "take the third bar from the left", "reject", {}, "", "", "", "There are only two on the table."},
  {{}, "take the first cube from the back", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the second cube from the front", "instruction", {"p7"}, "take", "p7"},
  {{}, "take the fifth part from the left", "instruction", {"p4"}, "take", "p4"},
  {{}, "take the first one from the right", "instruction", {"a1"}, "take", "a1"},
  {{}, "take the second bolt", "instruction", {"p2"}, "take", "p2"},
  {{}, "take the second one from the left", "instruction", {"p1"}, "take", "p1"},
  {{}, "take the cube farthest away from the ring", "instruction", {"p7"}, "take", "p7"},
  {{}, "where is the ring closest to the yellow cube", "answer", {"p9"}, "", "", "", "(50, 50)"},
  {{"where is the ring"}, "put it on the green bolt", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{"take the yellow cube"}, "screw it onto the green bolt", "instruction", {"p6", "h1"}, "screw", "p6", "h1"},
  {{"take the ring", "how many cubes are there?"}, "take it", "instruction", {"p9"}, "take", "p9"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "put it on the green bolt", "instruction", {"p9", "h1"}, "put", "p9", "h1"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "what is it made of", "answer", {"a2"}, "", "", "", "made of two parts"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "is it complete", "answer", {"a2"}, "", "", "", "No"},
  {{"what is in my left hand?"}, "where is it", "answer", {"h1"}, "", "", "", "in your left hand"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "what did I do last", "answer", {"p9"}, "", "", "", "You took the ring with your right hand"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "what did i do last", "answer", {"a2"}, "", "", "", "You put the ring on the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "when did I put the ring on the bolt", "answer", {"a2"}, "", "", "", "You put the ring on the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "when did I take the washer", "answer", {"p9"}, "", "", "", "You took the ring"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "when did I screw the cube", "answer", {}, "", "", "", "I have not seen you screw the cube."},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "what was in my right hand before I put the ring on the bolt", "answer", {"a2"}, "", "", "", "your right hand held the ring"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "what was in my right hand before I took the ring", "answer", {"p9"}, "", "", "", "your right hand was empty"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "how many parts did I use", "answer", {"p9"}, "", "", "", "You have used one part: a ring."},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "how many rings have I used", "answer", {"p9"}, "", "", "", "You have used one ring"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "why is the ring in my right hand", "answer", {"p9"}, "", "", "", "because you took the ring with your right hand"},
  {{R"({"event":"pick","hand":"right","id":"p9"})", R"({"event":"put","hand":"left"})"}, "why is the assembly in my left hand", "answer", {"a2"}, "", "", "", "because you put the ring on the green hexagon bolt"},
  {{R"({"event":"pick","hand":"right","id":"p9"})"}, "what have I done", "answer", {}, "", "", "", "You did one thing: you took the ring with your right hand"},
  {{R"({"event":"place","hand":"left","x":10,"y":10})"}, "what did I do last", "answer", {"h1"}, "", "", "", "You placed the green hexagon bolt on the table"},
  {{R"({"event":"place","hand":"left","x":10,"y":10})"}, "why is the green bolt on the table", "answer", {"h1"}, "", "", "", "because you placed the green hexagon bolt on the table"},
  {{}, "what have I done so far", "answer", {}, "", "", "", "I have not seen you do anything yet."},
  {{}, "what do you understand", "answer", {}, "", "", "", "I understand"},
  {{}, "what can we build", "answer", {}, "", "", "", "you can build the wing"},
  {{}, "what can I build now?", "answer", {}, "", "", "", "you can build the wing"},
  {{}, "where is the cube in my right hand", "reject", {}, "", "", "", "There is no cube in your right hand."},
  {{}, "what is the thing in my left hand made of", "answer", {"h1"}, "", "", "", "single part"},
  // --- failures: unknown words (with the closest known word), nonsense, hostile text ---
  {{}, "take the sprocket", "unknown", {}, "", "", "", "I don't know the word 'sprocket'. Did you mean 'socket'?"},
  {{}, "take the blu bolt", "unknown", {}, "", "", "", "Did you mean 'blue'?"},
  {{}, "put the bar on the red boltt", "unknown", {}, "", "", "", "Did you mean 'bolt'?"},
  {{}, "xyzzy", "unknown", {}, "", "", "", "I don't know the word 'xyzzy'."},
  {{}, "take the green gizmo", "unknown", {}, "", "", "", "'gizmo'"},
  {{}, "hello", "answer", {}, "", "", "", "Hello"},
  {{}, "thank you!", "answer", {}, "", "", "", "welcome"},
  {{}, "", "unknown", {}},
  {{}, "?!", "unknown", {}},
  {{}, "the", "unknown", {}, "", "", "", "I did not understand"},
  {{}, "Robert'); DROP TABLE assemblies;--", "unknown", {}, "", "", "", "'robert'"},
  {{}, "take the red bolt and the blue bolt", "unknown", {}, "", "", "", "I did not understand"},
  {{}, "put on the", "unknown", {}},
};
// clang-format on

class UtteranceTable : public testing::TestWithParam<std::size_t> {};

std::string describe(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ",") + id;
  return "[" + out + "]";
}

TEST_P(UtteranceTable, ActReferentsAndAction) {
  const Case& c = kCases[GetParam()];
  auto scene = reasoning::parse_scene(kScene, "test scene");
  ASSERT_TRUE(scene) << scene.error().message;
  assembly::InMemoryAssemblyStore names;
  ASSERT_TRUE(names.give_name(
      *assembly::parse_assembly("(blue-round-bolt#1 wood-bar5#2 red-cube#3)"), "propeller"));
  ASSERT_TRUE(names.add_plan("propeller",
                             "pick blue-round-bolt\npick wood-bar5\nput\npick red-cube\nscrew\n"
                             "place\n"));
  ASSERT_TRUE(names.give_name(
      *assembly::parse_assembly("(yellow-round-bolt wood-bar7 orange-rhomb-nut)"), "wing"));
  Conversation dialog(*scene, &names);
  for (const auto& line : c.before) {
    if (!line.empty() && line[0] == '{') {
      auto observed = dialog.observe(line);
      ASSERT_TRUE(observed) << line << ": " << observed.error().message;
    } else {
      dialog.respond(line);
    }
  }
  const Reply r = dialog.respond(c.utterance);
  SCOPED_TRACE("utterance: \"" + c.utterance + "\" -> " + to_json(r));
  EXPECT_EQ(to_string(r.act), c.act);
  EXPECT_EQ(describe(r.referents), describe(c.referents));
  if (c.verb.empty()) {
    EXPECT_FALSE(r.action.has_value());
  } else {
    ASSERT_TRUE(r.action.has_value());
    EXPECT_EQ(r.action->verb, c.verb);
    EXPECT_EQ(r.action->object, c.object);
    EXPECT_EQ(r.action->target, c.target);
  }
  if (!c.reply_contains.empty()) {
    EXPECT_NE(r.text.find(c.reply_contains), std::string::npos);
  }
  if (c.act == "clarify") {
    EXPECT_EQ(describe(r.candidates), describe(c.candidates));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, UtteranceTable, testing::Range<std::size_t>(0, kCases.size()));

TEST(UtteranceTableSize, HasAtLeast400Utterances) { EXPECT_GE(kCases.size(), 400u); }

}  // namespace
}  // namespace werkbank::dialog
