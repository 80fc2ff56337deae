#pragma once
// The speech front-end's parts on their own (`werkbank speech grammar|recognise|say`): the
// grammar with only the words the recogniser can pronounce, recognising WAV files, and a
// text spoken into a WAV file or to the speaker.
//
//   auto grammar = pronounceable_grammar({"airplane"});   // grammar->jsgf, ->left_out
//   recognise_wav_files(recogniser, {"takes/"}, false, std::cout, std::cerr);
//   say("take the red bolt", voice, "take.wav");

#include <iosfwd>
#include <string>
#include <vector>

#include "werkbank/speech/grammar.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {

// Grammar::generate with the standard lexicon and `names`; when the engines are there, the
// words not in the pronunciation dictionary are left out.
Result<Grammar> pronounceable_grammar(const std::vector<std::string>& names);

// Recognises every WAV file of `inputs` (folders: their .wav files in name order) and prints
// "FILE: TEXT   (confidence C)" or a JSON line {file, text, confidence, seconds} per file;
// a file that cannot be read or recognised is skipped with a line on `err`. The skipped count.
int recognise_wav_files(Recogniser& recogniser, const std::vector<std::string>& inputs, bool json,
                        std::ostream& out, std::ostream& err);

// Speaks `text` to the speaker, or into `wav` (16 kHz mono, as a microphone records) when set.
Status say(const std::string& text, const Voice& voice, const std::string& wav);
// `speech say WORDS`: the words joined by spaces, said with the standard voice, or the voice
// `voice_name` and `words_per_minute` where given ("" and 0: the standard voice's).
Status say_words(const std::vector<std::string>& words, const std::string& voice_name,
                 int words_per_minute, const std::string& wav);

}  // namespace werkbank::speech
