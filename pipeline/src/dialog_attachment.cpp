// The dialog on the Workbench's scene and events (dialog_attachment.hpp).
#include "werkbank/pipeline/dialog_attachment.hpp"

#include <cassert>
#include <string>
#include <utility>
#include <vector>

#include "werkbank/core/bounded_lines.hpp"

namespace werkbank::pipeline {

int attach_dialog(Workbench& workbench, dialog::Dialog& dialog, ReplyCallback on_reply) {
  auto tell = std::make_shared<ReplyCallback>(std::move(on_reply));
  workbench.set_text_responder(
      [&dialog, &workbench, tell](std::string_view text, const reasoning::SceneState& scene) {
        // The time of the utterance, for answers about the past ("12 seconds ago").
        const auto* said = workbench.current_observation();
        const dialog::Reply reply = dialog.respond(text, scene, said ? said->t : 0);
        if (*tell) (*tell)(reply);
        return reply.text;
      });
  workbench.set_refusal_responder([&dialog, tell](const reasoning::Observation& action,
                                                  std::string_view reason,
                                                  const reasoning::SceneState& scene) {
    dialog::Reply reply;
    reply.act = dialog::Act::reject;
    reply.text = std::string(reason);
    // While guiding, a refused action may be a mistake the guide explains (the wrong hand).
    if (auto observed = reasoning::parse_observed_action(action.text))
      if (auto explained = dialog.refused(*observed, reason, scene)) reply = std::move(*explained);
    reply.input = action.text;
    if (*tell) (*tell)(reply);
    return reply.text;
  });
  return workbench.subscribe([&dialog, &workbench, tell](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::action || e.action.kind == reasoning::ActionKind::fusion)
      return;
    // The dialog keeps no scene of its own: it follows the guide on the Workbench's scene
    // after the event.
    auto feedback = dialog.observe(e.action, workbench.scene());
    if (!feedback) return;
    const auto* cause = workbench.current_observation();
    if (cause && cause->stream == reasoning::StreamKind::action) feedback->input = cause->text;
    if (*tell) (*tell)(*feedback);
    WorkbenchEvent reply;
    reply.kind = WorkbenchEvent::Kind::reply;
    reply.t = e.t;
    reply.text = feedback->input;
    reply.reply = feedback->text;
    // Published after this action's subscribers ran (an event is never told inside another).
    if (auto s = workbench.publish(reply); !s) workbench.report_problem(s.error().message);
  });
}

std::optional<reasoning::Observation> dialog_line_observation(std::string_view line, double t,
                                                              int number) {
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) return std::nullopt;
  reasoning::Observation o;
  o.t = t;
  o.line = number;
  o.stream = line[first] == '{' ? reasoning::StreamKind::action : reasoning::StreamKind::text;
  o.text = std::string(line);
  return o;
}

// The longest typed line kept: 2 000 characters of UTF-8 (the dialog's max_input_length) fit
// in 8 000 bytes; the rest of a longer line is read and dropped, and the dialog answers the
// cut line as too long.
constexpr std::size_t kDialogLineBytes = 8000;

std::unique_ptr<Source> dialog_line_source(std::istream& in, std::string name,
                                           std::function<void()> before_read) {
  auto number = std::make_shared<int>(0);
  return std::make_unique<GeneratorSource>(
      std::move(name), StreamType::observations,
      [&in, number, before_read = std::move(before_read)]() -> std::optional<Packet> {
        std::string line;
        for (;;) {
          if (before_read) before_read();
          // At most kDialogLineBytes of a line are kept (the dialog refuses more than 2 000
          // characters anyway, lexicon.hpp); the rest of a longer line is read, not kept.
          if (core::read_bounded_line(in, line, kDialogLineBytes) == core::LineRead::end)
            return std::nullopt;
          ++*number;
          if (!line.empty() && line.back() == '\r') line.pop_back();
          if (auto o = dialog_line_observation(line, 0, *number)) return Packet(std::move(*o));
        }
      });
}

struct Conversation::Impl {
  Workbench workbench;
  dialog::Dialog dialog;
  std::vector<dialog::Reply> replies;  // of the line being pushed

  Impl(Workbench w, assembly::AssemblyStore* store, const dialog::Lexicon* lexicon)
      : workbench(std::move(w)), dialog(store, lexicon) {}

  // The replies to one observation, and whether the two-hand model refused it.
  std::pair<std::vector<dialog::Reply>, std::optional<std::string>> push(
      reasoning::Observation observation) {
    replies.clear();
    const size_t problems = workbench.problems().size();
    [[maybe_unused]] auto pushed = workbench.push(Packet(std::move(observation)));
    assert(pushed.ok());  // no database, no recording: nothing can fail to be written
    std::optional<std::string> refused;
    if (workbench.problems().size() > problems) refused = workbench.problems().back();
    return {std::exchange(replies, {}), refused};
  }
};

Conversation::Conversation(const reasoning::SceneState& scene, assembly::AssemblyStore* store,
                           const dialog::Lexicon* lexicon) {
  // Default options (no database, no recording, no scene file) cannot fail.
  auto workbench = Workbench::create({});
  assert(workbench.ok());
  impl_ = std::make_unique<Impl>(std::move(workbench).value(), store, lexicon);
  impl_->workbench.start_from(scene);
  attach_dialog(impl_->workbench, impl_->dialog,
                [impl = impl_.get()](const dialog::Reply& r) { impl->replies.push_back(r); });
}

Conversation::Conversation(Conversation&&) noexcept = default;
Conversation& Conversation::operator=(Conversation&&) noexcept = default;
Conversation::~Conversation() = default;

dialog::Reply Conversation::respond(std::string_view utterance, double t) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::text;
  o.text = std::string(utterance);
  auto [replies, refused] = impl_->push(std::move(o));
  assert(replies.size() == 1);
  return replies.front();
}

Result<std::optional<dialog::Reply>> Conversation::observe(std::string_view event_line) {
  using R = Result<std::optional<dialog::Reply>>;
  reasoning::Observation o;
  o.stream = reasoning::StreamKind::action;
  o.text = std::string(event_line);
  auto [replies, refused] = impl_->push(std::move(o));
  if (refused) return R::failure(*refused);
  if (replies.empty()) return std::optional<dialog::Reply>();
  return std::optional<dialog::Reply>(replies.back());
}

std::optional<dialog::Reply> Conversation::line(std::string_view text) {
  auto o = dialog_line_observation(text);
  if (!o) return std::nullopt;
  auto [replies, refused] = impl_->push(std::move(*o));
  if (replies.empty()) return std::nullopt;
  return replies.back();
}

const reasoning::SceneState& Conversation::scene() const { return impl_->workbench.scene(); }
const dialog::Dialog& Conversation::dialog() const { return impl_->dialog; }
Workbench& Conversation::workbench() { return impl_->workbench; }

}  // namespace werkbank::pipeline
