#pragma once
// The acting side of the dialog (private to dialog/): Dialog::Impl answers the parser's
// Utterance (utterance.hpp) about the scene of the call. What the files share: the things of
// the scene, the open question, the guide, one turn, and the wording helpers (wording.cpp).
//
//   file                      what it holds
//   dialog.cpp                the turn: the open question, the parse, one dispatch by intent;
//                             the things of the scene, the focus and salience
//   reference_resolution.cpp  what a noun phrase refers to, step by step; clarification
//   wording.cpp               how things are said (describe, wording::)
//   acts.cpp                  one function per act of the person: instructions, questions
//                             about the scene, naming, help
//   memory.cpp                one function per question about the past
//   guidance.cpp              guided building along a plan, feedback, mistakes
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/dialog/utterance.hpp"

namespace werkbank::dialog {

using assembly::Assembly;
using reasoning::ActionKind;

// One thing the person can refer to: a table item or a hand content.
struct Thing {
  std::string id, notation;
  std::optional<Hand> hand;  // empty: on the table
  double x = 0, y = 0;
  std::optional<Assembly> structure;
  bool is_assembly() const { return structure && !structure->is_part(); }
  const assembly::Part* part() const {
    return structure && structure->is_part() ? &structure->part() : nullptr;
  }
};

// A thing of this notation (its structure parsed when it is one), without id or place.
Thing thing_of(const std::string& notation);

// An open clarification question.
struct Pending {
  Utterance utterance;
  bool object_slot = true;  // which slot the question is about
  std::optional<std::string> bound_object;
  std::vector<std::string> candidates;
  NounPhrase np;
  std::string question;
};

// Guided instruction along a plan.
struct Guide {
  std::string name;
  assembly::Plan plan;
  std::size_t step = 0;
  std::map<std::string, std::string> placed;  // name given by a place step -> scene id
  std::string mistake;                        // the kind of the last feedback's mistake, or ""
  // The hands when each step up to the current one became due (expected[step] now): a
  // mistake undone (the wrong part put back, the nut unscrewed) brings them back, and an
  // undo of done steps brings back an earlier one.
  std::vector<reasoning::HandStates> expected;
  bool off_plan = false;  // a mistake not yet put right
  std::string advice;     // the last mistake's feedback: what to do about it
  // Mistakes on top of mistakes: the hands before each and the advice that was due then,
  // so undoing the last one brings back the advice of the one before.
  struct Detour {
    reasoning::HandStates hands;
    std::string advice;
  };
  std::vector<Detour> detours;
  reasoning::HandStates hands;  // after the last action observed
};

// A mistake of a guided session, for "what did I do wrong?".
struct Mistake {
  double t = 0;
  std::string kind;  // wrong-colour, …, or "" for an action no step asks for
  std::string text;  // the feedback
  bool put_right = false;
};

// What a noun phrase refers to.
struct Resolution {
  std::vector<Thing> matches;
  std::string problem;  // a reply when resolution failed for another reason than no match
};

// One utterance being answered: its parse, the slots a clarification bound already, the
// things of the scene and the reply so far (input filled in).
struct Turn {
  const Utterance& u;
  const std::optional<std::string>& bound_object;
  const std::optional<std::string>& bound_target;
  const std::vector<Thing>& all;
  const Reply& reply;

  // The thing with this scene id, or nullptr.
  const Thing* find(const std::string& id) const {
    for (const auto& t : all)
      if (t.id == id) return &t;
    return nullptr;
  }
};

// An action event as guidance compares it with a plan step.
struct Observed {
  ActionKind kind = ActionKind::pick;
  std::string id;        // the item picked, placed, made or added
  std::string notation;  // its notation (put, screw, unscrew: the assembly after it)
  std::string removed;   // unscrew: what came off
};

// An instruction werkbank gave.
struct Instructed {
  double t = 0;
  Action action;
  std::string text;
};

// A join that fits (assembly::put or screw), or the reply that says why not.
struct Join {
  std::optional<Assembly> made;
  std::string verb;  // "put" or "screw"
  const Thing* moved = nullptr;
  const Thing* onto = nullptr;
  std::string refusal, reason;  // when nothing was made
};

class Dialog::Impl {
 public:
  Impl(assembly::AssemblyStore* store, const Lexicon& lexicon) : store_(store), lexicon_(lexicon) {}

