#pragma once
// The dialog's memory of a recorded session: the action events of a session's log in the
// assembly database (the Workbench writes one line per event, db::Database::append_event),
// so that a dialog can answer questions about what happened ("when did I take the red
// bolt?", "how did I build the propeller?") — Winograd's SHRDLU answered such questions
// about its own past; here the past is the person's, as the cameras saw it.
//
//   auto database = db::Database::open("werkbank.db").value();
//   auto memory = recall_session(database, 3);   // now: the wall clock since it began
//   dialog.recall(std::move(memory).value());
//   dialog.respond("what did I do last?", scene);  // "You placed … 2 hours ago."

#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/dialog.hpp"

namespace werkbank::dialog {

struct RecalledSession {
  SessionMemory memory;
  std::string title, started_at;
  // Action lines that could not be read: "session 3, event 5: unknown hand \"middle\" -
  // skipped". Other events of the log (replies, stored assemblies, activities) are no
  // actions and are left out without a word.
  std::vector<std::string> problems;
};

// The action events of session `session`, in order. `now` is the moment of asking on the
// session's clock (seconds since it began); when not given, the time from its started_at to
// the system clock. Errors: no such session, the database cannot be read.
Result<RecalledSession> recall_session(db::Database& database, db::SessionId session,
                                       std::optional<double> now = std::nullopt);

// Seconds from an ISO 8601 UTC time ("2026-12-14T03:45:00Z") to the system clock; nullopt
// when the text is no such time.
std::optional<double> seconds_since(const std::string& iso_utc);

}  // namespace werkbank::dialog
