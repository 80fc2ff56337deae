#pragma once
// assembly/'s AssemblyStore on the database: where fusion (thesis p. 139-140, step 1) finds
// the liaison graphs of subassemblies built and fused before, where the dialog finds and
// gives names and plans, where `pick NAME` of a plan finds a stored assembly.
//
//   auto db = werkbank::db::Database::open(path);
//   werkbank::db::DatabaseAssemblyStore store(*db);
//   auto fused = werkbank::assembly::fuse(visual, process, &store);
//
// The store reads through the Database it is given, which must outlive it.

#include "werkbank/assembly/store.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {

class DatabaseAssemblyStore : public assembly::AssemblyStore {
 public:
  explicit DatabaseAssemblyStore(Database& database) : database_(&database) {}

  // The liaison graph of the assembly named `name` (regardless of case).
  Result<assembly::LiaisonGraph> graph_by_name(std::string_view name) const override;
  // Its structural description, when it was stored with a notation.
  Result<assembly::Assembly> assembly_by_name(std::string_view name) const override;
  // Every name of every stored assembly whose canonical key is `key`.
  Result<std::vector<std::string>> names_by_key(std::string_view key) const override;
  // Every name of every stored assembly, in the order of list_assemblies().
  Result<std::vector<std::string>> names() const override;
  // Stores the assembly (source "process", with its subassemblies) and names it.
  Status give_name(const assembly::Assembly& assembly, std::string_view name) override;
  // The steps of every plan of the assembly named `name`, oldest first.
  Result<std::vector<std::string>> plans_of(std::string_view name) const override;

 private:
  Database* database_;
};

}  // namespace werkbank::db
