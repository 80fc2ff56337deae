#pragma once
// The speech side of `werkbank dialog` (--speech-in, --speech-out): kept apart from
// cmd_dialog.cpp so the text dialog's command stays small.
//
//   SpeechFlags flags;                    add_speech_options(cmd, flags);
//   auto speech = SpokenDialog::create(flags, store);      // when flags.active()
//   attach_dialog(workbench, dialog, [&](auto& r) { speech->reply(r, json, std::cout); });
//   if (speech->listens()) return speech->listen(workbench, json, std::cout);

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "werkbank/assembly/store.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/workbench.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/spoken_dialog.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::app {

struct SpeechFlags {
  std::string in;         // a WAV file, a folder of them, or "mic"; "" reads text from stdin
  std::string out;        // a folder for reply-NNNN.wav, or "speaker"; "" prints only
  std::string voice;      // eSpeak NG voice for the replies; "" from data/speech/options.json
  double threshold = -1;  // below: "Did you say …?"; < 0 from data/speech/options.json
  bool active() const { return !in.empty() || !out.empty(); }
};

void add_speech_options(CLI::App* cmd, SpeechFlags& flags);

class SpokenDialog {
 public:
  // Opens the recogniser (with the store's names in its grammar) and the speech output.
  static Result<std::unique_ptr<SpokenDialog>> create(const SpeechFlags& flags,
                                                      assembly::AssemblyStore& store);
  ~SpokenDialog();

  bool listens() const { return recogniser_.has_value(); }
  // Prints one reply (with what was heard, when it answers speech) and speaks it.
  void reply(const dialog::Reply& reply, bool json, std::ostream& out);
  // Recognises every input in turn and gives the dialog what it should act on; 0, or 1 when
  // the input cannot be read at all.
  int listen(pipeline::Workbench& workbench, bool json, std::ostream& out);

 private:
  SpokenDialog() = default;
  void hear(pipeline::Workbench& workbench, const speech::Recognition& heard, bool json,
            std::ostream& out);

  assembly::AssemblyStore* store_ = nullptr;
  std::string in_;
  std::optional<speech::Recogniser> recogniser_;
  std::optional<speech::SpeechOutput> output_;
  std::optional<speech::Confirmation> confirmation_;
  std::optional<speech::Recognition> heard_;  // what the reply being printed answers
  bool names_changed_ = false;
};

}  // namespace werkbank::app
