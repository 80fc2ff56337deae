#pragma once
// Every recognised utterance of a speech evaluation (speech_evaluation.hpp) as a JSON line,
// for `werkbank eval speech --turns FILE`: the condition (voice, validation, wpm, snr,
// language), what was said and heard, the confidence, word errors, and whether the heard
// words give the same act and what the confirmation loop heard.
//
//   std::ofstream out("turns.jsonl");
//   write_speech_turns(*evaluation, out);

#include <iosfwd>

#include "werkbank/eval/speech_evaluation.hpp"

namespace werkbank::eval {

void write_speech_turns(const SpeechEvaluation& evaluation, std::ostream& out);

}  // namespace werkbank::eval
