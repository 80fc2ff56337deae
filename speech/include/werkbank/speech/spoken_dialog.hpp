#pragma once
// What the dialog does with a recognised utterance: act on it when the recogniser is sure
// enough, else ask "Did you say '…'?" and act on the next "yes" (a "no" asks again).
//
//   Confirmation confirm(SpeechOptions::standard().confidence_threshold);
//   auto decision = confirm.hear({"take the red bolt", 0.31});
//   decision.question->text;   // "Did you say 'take the red bolt'?"  (act clarify)
//   decision = confirm.hear({"yes", 0.9});
//   *decision.utterance;       // "take the red bolt": give it to the dialog

#include <filesystem>
#include <optional>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/speech/recogniser.hpp"
#include "werkbank/speech/synthesiser.hpp"

namespace werkbank::speech {

// The speech front-end's numbers, from data/speech/options.json.
struct SpeechOptions {
  // Below this confidence (in [0, 1]) the dialog asks "Did you say …?" before acting; the
  // shipped value is data/speech/options.json's (its choice: docs/results.md, "Speech").
  double confidence_threshold = 0.5;
  Voice voice;  // the voice replies are spoken in
  Status validate() const;
  static Result<SpeechOptions> load_file(const std::filesystem::path& path);
  // data_file("speech/options.json"); aborts with the message when the shipped file is broken.
  static const SpeechOptions& standard();
};

class Confirmation {
 public:
  explicit Confirmation(double threshold) : threshold_(threshold) {}

  struct Decision {
    std::optional<std::string> utterance;   // what to give the dialog
    std::optional<dialog::Reply> question;  // or what to ask (act clarify), or nothing
  };
  Decision hear(const Recognition& heard);
  bool asking() const { return pending_.has_value(); }

 private:
  double threshold_;
  std::optional<std::string> pending_;  // the words asked about
};

// The dialog's JSON line (dialog::to_json) with what was heard:
// {…,"heard":{"text":…,"confidence":…,"seconds":…}}.
std::string to_json(const dialog::Reply& reply, const Recognition& heard);

}  // namespace werkbank::speech
