#pragma once
// The pieces of `werkbank dialog`, a configuration of the Workbench: a recorded session the
// dialog recalls (questions about the past), the typed lines as a source stamped with the
// seconds since the dialog started, and (--act, dialog/virtual_constructor.hpp) the
// instructions carried out and the hands after each.
//
//   std::deque<std::string> acted;
//   bench.add_source(typed_lines(dialog_line_source(std::cin, "stdin"), acted, false, std::cout));

#include <deque>
#include <iosfwd>
#include <memory>
#include <string>

#include "werkbank/db/database.hpp"
#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/sources.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

// --session N|last: questions about the past are answered from that session's log (none
// when `session` is empty); the log's problems go to `err` as `werkbank dialog: …`.
Status recall_session(const std::string& session, db::Database& database, dialog::Dialog& dialog,
                      std::ostream& err);

// The lines of `typed` as observations stamped with the seconds since the dialog started
// (so that answers about the past say "12 seconds ago"). The event lines of `acted` (each
// instruction carried out) come first, shown on `out` as "  [act] …" unless `json`.
std::unique_ptr<Source> typed_lines(std::unique_ptr<Source> typed, std::deque<std::string>& acted,
                                    bool json, std::ostream& out);

// --act: after each action event, what the hands hold on `out` (JSON: the event line).
void show_hands(Workbench& workbench, bool json, std::ostream& out);

}  // namespace werkbank::pipeline
