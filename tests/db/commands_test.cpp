// The work of `werkbank db …` (db/commands.hpp) on an in-memory database.
#include "werkbank/db/commands.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace werkbank::db {
namespace {

constexpr const char* kPlan =
    "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n";

TEST(DatabaseCommands, StoreAssemblyWithItsPlanThenListAndPrintThePlan) {
  auto db = Database::open_in_memory();
  ASSERT_TRUE(db);
  AssemblyToStore wing{"(red-round-bolt wood-bar3 yellow-cube)", Source::typed, "wing",
                       "propeller.plan", kPlan};
  std::ostringstream out;
  ASSERT_TRUE(store_assembly(db.value(), wing, out));
  EXPECT_EQ(out.str(), "stored assembly #1 \"wing\" with the plan propeller.plan\n");
  std::ostringstream list;
  ASSERT_TRUE(print_list(db.value(), false, list));
  EXPECT_EQ(list.str().substr(0, list.str().find('\n')),
            "id    source   names                       structure");
  EXPECT_NE(list.str().find("#1    typed    \"wing\"                      (red-round-bolt"),
            std::string::npos)
      << list.str();
  std::ostringstream plans;
  ASSERT_TRUE(print_plans(db.value(), "wing", plans));
  EXPECT_NE(plans.str().find("# plan 1 \"propeller.plan\" for assembly #1"), std::string::npos);
  EXPECT_NE(plans.str().find(kPlan), std::string::npos);
}

TEST(DatabaseCommands, APlanThatBuildsSomethingElseStoresNothing) {
  auto db = Database::open_in_memory();
  ASSERT_TRUE(db);
  AssemblyToStore other{"(blue-round-bolt wood-bar5 red-cube)", Source::typed, "", "p.plan", kPlan};
  std::ostringstream out;
  const auto stored = store_assembly(db.value(), other, out);
  ASSERT_FALSE(stored);
  EXPECT_EQ(stored.error().message,
            "p.plan: the plan builds (red-round-bolt wood-bar3 yellow-cube), not "
            "(blue-round-bolt wood-bar5 red-cube)");
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(*db.value().assembly_count(), 0);
}

TEST(DatabaseCommands, QuotedNamesAndAnEmptyList) {
  EXPECT_EQ(quoted_names({}), "-");
  EXPECT_EQ(quoted_names({"a", "b c"}), "\"a\", \"b c\"");
  auto db = Database::open_in_memory();
  ASSERT_TRUE(db);
  std::ostringstream list;
  ASSERT_TRUE(print_list(db.value(), true, list));
  EXPECT_EQ(list.str(), "");
}

}  // namespace
}  // namespace werkbank::db
