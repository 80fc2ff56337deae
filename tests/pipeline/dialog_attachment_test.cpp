// A dialog attached to the Workbench reads the Workbench's scene: what the hands did in the
// demo session is what the dialog answers about, at the time it is asked.
#include "werkbank/pipeline/dialog_attachment.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/store.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/reasoning/scene_io.hpp"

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

Packet line(const std::string& words) { return *dialog_line_observation(words); }

// The Workbench of `werkbank dialog`: the demo scene, a dialog attached; every published
// event (kind and words) in order.
struct DialogBench {
  assembly::InMemoryAssemblyStore store;
  dialog::Dialog dialog{&store};
  std::optional<Workbench> workbench;
  std::vector<std::string> events;
  std::vector<dialog::Reply> replies;

  DialogBench() {
    WorkbenchOptions options;
    options.scene = data_file("dialog/demo_scene.json");
    workbench.emplace(Workbench::create(options).value());
    attach_dialog(*workbench, dialog, [this](const dialog::Reply& r) { replies.push_back(r); });
    workbench->subscribe([this](const WorkbenchEvent& e) {
      if (e.kind == WorkbenchEvent::Kind::reply)
        events.push_back("reply: " + e.reply);
      else if (e.kind == WorkbenchEvent::Kind::action)
        events.push_back("action: " + std::string(reasoning::to_string(e.action.kind)));
    });
  }
};

TEST(DialogAttachment, TheWorkbenchStartsFromASceneFileAndAppliesObservedActions) {
  DialogBench bench;
  auto& workbench = *bench.workbench;
  ASSERT_EQ(workbench.scene().table.size(), 7u);
  ASSERT_TRUE(workbench.push(line(R"({"event":"pick","hand":"left","id":"p1"})")).ok());
  // The pick is an action event like every inferred one; outside guidance no reply.
  EXPECT_EQ(bench.events, std::vector<std::string>({"action: pick"}));
  EXPECT_EQ(workbench.scene().table.size(), 6u);
  EXPECT_TRUE(workbench.problems().empty());
  ASSERT_TRUE(workbench.push(line("what is in my left hand?")).ok());
  ASSERT_EQ(bench.replies.size(), 1u);
  EXPECT_EQ(bench.replies[0].text, "Your left hand holds the red round bolt.");
}

TEST(DialogAttachment, AnImpossibleObservedActionIsAProblemAndChangesNothing) {
  DialogBench bench;
  auto& workbench = *bench.workbench;
  ASSERT_TRUE(workbench.push(line(R"({"event":"pick","hand":"left","id":"p1"})")).ok());
  const auto before = reasoning::to_json(workbench.scene());
  ASSERT_TRUE(workbench.push(line(R"({"event":"pick","hand":"left","id":"p4"})")).ok());
  ASSERT_EQ(workbench.problems().size(), 1u);
  EXPECT_EQ(workbench.problems()[0], "event pick: the left hand already holds red-round-bolt");
  EXPECT_EQ(reasoning::to_json(workbench.scene()), before);
  // The dialog says why, as a published reply to the event line.
  ASSERT_EQ(bench.replies.size(), 1u);
  EXPECT_EQ(to_string(bench.replies[0].act), "reject");
  EXPECT_EQ(bench.replies[0].input, R"({"event":"pick","hand":"left","id":"p4"})");
  EXPECT_EQ(bench.events.back(), "reply: event pick: the left hand already holds red-round-bolt");
}

TEST(DialogAttachment, TheGuidesFeedbackIsPublishedAfterTheActionsSubscribers) {
  DialogBench bench;
  auto& workbench = *bench.workbench;
  // Build and name an assembly, then be guided through building it again.
  for (const char* l :
       {R"({"event":"pick","hand":"left","id":"p1"})",
        R"({"event":"pick","hand":"right","id":"p4"})", R"({"event":"put"})",
        R"({"event":"pick","hand":"right","id":"p5"})", R"({"event":"screw"})",
        R"({"event":"place","x":250,"y":320})", "this is the propeller",
        "let's build the propeller", R"({"event":"new","id":"p8","part":"red-round-bolt"})"})
    ASSERT_TRUE(workbench.push(line(l)).ok()) << l;
  for (const auto& p : workbench.problems()) ADD_FAILURE() << p;
  // A subscriber added after the dialog still hears the action before the feedback.
  std::vector<std::string> order;
  workbench.subscribe([&](const WorkbenchEvent& e) {
    order.push_back(std::string(to_string(e.kind)) +
                    (e.kind == WorkbenchEvent::Kind::reply ? ": " + e.reply : ""));
  });
  bench.events.clear();
  ASSERT_TRUE(workbench.push(line(R"({"event":"pick","hand":"right","id":"p8"})")).ok());
  EXPECT_EQ(order, std::vector<std::string>(
                       {"action", "reply: Good. Step 2 of 6: pick up a three-hole bar."}));
  ASSERT_FALSE(bench.replies.empty());
  EXPECT_EQ(to_string(bench.replies.back().act), "guide");
  EXPECT_EQ(bench.replies.back().input, R"({"event":"pick","hand":"right","id":"p8"})");
}

TEST(DialogAttachment, AConversationIsAWorkbenchWithADialogAttached) {
  auto scene = reasoning::load_scene(data_file("dialog/demo_scene.json"));
  ASSERT_TRUE(scene);
  Conversation talk(*scene);
  EXPECT_FALSE(talk.line(R"({"event":"pick","hand":"left","id":"p1"})"));
  EXPECT_EQ(&talk.scene(), &talk.workbench().scene());  // the Workbench's scene, no copy
  EXPECT_EQ(talk.scene().table.size(), 6u);
  auto refused = talk.observe(R"({"event":"jump"})");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message,
            "event jump: unknown event (events: pick, place, put, screw, unscrew, new)");
  EXPECT_EQ(talk.respond("what is in my left hand?").text,
            "Your left hand holds the red round bolt.");
  EXPECT_FALSE(talk.line("  \t"));
}

TEST(DialogAttachment, ActionObservationsRecordAndReadBack) {
  const auto o = dialog_line_observation(R"({"event":"pick","id":"p1"})", 1.5, 3);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->stream, reasoning::StreamKind::action);
  const std::string json = reasoning::to_json_line(*o);
  EXPECT_EQ(json, R"({"line":"{\"event\":\"pick\",\"id\":\"p1\"}","stream":"action","t":1.5})");
  auto back = reasoning::parse_observation_line(json);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->stream, reasoning::StreamKind::action);
  EXPECT_EQ(back->text, o->text);
  EXPECT_EQ(dialog_line_observation("take the bolt")->stream, reasoning::StreamKind::text);
}

}  // namespace
}  // namespace werkbank::pipeline
