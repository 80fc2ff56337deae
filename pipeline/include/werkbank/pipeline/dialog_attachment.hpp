#pragma once
// Attaching a text dialog (dialog/dialog.hpp) to the Workbench, so that the dialog reads the
// same scene as every other subscriber: the dialog keeps no scene of its own — the
// Workbench owns the one scene, `werkbank dialog` is a configuration of it.
//
// Inputs: text observations (utterances) and action events (inferred by the cameras, or
// observed explicit actions: event lines a person reports). Outputs, each published as a
// reply event (and given to `on_reply` in full: act, referents, action):
//   - every text observation is answered by Dialog::respond on the Workbench's scene then;
//   - every action event goes to Dialog::observe on the scene after it; the guide's
//     feedback is published right after the action's subscribers ran (Workbench::publish
//     queues it, so no event is told inside another);
//   - an observed action the two-hand model refused is answered with a reject reply that
//     says why ("event pick: the left hand already holds red-round-bolt").
//
//   auto workbench = Workbench::create(options).value();   // options.scene = "scene.json"
//   db::DatabaseAssemblyStore store(database);
//   dialog::Dialog dialog(&store);
//   attach_dialog(workbench, dialog, [](const dialog::Reply& r) { std::cout << r.text; });
//   workbench.add_source(dialog_line_source(std::cin, "stdin"));  // utterances + event lines
//   workbench.run();

#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "werkbank/assembly/store.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

// Every reply in full, in the order the reply events are published; `input` is the
// utterance or the event line it answers.
using ReplyCallback = std::function<void(const dialog::Reply&)>;

// Sets the Workbench's text and refusal responders and subscribes the dialog to its action
// events; returns the subscription id (Workbench::unsubscribe detaches the event side). The
// dialog (and what on_reply uses) must outlive the Workbench's run; the Workbench must not be
// moved while attached.
int attach_dialog(Workbench& workbench, dialog::Dialog& dialog, ReplyCallback on_reply = {});

// One typed line as an observation at time t: an event line (an action observation) when its
// first non-blank character is '{', else an utterance (a text observation); nullopt when the
// line is blank. `number` is its 1-based line number (0: not from a file).
std::optional<reasoning::Observation> dialog_line_observation(std::string_view line, double t = 0,
                                                              int number = 0);

// A source of typed lines (standard input for `werkbank dialog`): each non-blank line as
// dialog_line_observation gives it (a trailing '\r' dropped), all at t = 0 so they keep their
// order. `before_read` runs before each line is read (the prompt "> " on a terminal).
std::unique_ptr<Source> dialog_line_source(std::istream& in, std::string name,
                                           std::function<void()> before_read = {});

// Conversation: a Workbench with a dialog attached, fed line by line by hand — the demo's
// scripts and the dialog's tests. It owns the Workbench (so the Workbench's scene is the
// only one) and the Dialog.
//
//   pipeline::Conversation talk(*reasoning::load_scene("scene.json"), &store);
//   talk.line("take the red bolt");                            // instruction: take p1
//   talk.line(R"({"event":"pick","hand":"left","id":"p1"})");  // nothing (no guidance)
//   talk.line("what is in my left hand?");                     // "Your left hand holds …"
class Conversation {
 public:
  // `store` may be null (no names); it and `lexicon` must outlive the conversation.
  explicit Conversation(const reasoning::SceneState& scene = {},
                        assembly::AssemblyStore* store = nullptr,
                        const dialog::Lexicon* lexicon = nullptr);
  Conversation(Conversation&&) noexcept;
  Conversation& operator=(Conversation&&) noexcept;
  ~Conversation();

  // Answers an utterance about the current scene; `t` is when it is said (seconds on the
  // events' clock; 0: the latest time the scene knows).
  dialog::Reply respond(std::string_view utterance, double t = 0);
  // Applies one event line. A refusal ("event pick: both hands are full (…)") changes
  // nothing. During guided instruction the result is the feedback, otherwise empty.
  Result<std::optional<dialog::Reply>> observe(std::string_view event_line);
  // One input line as dialog_line_observation reads it; a refused event becomes a reject
  // reply. Empty when there is nothing to say.
  std::optional<dialog::Reply> line(std::string_view text);

  const reasoning::SceneState& scene() const;
  const dialog::Dialog& dialog() const;
  Workbench& workbench();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::pipeline
