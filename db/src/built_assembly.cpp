#include "werkbank/db/built_assembly.hpp"

#include <ostream>

#include "werkbank/db/commands.hpp"

namespace werkbank::db {
namespace {

// Stores `notation` named "airplane" (or "demo airplane #ID" when that name is taken) and
// logs the session's final scene; the name, or nullopt after printing why not.
std::optional<std::string> store_named(const BuiltAssembly& built,
                                       const std::filesystem::path& file,
                                       const std::string& notation, const char* note,
                                       std::ostream& out) {
  auto opened = Database::open(file);
  if (!opened) return out << opened.error().message << "\n", std::nullopt;
  Database& database = opened.value();
  out << "What the session built: " << notation << note << "\n";
  auto added = database.add_assembly(notation, Source::process);
  if (!added) return out << added.error().message << "\n", std::nullopt;
  out << (added->inserted ? "Stored as assembly #" : "Already stored as assembly #") << added->id
      << ".\n";
  std::string name = "airplane";
  if (auto named = database.name_assembly(added->id, name); !named) {
    out << named.error().message << "\n";
    name = "demo airplane #" + std::to_string(added->id);
    if (auto again = database.name_assembly(added->id, name); !again)
      return out << again.error().message << "\n", std::nullopt;
  }
  out << "Named \"" << name << "\" (\"This is the " << name << "\", thesis p. 135).\n";
  if (built.scene) {
    auto session = database.begin_session("werkbank demo");
    if (session && database.append_event(*session, 0.0,
                                         "{\"event\":\"scene\",\"scene\":" + *built.scene + "}"))
      out << "The session's final scene is logged as session #" << *session << ".\n";
  }
  return name;
}

}  // namespace

std::optional<KeptAssembly> keep_built_assembly(const BuiltAssembly& built, std::ostream& out) {
  const auto file = built.database.empty() ? Database::default_path() : built.database;
  const std::string notation =
      built.notation.value_or("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))");
  out << "The database file: " << file.string()
      << (built.database.empty() ? " (the default, XDG data folder)" : " (--db)") << ".\n";
  const auto name = store_named(built, file, notation,
                                built.notation ? "" : " (Fig. 2.5; no session ran before)", out);
  if (!name) return std::nullopt;
  auto reopened = Database::open(file);
  if (!reopened) return out << reopened.error().message << "\n", std::nullopt;
  Database& database = reopened.value();
  auto record = database.resolve(*name);
  if (!record) return out << record.error().message << "\n", std::nullopt;
  out << "\nRead back by name (\"" << *name << "\"):\n";
  print_record(database, *record, out);
  auto by_structure = database.find_by_structure(notation);
  if (by_structure && *by_structure)
    out << "Found by structure (canonical liaison-graph key) as well: #" << (*by_structure)->id
        << ".\n";
  if (auto count = database.assembly_count(); count)
    out << "The database holds " << *count << " assemblies.\n";
  return KeptAssembly{*name, record->id};
}

}  // namespace werkbank::db
