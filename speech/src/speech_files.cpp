// The speech front-end's parts on their own (speech_files.hpp).
#include "werkbank/speech/speech_files.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "werkbank/core/text.hpp"
#include "werkbank/speech/audio.hpp"
#include "werkbank/speech/spoken_dialog.hpp"
#include "werkbank/speech/voice_dialog.hpp"

namespace werkbank::speech {

Result<Grammar> pronounceable_grammar(const std::vector<std::string>& names) {
  Pronounceable pronounceable;
  std::optional<Recogniser> recogniser;
  if (speech_engines_available()) {
    auto r = Recogniser::create({});
    if (r) recogniser.emplace(std::move(r).value());
  }
  if (recogniser) pronounceable = [&](std::string_view w) { return recogniser->knows_word(w); };
  return Grammar::generate(dialog::Lexicon::standard(), names, pronounceable);
}

int recognise_wav_files(Recogniser& recogniser, const std::vector<std::string>& inputs, bool json,
                        std::ostream& out, std::ostream& err) {
  std::vector<std::filesystem::path> files;
  for (const auto& input : inputs) {
    const auto in_input = wav_files(input);
    files.insert(files.end(), in_input.begin(), in_input.end());
  }
  int failures = 0;
  for (const auto& file : files) {
    auto audio = read_wav(file);
    auto heard =
        audio ? recogniser.recognise(*audio) : Result<Recognition>::failure(audio.error().message);
    if (!heard) {
      err << "werkbank speech recognise: " << heard.error().message << " - skipped\n";
      ++failures;
      continue;
    }
    const double confidence = std::round(heard->confidence * 1000) / 1000;
    if (json) {
      const nlohmann::json line = {{"file", file.string()},
                                   {"text", heard->text},
                                   {"confidence", confidence},
                                   {"seconds", std::round(heard->audio_seconds * 1000) / 1000}};
      out << line.dump() << "\n";
    } else {
      out << file.string() << ": " << heard->text << "   (confidence "
          << core::format_number(confidence) << ")\n";
    }
  }
  return failures;
}

Status say(const std::string& text, const Voice& voice, const std::string& wav) {
  if (wav.empty()) return play(text, voice);
  auto audio = synthesise(text, voice);
  if (!audio) return audio.error();
  return write_wav(wav, resample(*audio, 16000));
}

Status say_words(const std::vector<std::string>& words, const std::string& voice_name,
                 int words_per_minute, const std::string& wav) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
  Voice voice = SpeechOptions::standard().voice;
  if (!voice_name.empty()) voice.name = voice_name;
  if (words_per_minute > 0) voice.words_per_minute = words_per_minute;
  return say(text, voice, wav);
}

}  // namespace werkbank::speech
