// The dialog spoken to and speaking (voice_dialog.hpp).
#include "werkbank/speech/voice_dialog.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "werkbank/core/text.hpp"

namespace werkbank::speech {

std::vector<std::filesystem::path> wav_files(const std::filesystem::path& input) {
  if (!std::filesystem::is_directory(input)) return {input};
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(input))
    if (entry.path().extension() == ".wav") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

VoiceDialog::~VoiceDialog() {
  if (output_) output_->finish();
}

Result<std::unique_ptr<VoiceDialog>> VoiceDialog::create(const VoiceDialogOptions& flags,
                                                         assembly::AssemblyStore& store) {
  using R = Result<std::unique_ptr<VoiceDialog>>;
  if (!speech_engines_available()) return R::failure(speech_engines_missing_message());
  const auto& options = SpeechOptions::standard();
  std::unique_ptr<VoiceDialog> spoken(new VoiceDialog());
  spoken->store_ = &store;
  spoken->in_ = flags.in;
  spoken->confirmation_.emplace(flags.threshold >= 0 ? flags.threshold
                                                     : options.confidence_threshold);
  if (!flags.in.empty()) {
    if (flags.in != "mic" && !std::filesystem::exists(flags.in))
      return R::failure(flags.in + ": no such WAV file or folder");
    auto names = store.names();
    if (!names) return R::failure(names.error().message);
    RecogniserOptions ro;
    ro.names = *names;
    auto recogniser = Recogniser::create(ro);
    if (!recogniser) return R::failure(recogniser.error().message);
    spoken->recogniser_.emplace(std::move(recogniser).value());
  }
  if (!flags.out.empty()) {
    Voice voice = options.voice;
    if (!flags.voice.empty()) voice.name = flags.voice;
    auto output = flags.out == "speaker" ? SpeechOutput::to_speaker(voice)
                                         : SpeechOutput::to_folder(flags.out, voice);
    if (!output) return R::failure(output.error().message);
    spoken->output_.emplace(std::move(output).value());
  }
  return spoken;
}

void VoiceDialog::reply(const dialog::Reply& reply, bool json, std::ostream& out) {
  if (json)
    out << (heard_ ? to_json(reply, *heard_) : dialog::to_json(reply)) << "\n";
  else
    out << reply.text << "\n";
  out.flush();
  if (reply.act == dialog::Act::naming) names_changed_ = true;
  if (output_) output_->say(reply.text);  // queued: the next utterance does not wait
}

void VoiceDialog::hear(const Deliver& deliver, const Recognition& heard, bool json,
                       std::ostream& out, std::ostream& err) {
  if (!json)
    out << "> " << (heard.text.empty() ? "(nothing heard)" : heard.text) << "   [heard, confidence "
        << core::format_number(std::round(heard.confidence * 100) / 100) << "]\n";
  heard_ = heard;
  auto decision = confirmation_->hear(heard);
  if (decision.question) reply(*decision.question, json, out);
  if (decision.utterance) deliver(*decision.utterance);
  heard_.reset();
  if (names_changed_) {
    // A new name: the recogniser must hear it from now on.
    names_changed_ = false;
    if (auto names = store_->names(); names)
      if (auto set = recogniser_->set_names(*names); !set)
        err << "werkbank dialog: the grammar could not take the new name: " << set.error().message
            << "\n";
  }
}

int VoiceDialog::listen(const Deliver& deliver, bool json, std::ostream& out, std::ostream& err) {
  if (in_ == "mic") {
    auto microphone = Microphone::open();
    if (!microphone) {
      err << "werkbank dialog: " << microphone.error().message << "\n";
      return 1;
    }
    if (!json) out << "Listening (Ctrl-C ends) …\n";
    for (;;) {
      auto heard = recogniser_->listen(microphone.value());
      if (!heard) {
        err << "werkbank dialog: " << heard.error().message << "\n";
        return 1;
      }
      if (!heard->text.empty()) hear(deliver, *heard, json, out, err);
    }
  }
  const auto files = wav_files(in_);
  if (files.empty()) {
    err << "werkbank dialog: " << in_ << ": no .wav files in the folder\n";
    return 1;
  }
  for (const auto& file : files) {
    auto audio = read_wav(file);
    if (!audio) {
      err << audio.error().message << " - skipped\n";
      continue;
    }
    auto heard = recogniser_->recognise(*audio);
    if (!heard) {
      err << file.string() << ": " << heard.error().message << " - skipped\n";
      continue;
    }
    hear(deliver, *heard, json, out, err);
  }
  return 0;
}

}  // namespace werkbank::speech
