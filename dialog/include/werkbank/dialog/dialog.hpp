#pragma once
// The text dialog (thesis p. 42, 133-136): the person types instructions, questions and
// names; werkbank answers from the scene (table parts, hand contents) and the store of named
// assemblies, asks when a reference is ambiguous, and guides the person through a stored
// plan, giving feedback on every observed action. It keeps no scene of its own: whoever owns
// the scene (the pipeline's Workbench, pipeline/dialog_attachment.hpp) passes its
// snapshot to respond(), and every action event with the scene after it to observe().
//
//   assembly::InMemoryAssemblyStore store;
//   Dialog dialog(&store);
//   dialog.respond("take the bolt", scene);   // clarify: "Which bolt: the red one or …?"
//   dialog.respond("the red one", scene);     // instruction: take p1
//   auto event = detector.apply_observed(…);  // the person picks p1 (reasoning/)
//   dialog.observe(*event, detector.scene()); // feedback when guiding, else nothing
//   dialog.respond("what is in my left hand?", detector.scene());  // "Your left hand holds …"
//
// Every reply says what kind of act it is, which scene ids it refers to, and for an
// instruction the action it means (verb, object id, target id, hand); `reason` says why
// werkbank answered as it did (which parts matched, which rule refused).
//
// Pronouns follow one salience order. "it", "this", "that (one)": (1) the object of the last
// instruction werkbank gave or of the last action observed (the part just taken, the
// assembly just made or placed), whichever came last; (2) else the one referent of the last
// answer; (3) else what the person holds (of two held things the one taken last). "both" /
// "the two": the two held things when both hands are full, else the two referents of the
// last answer or question. "the other one": a thing like the last description that is not
// the last referent. Naming ("this is the airplane") prefers the assembly placed, taken or
// mentioned last.
//
// Questions about the past ("what did I do last?", "when did I take the red bolt?", "what
// was in my left hand before I screwed?", "how did I build the propeller?", "how many parts
// have I used?", "why is the bolt in my hand?") are answered from the session's action
// events: the scene's history, or a session recalled from the database's log (recall(),
// memory.hpp). Times are said relative to now ("12 seconds ago").

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/assembly/store.hpp"
#include "werkbank/dialog/german.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/reasoning/events.hpp"
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::dialog {

using reasoning::Hand;  // left / right, as in the two-hand model

enum class Act { instruction, answer, naming, clarify, reject, unknown, guide };
std::string_view to_string(Act act);

struct Action {
  std::string verb;    // take, put, screw, place, unscrew
  std::string object;  // scene id
  std::string target;  // scene id, or "" (take, place)
  std::string hand;    // take: the hand that takes; place: the hand that places; "" otherwise
};

// A recorded session's action events (the database's session log, memory.hpp), for
// questions about the past.
struct SessionMemory {
  std::vector<reasoning::ActionEvent> events;  // in the order they happened
  double now = 0;  // the moment of asking on the events' clock (seconds from the session start)
};

struct Reply {
  std::string input;
  std::string text;
  Act act = Act::answer;
  std::vector<std::string> referents;   // scene ids
  std::vector<std::string> candidates;  // clarify: the ids the question chooses between
  std::optional<Action> action;
  std::string reason;  // why, for reports and logs
  // Guided building: the kind of mistake the feedback explains — wrong-colour, wrong-type,
  // wrong-order, missing-part, step-skipped, wrong-target, wrong-hand — or "".
  std::string mistake;
};

// {"input":…,"reply":…,"act":…,"referents":[…],"action":{"verb":…,"object":…,"target":…,
// "hand":…}} plus "candidates":[…] for clarify; "action" is null when there is none, its
// "target" and "hand" are null when empty.
std::string to_json(const Reply& reply);

// The plan being guided, as a view shows it (Dialog::guide_state()).
struct GuideState {
  std::string name;                       // the assembly being built ("propeller")
  std::vector<assembly::PlanStep> steps;  // the plan
  std::vector<std::string> said;          // each step as the guide says it ("pick up a …")
  std::size_t current = 0;                // the index of the step due
  std::string mistake;                    // the kind of the last feedback's mistake, or ""
};

class Dialog {
 public:
  // `store` may be null: then names cannot be stored or looked up. It must outlive the
  // dialog. `lexicon` defaults to Lexicon::standard().
  explicit Dialog(assembly::AssemblyStore* store = nullptr, const Lexicon* lexicon = nullptr);
  ~Dialog();
  Dialog(Dialog&&) noexcept;
  Dialog& operator=(Dialog&&) noexcept;

  // Answers one utterance about `scene` (the owner's snapshot). `t` is the time of the
  // utterance on the scene's clock (0: not known — the latest time the scene knows).
  Reply respond(std::string_view utterance, const reasoning::SceneState& scene, double t = 0);
  // Questions about the past are answered from `memory` from now on instead of the scene's
  // history (a session recalled from the database, `werkbank dialog --session`).
  void recall(SessionMemory memory);
  // Takes note of one action event (reasoning's, with the hands after it) and the scene
  // after it: "this" and "it" follow what was picked, joined or placed, and an open
  // question is dropped. During guided instruction the result is the feedback on it;
  // otherwise (and for a New the plan does not ask for) an empty optional.
  std::optional<Reply> observe(const reasoning::ActionEvent& event,
                               const reasoning::SceneState& after);

  // An observed action the two-hand model refused for `reason`, with the scene it left as
  // it was. While guiding, a pick or place with a hand that cannot do it while the other
  // hand can is a wrong-hand mistake, explained with what to do ("Your left hand already
  // holds the red round bolt: take the three-hole bar with your right hand."); otherwise an
  // empty optional (the refusal's reason is the reply).
  std::optional<Reply> refused(const reasoning::ObservedAction& action, std::string_view reason,
                               const reasoning::SceneState& scene);

  bool guiding() const;
  // The plan and its current step while guiding(); nullopt otherwise (also once the last
  // step was done).
  std::optional<GuideState> guide_state() const;

  // The language of the utterances and replies (german.hpp): English, German, or each
  // utterance's own (the default). Feedback on observed actions uses the language of the
  // last utterance.
  void set_language(LanguageChoice choice);
  // The language of the last reply.
  Language language() const;

 private:
  class Impl;  // the acts, reference resolution, memory and guidance (dialog/src)
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::dialog
