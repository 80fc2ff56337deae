#pragma once
// Where fusion (thesis §7.2, step 1) finds the subassemblies a construction process names:
// previously built and fused assemblies, by name or by canonical key. db/ implements it on
// SQLite; InMemoryAssemblyStore serves tests and the command line.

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
  // The liaison graph stored under `name`, or an error "no stored assembly is named \"X\"".
  virtual Result<LiaisonGraph> graph_by_name(std::string_view name) const = 0;
  // The structural description stored under `name`, when the store keeps one; the default
  // says it does not.
  virtual Result<Assembly> assembly_by_name(std::string_view name) const;
  // The names stored for assemblies whose canonical key is `key` (empty when none).
  virtual Result<std::vector<std::string>> names_by_key(std::string_view key) const = 0;
};

class InMemoryAssemblyStore : public AssemblyStore {
 public:
  // Stores (or replaces) `name`.
  void add(std::string name, const Assembly& assembly);
  void add(std::string name, LiaisonGraph graph);

  Result<LiaisonGraph> graph_by_name(std::string_view name) const override;
  Result<Assembly> assembly_by_name(std::string_view name) const override;
  Result<std::vector<std::string>> names_by_key(std::string_view key) const override;

 private:
  struct Entry {
    LiaisonGraph graph;
    std::optional<Assembly> assembly;
  };
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace werkbank::assembly
