#pragma once
// Speech synthesis with eSpeak NG: a reply's text to audio or to the speaker, and the
// SpeechOutput that speaks every reply of the dialog without holding the reply up.
//
//   auto audio = synthesise("Your left hand is empty.", {.name = "en-us", .words_per_minute =
//   150}); auto out = SpeechOutput::to_folder("replies/");   // replies/reply-0001.wav, …
//   out->say("Which bolt: the red one or the blue one?");   // returns at once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "werkbank/core/result.hpp"
#include "werkbank/speech/audio.hpp"

namespace werkbank::speech {

struct Voice {
  std::string name = "en-us";  // an eSpeak NG voice, optionally with a variant ("en-gb+f3")
  int words_per_minute = 160;  // eSpeak's rate, 80-450
  // "voice.words_per_minute must be in [80, 450], got 20", or ok.
  Status validate() const;
};

// The text spoken by `voice`, at eSpeak NG's rate (22050 Hz). eSpeak NG is one per process:
// calls are serialised.
Result<Audio> synthesise(std::string_view text, const Voice& voice);
// Speaks the text on the default audio output and returns when it has been spoken.
Status play(std::string_view text, const Voice& voice);

// Speaks replies on a thread of its own: say() queues and returns at once, so a reply is
// never held up by its synthesis. To a folder, reply N becomes reply-NNNN.wav; to the speaker,
// it is played. A synthesis that fails is reported on stderr and the rest go on.
class SpeechOutput {
 public:
  static Result<SpeechOutput> to_folder(const std::filesystem::path& folder, Voice voice = {});
  static Result<SpeechOutput> to_speaker(Voice voice = {});
  SpeechOutput(SpeechOutput&&) noexcept;
  SpeechOutput& operator=(SpeechOutput&&) noexcept;
  ~SpeechOutput();  // finish()

  // Queues the text; returns the file it will be written to ("" for the speaker).
  std::string say(std::string_view text);
  // Waits until everything queued has been spoken or written.
  void finish();

 private:
  struct Impl;
  explicit SpeechOutput(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::speech