  // dialog.cpp: the turn.
  Reply respond(std::string_view utterance, const reasoning::SceneState& scene, double t);
  void recall(SessionMemory memory) {
    memory_ = std::move(memory);
    past_focus_.reset();
    held_moment_.reset();
  }
  // guidance.cpp
  std::optional<Reply> observe(const reasoning::ActionEvent& event,
                               const reasoning::SceneState& after);
  std::optional<Reply> refused(const reasoning::ObservedAction& action, std::string_view reason,
                               const reasoning::SceneState& scene);
  bool guiding() const { return guide_ != nullptr; }
  std::optional<GuideState> guide_state() const;
  void set_language(LanguageChoice choice) { language_choice_ = choice; }
  Language language() const { return language_; }

 private:
  // dialog.cpp: the turn, the things of the scene, the focus.
  Reply respond_english(std::string_view utterance, double t);
  std::optional<Reply> answer_pending(const Utterance& u, const Reply& reply);
  Reply handle(const Utterance& u, const std::optional<std::string>& bound_object,
               const std::optional<std::string>& bound_target, Reply reply);
  std::vector<Thing> things() const;
  // The referents of a reply become salient: an instruction's object (action = true) or an
  // answer's referents.
  void mention(const std::vector<std::string>& ids, bool action = false);
  std::optional<std::string> name_of(const Thing& t) const;
  std::optional<Assembly> stored(const std::string& name) const;
  // Salience (dialog.hpp): the ids "it" (n = 1) or "both" (n = 2) may mean, best first.
  std::vector<std::string> salient(const std::vector<Thing>& all, std::size_t n) const;
  const std::vector<reasoning::ActionEvent>& past() const;
  double now() const;

  // reference_resolution.cpp: resolve() and its steps.
  Resolution resolve(const NounPhrase& np, const std::vector<Thing>& all, bool for_naming,
                     int depth = 0) const;
  Resolution resolve_pronoun(const NounPhrase& np, const std::vector<Thing>& all,
                             bool for_naming) const;
  Resolution resolve_both(const NounPhrase& np, const std::vector<Thing>& all) const;
  // "the other one": the candidates not in focus, described like the last description.
  NounPhrase keep_other(const NounPhrase& np, std::vector<Thing>& c) const;
  void keep_named(const std::string& name, std::vector<Thing>& c) const;
  // A spatial relation to one or two landmarks; false with `problem` when a landmark is
  // not found.
  bool keep_related(const NounPhrase& np, const std::vector<Thing>& all, int depth,
                    std::vector<Thing>& c, std::string& problem) const;
  bool landmark_of(const NounPhrase& landmark, const std::vector<Thing>& everything, int depth,
                   Resolution& out) const;
  std::optional<Reply> resolve_slot(const Turn& turn, const NounPhrase& np,
                                    const std::optional<std::string>& bound, bool object_slot,
                                    bool for_naming, const Thing*& out);
  Reply clarify(const NounPhrase& np, const std::vector<Thing>& candidates, Reply reply);
  Reply no_match(const NounPhrase& np, const std::string& extra, Reply reply);

  // wording.cpp
  std::string describe(const Thing& t, bool with_place = false) const;

