#pragma once
// `werkbank eval speech` end to end: the utterance table loaded, the quick subset or the
// options given, the evaluation run, its turns written when asked, and the table it prints.
//
//   SpeechEvaluationRequest r;  r.quick = true;
//   std::cout << *speech_evaluation_table(r, [](std::string_view line) { std::cerr << line; });

#include <string>

#include "werkbank/eval/speech_evaluation.hpp"

namespace werkbank::eval {

struct SpeechEvaluationRequest {
  SpeechEvaluationOptions options;  // "none" among the validation voices: none
  std::string table;                // utterance table; "" = data/dialog/utterances.json
  std::string turns;                // JSON lines of every recognised utterance; "" = none
  std::string language = "both";    // grammar, general or both
  bool quick = false;               // en-us, 160 wpm, 20 dB, every 10th utterance
};

// SpeechEvaluation::table() of the evaluation `request` asks for; errors name the table or
// the turns file.
Result<std::string> speech_evaluation_table(SpeechEvaluationRequest request,
                                            const Progress& progress);

}  // namespace werkbank::eval
