// Synthesis with Debian's eSpeak NG 1.51 (libespeak-ng-dev). eSpeak NG keeps one global
// state per process, so every call holds one lock and (re)initialises it for its output.
#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>

#include <mutex>

#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {
namespace {

enum class Output { none, memory, speaker };

std::mutex engine_lock;
Output engine_output = Output::none;
int engine_rate = 22050;

int collect(short* wav, int count, espeak_EVENT* events) {
  if (wav && count > 0 && events) {
    auto* into = static_cast<Audio*>(events->user_data);
    into->samples.insert(into->samples.end(), wav, wav + count);
  }
  return 0;
}

// Under engine_lock: eSpeak NG ready for `output` with the voice set.
Status prepare(Output output, const Voice& voice) {
  if (auto valid = voice.validate(); !valid) return valid;
  if (engine_output != output) {
    if (engine_output != Output::none) espeak_Terminate();
    const auto mode = output == Output::memory ? AUDIO_OUTPUT_SYNCHRONOUS : AUDIO_OUTPUT_PLAYBACK;
    const int rate = espeak_Initialize(mode, 0, nullptr, 0);
    if (rate <= 0) {
      engine_output = Output::none;
      return Status::failure("eSpeak NG could not start (is espeak-ng-data installed?)");
    }
    engine_rate = rate;
    espeak_SetSynthCallback(collect);
    engine_output = output;
  }
  if (espeak_SetVoiceByName(voice.name.c_str()) != EE_OK)
    return Status::failure(
        "eSpeak NG has no voice '" + voice.name +
        "' (voices: en-us, en, en-gb-scotland, en-gb-x-rp, …; variants +f3, +m3, …)");
  espeak_SetParameter(espeakRATE, voice.words_per_minute, 0);
  return ok_status();
}

}  // namespace

Result<Audio> synthesise(std::string_view text, const Voice& voice) {
  std::lock_guard lock(engine_lock);
  if (auto ready = prepare(Output::memory, voice); !ready)
    return Result<Audio>::failure(ready.error().message);
  Audio audio;
  audio.sample_rate = engine_rate;
  const std::string t(text);
  if (espeak_Synth(t.c_str(), t.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr,
                   &audio) != EE_OK)
    return Result<Audio>::failure("eSpeak NG could not speak: " + t);
  espeak_Synchronize();
  return audio;
}

Status play(std::string_view text, const Voice& voice) {
  std::lock_guard lock(engine_lock);
  if (auto ready = prepare(Output::speaker, voice); !ready) return ready;
  const std::string t(text);
  Audio ignored;
  if (espeak_Synth(t.c_str(), t.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr,
                   &ignored) != EE_OK)
    return Status::failure("eSpeak NG could not play: " + t);
  espeak_Synchronize();
  return ok_status();
}

}  // namespace werkbank::speech
