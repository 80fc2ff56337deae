// Acting on what was heard, or asking first.
#include "werkbank/speech/spoken_dialog.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/core/json_problems.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::speech {

Status SpeechOptions::validate() const {
  if (!(confidence_threshold >= 0 && confidence_threshold <= 1))
    return Status::failure("speech.confidence_threshold must be in [0, 1], got " +
                           std::to_string(confidence_threshold));
  return voice.validate();
}

Result<SpeechOptions> SpeechOptions::load_file(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path);
  if (!in) return Result<SpeechOptions>::failure(where + ": cannot open the speech options");
  SpeechOptions options;
  const std::string text(std::istreambuf_iterator<char>(in), {});
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return Result<SpeechOptions>::failure(where + ": " + core::json_problem(text, e.what()));
  }
  try {
    options.confidence_threshold = j.value("confidence_threshold", options.confidence_threshold);
    if (j.contains("voice")) {
      options.voice.name = j.at("voice").value("name", options.voice.name);
      options.voice.words_per_minute =
          j.at("voice").value("words_per_minute", options.voice.words_per_minute);
    }
  } catch (const nlohmann::json::exception& e) {
    return Result<SpeechOptions>::failure(where + ": " + core::json_library_words(e.what()));
  }
  if (auto valid = options.validate(); !valid)
    return Result<SpeechOptions>::failure(where + ": " + valid.error().message);
  return options;
}

const SpeechOptions& SpeechOptions::standard() {
  static const SpeechOptions options = [] {
    auto loaded = load_file(data_file("speech/options.json"));
    if (!loaded) {
      std::cerr << "werkbank: the shipped speech options are broken: " << loaded.error().message
                << "\n";
      std::abort();
    }
    return std::move(loaded).value();
  }();
  return options;
}

Confirmation::Decision Confirmation::hear(const Recognition& heard) {
  Decision decision;
  if (heard.text.empty()) return decision;  // nothing heard: nothing to do
  if (pending_) {
    const std::string asked = *pending_;
    if (heard.text == "yes") {
      pending_.reset();
      decision.utterance = asked;
      return decision;
    }
    pending_.reset();
    if (heard.text == "no") {
      dialog::Reply again;
      again.input = heard.text;
      again.act = dialog::Act::clarify;
      again.text = "Please say it again.";
      again.reason = "the person did not say '" + asked + "'";
      decision.question = again;
      return decision;
    }
    // Anything else is a new utterance; it is judged by its own confidence below.
  }
  if (heard.confidence >= threshold_) {
    decision.utterance = heard.text;
    return decision;
  }
  pending_ = heard.text;
  dialog::Reply question;
  question.input = heard.text;
  question.act = dialog::Act::clarify;
  question.text = "Did you say '" + heard.text + "'?";
  question.reason = "speech confidence " +
                    core::format_number(std::round(heard.confidence * 100) / 100) + " is below " +
                    core::format_number(threshold_);
  decision.question = question;
  return decision;
}

std::string to_json(const dialog::Reply& reply, const Recognition& heard) {
  auto j = nlohmann::json::parse(dialog::to_json(reply));
  j["heard"] = {{"text", heard.text},
                {"confidence", std::round(heard.confidence * 1000) / 1000},
                {"seconds", std::round(heard.audio_seconds * 1000) / 1000}};
  return j.dump();
}

}  // namespace werkbank::speech
