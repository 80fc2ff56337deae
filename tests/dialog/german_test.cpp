// werkbank's German (dialog/german.hpp, data/dialog/lexicon-de.json): German read as the
// parser's English, replies in German with declined noun phrases, the language chosen per
// utterance, the German cases of the utterance table replying in German, and German
// questions about the past against a real database file.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "werkbank/core/data_files.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/german.hpp"
#include "werkbank/dialog/memory.hpp"
#include "werkbank/dialog/utterance_table.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {
namespace {

const German& de() { return German::standard(); }

TEST(GermanToEnglish, WordsPhrasesCasesAndEndings) {
  EXPECT_EQ(de().to_english("Nimm die rote Schraube!"), "take the red bolt");
  EXPECT_EQ(de().to_english("nimm den roten Würfel"), "take the red cube");
  EXPECT_EQ(de().to_english("NIMM DEN GRÜNEN WÜRFEL"), "take the green cube");
  EXPECT_EQ(de().to_english("nimm die 3-Loch-Leiste"), "take the 3 hole bar");
  EXPECT_EQ(de().to_english("was habe ich in der linken Hand?"), "what have i in the left hand");
  // Accusative after "in" is a direction, dative a place.
  EXPECT_EQ(de().to_english("schraub die Schraube in den Würfel"), "screw the bolt into the cube");
  EXPECT_EQ(de().to_english("steck den Ring auf die Schraube in meiner linken Hand"),
            "put the ring on the bolt in my left hand");
  EXPECT_EQ(de().to_english("nimm die Schrauben"), "take the bolts");
}

TEST(GermanToEnglish, ClauseFinalVerbsAndSeparableParticles) {
  EXPECT_EQ(de().to_english("wann habe ich die rote Schraube genommen?"),
            "when have i taken the red bolt");
  EXPECT_EQ(de().to_english("was war in meiner linken Hand, bevor ich geschraubt habe?"),
            "what was in my left hand before i screwed");
  EXPECT_EQ(de().to_english("lass uns den Propeller bauen"), "let us build the Propeller");
  EXPECT_EQ(de().to_english("kannst du die kurze Leiste nehmen?"), "can you take the short bar");
  EXPECT_EQ(de().to_english("schraub den Würfel an"), "screw the cube");
  EXPECT_EQ(de().to_english("leg die grüne Schraube ab"), "put down the green bolt");
  // The first word is read as a verb, later ones as nouns.
  EXPECT_EQ(de().to_english("schraube die Schraube fest"), "screw the bolt");
  // "das" without a noun after it is a pronoun; an article before a place heads a phrase.
  EXPECT_EQ(de().to_english("das ist das Flugzeug"), "this is the Flugzeug");
  EXPECT_EQ(de().to_english("was ist das"), "what is this");
  EXPECT_EQ(de().to_english("die in meiner linken Hand"), "the one in my left hand");
}

TEST(GermanReplies, NounPhrasesTakeTheirCaseAndGender) {
  EXPECT_EQ(de().noun_phrase("the red round bolt", "nom"), "die rote Rundkopfschraube");
  EXPECT_EQ(de().noun_phrase("the red round bolt", "dat"), "der roten Rundkopfschraube");
  EXPECT_EQ(de().noun_phrase("the yellow cube", "acc"), "den gelben Würfel");
  EXPECT_EQ(de().noun_phrase("the yellow cube", "dat"), "dem gelben Würfel");
  EXPECT_EQ(de().noun_phrase("a yellow cube", "nom"), "ein gelber Würfel");
  EXPECT_EQ(de().noun_phrase("a yellow cube", "acc"), "einen gelben Würfel");
  EXPECT_EQ(de().noun_phrase("a part", "nom"), "ein Teil");
  EXPECT_EQ(de().noun_phrase("three bolts", "nom"), "drei Schrauben");
  EXPECT_EQ(de().noun_phrase("the three-hole bar", "acc"), "die Dreilochleiste");
  EXPECT_EQ(de().noun_phrase("the green hexagon bolt in your left hand", "acc"),
            "die grüne Sechskantschraube in deiner linken Hand");
  EXPECT_EQ(de().noun_phrase("the propeller", "dat"), "der Baugruppe „propeller“");
  char gender = 'm';
  EXPECT_EQ(de().noun_phrase("the yellow one or the green one", "nom", &gender),
            "der gelbe oder der grüne");
}

TEST(GermanReplies, SentencesByPattern) {
  EXPECT_EQ(de().reply("Your left hand holds the green hexagon bolt."),
            "Deine linke Hand hält die grüne Sechskantschraube.");
  EXPECT_EQ(de().reply("Take the red round bolt with your right hand."),
            "Nimm die rote Rundkopfschraube mit deiner rechten Hand.");
  EXPECT_EQ(de().reply("Which cube: the yellow one or the green one?"),
            "Welcher Würfel: der gelbe oder der grüne?");
  EXPECT_EQ(de().reply("There are three bolts on the table."),
            "Auf dem Tisch liegen drei Schrauben.");
  EXPECT_EQ(de().reply("I don't know the word 'schrabe'."),
            "Das Wort 'schrabe' kenne ich nicht. Meinst du 'schraube'?");
  // A sentence no pattern knows stays as it was.
  EXPECT_EQ(de().reply("Xyzzy."), "Xyzzy.");
}

TEST(GermanLanguage, ChosenByTheUtterance) {
  const auto& en = Lexicon::standard();
  EXPECT_GT(de().german_words("nimm die rote Schraube", en), 0);
  EXPECT_GT(de().german_words("was habe ich in der linken Hand?", en), 0);
  EXPECT_LT(de().german_words("take the red bolt", en), 0);
  EXPECT_LT(de().german_words("what was in my left hand before I screwed?", en), 0);
  EXPECT_EQ(de().german_words("propeller", en), 0);
  EXPECT_EQ(language_choice("auto"), LanguageChoice::automatic);
  EXPECT_FALSE(language_choice("fr").has_value());

  auto scene = reasoning::load_scene(data_file("dialog/demo_scene.json"));
  ASSERT_TRUE(scene) << scene.error().message;
  Dialog dialog;
  auto r = dialog.respond("nimm die rote Schraube", *scene);
  EXPECT_EQ(dialog.language(), Language::de);
  EXPECT_EQ(r.text, "Nimm die rote Rundkopfschraube mit deiner linken Hand.");
  ASSERT_TRUE(r.action.has_value());
  EXPECT_EQ(r.action->object, "p1");
  r = dialog.respond("take the red bolt", *scene);
  EXPECT_EQ(dialog.language(), Language::en);
  EXPECT_EQ(r.text, "Take the red round bolt with your left hand.");
  // A word both languages could mean keeps the language of the turn before.
  dialog.respond("nimm die Schraube", *scene);
  r = dialog.respond("blau", *scene);
  EXPECT_EQ(dialog.language(), Language::de);
  EXPECT_EQ(r.action->object, "p3");
  // A fixed language reads every line as that language.
  dialog.set_language(LanguageChoice::en);
  r = dialog.respond("nimm die rote Schraube", *scene);
  EXPECT_EQ(r.act, Act::unknown);
  EXPECT_EQ(r.text, "I don't know the word 'nimm'. Did you mean 'name'?");
}

// Every German case of the utterance table answers in German: no sentence of its reply is
// left in English.
TEST(GermanReplies, EveryGermanCaseOfTheTableRepliesInGerman) {
  auto table = UtteranceTable::load_file(data_file("dialog/utterances.json"));
  ASSERT_TRUE(table) << table.error().message;
  auto names = table->store();
  ASSERT_TRUE(names) << names.error().message;
  std::size_t german = 0;
  std::vector<std::string> english;
  for (const auto& c : table->cases) {
    if (c.language != "de") continue;
    ++german;
    auto store = table->store();
    pipeline::Conversation dialog(table->scene, &store.value());
    for (const auto& line : c.before) {
      if (!line.empty() && line[0] == '{')
        (void)dialog.observe(line);
      else
        dialog.respond(line);
    }
    const auto r = dialog.respond(c.utterance);
    for (const char* word :
         {" the ", "The ", "Your ", " your ", " is ", "You ", " you ", " and ", " hand", "I "})
      if (r.text.find(word) != std::string::npos) {
        english.push_back(c.utterance + " -> " + r.text);
        break;
      }
  }
  EXPECT_GE(german, 200u);
  std::string list;
  for (const auto& e : english) list += "\n  " + e;
  EXPECT_TRUE(english.empty()) << english.size() << " German cases replied in English:" << list;
}

}  // namespace
}  // namespace werkbank::dialog

