// The speech front-end: audio files, noise, the grammar from the lexicon, the word error
// rate, asking before acting, and (when built with the engines) eSpeak NG to PocketSphinx.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/spoken_dialog.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {
namespace {

Recognition recognition(std::string text, double confidence, double seconds) {
  Recognition r;
  r.text = std::move(text);
  r.confidence = confidence;
  r.audio_seconds = seconds;
  return r;
}

Audio tone(int rate, double seconds, double frequency, double amplitude) {
  Audio a;
  a.sample_rate = rate;
  for (int i = 0; i < static_cast<int>(rate * seconds); ++i)
    a.samples.push_back(static_cast<std::int16_t>(
        amplitude * std::sin(2 * 3.14159265358979 * frequency * i / rate)));
  return a;
}

double power(const std::vector<std::int16_t>& s) {
  double p = 0;
  for (auto v : s) p += static_cast<double>(v) * v;
  return p / static_cast<double>(s.size());
}

std::filesystem::path temp_dir() {
  const char* base = std::getenv("TEST_TMPDIR");
  auto dir = std::filesystem::path(base ? base : "/tmp") / "werkbank-speech-test";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Audio, AWavFileReadsBackTheSameSamples) {
  const Audio a = tone(16000, 0.1, 440, 8000);
  const auto file = temp_dir() / "tone.wav";
  ASSERT_TRUE(write_wav(file, a));
  auto b = read_wav(file);
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(b->sample_rate, 16000);
  EXPECT_EQ(b->samples, a.samples);
}

TEST(Audio, ANonWavFileIsAnErrorNamingIt) {
  const auto file = temp_dir() / "not.wav";
  std::ofstream(file) << "hello";
  auto b = read_wav(file);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("not.wav: not a WAV file"), std::string::npos);
}

TEST(Audio, ResamplingKeepsTheDurationAndATone) {
  const Audio a = tone(22050, 1.0, 440, 8000);
  const Audio b = resample(a, 16000);
  EXPECT_EQ(b.sample_rate, 16000);
  EXPECT_EQ(b.samples.size(), 16000u);
  // A 440 Hz tone passes the low-pass unchanged: the same power (within 2 %).
  EXPECT_NEAR(power(b.samples) / power(a.samples), 1.0, 0.02);
}

TEST(Audio, NoiseHasTheAskedSignalToNoiseRatio) {
  const Audio a = tone(16000, 1.0, 300, 6000);
  const Audio noisy = with_noise(a, 10.0, 1);
  std::vector<std::int16_t> noise(a.samples.size());
  for (std::size_t i = 0; i < noise.size(); ++i)
    noise[i] = static_cast<std::int16_t>(noisy.samples[i] - a.samples[i]);
  const double snr = 10 * std::log10(power(a.samples) / power(noise));
  EXPECT_NEAR(snr, 10.0, 0.2);
  EXPECT_EQ(with_noise(a, 10.0, 1).samples, noisy.samples);  // deterministic for a seed
}

TEST(Grammar, HasTheLexiconsWordsAndTheNames) {
  auto g = Grammar::generate(dialog::Lexicon::standard(), {"propeller", "demo propeller"});
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_NE(g->jsgf.find("public <utterance>"), std::string::npos);
  EXPECT_NE(g->jsgf.find("<verb_take> = fetch\n    | fetched\n    | get"), std::string::npos);
  EXPECT_NE(g->jsgf.find("<name> = demo propeller\n    | propeller;"), std::string::npos);
  EXPECT_NE(g->jsgf.find("assemblies"), std::string::npos);  // the plural of "assembly"
  for (const char* w : {"hexagon", "washer", "lilac", "seven", "propeller"})
    EXPECT_TRUE(std::binary_search(g->words.begin(), g->words.end(), w)) << w;
  // "bar3" is a spelling nobody says: left out.
  EXPECT_TRUE(std::binary_search(g->left_out.begin(), g->left_out.end(), "bar3"));
}

