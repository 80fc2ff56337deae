// Thesis p. 140-141 through the real database: the subassemblies of Fig. 7.4 (B2-B4, results
// of earlier fusions) are retrieved from the database file for step 1 of the fusion, the
// fused liaison graph is stored with its subassembly links, and a later fusion retrieves it
// as a subassembly in turn.
#include <gtest/gtest.h>

#include "db_test_support.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {
namespace {

using assembly::LiaisonGraph;
using testing_support::TempFolder;

// (A1)-(A3): the assembly recognition result of Fig. 7.4(c), the rhomb nut missing.
constexpr const char* kVisual =
    "bolt#a - bar5#x - cube#a\n"
    "bolt#b - bar5#x - cube#b\n"
    "bolt#c - cube#b\n";
// (A1), (A2*), (A3): the fused graph of p. 141.
constexpr const char* kFused =
    "bolt#a - bar5#x - cube#a\n"
    "bolt#b - rhomb-nut - bar5#x - cube#b\n"
    "bolt#c - cube#b";

Database open(const std::filesystem::path& file) {
  auto db = Database::open(file);
  EXPECT_TRUE(db.ok()) << (db.ok() ? "" : db.error().message);
  return std::move(db).value();
}

AssemblyId store(Database& db, const std::string& lines, const std::string& name) {
  NewAssembly a;
  a.notation = lines;
  a.source = Source::fused;
  a.recorded_at = "2026-12-14T05:00:00Z";
  auto added = db.add_assembly(a);
  EXPECT_TRUE(added.ok()) << (added.ok() ? "" : added.error().message);
  if (!added.ok()) return 0;
  EXPECT_TRUE(db.name_assembly(added->id, name).ok());
  return added->id;
}

TEST(DatabaseFusion, Fig74StoresTheFusedAssemblyAndRetrievesSubassembliesForTheNextFusion) {
  TempFolder tmp;
  const auto file = tmp / "werkbank.db";
  // Earlier sessions: (B2)-(B4), each the result of a previous fusion step.
  AssemblyId sub[3] = {};
  {
    Database db = open(file);
    sub[0] = store(db, "bolt#1 - rhomb-nut", "ASSEMBLY 1");
    sub[1] = store(db, "bolt#2 - bar5 - cube#1", "ASSEMBLY 2");
    sub[2] = store(db, "bolt#3 - cube#2", "ASSEMBLY 3");
  }
  // This session (a new connection, as a new run of werkbank would open it): (B1) names
  // the subassemblies, step 1 retrieves them from the database.
  AssemblyId fused_id = 0;
  {
    Database db = open(file);
    DatabaseAssemblyStore from_database(db);
    auto process = assembly::parse_process("ASSEMBLY 4: ASSEMBLY 1 - ASSEMBLY 2 - ASSEMBLY 3\n");
    ASSERT_TRUE(process.ok()) << process.error().message;
    auto visual = LiaisonGraph::parse(kVisual);
    ASSERT_TRUE(visual.ok());
    auto fused = assembly::fuse(*visual, *process, &from_database);
    ASSERT_TRUE(fused.ok()) << fused.error().message;
    EXPECT_EQ(fused->fused.print("\n"), kFused);
    // "This fused liaison-graph is now stored in the assembly database" (p. 141), linked to
    // the subassemblies it was built from, in the roles of (B1): bolt, misc, nut.
    fused_id = store(db, fused->fused.print("\n"), "ASSEMBLY 4");
    ASSERT_NE(fused_id, 0);
    const SubassemblyRole roles[3] = {SubassemblyRole::bolt, SubassemblyRole::misc,
                                      SubassemblyRole::nut};
    for (int i = 0; i < 3; ++i)
      ASSERT_TRUE(db.link_subassembly(fused_id, i, sub[i], roles[i]).ok());
  }
  // Read back from the file: the fused graph, its source, its subassemblies.
  Database db = open(file);
  auto record = db.find_by_name("assembly 4");
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->id, fused_id);
  EXPECT_EQ((*record)->source, Source::fused);
  EXPECT_EQ((*record)->liaison_lines,
            (std::vector<std::string>{"bolt#a - bar5#x - cube#a",
                                      "bolt#b - rhomb-nut - bar5#x - cube#b", "bolt#c - cube#b"}));
  auto links = db.subassemblies_of(fused_id);
  ASSERT_TRUE(links.ok());
  ASSERT_EQ(links->size(), 3u);
  EXPECT_EQ((*links)[0].child, sub[0]);
  EXPECT_EQ((*links)[0].role, SubassemblyRole::bolt);
  EXPECT_EQ((*links)[2].child, sub[2]);
  EXPECT_EQ((*links)[2].role, SubassemblyRole::nut);
  auto parents = db.assemblies_containing(sub[1]);
  ASSERT_TRUE(parents.ok());
  ASSERT_EQ(parents->size(), 1u);
  EXPECT_EQ(parents->front().names, std::vector<std::string>{"ASSEMBLY 4"});
  // By structure: the same assembly described with other identities finds it, and the
  // store names it by canonical key.
  auto same = db.find_by_structure(
      "bolt#3 - cube#9\nbolt#1 - bar5#7 - cube#8\nbolt#2 - rhomb-nut - bar5#7 - cube#9");
  ASSERT_TRUE(same.ok()) << same.error().message;
  ASSERT_TRUE(same->has_value());
  EXPECT_EQ((*same)->id, fused_id);
  DatabaseAssemblyStore from_database(db);
  auto names = from_database.names_by_key(LiaisonGraph::parse(kFused)->canonical_key());
  ASSERT_TRUE(names.ok());
  EXPECT_EQ(*names, std::vector<std::string>{"ASSEMBLY 4"});
  auto graph = from_database.graph_by_name("Assembly 4");
  ASSERT_TRUE(graph.ok()) << graph.error().message;
  EXPECT_EQ(graph->print("\n"), kFused);
  auto missing = from_database.graph_by_name("ASSEMBLY 9");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "no stored assembly is named \"ASSEMBLY 9\"");

  // The next fusion: a fourth bolt with a ring goes through a free hole of the bar of
  // ASSEMBLY 4 into a new cube. The camera misses the (small) ring; the process names
  // ASSEMBLY 4, whose structure step 1 retrieves from the database.
  auto process = assembly::parse_process("ASSEMBLY 5: bolt#4 - ring - ASSEMBLY 4 - cube#4\n");
  ASSERT_TRUE(process.ok()) << process.error().message;
  auto visual = LiaisonGraph::parse(std::string(kFused) + "\nbolt#d - bar5#x - cube#d");
  ASSERT_TRUE(visual.ok()) << visual.error().message;
  auto next = assembly::fuse(*visual, *process, &from_database);
  ASSERT_TRUE(next.ok()) << next.error().message;
  for (const auto& line : next->report) std::cout << "  " << line << "\n";
  const auto lines = next->fused.line_texts();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1], "bolt#b - rhomb-nut - bar5#x - cube#b");
  EXPECT_EQ(lines[3], "bolt#d - ring - bar5#x - cube#d");
}

