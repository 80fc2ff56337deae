// The lexicon file (data/dialog/lexicon.json): the parser's phrases are read from it, and a
// malformed entry is named by its file and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "werkbank/core/data_files.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {
namespace {

nlohmann::ordered_json shipped() {
  std::ifstream in(data_file("dialog/lexicon.json"));
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::ordered_json::parse(text.str());
}

std::string error_of(const nlohmann::ordered_json& j) {
  auto lexicon = Lexicon::parse(j.dump(), "my-lexicon.json", assembly::Catalogue::standard());
  return lexicon ? std::string("(loaded)") : lexicon.error().message;
}

TEST(LexiconPhrases, TheParsersPhrasesComeFromTheFileInItsOrder) {
  const auto& lexicon = Lexicon::standard();
  const Lexicon::PhraseList greeting{{"hello"}, {"hi"}, {"hey"}, {"good", "morning"}};
  EXPECT_EQ(lexicon.phrases("greeting"), greeting);
  EXPECT_EQ(lexicon.phrases("np.both").front(), (std::vector<std::string>{"both", "of", "them"}));
  EXPECT_EQ(lexicon.ordinal("second"), 2);
  EXPECT_EQ(lexicon.ordinal("3rd"), 3);
  EXPECT_EQ(lexicon.ordinal("bolt"), 0);
}

TEST(LexiconPhrases, ANewPhraseInTheFileIsUnderstood) {
  auto j = shipped();
  j["phrases"]["what.last"].push_back("was my latest move");
  j["function_words"].push_back("latest");
  j["function_words"].push_back("move");
  auto lexicon = Lexicon::parse(j.dump(), "my-lexicon.json", assembly::Catalogue::standard());
  ASSERT_TRUE(lexicon) << lexicon.error().message;
  EXPECT_EQ(parse_utterance("what was my latest move?", *lexicon).intent, Intent::ask_last);
  EXPECT_EQ(parse_utterance("what was my latest move?", Lexicon::standard()).intent,
            Intent::unknown_word);
}

TEST(LexiconPhrases, AMalformedPhraseEntryIsNamedByFileAndKey) {
  auto j = shipped();
  j["phrases"]["greeting"][1] = 3;
  EXPECT_EQ(error_of(j), "my-lexicon.json: phrases.greeting[1] must be a phrase (a string), got 3");

  j = shipped();
  j["phrases"]["what.last"][0] = " - ";
  EXPECT_EQ(error_of(j), "my-lexicon.json: phrases.what.last[0] is an empty phrase");

  j = shipped();
  j["phrases"]["np.determiner"] = "the";
  EXPECT_EQ(error_of(j), "my-lexicon.json: phrases.np.determiner must be a list of phrases");

  j = shipped();
  j["phrases"].erase("when.opener");
  EXPECT_EQ(error_of(j),
            "my-lexicon.json: phrases.when.opener is missing (a list the parser reads)");

  j = shipped();
  j["phrases"]["greetings"] = {"hello"};
  EXPECT_EQ(error_of(j), "my-lexicon.json: phrases.greetings is no list the parser reads");

  j = shipped();
  j.erase("phrases");
  EXPECT_EQ(error_of(j), "my-lexicon.json: phrases must be an object of phrase lists");

  j = shipped();
  j["verbs"]["take"][2] = nullptr;
  EXPECT_EQ(error_of(j), "my-lexicon.json: verbs.take[2] must be a phrase (a string), got null");

  j = shipped();
  j["ordinals"]["sixth"] = "6";
  EXPECT_EQ(error_of(j), "my-lexicon.json: ordinals.sixth must be a whole number, got \"6\"");
}

TEST(LexiconPhrases, LoadFileNamesTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "werkbank-lexicon-test.json";
  auto j = shipped();
  j["phrases"]["thanks"][0] = std::vector<int>{1};
  std::ofstream(path) << j.dump();
  auto lexicon = Lexicon::load_file(path, assembly::Catalogue::standard());
  ASSERT_FALSE(lexicon);
  EXPECT_EQ(lexicon.error().message,
            path.string() + ": phrases.thanks[0] must be a phrase (a string), got [1]");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace werkbank::dialog
