#pragma once
// The demo's database section: what a session built is stored in the database a new user
// gets, named, and read back through a fresh connection, as `take the airplane` tomorrow
// would.
//
//   auto kept = keep_built_assembly({"", "(bolt#1 bar3 cube#1)", std::nullopt}, std::cout);
//   // kept->name == "airplane" (or "demo airplane #ID" when that name is taken)

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "werkbank/db/database.hpp"

namespace werkbank::db {

struct BuiltAssembly {
  std::filesystem::path database;       // empty: Database::default_path()
  std::optional<std::string> notation;  // what the session built; none: Fig. 2.5's assembly
  std::optional<std::string> scene;     // the session's final scene (JSON), logged when given
};

struct KeptAssembly {
  std::string name;
  AssemblyId id = 0;
};

// Stores, names and reads back `built`, saying so on `out`; nullopt after printing why not.
std::optional<KeptAssembly> keep_built_assembly(const BuiltAssembly& built, std::ostream& out);

}  // namespace werkbank::db
