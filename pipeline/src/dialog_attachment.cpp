// The dialog on the Workbench's scene and events (dialog_attachment.hpp).
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::pipeline {

int attach_dialog(Workbench& workbench, dialog::Dialog& dialog) {
  workbench.set_text_responder(
      [&dialog](std::string_view text, const reasoning::SceneState& scene) {
        return dialog.respond(text, scene).text;
      });
  return workbench.subscribe([&dialog, &workbench](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::action || e.action.kind == reasoning::ActionKind::fusion)
      return;
    // The dialog keeps no scene of its own: it follows the guide on the Workbench's scene
    // after the event (its feedback is the reply of the next text observation's turn).
    (void)dialog.observe(e.action, workbench.scene());
  });
}

}  // namespace werkbank::pipeline
