#pragma once
// The speech front-end measured (docs/results.md, "Speech"): every utterance of the dialog's table
// (data/dialog/utterances.json) spoken by eSpeak NG in several voices and speeds, mixed with
// white noise at several SNRs, recognised by PocketSphinx with werkbank's grammar and with
// its general English model; per condition the word error rate, and the share of utterances
// whose dialog act and referents are those the typed text gets. The confidence threshold of
// "Did you say …?" is chosen on the validation voices only, and its effect reported on the
// others.
//
//   auto table = dialog::UtteranceTable::load_file(data_file("dialog/utterances.json"));
//   auto result = evaluate_speech(*table, {}, [](std::string_view line) { std::cerr << line; });
//   std::cout << result->table();

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/dialog/utterance_table.hpp"

namespace werkbank::eval {

struct SpeechEvaluationOptions {
  std::vector<std::string> voices = {"en-us", "en-gb-x-rp", "en-gb-scotland"};  // reported
  std::vector<std::string> validation_voices = {"en-us+f3"};  // choose the threshold only
  std::vector<int> words_per_minute = {140, 190};
  std::vector<double> snr_db = {20, 10};
  std::size_t every = 1;      // every n-th utterance of the table (1: all; the CI test takes a few)
  std::size_t first = 0;      // the first one taken: `first`, `first + every`, …
  bool grammar_model = true;  // werkbank's grammar
  bool general_model = true;  // PocketSphinx's general English model
  std::uint32_t seed = 1;     // of the noise
  // The confidence threshold applied; unset: chosen on the validation voices' grammar turns.
  std::optional<double> threshold;
};

// Which English utterances (indices into the table's English cases, `count` of them) the
// validation voices and the reported voices speak: `first`, `first + every`, … — and when
// there are both, alternately: the 1st, 3rd, 5th … of those to the validation voices, the 2nd,
// 4th … to the reported ones, so no utterance that chose the threshold is reported.
//   utterance_split(10, 2, 0, true)  -> validation {0, 4, 8}, reported {2, 6}
//   utterance_split(10, 2, 1, false) -> validation {}, reported {1, 3, 5, 7, 9}
struct UtteranceSplit {
  std::vector<std::size_t> validation, reported;
};
UtteranceSplit utterance_split(std::size_t count, std::size_t every, std::size_t first,
                               bool with_validation);

struct SpeechCondition {
  std::string voice;
  int words_per_minute = 0;
  double snr_db = 0;
  std::string language;  // "grammar" or "general"
  bool validation = false;
  int utterances = 0, words = 0, word_errors = 0;
  int same_act = 0;  // act and referents as from the typed text
  // With the threshold: acted on although wrong, and asked although right.
  int acted_wrong = 0, asked_right = 0;
  double audio_seconds = 0, decode_seconds = 0;  // decoding: processor seconds, one thread
  double word_error_rate() const { return words ? static_cast<double>(word_errors) / words : 0; }
  double same_act_share() const {
    return utterances ? static_cast<double>(same_act) / utterances : 0;
  }
  double real_time_factor() const {
    return decode_seconds > 0 ? audio_seconds / decode_seconds : 0;
  }
};

// One recognised utterance, for choosing the threshold.
struct SpokenTurn {
  double confidence = 0;
  bool same_act = false;
};

// One recognised utterance with what was said and heard (`werkbank eval speech --turns`).
struct SpeechTurn {
  std::size_t condition = 0;  // index into SpeechEvaluation::conditions
  std::size_t utterance = 0;  // index among the table's English cases
  std::string said, heard;    // the words spoken and the words recognised
  double confidence = 0;
  int words = 0, word_errors = 0;
  bool same_act = false;
  std::string loop_heard;  // the word loop's words (Recognition::loop_text)
  double loop_margin = 0;
};

struct SpeechEvaluation {
  std::vector<SpeechCondition> conditions;
  std::vector<SpeechTurn> turns;  // every recognised utterance, in order
  double threshold = 0;  // options.threshold, or chosen on the validation voices' grammar turns
  // Where the threshold came from: "given" (options.threshold), "chosen" (on the validation
  // voices) or "none" (no threshold given and no validation voices: 0, every turn acted on).
  std::string threshold_source = "none";
  int skipped = 0;     // utterances with no words to speak ("", "?!")
  int utterances = 0;  // spoken per condition
  // The table of docs/results.md (Markdown) and the summary lines under it.
  std::string table() const;
};

// The threshold in {0, 0.05, …, 0.95} with the fewest (acted wrong + asked right) turns.
double choose_threshold(const std::vector<SpokenTurn>& turns);

using Progress = std::function<void(std::string_view line)>;
Result<SpeechEvaluation> evaluate_speech(const dialog::UtteranceTable& table,
                                         const SpeechEvaluationOptions& options,
                                         const Progress& progress = {});

}  // namespace werkbank::eval