namespace werkbank::dialog {
namespace {

// Whether the dialog's reply to a case is what the case expects (act, referents, action).
bool case_right(const UtteranceTable& table, const UtteranceCase& c, std::string& got) {
  auto store = table.store();
  pipeline::Conversation dialog(table.scene, &store.value());
  for (const auto& line : c.before) {
    if (!line.empty() && line[0] == '{')
      (void)dialog.observe(line);
    else
      dialog.respond(line);
  }
  const auto r = dialog.respond(c.utterance);
  got = to_json(r);
  if (std::string(to_string(r.act)) != c.act || r.referents != c.referents) return false;
  if (c.verb.empty()) return !r.action.has_value();
  return r.action && r.action->verb == c.verb && r.action->object == c.object &&
         r.action->target == c.target;
}

// The held-out German utterances (data/dialog/utterances-de-heldout.json), written after the
// lexicon was developed and never used to change it: docs/results.md reports the share right
// (printed here with each miss); the test fails only below half right.
TEST(GermanHeldOut, ShareRight) {
  auto table = UtteranceTable::load_file(data_file("dialog/utterances-de-heldout.json"));
  ASSERT_TRUE(table) << table.error().message;
  ASSERT_GE(table->cases.size(), 40u);
  std::size_t right = 0;
  for (const auto& c : table->cases) {
    std::string got;
    if (case_right(*table, c, got))
      ++right;
    else
      std::cout << "  held-out miss: " << c.utterance << " -> " << got << "\n";
  }
  std::cout << "held-out German: " << right << " of " << table->cases.size() << " right\n";
  EXPECT_GE(2 * right, table->cases.size());
}

}  // namespace
}  // namespace werkbank::dialog