TEST(Grammar, AWordNobodyCanSayDropsItsPhrases) {
  auto g = Grammar::generate(dialog::Lexicon::standard(), {"zork wing"},
                             [](std::string_view w) { return w != "zork" && w != "rhomb"; });
  ASSERT_TRUE(g);
  EXPECT_EQ(g->jsgf.find("zork"), std::string::npos);
  EXPECT_EQ(g->jsgf.find("rhomb nut"), std::string::npos);
  EXPECT_NE(g->jsgf.find("diamond nut"), std::string::npos);
}

TEST(SpokenWords, AreWhatAPersonSays) {
  const auto& lexicon = dialog::Lexicon::standard();
  EXPECT_EQ(spoken_words("Take the 3-hole bar!", lexicon), "take the three hole bar");
  EXPECT_EQ(spoken_words("What's in my left hand?", lexicon), "what's in my left hand");
  EXPECT_EQ(spoken_words("call it 'big wing'", lexicon), "call it big wing");
  EXPECT_EQ(spoken_words("take the bar with 7 holes", lexicon), "take the bar with seven holes");
}

TEST(WordErrors, CountSubstitutionsInsertionsAndDeletions) {
  EXPECT_EQ(word_errors("take the red bolt", "take the red bolt").errors, 0);
  EXPECT_EQ(word_errors("take the red bolt", "take red bolt").errors, 1);
  EXPECT_EQ(word_errors("take the red bolt", "take the bread bolt now").errors, 2);
  EXPECT_EQ(word_errors("take the red bolt", "").errors, 4);
  EXPECT_EQ(word_errors("take the red bolt", "").words, 4);
}

TEST(Confirmation, AsksBelowTheThresholdAndActsOnYes) {
  Confirmation confirm(0.5);
  auto sure = confirm.hear(recognition("take the red bolt", 0.9, 1.0));
  ASSERT_TRUE(sure.utterance);
  EXPECT_EQ(*sure.utterance, "take the red bolt");
  auto unsure = confirm.hear(recognition("take the bread bolt", 0.2, 1.0));
  ASSERT_TRUE(unsure.question);
  EXPECT_FALSE(unsure.utterance);
  EXPECT_EQ(unsure.question->text, "Did you say 'take the bread bolt'?");
  EXPECT_EQ(unsure.question->act, dialog::Act::clarify);
  EXPECT_EQ(unsure.question->reason, "speech confidence 0.2 is below 0.5");
  auto yes = confirm.hear(recognition("yes", 0.3, 0.4));  // a yes needs no confidence of its own
  ASSERT_TRUE(yes.utterance);
  EXPECT_EQ(*yes.utterance, "take the bread bolt");
  confirm.hear(recognition("take the blue bolt", 0.1, 1.0));
  auto no = confirm.hear(recognition("no", 0.9, 0.4));
  ASSERT_TRUE(no.question);
  EXPECT_EQ(no.question->text, "Please say it again.");
  EXPECT_FALSE(confirm.asking());
}

TEST(SpeechJson, AddsWhatWasHeard) {
  dialog::Reply reply;
  reply.input = "hello";
  reply.text = "Hello.";
  EXPECT_EQ(to_json(reply, recognition("hello", 0.8765, 0.5))
                    .find(R"("heard":{"confidence":0.877,"seconds":0.5,"text":"hello"})") !=
                std::string::npos,
            true)
      << to_json(reply, recognition("hello", 0.8765, 0.5));
}

TEST(SpeechOptions, TheShippedFileIsValid) {
  const auto& o = SpeechOptions::standard();
  EXPECT_GT(o.confidence_threshold, 0.0);
  EXPECT_LT(o.confidence_threshold, 1.0);
  EXPECT_FALSE((Voice{"en-us", 20}.validate()));
}

class Engines : public testing::Test {
 protected:
  // One recogniser for the suite: loading PocketSphinx's model takes most of a second.
  static Recogniser& recogniser() {
    static Recogniser shared = [] {
      auto created = Recogniser::create({});
      if (!created) {
        std::cerr << created.error().message << "\n";
        std::abort();
      }
      return std::move(created).value();
    }();
    return shared;
  }
  void SetUp() override {
    if (!speech_engines_available()) GTEST_SKIP() << speech_engines_missing_message();
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "PocketSphinx and eSpeak NG are not built with the sanitizers; the engine "
                    "tests run in the normal build";
#endif
  }
};