  // acts.cpp: one function per act of the person.
  std::string holding(Hand h) const;  // what the hand holds, described
  Reply small_talk(const Turn& turn);
  Reply instruct(const Turn& turn);
  Reply instruct_both(const Turn& turn);
  Reply instruction(const Utterance& u, const Thing& object, const Thing* target, Reply reply);
  Reply instruct_take(const Utterance& u, const Thing& x, Reply reply);
  Reply instruct_join(const Utterance& u, const Thing& x, const Thing* y, Reply reply);
  Join join_put(const Thing& x, const Thing& y) const;
  Join join_screw(const Utterance& u, const Thing& x, const Thing& y) const;
  Join join_connect(const Thing& x, const Thing& y) const;
  // Why the hands cannot do the join, or "".
  std::string hands_refuse_join(const Thing& x, const Thing& y, const Join& join) const;
  Reply answer_hands(const Turn& turn);
  Reply answer_table(const Turn& turn);
  Reply answer_count(const Turn& turn);
  std::optional<Reply> about(const Turn& turn, const Thing*& x, Reply& reply);
  Reply answer_about_stored(const Turn& turn, const assembly::Assembly& stored);
  Reply answer_where(const Turn& turn);
  Reply answer_made_of(const Turn& turn);
  Reply answer_complete(const Turn& turn);
  Reply answer_fits(const Turn& turn);
  Reply answer_next(const Turn& turn);
  Reply answer_match(const Turn& turn);
  Reply name_assembly(const Turn& turn);
  Reply answer_fragment(const Turn& turn);
  Reply answer_help(const Turn& turn);
  Reply answer_buildable(const Turn& turn);
  // "unscrew the cube", "take it apart": the undo of Put / Screw on a held assembly.
  Reply instruct_unscrew(const Turn& turn);
  // Which assembly `turn` means to take apart, into `chosen`; a reply when the turn ends there
  // (nothing held, both hands full, an unresolved reference).
  std::optional<Reply> choose_to_unscrew(const Turn& turn, const Reply& reply,
                                         const Thing*& chosen);

  // A thing's size from the catalogue (data/parts.json), for long / short and big / small:
  // `length` — a misc part's holes, a bolt's thread length (nothing for nuts and
  // assemblies); else its bulk — (holes + threads) * 10 + thickness for a misc or nut part,
  // its thread length for a bolt, 100 per part for an assembly.
  static std::optional<double> size_of(const Thing& t, bool length);

  // memory.cpp: one act per question about the past, answered from past().
  Reply answer_last(const Turn& turn);
  Reply answer_done(const Turn& turn);
  Reply answer_when(const Turn& turn);
  Reply answer_held_before(const Turn& turn);
  Reply answer_how_built(const Turn& turn);
  Reply answer_used(const Turn& turn);
  Reply answer_why(const Turn& turn);
  Reply answer_held_at(const Turn& turn);
  Reply answer_held_last(Reply reply, const std::vector<Hand>& asked);
  Reply answer_mistakes(const Turn& turn);
  // "left hand?": the last question about a hand, about this hand.
  Reply answer_hand_ellipsis(const Turn& turn);
  // The event as the person did it, in the past tense: "you took the red round bolt with
  // your left hand".
  std::string said_in_past(const reasoning::ActionEvent& e) const;
  // "12 seconds ago"
  std::string ago_of(const reasoning::ActionEvent& e) const;
  // The indices of the events the person did (pick, put, screw, place, connect).
  std::vector<std::size_t> person_actions() const;
  // The indices of the events of `verb` whose thing `np` (and target `target`) describes.
  std::vector<std::size_t> matching(const Turn& turn, const std::optional<NounPhrase>& np,
                                    const std::string& verb,
                                    const std::optional<NounPhrase>& target) const;
  // The structure key and words of the assembly asked about, or a reply.
  std::optional<Reply> how_built_target(const Turn& turn, Reply& reply, std::string& key,
                                        std::string& called);

  // guidance.cpp
  Reply start_guide(const std::string& name, Reply reply);
  Reply stop_guide(Reply reply);
  Reply restart_guide(Reply reply);
  // The feedback when the hands are back as the plan has them after a mistake or an undo
  // (Guide::expected), or nullopt.
  std::optional<std::string> back_on_plan(const Observed& observed);
  std::string describe_step(std::size_t index) const;
  std::string step_text(std::size_t index) const;
  std::string guide_feedback(const Observed& observed);
  bool step_done(const Observed& observed) const;
  std::pair<std::string, std::string> explain_mistake(const Observed& observed) const;
  std::pair<std::string, std::string> explain_pick(const Observed& observed) const;
  std::pair<std::string, std::string> explain_join(const Observed& observed) const;
  std::pair<std::string, std::string> explain_place(const Observed& observed) const;
  // "the red round bolt", "the propeller", "that assembly".
  std::string guide_words(const std::string& notation) const;
  // The first later pick step whose part `part` is, and whether only picks and puts lie
  // between (the same bolt).
  std::optional<std::pair<std::size_t, bool>> later_pick(const assembly::Part& part) const;
  // The misc parts still due on the current bolt: the picks before its next screw.
  std::vector<std::string> due_misc() const;

