// Dialog::guide_state(): the plan being guided and its current step, read-only, as the web
// view shows it.
#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::dialog {
namespace {

TEST(GuideState, FollowsTheStepsOfTheStoredPlanAndEndsWithTheLastOne) {
  assembly::InMemoryAssemblyStore store;
  store.add("propeller",
            assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)").value());
  ASSERT_TRUE(store.add_plan("propeller",
                             "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\n"
                             "screw\nplace\n"));
  pipeline::Conversation talk({}, &store);
  for (const char* line : {R"({"event":"new","id":"p1","part":"red-round-bolt","x":100,"y":100})",
                           R"({"event":"new","id":"p2","part":"wood-bar3","x":200,"y":100})",
                           R"({"event":"new","id":"p3","part":"yellow-cube","x":300,"y":100})"})
    ASSERT_TRUE(talk.observe(line));
  EXPECT_FALSE(talk.dialog().guide_state());

  EXPECT_EQ(talk.respond("let's build the propeller").act, Act::guide);
  auto state = talk.dialog().guide_state();
  ASSERT_TRUE(state);
  EXPECT_EQ(state->name, "propeller");
  ASSERT_EQ(state->steps.size(), 6u);
  EXPECT_EQ(state->steps[0].kind, assembly::StepKind::pick);
  EXPECT_EQ(state->steps[0].argument, "red-round-bolt");
  ASSERT_EQ(state->said.size(), 6u);
  EXPECT_EQ(state->said[0], "pick up a red round bolt");
  EXPECT_EQ(state->said[2], "put the part in one hand onto the bolt in the other");
  EXPECT_EQ(state->current, 0u);
  EXPECT_EQ(state->mistake, "");

  // A part of a later step: the step stays, the mistake is named.
  ASSERT_TRUE(talk.observe(R"({"event":"pick","hand":"left","id":"p3"})"));
  EXPECT_EQ(talk.dialog().guide_state()->current, 0u);
  EXPECT_EQ(talk.dialog().guide_state()->mistake, "step-skipped");
  ASSERT_TRUE(talk.observe(R"({"event":"place","hand":"left","x":300,"y":100})"));

  // The right one: the next step is due.
  ASSERT_TRUE(talk.observe(R"({"event":"pick","hand":"left","id":"p1"})"));
  EXPECT_EQ(talk.dialog().guide_state()->current, 1u);
  EXPECT_EQ(talk.dialog().guide_state()->mistake, "");
  for (const char* line :
       {R"({"event":"pick","hand":"right","id":"p2"})", R"({"event":"put","hand":"left"})",
        R"({"event":"pick","hand":"right","id":"p3"})", R"({"event":"screw","hand":"left"})"})
    ASSERT_TRUE(talk.observe(line)) << line;
  EXPECT_EQ(talk.dialog().guide_state()->current, 5u);
  ASSERT_TRUE(talk.observe(R"({"event":"place","hand":"left","x":150,"y":300})"));
  EXPECT_FALSE(talk.dialog().guide_state());  // built: no plan is guided any more
}

}  // namespace
}  // namespace werkbank::dialog
