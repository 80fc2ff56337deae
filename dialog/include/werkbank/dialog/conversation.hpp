#pragma once
// Conversation: a Dialog over a scene that a reasoning::ActionDetector owns, fed line by line
// — an utterance, or an event line (reasoning/scene_io.hpp) that says what the person did.
// The detector applies each event through its two-hand model (the one interpreter of pick,
// put, screw and place) and the dialog is told the event and the scene after it. This is
// what `werkbank dialog --scene S` runs; the pipeline's Workbench takes the detector's place
// where cameras see the actions.
//
//   Conversation talk(*reasoning::load_scene("scene.json"), &store);
//   talk.line("take the red bolt");                          // instruction: take p1
//   talk.line(R"({"event":"pick","hand":"left","id":"p1"})");  // nothing (no guidance)
//   talk.line("what is in my left hand?");                   // "Your left hand holds …"

#include <optional>
#include <string_view>

#include "werkbank/assembly/store.hpp"
#include "werkbank/core/result.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/reasoning/action_detector.hpp"

namespace werkbank::dialog {

class Conversation {
 public:
  // `store` may be null (no names); it must outlive the conversation.
  explicit Conversation(const reasoning::SceneState& scene = {},
                        assembly::AssemblyStore* store = nullptr, const Lexicon* lexicon = nullptr);

  // Answers an utterance about the current scene.
  Reply respond(std::string_view utterance);
  // Applies one event line. Errors ("event pick: both hands are full (…)") change nothing.
  // During guided instruction the result is the feedback, otherwise an empty optional.
  Result<std::optional<Reply>> observe(std::string_view event_line);
  // One input line: an event line when it starts with '{' (an error becomes a reject
  // reply), else an utterance. Empty when there is nothing to say.
  std::optional<Reply> line(std::string_view text);

  const reasoning::SceneState& scene() const { return detector_.scene(); }
  const Dialog& dialog() const { return dialog_; }

 private:
  reasoning::ActionDetector detector_;
  Dialog dialog_;
};

}  // namespace werkbank::dialog
