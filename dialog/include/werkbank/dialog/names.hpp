#pragma once
// What the dialog needs from the assembly database (thesis p. 135: "The names given to
// assemblies are stored together with the structural descriptions ... in the assembly
// database"): names by structure, structures by name, naming, and plans.
//
// The dialog talks to this small interface so that it can be tested without SQLite;
// DatabaseNames adapts db::Database to it, MemoryNames keeps everything in memory.
// Structures are compared by the canonical key of their liaison graph, so a freshly built
// copy of the stored "propeller" is found as "the propeller" too.
//
//   auto db = db::Database::open(path);
//   DatabaseNames names(*db);
//   names.name_of("(red-round-bolt wood-bar3 yellow-cube)");   // "propeller"

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::db {
class Database;
}

namespace werkbank::dialog {

class AssemblyNames {
 public:
  virtual ~AssemblyNames() = default;
  // Every name, as given.
  virtual std::vector<std::string> names() = 0;
  // The first name of the stored assembly with the same structure as `notation`, if any.
  virtual std::optional<std::string> name_of(const std::string& notation) = 0;
  // The notation stored under `name` (compared regardless of case).
  virtual std::optional<std::string> notation_of(const std::string& name) = 0;
  // Stores the assembly (if its structure is new) and gives it the name. Errors: a name
  // another assembly has, an empty name, a database that cannot be written.
  virtual Status give_name(const std::string& notation, const std::string& name) = 0;
  // The text of the first stored plan of the assembly called `name`, if any.
  virtual std::optional<std::string> plan_of(const std::string& name) = 0;
};

// The canonical key of an assembly's liaison graph, or "" when the notation does not parse.
std::string structure_key(const std::string& notation);

// Names kept in memory (tests; a dialog without a database file).
class MemoryNames final : public AssemblyNames {
 public:
  std::vector<std::string> names() override;
  std::optional<std::string> name_of(const std::string& notation) override;
  std::optional<std::string> notation_of(const std::string& name) override;
  Status give_name(const std::string& notation, const std::string& name) override;
  std::optional<std::string> plan_of(const std::string& name) override;
  // Stores a plan for the assembly called `name` (which must exist).
  Status add_plan(const std::string& name, const std::string& plan_text);

 private:
  struct Entry {
    std::string notation, key;
    std::vector<std::string> names;
    std::string plan;
  };
  Entry* find(const std::string& name);
  std::vector<Entry> entries_;
};

// The assembly database (db/) seen through AssemblyNames. The database must outlive it.
class DatabaseNames final : public AssemblyNames {
 public:
  explicit DatabaseNames(db::Database& database) : database_(database) {}
  std::vector<std::string> names() override;
  std::optional<std::string> name_of(const std::string& notation) override;
  std::optional<std::string> notation_of(const std::string& name) override;
  Status give_name(const std::string& notation, const std::string& name) override;
  std::optional<std::string> plan_of(const std::string& name) override;

 private:
  db::Database& database_;
  std::map<std::string, std::optional<std::string>> name_cache_;  // notation -> name
};

}  // namespace werkbank::dialog
