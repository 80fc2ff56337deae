// The database's import (db/database.hpp, `werkbank db import`): into an empty in-memory
// database a JSON export imports completely or not at all; what was imported exports to a
// JSON that imports into a fresh database to the same export.
#include "../fuzz_target.hpp"
#include "werkbank/db/database.hpp"

using namespace werkbank;

WERKBANK_FUZZ_TARGET(db_import) {
  auto database = db::Database::open_in_memory();
  FUZZ_CHECK(database.ok());
  const std::string empty = database.value().export_json().value();
  if (!database.value().import_json(input)) {
    FUZZ_CHECK(database.value().export_json().value() == empty);
    return;
  }
  const std::string exported = database.value().export_json().value();
  auto fresh = db::Database::open_in_memory();
  FUZZ_CHECK(fresh.ok());
  FUZZ_CHECK(fresh.value().import_json(exported).ok());
  FUZZ_CHECK(fresh.value().export_json().value() == exported);
}
