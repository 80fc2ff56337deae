// AssemblyNames over memory and over the assembly database.
#include "werkbank/dialog/names.hpp"

#include <algorithm>
#include <cctype>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::dialog {

std::string structure_key(const std::string& notation) {
  auto parsed = assembly::parse_assembly(notation);
  if (!parsed) return "";
  return assembly::LiaisonGraph::from_assembly(*parsed).canonical_key();
}

namespace {
std::string fold(const std::string& name) { return db::fold_name(name); }
}  // namespace

MemoryNames::Entry* MemoryNames::find(const std::string& name) {
  for (auto& e : entries_)
    for (const auto& n : e.names)
      if (fold(n) == fold(name)) return &e;
  return nullptr;
}

std::vector<std::string> MemoryNames::names() {
  std::vector<std::string> all;
  for (const auto& e : entries_) all.insert(all.end(), e.names.begin(), e.names.end());
  return all;
}

std::optional<std::string> MemoryNames::name_of(const std::string& notation) {
  const std::string key = structure_key(notation);
  if (key.empty()) return std::nullopt;
  for (const auto& e : entries_)
    if (e.key == key && !e.names.empty()) return e.names.front();
  return std::nullopt;
}

std::optional<std::string> MemoryNames::notation_of(const std::string& name) {
  if (auto* e = find(name)) return e->notation;
  return std::nullopt;
}

Status MemoryNames::give_name(const std::string& notation, const std::string& name) {
  std::string trimmed = name;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back())))
    trimmed.pop_back();
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.front())))
    trimmed.erase(trimmed.begin());
  if (trimmed.empty()) return Status::failure("a name must not be empty");
  const std::string key = structure_key(notation);
  if (key.empty()) return Status::failure("not an assembly: " + notation);
  if (auto* holder = find(trimmed); holder && holder->key != key)
    return Status::failure("the name \"" + trimmed + "\" is already given to " + holder->notation);
  auto it =
      std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) {
    entries_.push_back({notation, key, {}, {}});
    it = entries_.end() - 1;
  }
  if (std::none_of(it->names.begin(), it->names.end(),
                   [&](const std::string& n) { return fold(n) == fold(trimmed); }))
    it->names.push_back(trimmed);
  return ok_status();
}

std::optional<std::string> MemoryNames::plan_of(const std::string& name) {
  if (auto* e = find(name); e && !e->plan.empty()) return e->plan;
  return std::nullopt;
}

Status MemoryNames::add_plan(const std::string& name, const std::string& plan_text) {
  auto* e = find(name);
  if (!e) return Status::failure("no assembly is called \"" + name + "\"");
  e->plan = plan_text;
  return ok_status();
}

std::vector<std::string> DatabaseNames::names() {
  std::vector<std::string> all;
  auto listed = database_.list_assemblies();
  if (!listed) return all;
  for (const auto& a : *listed) all.insert(all.end(), a.names.begin(), a.names.end());
  return all;
}

std::optional<std::string> DatabaseNames::name_of(const std::string& notation) {
  if (auto it = name_cache_.find(notation); it != name_cache_.end()) return it->second;
  std::optional<std::string> name;
  auto found = database_.find_by_structure(notation);
  if (found && found->has_value() && !(*found)->names.empty()) name = (*found)->names.front();
  name_cache_[notation] = name;
  return name;
}

std::optional<std::string> DatabaseNames::notation_of(const std::string& name) {
  auto found = database_.find_by_name(name);
  if (!found || !found->has_value()) return std::nullopt;
  return (*found)->notation;
}

Status DatabaseNames::give_name(const std::string& notation, const std::string& name) {
  name_cache_.clear();
  auto added = database_.add_assembly({.notation = notation,
                                       .source = db::Source::process,
                                       .recorded_at = {},
                                       .store_subassemblies = true});
  if (!added) return Status::failure(added.error().message);
  return database_.name_assembly(added->id, name);
}

std::optional<std::string> DatabaseNames::plan_of(const std::string& name) {
  auto found = database_.find_by_name(name);
  if (!found || !found->has_value()) return std::nullopt;
  auto plans = database_.plans_of((*found)->id);
  if (!plans || plans->empty()) return std::nullopt;
  return plans->front().steps;
}

}  // namespace werkbank::dialog
