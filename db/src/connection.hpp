#pragma once
// Database::Impl: the SQLite connection with its prepared-statement cache, and the
// translation of SQLite's exceptions into one-line messages for the person.

#include <SQLiteCpp/SQLiteCpp.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include "werkbank/db/database.hpp"

namespace werkbank::db {

struct Database::Impl {
  std::filesystem::path path;  // empty in memory
  OpenOptions options;
  std::unique_ptr<SQLite::Database> sql;
  int version = 0;
  int depth = 0;  // open transactions and savepoints
  std::unordered_map<const char*, std::unique_ptr<SQLite::Statement>> statements;

  // A prepared statement for `text` (a string literal: cached by its address), reset and
  // with its bindings cleared.
  SQLite::Statement& statement(const char* text);
  std::string display_name() const;
};

namespace detail {

// "PATH is not an SQLite database …", "PATH is corrupt …", "PATH stayed busy …".
Error describe_failure(const Database::Impl& impl, const SQLite::Exception& e,
                       std::string_view doing);
bool is_busy(const SQLite::Exception& e);

// Runs `body` (returning a Result) and turns SQLite's and the JSON library's exceptions into
// an error naming the file and what was being done.
template <typename Body>
auto guarded(const Database::Impl& impl, std::string_view doing, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const SQLite::Exception& e) {
    return describe_failure(impl, e, doing);
  } catch (const std::exception& e) {
    return Error{impl.display_name() + ": " + std::string(doing) + ": " + e.what()};
  }
}

// Checks that `text` is valid UTF-8 (what the export's JSON needs); the error names `what`
// and the byte offset.
Status check_utf8(std::string_view text, std::string_view what);

std::string now_utc();

}  // namespace detail
}  // namespace werkbank::db
