#pragma once
// The database schema as a list of forward migrations per backend: migrations()[i] turns a
// database of schema version i into version i + 1 (SQLite: PRAGMA user_version; PostgreSQL:
// the table werkbank_schema). Both lists have the same length and the same tables and
// columns at each version. A released migration is never edited; a change of the schema is
// a new entry at the end of both.

#include <string_view>
#include <vector>

namespace werkbank::db::detail {

// PRAGMA application_id of a werkbank database: "wrkb" in ASCII.
inline constexpr int kApplicationId = 0x77726b62;

const std::vector<std::string_view>& sqlite_migrations();
const std::vector<std::string_view>& postgresql_migrations();

}  // namespace werkbank::db::detail
