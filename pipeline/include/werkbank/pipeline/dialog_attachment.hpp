#pragma once
// Attaching a text dialog (dialog/dialog.hpp) to the Workbench, so that the dialog reads the
// same scene as every other subscriber: every action event the Workbench publishes is
// observed by the dialog (its scene follows the Workbench's), and every text observation is
// answered by Dialog::respond, the answer published as a reply event.
//
//   auto workbench = Workbench::create(options).value();
//   dialog::Dialog dialog(workbench.scene(), &names);
//   attach_dialog(workbench, dialog);        // dialog must outlive the workbench's run
//   workbench.add_source(JsonLinesSource::open("-").value());   // table + text lines
//   workbench.run();

#include "werkbank/dialog/dialog.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::pipeline {

// Returns the subscription id (Workbench::unsubscribe detaches the event side).
int attach_dialog(Workbench& workbench, dialog::Dialog& dialog);

}  // namespace werkbank::pipeline