TEST(DatabaseAssemblyStore, NamesStructuresAndPlansThroughTheOneStoreInterface) {
  TempFolder tmp;
  Database db = open(tmp / "werkbank.db");
  DatabaseAssemblyStore store(db);
  const auto propeller = assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(propeller.ok());
  ASSERT_TRUE(store.give_name(*propeller, "propeller"));
  ASSERT_TRUE(store.give_name(*propeller, "Rotor"));  // a second name, one assembly
  EXPECT_EQ(store.names().value(), (std::vector<std::string>{"propeller", "Rotor"}));
  EXPECT_EQ(store.name_of(*assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)")),
            "propeller");
  EXPECT_EQ(store.find("ROTOR")->notation(), "(red-round-bolt wood-bar3 yellow-cube)");
  EXPECT_FALSE(
      store.give_name(*assembly::parse_assembly("(red-round-bolt yellow-cube)"), "propeller"));
  EXPECT_EQ(store.plans_of("propeller").value(), std::vector<std::string>{});
  auto record = db.find_by_name("propeller");
  ASSERT_TRUE(record.ok() && record->has_value());
  ASSERT_TRUE(db.add_plan((*record)->id, "p.plan", "pick red-round-bolt\n").ok());
  EXPECT_EQ(store.plans_of("rotor").value(), std::vector<std::string>{"pick red-round-bolt\n"});
  EXPECT_FALSE(store.plans_of("airplane").ok());
}

}  // namespace
}  // namespace werkbank::db
