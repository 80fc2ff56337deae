// The dialog on the Workbench's events (dialog_attachment.hpp).
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::pipeline {

int attach_dialog(Workbench& workbench, dialog::Dialog& dialog) {
  workbench.set_text_responder([&dialog](std::string_view text, const reasoning::SceneState&) {
    return dialog.respond(text).text;
  });
  return workbench.subscribe([&dialog, &workbench](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::action || e.action.kind == reasoning::ActionKind::fusion)
      return;
    // An event the dialog cannot apply leaves its scene as it was; the Workbench says so.
    if (auto observed = dialog.observe(reasoning::to_json_line(e.action)); !observed)
      workbench.report_problem("dialog: " + observed.error().message);
  });
}

}  // namespace werkbank::pipeline
