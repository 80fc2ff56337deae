#pragma once
// The dialog spoken to and speaking (`werkbank dialog --speech-in FILE|DIR|mic --speech-out
// DIR|speaker`): each recognised utterance goes through the Confirmation ("Did you say …?")
// and what the dialog should act on is handed to `deliver`; each reply is printed (with what
// was heard, in JSON) and spoken. A reply that names an assembly puts the new name into the
// recogniser's grammar.
//
//   auto spoken = VoiceDialog::create(options, store);
//   attach_dialog(workbench, dialog, [&](auto& r) { (*spoken)->reply(r, json, std::cout); });
//   (*spoken)->listen([&](const std::string& u) { push(u); }, json, std::cout, std::cerr);

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/store.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/spoken_dialog.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {

struct VoiceDialogOptions {
  std::string in;         // a WAV file, a folder of them, or "mic"; "" reads text from stdin
  std::string out;        // a folder for reply-NNNN.wav, or "speaker"; "" prints only
  std::string voice;      // eSpeak NG voice for the replies; "" from data/speech/options.json
  double threshold = -1;  // below: "Did you say …?"; < 0 from data/speech/options.json
  bool active() const { return !in.empty() || !out.empty(); }
};

// The .wav files of a folder in name order, or `input` itself when it is no folder.
std::vector<std::filesystem::path> wav_files(const std::filesystem::path& input);

class VoiceDialog {
 public:
  // Opens the recogniser (with the store's names in its grammar) and the speech output.
  static Result<std::unique_ptr<VoiceDialog>> create(const VoiceDialogOptions& options,
                                                     assembly::AssemblyStore& store);
  ~VoiceDialog();

  bool listens() const { return recogniser_.has_value(); }
  // Prints one reply (with what was heard, when it answers speech) and speaks it.
  void reply(const dialog::Reply& reply, bool json, std::ostream& out);
  // Recognises every input in turn and hands what the dialog should act on to `deliver`;
  // 0, or 1 when the input cannot be read at all (the problems on `err`).
  using Deliver = std::function<void(const std::string& utterance)>;
  int listen(const Deliver& deliver, bool json, std::ostream& out, std::ostream& err);

 private:
  VoiceDialog() = default;
  void hear(const Deliver& deliver, const Recognition& heard, bool json, std::ostream& out,
            std::ostream& err);

  assembly::AssemblyStore* store_ = nullptr;
  std::string in_;
  std::optional<Recogniser> recogniser_;
  std::optional<SpeechOutput> output_;
  std::optional<Confirmation> confirmation_;
  std::optional<Recognition> heard_;  // what the reply being printed answers
  bool names_changed_ = false;
};

}  // namespace werkbank::speech
