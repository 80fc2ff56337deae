#pragma once
// The text dialog (thesis p. 42, 133-136): the person types instructions, questions and
// names; werkbank answers from the scene (table parts, hand contents) and the assembly
// database, asks when a reference is ambiguous, and guides the person through a stored
// plan, giving feedback on every observed action. It never changes the scene by itself:
// only observed events (observe()) do.
//
//   MemoryNames names;
//   Dialog dialog(scene, &names);
//   dialog.respond("take the bolt");    // clarify: "Which bolt: the red one or the blue one?"
//   dialog.respond("the red one");      // instruction: take p1
//   dialog.observe(R"({"event":"pick","hand":"left","id":"p1"})");
//   dialog.respond("what is in my left hand?");   // answer: "Your left hand holds …"
//
// Every reply says what kind of act it is, which scene ids it refers to, and for an
// instruction the action it means (verb, object id, target id); `reason` says why werkbank
// answered as it did (which parts matched, which rule refused).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/dialog/lexicon.hpp"
#include "werkbank/dialog/names.hpp"
#include "werkbank/dialog/scene.hpp"
#include "werkbank/dialog/utterance.hpp"
#include "werkbank/reasoning/scene_state.hpp"

namespace werkbank::dialog {

enum class Act { instruction, answer, naming, clarify, reject, unknown, guide };
std::string_view to_string(Act act);

struct Action {
  std::string verb;    // take, put, screw, place
  std::string object;  // scene id
  std::string target;  // scene id, or "" (take, place)
};

struct Reply {
  std::string input;
  std::string text;
  Act act = Act::answer;
  std::vector<std::string> referents;   // scene ids
  std::vector<std::string> candidates;  // clarify: the ids the question chooses between
  std::optional<Action> action;
  std::string reason;  // why, for reports and logs
};

// {"input":…,"reply":…,"act":…,"referents":[…],"action":{"verb":…,"object":…,"target":…}}
// plus "candidates":[…] for clarify; "action" is null when there is none.
std::string to_json(const Reply& reply);

class Dialog {
 public:
  // `names` may be null: then names cannot be stored or looked up. It must outlive the
  // dialog. `lexicon` defaults to Lexicon::standard().
  explicit Dialog(reasoning::SceneState scene = {}, AssemblyNames* names = nullptr,
                  const Lexicon* lexicon = nullptr);

  // Answers one utterance.
  Reply respond(std::string_view utterance);
  // Applies one observed event line (scene.hpp). During guided instruction the result is
  // the feedback on it; otherwise an empty optional. A bad event is an error and changes
  // nothing.
  Result<std::optional<Reply>> observe(std::string_view event_line);

  const reasoning::SceneState& scene() const { return scene_; }
  bool guiding() const { return guide_ != nullptr; }

 private:
  struct Thing;
  struct Pending;
  struct Guide;
  struct Resolution;

  Reply handle(const Utterance& u, const std::optional<std::string>& bound_object,
               const std::optional<std::string>& bound_target, Reply reply);
  std::vector<Thing> things() const;
  Resolution resolve(const NounPhrase& np, const std::vector<Thing>& all, bool for_naming,
                     int depth = 0) const;
  std::string describe(const Thing& t, bool with_place = false) const;
  std::string describe_step(std::size_t index) const;
  std::string step_text(std::size_t index) const;
  void mention(const std::vector<std::string>& ids);
  Reply instruction(const Utterance& u, const Thing& object, const Thing* target, Reply reply);
  Reply clarify(const NounPhrase& np, const std::vector<Thing>& candidates, Reply reply);
  Reply no_match(const NounPhrase& np, const std::string& extra, Reply reply);
  Reply start_guide(const std::string& name, Reply reply);
  std::optional<std::string> name_of(const Thing& t) const;
  std::string guide_feedback(const ObservedAction& observed);

  reasoning::SceneState scene_;
  AssemblyNames* names_;
  const Lexicon& lexicon_;
  std::vector<std::string> focus_;       // the referents of the last utterance
  std::optional<NounPhrase> last_np_;    // its description, for "the other one"
  std::map<std::string, long> recency_;  // id -> when it was last placed, taken or mentioned
  long clock_ = 0;
  std::shared_ptr<Pending> pending_;
  std::shared_ptr<Guide> guide_;
};

}  // namespace werkbank::dialog
