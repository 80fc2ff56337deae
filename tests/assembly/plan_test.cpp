// Construction plans: parse/print and generation (Fig. 7.6); running them with two hands is
// reasoning's (tests/reasoning/plan_execution_test.cpp).
#include "werkbank/assembly/plan.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

TEST(Plan, Fig76IsBuiltSubassembliesFirst) {
  // Fig. 7.6 / p. 143: ASSEMBLY 1 (bolt 3 + cube 2) is built and placed, then bar and bolt 2
  // are joined and tightened with ASSEMBLY 1 (ASSEMBLY 2, placed), then bolt 1 takes
  // ASSEMBLY 2 and is tightened with cube 1.
  auto a = parse_assembly("(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)");
  ASSERT_TRUE(a.ok());
  auto plan = generate_plan(*a);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(print_plan(*plan),
            "# builds (bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)\n"
            "# ASSEMBLY 1 = (bolt#3 cube#2)\n"
            "# ASSEMBLY 2 = (bolt#2 bar3 nut:(bolt#3 cube#2))\n"
            "pick bolt#3\npick cube#2\nscrew\nplace ASSEMBLY 1\n"
            "pick bolt#2\npick bar3\nput\npick ASSEMBLY 1\nscrew\nplace ASSEMBLY 2\n"
            "pick bolt#1\npick ASSEMBLY 2\nput\npick cube#1\nscrew\nplace\n");
}

TEST(Plan, PrintParseRoundTrip) {
  const std::string text =
      "# a plan\nnew red-round-bolt\npick red-round-bolt\npick bar3\nput\npick cube\nscrew\n"
      "place airplane\n";
  auto plan = parse_plan(text);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(print_plan(*plan), text);
  EXPECT_EQ(plan->steps.size(), 7u);
  EXPECT_EQ(plan->steps[6].argument, "airplane");
  EXPECT_EQ(plan->steps[1].line_number, 3);
}

struct PlanError {
  const char* text;
  const char* message;
};
class PlanErrors : public testing::TestWithParam<PlanError> {};

TEST_P(PlanErrors, NameFileLineAndReason) {
  auto plan = parse_plan(GetParam().text, "plan.txt");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(plan.error().message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlanErrors,
    testing::Values(
        PlanError{"pick bolt\ngrab bar3\n",
                  "plan.txt:2: unknown step \"grab\" (steps: pick, put, screw, place, new)"},
        PlanError{"pick\n", "plan.txt:1: pick needs a part or the name of an assembly"},
        PlanError{"put bar3\n",
                  "plan.txt:1: put takes no argument (it joins what the hands hold), got \"bar3\""},
        PlanError{"new sprocket\n",
                  "plan.txt:1: new needs a part: unknown part type \"sprocket\" (types: bolt, "
                  "round-bolt, hexagon-bolt, bar3, bar5, bar7, felly, socket, ring, cube, "
                  "rhomb-nut)"},
        PlanError{"# only a comment\n", "plan.txt: the plan has no steps"}));

}  // namespace
}  // namespace werkbank::assembly
