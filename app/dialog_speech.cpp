// `werkbank dialog --speech-in FILE|DIR|mic --speech-out DIR|speaker`.
#include "dialog_speech.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "werkbank/core/text.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::app {

void add_speech_options(CLI::App* cmd, SpeechFlags& flags) {
  cmd->add_option("--speech-in", flags.in,
                  "Speak instead of typing: a 16-bit PCM WAV file, a folder of them (in name "
                  "order), or 'mic' (PocketSphinx's audio input); the recognised words and their "
                  "confidence go into the JSON");
  cmd->add_option("--speech-out", flags.out,
                  "Speak every reply with eSpeak NG: a folder (reply-0001.wav, …) or 'speaker'");
  cmd->add_option("--voice", flags.voice,
                  "eSpeak NG voice for the replies, e.g. en-us, en-gb-x-rp, en-us+f3 (default from "
                  "data/speech/options.json)");
  cmd->add_option("--speech-confidence", flags.threshold,
                  "Below this confidence werkbank asks \"Did you say …?\" instead of acting "
                  "(default from data/speech/options.json)")
      ->check(CLI::Range(0.0, 1.0));
}

SpokenDialog::~SpokenDialog() {
  if (output_) output_->finish();
}

Result<std::unique_ptr<SpokenDialog>> SpokenDialog::create(const SpeechFlags& flags,
                                                           assembly::AssemblyStore& store) {
  using R = Result<std::unique_ptr<SpokenDialog>>;
  if (!speech::speech_engines_available())
    return R::failure(speech::speech_engines_missing_message());
  const auto& options = speech::SpeechOptions::standard();
  std::unique_ptr<SpokenDialog> spoken(new SpokenDialog());
  spoken->store_ = &store;
  spoken->in_ = flags.in;
  spoken->confirmation_.emplace(flags.threshold >= 0 ? flags.threshold
                                                     : options.confidence_threshold);
  if (!flags.in.empty()) {
    if (flags.in != "mic" && !std::filesystem::exists(flags.in))
      return R::failure(flags.in + ": no such WAV file or folder");
    auto names = store.names();
    if (!names) return R::failure(names.error().message);
    speech::RecogniserOptions ro;
    ro.names = *names;
    auto recogniser = speech::Recogniser::create(ro);
    if (!recogniser) return R::failure(recogniser.error().message);
    spoken->recogniser_.emplace(std::move(recogniser).value());
  }
  if (!flags.out.empty()) {
    speech::Voice voice = options.voice;
    if (!flags.voice.empty()) voice.name = flags.voice;
    auto output = flags.out == "speaker" ? speech::SpeechOutput::to_speaker(voice)
                                         : speech::SpeechOutput::to_folder(flags.out, voice);
    if (!output) return R::failure(output.error().message);
    spoken->output_.emplace(std::move(output).value());
  }
  return spoken;
}

void SpokenDialog::reply(const dialog::Reply& reply, bool json, std::ostream& out) {
  if (json)
    out << (heard_ ? speech::to_json(reply, *heard_) : dialog::to_json(reply)) << "\n";
  else
    out << reply.text << "\n";
  out.flush();
  if (reply.act == dialog::Act::naming) names_changed_ = true;
  if (output_) output_->say(reply.text);  // queued: the next utterance does not wait
}

void SpokenDialog::hear(pipeline::Workbench& workbench, const speech::Recognition& heard, bool json,
                        std::ostream& out) {
  if (!json)
    out << "> " << (heard.text.empty() ? "(nothing heard)" : heard.text) << "   [heard, confidence "
        << core::format_number(std::round(heard.confidence * 100) / 100) << "]\n";
  heard_ = heard;
  auto decision = confirmation_->hear(heard);
  if (decision.question) reply(*decision.question, json, out);
  if (decision.utterance) {
    if (auto observation = pipeline::dialog_line_observation(*decision.utterance))
      if (auto pushed = workbench.push(*observation); !pushed)
        std::cerr << "werkbank dialog: " << pushed.error().message << "\n";
  }
  heard_.reset();
  if (names_changed_) {
    // A new name: the recogniser must hear it from now on.
    names_changed_ = false;
    if (auto names = store_->names(); names)
      if (auto set = recogniser_->set_names(*names); !set)
        std::cerr << "werkbank dialog: the grammar could not take the new name: "
                  << set.error().message << "\n";
  }
}

int SpokenDialog::listen(pipeline::Workbench& workbench, bool json, std::ostream& out) {
  if (in_ == "mic") {
    auto microphone = speech::Microphone::open();
    if (!microphone) {
      std::cerr << "werkbank dialog: " << microphone.error().message << "\n";
      return 1;
    }
    if (!json) out << "Listening (Ctrl-C ends) …\n";
    for (;;) {
      auto heard = recogniser_->listen(microphone.value());
      if (!heard) {
        std::cerr << "werkbank dialog: " << heard.error().message << "\n";
        return 1;
      }
      if (!heard->text.empty()) hear(workbench, *heard, json, out);
    }
  }
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(in_)) {
    for (const auto& entry : std::filesystem::directory_iterator(in_))
      if (entry.path().extension() == ".wav") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      std::cerr << "werkbank dialog: " << in_ << ": no .wav files in the folder\n";
      return 1;
    }
  } else {
    files.emplace_back(in_);
  }
  for (const auto& file : files) {
    auto audio = speech::read_wav(file);
    if (!audio) {
      std::cerr << audio.error().message << " - skipped\n";
      continue;
    }
    auto heard = recogniser_->recognise(*audio);
    if (!heard) {
      std::cerr << file.string() << ": " << heard.error().message << " - skipped\n";
      continue;
    }
    hear(workbench, *heard, json, out);
  }
  return 0;
}

}  // namespace werkbank::app
