// The one store of named assemblies (store.hpp), in memory: names regardless of case,
// structures by canonical key (the three descriptions of Fig. 2.5 are one named assembly),
// naming rules and plans.
#include "werkbank/assembly/store.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

TEST(InMemoryAssemblyStore, TheThreeDescriptionsOfFig25AreOneNamedAssembly) {
  InMemoryAssemblyStore store;
  ASSERT_TRUE(store.give_name(
      *parse_assembly("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))"), "  wing "));
  EXPECT_EQ(
      store.name_of(*parse_assembly("(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))")),
      "wing");
  EXPECT_EQ(
      store.name_of(*parse_assembly("(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)")),
      "wing");
  EXPECT_EQ(store.name_of(*parse_assembly("(bolt#1 bar3 cube#1)")), std::nullopt);
  EXPECT_EQ(store.find("WING")->notation(),
            "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))");
  EXPECT_EQ(store.names().value(), std::vector<std::string>{"wing"});
}

TEST(InMemoryAssemblyStore, NamesArePlansAreSharedByTheNamesOfOneStructure) {
  InMemoryAssemblyStore store;
  const auto propeller = *parse_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(store.give_name(propeller, "propeller"));
  EXPECT_EQ(
      store.give_name(*parse_assembly("(red-round-bolt yellow-cube)"), "Propeller").error().message,
      "the name \"propeller\" is already given to (red-round-bolt wood-bar3 yellow-cube)");
  EXPECT_EQ(store.give_name(propeller, "   ").error().message, "a name must not be empty");
  ASSERT_TRUE(store.add_plan("propeller", "pick red-round-bolt\n"));
  ASSERT_TRUE(store.give_name(propeller, "rotor"));
  EXPECT_EQ(store.plans_of("ROTOR").value(), std::vector<std::string>{"pick red-round-bolt\n"});
  EXPECT_EQ(store.names_by_key(LiaisonGraph::from_assembly(propeller).canonical_key()).value(),
            (std::vector<std::string>{"propeller", "rotor"}));
  EXPECT_FALSE(store.plans_of("airplane").ok());
  EXPECT_FALSE(store.add_plan("airplane", "pick bolt\n"));
  // A graph-only entry (a fusion result) has no structural description.
  store.add("fused", LiaisonGraph::from_assembly(propeller));
  EXPECT_FALSE(store.assembly_by_name("fused").ok());
  EXPECT_TRUE(store.graph_by_name("fused").ok());
}

}  // namespace
}  // namespace werkbank::assembly
