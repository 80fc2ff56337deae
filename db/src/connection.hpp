#pragma once
// Database::Impl: one connection to a backend (the embedded SQLite file, or a PostgreSQL
// server) with its prepared-statement cache, and the translation of the backends' failures
// into one-line messages for the person.
//
// The SQL the database runs is written once, with `?` (or `?N`) placeholders; the
// PostgreSQL connection numbers them `$N` when it prepares a statement. Every statement is
// a string literal of db/src; values only ever travel as bound parameters. No SQLite or
// libpq type appears outside sqlite_connection.cpp and postgresql_connection.cpp.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "werkbank/db/database.hpp"

namespace werkbank::db {

namespace detail {

enum class Dialect { sqlite, postgresql };

// What went wrong, as far as a caller can do something about it.
enum class FailureKind {
  not_a_database,   // the file is not an SQLite database
  corrupt,          // the file is damaged
  busy,             // another process held a lock for longer than the timeout
  cannot_open,      // the file (or the server) could not be opened
  read_only,        // a write on a database opened read-only (or a read-only file)
  disk_full,        // no space left
  write_failed,     // a write to the file failed (an I/O error: a full disk or a file size limit
                    // reaches SQLite so, describe_failure looks which)
  duplicate,        // a unique key (name, id) is taken: another writer was first
  retry,            // serialization failure or deadlock: run the transaction again
  connection_lost,  // the server went away (restarted, network)
  other,
};

// Thrown by a Connection or Query; caught by detail::guarded and turned into an Error.
class BackendError : public std::runtime_error {
 public:
  BackendError(FailureKind kind, const std::string& what) : std::runtime_error(what), kind(kind) {}
  FailureKind kind;
};

class Query;

// One value of the current row of a Query (SQLiteCpp's Column, for either backend).
class Column {
 public:
  Column(Query& query, int index) : query_(query), index_(index) {}
  std::int64_t getInt64() const;
  int getInt() const { return static_cast<int>(getInt64()); }
  double getDouble() const;
  std::string getString() const;
  bool isNull() const;

 private:
  Query& query_;
  int index_;
};

// A prepared statement. bind() indices start at 1; getColumn() at 0.
class Query {
 public:
  virtual ~Query() = default;
  virtual void bind(int index, std::int64_t value) = 0;
  void bind(int index, int value) { bind(index, static_cast<std::int64_t>(value)); }
  virtual void bind(int index, double value) = 0;
  virtual void bind(int index, const std::string& value) = 0;
  virtual void bind(int index) = 0;  // NULL
  // Runs the statement (the first call) and moves to the next row; false when there is none.
  virtual bool executeStep() = 0;
  // Runs a statement that returns no rows; the number of rows it changed.
  virtual int exec() = 0;
  // Back to before the first executeStep, bindings kept until the next statement() call.
  virtual void reset() = 0;
  Column getColumn(int index) { return Column(*this, index); }

  virtual std::int64_t column_int64(int index) = 0;
  virtual double column_double(int index) = 0;
  virtual std::string column_text(int index) = 0;
  virtual bool column_null(int index) = 0;
};

inline std::int64_t Column::getInt64() const { return query_.column_int64(index_); }
inline double Column::getDouble() const { return query_.column_double(index_); }
inline std::string Column::getString() const { return query_.column_text(index_); }
inline bool Column::isNull() const { return query_.column_null(index_); }

class Connection {
 public:
  virtual ~Connection() = default;
  virtual Dialect dialect() const = 0;
  // Runs SQL without parameters (transaction control, migrations), possibly several
  // statements.
  virtual void exec(const std::string& sql) = 0;
  // A prepared statement for `text` (a string literal: cached by its address), reset and
  // with its bindings cleared.
  virtual Query& statement(const char* text) = 0;
  // Starts the outermost write transaction: SQLite takes the write lock up front (BEGIN
  // IMMEDIATE); PostgreSQL begins a read-committed transaction.
  virtual void begin_write() = 0;
  // PostgreSQL: whether the server connection is gone, and a new attempt to connect
  // (prepared statements are prepared again). SQLite never loses its file.
  virtual bool lost() const { return false; }
  virtual void reconnect() {}
};

}  // namespace detail

struct Database::Impl {
  std::filesystem::path path;  // the file, or the PostgreSQL URI; empty in memory
  OpenOptions options;
  std::unique_ptr<detail::Connection> sql;
  int version = 0;
  int depth = 0;      // open transactions and savepoints
  std::string bench;  // the workbench written into session and event rows
  // What the last failure was (set by describe_failure): in_transaction runs a transaction
  // again when another writer took the same key first or the server connection was lost.
  mutable std::optional<detail::FailureKind> last_failure;

  detail::Query& statement(const char* text) { return sql->statement(text); }
  detail::Dialect dialect() const { return sql->dialect(); }
  std::string display_name() const;
};

namespace detail {

// "PATH is not an SQLite database …", "PATH is corrupt …", "PATH stayed busy …".
Error describe_failure(const Database::Impl& impl, const BackendError& e, std::string_view doing);
inline bool is_busy(const BackendError& e) { return e.kind == FailureKind::busy; }

// Runs `body` (returning a Result) and turns the backends' and the JSON library's exceptions
// into an error naming the database and what was being done.
template <typename Body>
auto guarded(const Database::Impl& impl, std::string_view doing, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const BackendError& e) {
    return describe_failure(impl, e, doing);
  } catch (const std::exception& e) {
    return Error{impl.display_name() + ": " + std::string(doing) + ": " + e.what()};
  }
}

// Checks that `text` is valid UTF-8 (what the export's JSON needs); the error names `what`
// and the byte offset.
Status check_utf8(std::string_view text, std::string_view what);

std::string now_utc();

// The backends. Each throws BackendError when it cannot connect; schema set-up is
// Database::open's (configure_sqlite / configure_postgresql below).
struct SqliteOpen {
  std::string file;  // ":memory:" for a private in-memory database
  bool read_only = false;
  bool create = false;
  int busy_timeout_ms = 5000;
  bool uri = false;  // `file` is an SQLite URI ("file:PATH?immutable=1")
};
std::unique_ptr<Connection> open_sqlite(const SqliteOpen& how);
// Whether `location` names a PostgreSQL server ("postgresql://…" or "postgres://…").
bool is_postgresql_uri(std::string_view location);
std::unique_ptr<Connection> open_postgresql(const std::string& uri, int connect_timeout_ms);

// PostgreSQL: takes a transaction-level advisory lock on `key` (a canonical key), so that
// two benches storing the same structure at once store it once. SQLite: nothing (its write
// transactions hold the one write lock already).
void lock_key(Database::Impl& impl, std::string_view key);

// Checks the header and migrates the schema of a freshly opened connection.
Status configure_sqlite(Database::Impl& impl, bool in_memory);
Status configure_postgresql(Database::Impl& impl);

}  // namespace detail
}  // namespace werkbank::db
