// A dialog attached to the Workbench reads the Workbench's scene: what the hands did in the
// demo session is what the dialog answers about, at the time it is asked.
#include "werkbank/pipeline/dialog_attachment.hpp"

#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"

namespace werkbank::pipeline {
namespace {

Packet text(double t, std::string words) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::text;
  o.text = std::move(words);
  return o;
}

TEST(DialogAttachment, TheDialogAnswersFromTheWorkbenchScene) {
  WorkbenchOptions options;
  options.memory = load_part_memory_options("").value();
  auto workbench = Workbench::create(options).value();
  dialog::Dialog dialog;
  attach_dialog(workbench, dialog);
  workbench.add_source(
      JsonLinesSource::open(data_file("sessions/demo-session.jsonl").string()).value());
  workbench.add_source(GeneratorSource::of(
      "text", StreamType::observations,
      {text(3.0, "what is in my left hand?"), text(10.0, "what is in my left hand?")}));
  std::vector<std::string> replies;
  workbench.subscribe([&](const WorkbenchEvent& e) {
    if (e.kind == WorkbenchEvent::Kind::reply) replies.push_back(e.reply);
  });
  ASSERT_TRUE(workbench.run().ok());
  for (const auto& p : workbench.problems()) ADD_FAILURE() << p;
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0], "Your left hand holds the orange round bolt.");  // picked at 2.2 s
  EXPECT_EQ(replies[1], "Your left hand is empty.");  // the assembly placed at 9.4 s
}

}  // namespace
}  // namespace werkbank::pipeline
