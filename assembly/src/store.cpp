// The store of named assemblies (store.hpp), in memory.
#include "werkbank/assembly/store.hpp"

#include <algorithm>
#include <cctype>

#include "assembly_internal.hpp"

namespace werkbank::assembly {

namespace {

// Names compare regardless of (ASCII) case and surrounding white space; db/ folds Unicode.
std::string fold(std::string_view name) {
  std::string out = internal::trim(name);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string no_such(std::string_view name) {
  return "no stored assembly is named \"" + std::string(name) + "\"";
}

}  // namespace

Result<Assembly> AssemblyStore::assembly_by_name(std::string_view name) const {
  return Result<Assembly>::failure("this store keeps no structural description for \"" +
                                   std::string(name) + "\"");
}

std::optional<std::string> AssemblyStore::name_of(const Assembly& structure) const {
  auto names = names_by_key(LiaisonGraph::from_assembly(structure).canonical_key());
  if (!names || names->empty()) return std::nullopt;
  return names->front();
}

std::optional<Assembly> AssemblyStore::find(std::string_view name) const {
  auto found = assembly_by_name(name);
  if (!found) return std::nullopt;
  return std::move(found).value();
}

std::size_t InMemoryAssemblyStore::index_of(std::string_view name) const {
  const std::string folded = fold(name);
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (fold(entries_[i].name) == folded) return i;
  return entries_.size();
}

const InMemoryAssemblyStore::Entry* InMemoryAssemblyStore::entry(std::string_view name) const {
  const std::size_t i = index_of(name);
  return i < entries_.size() ? &entries_[i] : nullptr;
}

void InMemoryAssemblyStore::put(Entry e) {
  const std::size_t i = index_of(e.name);
  if (i < entries_.size())
    entries_[i] = std::move(e);
  else
    entries_.push_back(std::move(e));
}

void InMemoryAssemblyStore::add(std::string name, const Assembly& assembly) {
  auto graph = LiaisonGraph::from_assembly(assembly);
  std::string key = graph.canonical_key();
  put(Entry{std::move(name), std::move(graph), std::move(key), assembly, {}});
}

void InMemoryAssemblyStore::add(std::string name, LiaisonGraph graph) {
  std::string key = graph.canonical_key();
  put(Entry{std::move(name), std::move(graph), std::move(key), std::nullopt, {}});
}

Status InMemoryAssemblyStore::add_plan(std::string_view name, std::string plan_text) {
  const auto* e = entry(name);
  if (!e) return Status::failure(no_such(name));
  // Every name of the structure shares its plans (one assembly, several names).
  const std::string key = e->key;
  for (auto& other : entries_)
    if (other.key == key) other.plans.push_back(plan_text);
  return ok_status();
}

Result<std::vector<std::string>> InMemoryAssemblyStore::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

Result<LiaisonGraph> InMemoryAssemblyStore::graph_by_name(std::string_view name) const {
  const auto* e = entry(name);
  if (!e) return Result<LiaisonGraph>::failure(no_such(name));
  return e->graph;
}

Result<Assembly> InMemoryAssemblyStore::assembly_by_name(std::string_view name) const {
  const auto* e = entry(name);
  if (!e) return Result<Assembly>::failure(no_such(name));
  if (!e->assembly) return AssemblyStore::assembly_by_name(name);
  return *e->assembly;
}

Result<std::vector<std::string>> InMemoryAssemblyStore::names_by_key(std::string_view key) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.key == key) out.push_back(e.name);
  return out;
}

Status InMemoryAssemblyStore::give_name(const Assembly& assembly, std::string_view name) {
  const std::string given = internal::trim(name);
  if (given.empty()) return Status::failure("a name must not be empty");
  auto graph = LiaisonGraph::from_assembly(assembly);
  const std::string key = graph.canonical_key();
  if (const auto* holder = entry(given)) {
    if (holder->key == key) return ok_status();
    return Status::failure("the name \"" + holder->name + "\" is already given to " +
                           (holder->assembly ? holder->assembly->notation() : holder->key));
  }
  Entry e{given, std::move(graph), key, assembly, {}};
  // A new name of a stored structure shares its plans.
  for (const auto& other : entries_)
    if (other.key == key) {
      e.plans = other.plans;
      break;
    }
  entries_.push_back(std::move(e));
  return ok_status();
}

Result<std::vector<std::string>> InMemoryAssemblyStore::plans_of(std::string_view name) const {
  const auto* e = entry(name);
  if (!e) return Result<std::vector<std::string>>::failure(no_such(name));
  return e->plans;
}

}  // namespace werkbank::assembly
