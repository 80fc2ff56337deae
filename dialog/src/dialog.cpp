// The text dialog (dialog.hpp): one turn — the open question, the parse, the act — and the
// things of the scene it is about. Reference resolution, wording, the acts and guidance
// live in the files named after them.
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/core/enum_words.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "dialog_internal.hpp"
#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::dialog {

namespace {
constexpr core::EnumWords<Act, 7> kActWords{{{
    {Act::instruction, "instruction"},
    {Act::answer, "answer"},
    {Act::naming, "naming"},
    {Act::clarify, "clarify"},
    {Act::reject, "reject"},
    {Act::unknown, "unknown"},
    {Act::guide, "guide"},
}}};
}  // namespace

std::string_view to_string(Act act) { return kActWords.word(act); }

std::string to_json(const Reply& reply) {
  nlohmann::ordered_json j;  // keys in the documented order
  // Input may hold any bytes; invalid UTF-8 is replaced when dumped.
  j["input"] = reply.input;
  j["reply"] = reply.text;
  j["act"] = std::string(to_string(reply.act));
  j["referents"] = reply.referents;
  if (reply.action)
    j["action"] = {
        {"verb", reply.action->verb},
        {"object", reply.action->object},
        {"target", reply.action->target.empty() ? nlohmann::ordered_json(nullptr)
                                                : nlohmann::ordered_json(reply.action->target)},
        {"hand", reply.action->hand.empty() ? nlohmann::ordered_json(nullptr)
                                            : nlohmann::ordered_json(reply.action->hand)}};
  else
    j["action"] = nullptr;
  if (reply.act == Act::clarify) j["candidates"] = reply.candidates;
  if (!reply.mistake.empty()) j["mistake"] = reply.mistake;
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string structure_key(const Assembly& a) {
  return assembly::LiaisonGraph::from_assembly(a).canonical_key();
}

bool folded_equal(const std::string& a, const std::string& b) {
  return db::fold_name(a) == db::fold_name(b);
}

Thing thing_of(const std::string& notation) {
  Thing t;
  t.notation = notation;
  if (auto parsed = assembly::parse_assembly(notation)) t.structure = std::move(parsed).value();
  return t;
}

Dialog::Dialog(assembly::AssemblyStore* store, const Lexicon* lexicon)
    : impl_(std::make_unique<Impl>(store, lexicon ? *lexicon : Lexicon::standard())) {}
Dialog::~Dialog() = default;
Dialog::Dialog(Dialog&&) noexcept = default;
Dialog& Dialog::operator=(Dialog&&) noexcept = default;

Reply Dialog::respond(std::string_view utterance, const reasoning::SceneState& scene, double t) {
  return impl_->respond(utterance, scene, t);
}
void Dialog::recall(SessionMemory memory) { impl_->recall(std::move(memory)); }
std::optional<Reply> Dialog::observe(const reasoning::ActionEvent& event,
                                     const reasoning::SceneState& after) {
  return impl_->observe(event, after);
}
std::optional<Reply> Dialog::refused(const reasoning::ObservedAction& action,
                                     std::string_view reason, const reasoning::SceneState& scene) {
  return impl_->refused(action, reason, scene);
}
bool Dialog::guiding() const { return impl_->guiding(); }
std::optional<GuideState> Dialog::guide_state() const { return impl_->guide_state(); }
void Dialog::set_language(LanguageChoice choice) { impl_->set_language(choice); }
Language Dialog::language() const { return impl_->language(); }

std::vector<Thing> Dialog::Impl::things() const {
  std::vector<Thing> all;
  auto make = [](const std::string& id, const std::string& notation) {
    Thing t = thing_of(notation);
    t.id = id;
    return t;
  };
  for (const auto& item : scene().table) {
    Thing t = make(item.id, item.notation);
    t.x = item.position.x;
    t.y = item.position.y;
    all.push_back(std::move(t));
  }
  for (Hand h : {Hand::left, Hand::right}) {
    const auto& held = scene().hand(h);
    if (held.empty()) continue;
    Thing t = make(held.id, held.notation);
    t.hand = h;
    all.push_back(std::move(t));
  }
  return all;
}

std::optional<std::string> Dialog::Impl::name_of(const Thing& t) const {
  if (!store_ || !t.is_assembly()) return std::nullopt;
  return store_->name_of(*t.structure);
}

std::optional<Assembly> Dialog::Impl::stored(const std::string& name) const {
  if (!store_) return std::nullopt;
  return store_->find(name);
}

void Dialog::Impl::mention(const std::vector<std::string>& ids, bool action) {
  if (ids.empty()) return;
  focus_ = ids;
  for (const auto& id : ids) recency_[id] = ++clock_;
  if (action) {
    action_focus_ = {ids.front()};
    action_when_ = clock_;
  } else {
    answer_focus_ = ids;
    answer_when_ = clock_;
  }
}

std::vector<std::string> Dialog::Impl::salient(const std::vector<Thing>& all, std::size_t n) const {
  auto present = [&](const std::string& id) {
    return std::any_of(all.begin(), all.end(), [&](const Thing& t) { return t.id == id; });
  };
  std::vector<const Thing*> held;
  for (const auto& t : all)
    if (t.hand) held.push_back(&t);
  auto when = [&](const std::string& id) {
    auto it = recency_.find(id);
    return it == recency_.end() ? -1L : it->second;
  };
  std::sort(held.begin(), held.end(),
            [&](const Thing* a, const Thing* b) { return when(a->id) > when(b->id); });
  std::vector<std::string> order;
  if (n == 2) {
    if (held.size() == 2) return {held[0]->id, held[1]->id};
    if (answer_focus_.size() == 2 && present(answer_focus_[0]) && present(answer_focus_[1]))
      return answer_focus_;
    if (focus_.size() == 2 && present(focus_[0]) && present(focus_[1])) return focus_;
    return {};
  }
  // 1. the object of the last instruction or observed action, 2. the last answer's one
  // referent, 3. what the person holds.
  if (!action_focus_.empty() && present(action_focus_.front()))
    order.push_back(action_focus_.front());
  if (answer_focus_.size() == 1 && present(answer_focus_.front()))
    order.push_back(answer_focus_.front());
  for (const auto* t : held) order.push_back(t->id);
  return order;
}

std::optional<double> Dialog::Impl::size_of(const Thing& t, bool length) {
  if (t.is_assembly()) {
    if (length) return std::nullopt;
    return 100.0 * static_cast<double>(t.structure->parts().size());
  }
  const auto* p = t.part();
  if (!p) return std::nullopt;
  const auto* type = assembly::type_of(*p);
  if (!type) return std::nullopt;
  if (type->function == assembly::PartFunction::bolt) return type->thread_length;
  if (length) {
    if (type->function != assembly::PartFunction::misc) return std::nullopt;
    return type->holes;
  }
  return (type->holes + type->threads) * 10.0 + type->thickness;
}

const std::vector<reasoning::ActionEvent>& Dialog::Impl::past() const {
  return memory_ ? memory_->events : scene().history;
}

double Dialog::Impl::now() const {
  if (memory_) return memory_->now;
  double t = std::max(utterance_t_, scene().t);
  if (!scene().history.empty()) t = std::max(t, scene().history.back().t);
  return t;
}

Reply Dialog::Impl::respond(std::string_view utterance, const reasoning::SceneState& scene,
                            double t) {
  // The scene of this call; every part of the answer reads it through scene().
  scene_ = &scene;
  struct Forget {
    const reasoning::SceneState*& current;
    ~Forget() { current = nullptr; }
  } forget{scene_};
  const German& german = German::standard();
  if (language_choice_ != LanguageChoice::automatic) {
    language_ = language_choice_ == LanguageChoice::de ? Language::de : Language::en;
  } else if (utterance.size() <= lexicon_.options().max_input_length) {
    const int score = german.german_words(utterance, lexicon_);
    if (score != 0) language_ = score > 0 ? Language::de : Language::en;
  }
  if (language_ == Language::en || utterance.size() > lexicon_.options().max_input_length)
    return respond_english(utterance, t);
  Reply reply = respond_english(german.to_english(utterance), t);
  reply.input = std::string(utterance);
  reply.text = german.reply(reply.text);
  return reply;
}

Reply Dialog::Impl::respond_english(std::string_view utterance, double t) {
  utterance_t_ = t;
  Reply reply;
  reply.input = std::string(utterance);
  if (utterance.size() > lexicon_.options().max_input_length) {
    reply.act = Act::unknown;
    reply.text = "That is too long for me (" + std::to_string(utterance.size()) +
                 " characters; I read at most " +
                 std::to_string(lexicon_.options().max_input_length) + ").";
    return reply;
  }
  KnownNames known;
  if (store_)
    if (auto names = store_->names()) known = std::move(names).value();
  Utterance u = parse_utterance(utterance, lexicon_, known);
  if (u.intent == Intent::hand_ellipsis && pending_) {
    // "left hand?" answering "Which bolt …?": the one in that hand.
    NounPhrase np;
    np.hand = u.hand;
    np.text = std::string(utterance);
    u.intent = Intent::fragment;
    u.object = np;
  }
  if (auto answered = answer_pending(u, reply)) return *answered;
  return handle(u, std::nullopt, std::nullopt, reply);
}

// The answer to an open clarification question: a bare description that picks one of its
// candidates finishes the utterance it was about; several ask again, none asks again. Any
// other utterance drops the question (nullopt: answer it as it is).
std::optional<Reply> Dialog::Impl::answer_pending(const Utterance& u, const Reply& reply) {
  if (!pending_) return std::nullopt;
  auto pending = pending_;
  pending_.reset();
  if (u.intent != Intent::fragment || !u.object) return std::nullopt;
  std::vector<Thing> candidates;
  for (auto& t : things())
    if (std::find(pending->candidates.begin(), pending->candidates.end(), t.id) !=
        pending->candidates.end())
      candidates.push_back(t);
  auto r = resolve(*u.object, candidates, false);
  if (r.problem.empty() && r.matches.size() == 1) {
    if (pending->object_slot)
      return handle(pending->utterance, r.matches.front().id, std::nullopt, reply);
    return handle(pending->utterance, pending->bound_object, r.matches.front().id, reply);
  }
  if (r.problem.empty() && r.matches.size() > 1) {
    auto again = clarify(pending->np, r.matches, reply);
    pending->candidates = again.candidates;
    pending_ = pending;
    return again;
  }
  // None of them: ask again.
  Reply asked = reply;
  asked.act = Act::clarify;
  asked.candidates = pending->candidates;
  asked.text =
      "None of them is " + wording::from_system_side(u.object->text) + ". " + pending->question;
  pending_ = pending;
  return asked;
}

Reply Dialog::Impl::handle(const Utterance& u, const std::optional<std::string>& bound_object,
                           const std::optional<std::string>& bound_target, Reply reply) {
  const auto all = things();
  const Turn turn{u, bound_object, bound_target, all, reply};
  switch (u.intent) {
    case Intent::empty:
    case Intent::greeting:
    case Intent::thanks:
    case Intent::unknown_word:
    case Intent::not_understood:
      return small_talk(turn);
    case Intent::take:
    case Intent::put:
    case Intent::screw:
    case Intent::place:
    case Intent::connect:
      return instruct(turn);
    case Intent::ask_hand:
      return answer_hands(turn);
    case Intent::ask_table:
      return answer_table(turn);
    case Intent::ask_count:
      return answer_count(turn);
    case Intent::ask_where:
      return answer_where(turn);
    case Intent::ask_made_of:
      return answer_made_of(turn);
    case Intent::ask_complete:
      return answer_complete(turn);
    case Intent::ask_fits:
      return answer_fits(turn);
    case Intent::ask_next:
      return answer_next(turn);
    case Intent::ask_match:
      return answer_match(turn);
    case Intent::name:
      return name_assembly(turn);
    case Intent::build:
      return start_guide(u.name, reply);
    case Intent::fragment:
      return answer_fragment(turn);
    case Intent::help:
      return answer_help(turn);
    case Intent::ask_buildable:
      return answer_buildable(turn);
    case Intent::ask_last:
      return answer_last(turn);
    case Intent::ask_done:
      return answer_done(turn);
    case Intent::ask_when:
      return answer_when(turn);
    case Intent::ask_held_before:
      return answer_held_before(turn);
    case Intent::ask_how_built:
      return answer_how_built(turn);
    case Intent::ask_used:
      return answer_used(turn);
    case Intent::ask_why:
      return answer_why(turn);
    case Intent::ask_held_at:
      return answer_held_at(turn);
    case Intent::ask_mistakes:
      return answer_mistakes(turn);
    case Intent::hand_ellipsis:
      return answer_hand_ellipsis(turn);
    case Intent::stop_guide:
      return stop_guide(reply);
    case Intent::restart_guide:
      return restart_guide(reply);
    case Intent::unscrew:
      return instruct_unscrew(turn);
  }
  return reply;
}

}  // namespace werkbank::dialog
