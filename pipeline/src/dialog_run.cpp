// The pieces of `werkbank dialog` (dialog_run.hpp).
#include "werkbank/pipeline/dialog_run.hpp"

#include <chrono>
#include <ostream>
#include <sstream>

#include "werkbank/dialog/memory.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::pipeline {

Status recall_session(const std::string& session, db::Database& database, dialog::Dialog& dialog,
                      std::ostream& err) {
  if (session.empty()) return ok_status();
  db::SessionId id = 0;
  if (session == "last") {
    auto sessions = database.list_sessions();
    if (!sessions) return sessions.error();
    if (sessions->empty()) return Status::failure("the database has no recorded session");
    id = sessions->back().id;
  } else {
    std::istringstream number(session);
    if (!(number >> id) || !number.eof())
      return Status::failure("--session must be a session number or 'last', got '" + session + "'");
  }
  auto recalled = dialog::recall_session(database, id);
  if (!recalled) return recalled.error();
  for (const auto& p : recalled->problems) err << "werkbank dialog: " << p << "\n";
  dialog.recall(std::move(recalled->memory));
  return ok_status();
}

std::unique_ptr<Source> typed_lines(std::unique_ptr<Source> typed, std::deque<std::string>& acted,
                                    bool json, std::ostream& out) {
  auto shared = std::shared_ptr<Source>(std::move(typed));
  const auto start = std::chrono::steady_clock::now();
  return std::make_unique<GeneratorSource>(
      "stdin", StreamType::observations,
      [shared, start, &acted, json, &out]() -> std::optional<Packet> {
        std::optional<Packet> packet;
        if (acted.empty()) {
          packet = shared->next();
        } else {
          if (!json) out << "  [act] " << acted.front() << "\n";
          packet = Packet(*dialog_line_observation(acted.front()));
          acted.pop_front();
        }
        if (packet && std::holds_alternative<reasoning::Observation>(*packet))
          std::get<reasoning::Observation>(*packet).t =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return packet;
      });
}

void show_hands(Workbench& workbench, bool json, std::ostream& out) {
  workbench.subscribe([json, &out](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::action || e.action.kind == reasoning::ActionKind::fusion)
      return;
    if (json)
      out << reasoning::to_json_line(e.action) << "\n";
    else
      out << "  [hands] " << reasoning::describe(e.action.hands) << "\n";
  });
}

}  // namespace werkbank::pipeline
