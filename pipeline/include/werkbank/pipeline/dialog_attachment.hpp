#pragma once
// Attaching a text dialog (dialog/dialog.hpp) to the Workbench, so that the dialog reads the
// same scene as every other subscriber: the dialog keeps no scene of its own; every text
// observation is answered by Dialog::respond on the Workbench's scene at that moment (the
// answer published as a reply event), and every action event is passed to Dialog::observe
// for guided instruction.
//
//   auto workbench = Workbench::create(options).value();
//   db::DatabaseAssemblyStore store(database);
//   dialog::Dialog dialog(&store);
//   attach_dialog(workbench, dialog);        // dialog must outlive the workbench's run
//   workbench.add_source(JsonLinesSource::open("-").value());   // table + text lines
//   workbench.run();

#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

// Returns the subscription id (Workbench::unsubscribe detaches the event side).
int attach_dialog(Workbench& workbench, dialog::Dialog& dialog);

}  // namespace werkbank::pipeline
