#pragma once
// The database schema as a list of forward migrations: migrations()[i] turns a database of
// schema version i into version i + 1 (PRAGMA user_version). A released migration is never
// edited; a change of the schema is a new entry at the end.

#include <string_view>
#include <vector>

namespace werkbank::db::detail {

// PRAGMA application_id of a werkbank database: "wrkb" in ASCII.
inline constexpr int kApplicationId = 0x77726b62;

const std::vector<std::string_view>& migrations();

}  // namespace werkbank::db::detail
