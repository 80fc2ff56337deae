#pragma once
// AssemblyStore: the one store of named assemblies (thesis p. 135: "The names given to
// assemblies are stored together with the structural descriptions ... in the assembly
// database"). Fusion (§7.2, step 1) finds the subassemblies a construction process names in
// it; the dialog resolves "the propeller", names "this is the airplane" and finds the plan it
// guides along; plans (`pick NAME`) and plan verification find stored assemblies by name.
//
// Names are compared regardless of case and of surrounding white space; structures by the
// canonical key of their liaison graph, so a freshly built copy of the stored "propeller",
// in any of its descriptions (Fig. 2.5), is found as "the propeller" too. db/ implements it
// on SQLite (db::DatabaseAssemblyStore); InMemoryAssemblyStore serves tests, the command line
// and a dialog without a database file.
//
//   InMemoryAssemblyStore store;
//   store.give_name(*parse_assembly("(red-round-bolt wood-bar3 yellow-cube)"), "propeller");
//   store.names_by_key(LiaisonGraph::from_assembly(built).canonical_key());  // {"propeller"}
//   store.assembly_by_name("Propeller");   // (red-round-bolt wood-bar3 yellow-cube)

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

class AssemblyStore {
 public:
  virtual ~AssemblyStore() = default;
  // Every name, as it was given, in the order the store keeps them.
  virtual Result<std::vector<std::string>> names() const = 0;
  // The liaison graph stored under `name`, or an error "no stored assembly is named \"X\"".
  virtual Result<LiaisonGraph> graph_by_name(std::string_view name) const = 0;
  // The structural description stored under `name`, when the store keeps one; the default
  // says it does not.
  virtual Result<Assembly> assembly_by_name(std::string_view name) const;
  // The names stored for assemblies whose canonical key is `key` (empty when none), the
  // first given first.
  virtual Result<std::vector<std::string>> names_by_key(std::string_view key) const = 0;
  // Stores `assembly` (when its structure is new) and gives it `name`. Errors: an empty
  // name, a name another assembly has, a store that cannot be written.
  virtual Status give_name(const Assembly& assembly, std::string_view name) = 0;
  // The texts of the construction plans stored for the assembly called `name`, the first
  // stored first (empty when it has none; an error when no assembly has that name).
  virtual Result<std::vector<std::string>> plans_of(std::string_view name) const = 0;

  // Conveniences over the above: the first name of an assembly with the structure of
  // `structure` (nullopt when none, or the store cannot be read), and the structure stored
  // under `name` (nullopt when none).
  std::optional<std::string> name_of(const Assembly& structure) const;
  std::optional<Assembly> find(std::string_view name) const;
};

class InMemoryAssemblyStore : public AssemblyStore {
 public:
  // Stores (or replaces) `name`, without the checks of give_name.
  void add(std::string name, const Assembly& assembly);
  void add(std::string name, LiaisonGraph graph);
  // Stores a plan text for the assembly called `name`. Error: no assembly has that name.
  Status add_plan(std::string_view name, std::string plan_text);

  Result<std::vector<std::string>> names() const override;
  Result<LiaisonGraph> graph_by_name(std::string_view name) const override;
  Result<Assembly> assembly_by_name(std::string_view name) const override;
  Result<std::vector<std::string>> names_by_key(std::string_view key) const override;
  Status give_name(const Assembly& assembly, std::string_view name) override;
  Result<std::vector<std::string>> plans_of(std::string_view name) const override;

 private:
  struct Entry {
    std::string name;  // as given
    LiaisonGraph graph;
    std::string key;  // graph.canonical_key()
    std::optional<Assembly> assembly;
    std::vector<std::string> plans;
  };
  std::size_t index_of(std::string_view name) const;  // entries_.size() when absent
  const Entry* entry(std::string_view name) const;
  void put(Entry entry);        // adds, or replaces the entry of the same name
  std::vector<Entry> entries_;  // in the order given
};

}  // namespace werkbank::assembly
