#include "werkbank/db/assembly_store.hpp"

#include "structure.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::db {

namespace {
Result<AssemblyRecord> named(Database& database, std::string_view name) {
  auto found = database.find_by_name(name);
  if (!found) return found.error();
  if (!*found) return Error{"no stored assembly is named \"" + std::string(name) + "\""};
  return std::move(**found);
}
}  // namespace

Result<assembly::LiaisonGraph> DatabaseAssemblyStore::graph_by_name(std::string_view name) const {
  auto record = named(*database_, name);
  if (!record) return record.error();
  auto graph = assembly::LiaisonGraph::parse(detail::join_lines(record->liaison_lines));
  if (!graph)
    return Error{"the stored liaison graph of \"" + std::string(name) + "\" (#" +
                 std::to_string(record->id) + ") does not parse: " + graph.error().message};
  return std::move(graph).value();
}

Result<assembly::Assembly> DatabaseAssemblyStore::assembly_by_name(std::string_view name) const {
  auto record = named(*database_, name);
  if (!record) return record.error();
  if (record->notation.empty())
    return Error{"\"" + std::string(name) + "\" (#" + std::to_string(record->id) +
                 ") is stored as a liaison graph only, without a structural description"};
  return assembly::parse_assembly(record->notation);
}

Result<std::vector<std::string>> DatabaseAssemblyStore::names_by_key(std::string_view key) const {
  auto all = database_->assemblies_with_key(key);
  if (!all) return all.error();
  std::vector<std::string> names;
  for (const auto& r : *all) names.insert(names.end(), r.names.begin(), r.names.end());
  return names;
}

Result<std::vector<std::string>> DatabaseAssemblyStore::names() const {
  auto listed = database_->list_assemblies();
  if (!listed) return listed.error();
  std::vector<std::string> all;
  for (const auto& a : *listed) all.insert(all.end(), a.names.begin(), a.names.end());
  return all;
}

Status DatabaseAssemblyStore::give_name(const assembly::Assembly& assembly, std::string_view name) {
  return database_->in_transaction([&]() -> Status {
    auto added = database_->add_assembly({.notation = assembly.notation(),
                                          .source = Source::process,
                                          .recorded_at = {},
                                          .store_subassemblies = true});
    if (!added) return added.error();
    return database_->name_assembly(added->id, name);
  });
}

Result<std::vector<std::string>> DatabaseAssemblyStore::plans_of(std::string_view name) const {
  auto record = named(*database_, name);
  if (!record) return record.error();
  auto plans = database_->plans_of(record->id);
  if (!plans) return plans.error();
  std::vector<std::string> texts;
  for (const auto& p : *plans) texts.push_back(p.steps);
  return texts;
}

}  // namespace werkbank::db