  const reasoning::SceneState& scene() const { return *scene_; }

  const reasoning::SceneState* scene_ = nullptr;  // the snapshot of the current call
  assembly::AssemblyStore* store_;
  const Lexicon& lexicon_;
  std::vector<std::string> focus_;         // the referents of the last utterance
  std::vector<std::string> action_focus_;  // the object of the last instruction or action
  std::vector<std::string> answer_focus_;  // the referents of the last answer
  long action_when_ = -1, answer_when_ = -1;
  std::optional<SessionMemory> memory_;  // a recalled session
  double utterance_t_ = 0;               // the time of the utterance being answered
  std::vector<Instructed> instructed_;   // the instructions werkbank gave, in order
  std::optional<NounPhrase> last_np_;    // its description, for "the other one"
  std::map<std::string, long> recency_;  // id -> when it was last placed, taken or mentioned
  long clock_ = 0;
  std::shared_ptr<Pending> pending_;
  std::shared_ptr<Guide> guide_;
  std::string guided_name_;  // the assembly guided last, for "restart"
  std::vector<Mistake> mistakes_;
  bool ever_guided_ = false;
  // Questions about the past: the event talked about last ("before that" is before it),
  // the last question about a hand and its moment (for "left hand?": the hands after event
  // held_moment_, -1 before the first) .
  std::optional<std::size_t> past_focus_;
  std::optional<Utterance> last_hand_question_;
  std::optional<long> held_moment_;
  std::string held_moment_words_;
  bool reuse_moment_ = false;
  LanguageChoice language_choice_ = LanguageChoice::automatic;
  Language language_ = Language::en;
};

// The canonical key of an assembly's liaison graph: equal for every description of one
// structure (Fig. 2.5).
std::string structure_key(const Assembly& a);
// Names compare as the database compares them (db::fold_name).
bool folded_equal(const std::string& a, const std::string& b);

// Wording (wording.cpp): how the dialog says things.
namespace wording {
// "three-hole bar" for bar3, "round bolt" for round-bolt.
std::string type_words(const std::string& type);
// "red round bolt", "three-hole bar" (a colour that every part of the type has is left out).
std::string part_words(const std::string& colour, const std::string& type);
// "a red cube", "an orange rhomb nut".
std::string with_article(const std::string& words);
// "a, b and c" (last = "and") or "a, b or c".
std::string join(const std::vector<std::string>& items, const std::string& last);
// "no", "one" … "ten", then digits.
std::string number_word(std::size_t n);
std::string plural_of(const std::string& noun);
std::string capitalise(std::string s);
// "your left hand"
std::string hand_text(Hand h);
// "(120, 300)"
std::string coordinates(double x, double y);
// The notation without the parts' identities, as replies show it: "[red-hexagon-bolt
// wood-bar5]" for "[red-hexagon-bolt#1 wood-bar5#2]" (identities are internal).
std::string plain_notation(const Assembly& a);
// The description of a noun phrase for "There is no …": the typed words without article,
// from the system's side (from_system_side).
std::string np_words(const NounPhrase& np);
// The person's words as werkbank says them back: my -> your, I / me -> you, am -> are,
// mine -> yours, word by word ("your" stays: people say "your left hand" for their own).
std::string from_system_side(const std::string& text);
// "just now", "12 seconds ago", "3 minutes ago", "2 hours ago", "5 days ago".
std::string ago(double seconds);
}  // namespace wording

}  // namespace werkbank::dialog
