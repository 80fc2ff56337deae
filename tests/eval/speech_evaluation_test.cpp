// The speech evaluation on a small subset (every 200th English utterance: 3, one voice, one
// speed, 20 dB, the grammar with its word-loop confidence): the full table is `werkbank eval
// speech` (docs/results.md, Speech).
#include <gtest/gtest.h>

#include <algorithm>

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

// The utterances that choose the threshold are never reported: alternately split when both
// kinds of voices speak in one run; `first` shifts the selection (every 20th from 5 shares
// nothing with every 10th from 0).
TEST(SpeechEvaluation, ValidationAndReportedVoicesSpeakDisjointUtterances) {
  const auto both = utterance_split(10, 2, 0, true);
  EXPECT_EQ(both.validation, (std::vector<std::size_t>{0, 4, 8}));
  EXPECT_EQ(both.reported, (std::vector<std::size_t>{2, 6}));
  const auto reported_only = utterance_split(10, 2, 1, false);
  EXPECT_TRUE(reported_only.validation.empty());
  EXPECT_EQ(reported_only.reported, (std::vector<std::size_t>{1, 3, 5, 7, 9}));
  const auto tenth = utterance_split(402, 10, 0, false).reported;
  const auto twentieth = utterance_split(402, 20, 5, false).reported;
  EXPECT_EQ(twentieth.size(), 20u);
  for (std::size_t i : twentieth) EXPECT_EQ(std::count(tenth.begin(), tenth.end(), i), 0) << i;
  EXPECT_EQ(utterance_split(3, 0, 0, false).reported, (std::vector<std::size_t>{0, 1, 2}));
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
