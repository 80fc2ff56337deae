// The speech evaluation on a small subset (every 200th English utterance: 3, one voice, one
// speed, 20 dB, the grammar with its word-loop confidence): the full table is `werkbank eval
// speech` (docs/results.md, Speech).
#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/eval/speech_evaluation.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/spoken_dialog.hpp"

namespace werkbank::eval {
namespace {

TEST(SpeechEvaluation, ChoosesTheThresholdWithTheFewestWrongDecisions) {
  // Right turns at 0.9 and 0.8, wrong ones at 0.3 and 0.2: any threshold in (0.3, 0.8]
  // separates them; the first such step is 0.35.
  EXPECT_DOUBLE_EQ(choose_threshold({{0.9, true}, {0.8, true}, {0.3, false}, {0.2, false}}), 0.35);
  // All right: acting always (threshold 0) is best.
  EXPECT_DOUBLE_EQ(choose_threshold({{0.9, true}, {0.1, true}}), 0.0);
}

TEST(SpeechEvaluation, ASmallSubsetWithTheGrammarAt20Decibels) {
  if (!speech::speech_engines_available()) GTEST_SKIP() << speech::speech_engines_missing_message();
  auto table = dialog::UtteranceTable::load_file(data_file("dialog/utterances.json"));
  ASSERT_TRUE(table) << table.error().message;
  SpeechEvaluationOptions options;
  options.voices = {"en-us"};
  options.validation_voices = {};
  options.words_per_minute = {160};
  options.snr_db = {20};
  options.every = 200;
  options.general_model = false;
  options.threshold = speech::SpeechOptions::standard().confidence_threshold;
  auto result = evaluate_speech(*table, options);
  ASSERT_TRUE(result) << result.error().message;
  ASSERT_EQ(result->conditions.size(), 1u);
  const auto& c = result->conditions[0];
  SCOPED_TRACE(result->table());
  EXPECT_EQ(c.utterances, 3);
  // The numbers this subset gives (eSpeak NG, the seeded noise and PocketSphinx are
  // deterministic), so a change to the grammar, the audio, the confidence or the dialog shows
  // here. These three are all understood (one word wrong); larger samples are far below the
  // issue's target of act and referents right for >= 95 % at 20 dB (docs/results.md, Speech).
  EXPECT_EQ(c.same_act, 3);
  EXPECT_EQ(c.words, 16);
  EXPECT_EQ(c.word_errors, 1);
  // With the shipped threshold (chosen on the validation voice): wrong turns acted on, and
  // right ones asked about.
  EXPECT_EQ(c.acted_wrong, 0);
  EXPECT_EQ(c.asked_right, 0);
}

}  // namespace
}  // namespace werkbank::eval
