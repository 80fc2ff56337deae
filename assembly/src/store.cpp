#include "werkbank/assembly/store.hpp"

namespace werkbank::assembly {

Result<Assembly> AssemblyStore::assembly_by_name(std::string_view name) const {
  return Result<Assembly>::failure("this store keeps no structural description for \"" +
                                   std::string(name) + "\"");
}

void InMemoryAssemblyStore::add(std::string name, const Assembly& assembly) {
  entries_[std::move(name)] = Entry{LiaisonGraph::from_assembly(assembly), assembly};
}

void InMemoryAssemblyStore::add(std::string name, LiaisonGraph graph) {
  entries_[std::move(name)] = Entry{std::move(graph), std::nullopt};
}

Result<LiaisonGraph> InMemoryAssemblyStore::graph_by_name(std::string_view name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    return Result<LiaisonGraph>::failure("no stored assembly is named \"" + std::string(name) +
                                         "\"");
  }
  return it->second.graph;
}

Result<Assembly> InMemoryAssemblyStore::assembly_by_name(std::string_view name) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) {
    return Result<Assembly>::failure("no stored assembly is named \"" + std::string(name) + "\"");
  }
  if (!it->second.assembly) return AssemblyStore::assembly_by_name(name);
  return *it->second.assembly;
}

Result<std::vector<std::string>> InMemoryAssemblyStore::names_by_key(std::string_view key) const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) {
    if (entry.graph.canonical_key() == key) out.push_back(name);
  }
  return out;
}

}  // namespace werkbank::assembly
