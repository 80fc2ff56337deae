// A dialog over an ActionDetector's scene, line by line (conversation.hpp).
#include "werkbank/dialog/conversation.hpp"

#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {

Conversation::Conversation(const reasoning::SceneState& scene, assembly::AssemblyStore* store,
                           const Lexicon* lexicon)
    : dialog_(store, lexicon) {
  detector_.start_from(scene);
}

Reply Conversation::respond(std::string_view utterance) {
  return dialog_.respond(utterance, detector_.scene());
}

Result<std::optional<Reply>> Conversation::observe(std::string_view event_line) {
  using R = Result<std::optional<Reply>>;
  auto action = reasoning::parse_observed_action(event_line);
  if (!action) return R::failure(action.error().message);
  auto event = detector_.apply_observed(*action);
  if (!event) {
    return R::failure("event " + std::string(reasoning::to_string(action->kind)) + ": " +
                      event.error().message);
  }
  auto reply = dialog_.observe(*event, detector_.scene());
  if (reply) reply->input = std::string(event_line);
  return reply;
}

std::optional<Reply> Conversation::line(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return std::nullopt;
  if (text[first] != '{') return respond(text);
  auto observed = observe(text);
  if (observed) return *observed;
  Reply reply;
  reply.input = std::string(text);
  reply.act = Act::reject;
  reply.text = observed.error().message;
  return reply;
}

}  // namespace werkbank::dialog