TEST_F(Engines, WhatESpeakSaysTheGrammarHears) {
  auto audio = synthesise("take the red bolt", {"en-us", 160});
  ASSERT_TRUE(audio) << audio.error().message;
  EXPECT_EQ(audio->sample_rate, 22050);
  EXPECT_GT(audio->seconds(), 0.5);
  ASSERT_TRUE(recogniser().set_names({}));
  auto heard = recogniser().recognise(*audio);
  ASSERT_TRUE(heard) << heard.error().message;
  EXPECT_EQ(heard->text, "take the red bolt");
  EXPECT_GT(heard->confidence, 0.0);
  EXPECT_LE(heard->confidence, 1.0);
}

TEST_F(Engines, TheConfidenceComparesTheGrammarWithAFreeLoopOverItsWords) {
  auto audio = synthesise("take the red bolt", {"en-us", 160});
  ASSERT_TRUE(audio);
  ASSERT_TRUE(recogniser().set_names({}));
  auto heard = recogniser().recognise(*audio);
  ASSERT_TRUE(heard);
  // The loop decoded the same audio: its words, and the grammar's margin below it.
  EXPECT_FALSE(heard->loop_text.empty());
  EXPECT_LE(heard->loop_margin, 0.0);
  EXPECT_DOUBLE_EQ(heard->confidence, std::exp(kMarginScale * heard->loop_margin));
  // A grammar set without its words has no loop: the lattice posterior is the confidence.
  auto grammar = Grammar::generate(dialog::Lexicon::standard(), {},
                                   [](std::string_view w) { return recogniser().knows_word(w); });
  ASSERT_TRUE(grammar);
  ASSERT_TRUE(recogniser().set_grammar(grammar->jsgf));
  auto plain = recogniser().recognise(*audio);
  ASSERT_TRUE(plain);
  // Not the exact words: PocketSphinx's cepstral mean adapts over the utterances a process has
  // heard, so this decode hears "take" or "stick" depending on the tests before it (ctest runs
  // this test alone).
  EXPECT_NE(plain->text.find("the red bolt"), std::string::npos) << plain->text;
  EXPECT_TRUE(plain->loop_text.empty());
  EXPECT_DOUBLE_EQ(plain->loop_margin, 0.0);
  ASSERT_TRUE(recogniser().set_names({}));
}

TEST_F(Engines, ANewNameIsHeardAfterTheGrammarIsRegenerated) {
  auto audio = synthesise("where is the helicopter", {"en-us", 160});
  ASSERT_TRUE(audio);
  ASSERT_TRUE(recogniser().set_names({}));
  EXPECT_EQ(recogniser().recognise(*audio)->text.find("helicopter"), std::string::npos);
  ASSERT_TRUE(recogniser().set_names({"helicopter"}));
  // The name is heard now (eSpeak's "the" is often heard as "a").
  EXPECT_NE(recogniser().recognise(*audio)->text.find("helicopter"), std::string::npos);
}

TEST_F(Engines, SpeechOutputWritesOneFilePerReplyWithoutWaiting) {
  const auto dir = temp_dir() / "replies";
  std::filesystem::remove_all(dir);
  auto created = SpeechOutput::to_folder(dir);
  ASSERT_TRUE(created) << created.error().message;
  auto& out = created.value();
  EXPECT_EQ(out.say("Your left hand is empty."), (dir / "reply-0001.wav").string());
  EXPECT_EQ(out.say("Hello."), (dir / "reply-0002.wav").string());
  out.finish();
  auto first = read_wav(dir / "reply-0001.wav");
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_GT(first->seconds(), 0.8);
  EXPECT_TRUE(std::filesystem::exists(dir / "reply-0002.wav"));
}

}  // namespace
}  // namespace werkbank::speech
