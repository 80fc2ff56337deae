// The embedded backend: one SQLite file (SQLiteCpp), WAL journal, busy timeout, the
// schema version in PRAGMA user_version.
#include <SQLiteCpp/SQLiteCpp.h>
#include <sqlite3.h>

#include <unordered_map>

#include "connection.hpp"
#include "schema.hpp"

namespace werkbank::db::detail {

namespace {

FailureKind kind_of(const SQLite::Exception& e) {
  switch (e.getErrorCode()) {
    case SQLITE_NOTADB:
      return FailureKind::not_a_database;
    case SQLITE_CORRUPT:
      return FailureKind::corrupt;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return FailureKind::busy;
    case SQLITE_CANTOPEN:
      return FailureKind::cannot_open;
    case SQLITE_READONLY:
      return FailureKind::read_only;
    case SQLITE_FULL:
      return FailureKind::disk_full;
    case SQLITE_IOERR:
      switch (e.getExtendedErrorCode()) {
        case SQLITE_IOERR_WRITE:
        case SQLITE_IOERR_FSYNC:
        case SQLITE_IOERR_TRUNCATE:
        case SQLITE_IOERR_SHMSIZE:
          return FailureKind::write_failed;
        default:
          return FailureKind::other;
      }
    case SQLITE_CONSTRAINT:
      return e.getExtendedErrorCode() == SQLITE_CONSTRAINT_PRIMARYKEY ||
                     e.getExtendedErrorCode() == SQLITE_CONSTRAINT_UNIQUE
                 ? FailureKind::duplicate
                 : FailureKind::other;
    default:
      return FailureKind::other;
  }
}

[[noreturn]] void rethrow(const SQLite::Exception& e) { throw BackendError(kind_of(e), e.what()); }

class SqliteQuery final : public Query {
 public:
  SqliteQuery(SQLite::Database& db, const char* text) try : statement_(db, text) {
  } catch (const SQLite::Exception& e) {
    rethrow(e);
  }

  void bind(int index, std::int64_t value) override {
    call([&] { statement_.bind(index, static_cast<int64_t>(value)); });
  }
  void bind(int index, double value) override {
    call([&] { statement_.bind(index, value); });
  }
  void bind(int index, const std::string& value) override {
    call([&] { statement_.bind(index, value); });
  }
  void bind(int index) override {
    call([&] { statement_.bind(index); });
  }
  bool executeStep() override {
    bool row = false;
    call([&] { row = statement_.executeStep(); });
    return row;
  }
  int exec() override {
    int changed = 0;
    call([&] { changed = statement_.exec(); });
    return changed;
  }
  void reset() override {
    call([&] { statement_.reset(); });
  }
  void clear() {
    call([&] {
      statement_.reset();
      statement_.clearBindings();
    });
  }
  std::int64_t column_int64(int index) override { return statement_.getColumn(index).getInt64(); }
  double column_double(int index) override { return statement_.getColumn(index).getDouble(); }
  std::string column_text(int index) override { return statement_.getColumn(index).getString(); }
  bool column_null(int index) override { return statement_.getColumn(index).isNull(); }

 private:
  template <typename F>
  void call(F&& f) {
    try {
      f();
    } catch (const SQLite::Exception& e) {
      rethrow(e);
    }
  }
  SQLite::Statement statement_;
};

class SqliteConnection final : public Connection {
 public:
  explicit SqliteConnection(std::unique_ptr<SQLite::Database> db) : db_(std::move(db)) {}
  ~SqliteConnection() override { statements_.clear(); }  // statements before the connection

  Dialect dialect() const override { return Dialect::sqlite; }
  void exec(const std::string& sql) override {
    try {
      db_->exec(sql);
    } catch (const SQLite::Exception& e) {
      rethrow(e);
    }
  }
  Query& statement(const char* text) override {
    auto& slot = statements_[text];
    if (!slot)
      slot = std::make_unique<SqliteQuery>(*db_, text);
    else
      slot->clear();
    return *slot;
  }
  void begin_write() override { statement("BEGIN IMMEDIATE").exec(); }

 private:
  std::unique_ptr<SQLite::Database> db_;
  std::unordered_map<const char*, std::unique_ptr<SqliteQuery>> statements_;
};

int pragma_int(Connection& sql, const char* pragma) {
  auto& q = sql.statement(pragma);
  const int value = q.executeStep() ? q.getColumn(0).getInt() : 0;
  q.reset();
  return value;
}

// Brings the schema forward, one migration per transaction. Another process may be doing
// the same: the version is read again under the write lock.
Status migrate(Database::Impl& impl) {
  const auto& steps = sqlite_migrations();
  const int target = static_cast<int>(steps.size());
  while (impl.version < target) {
    if (impl.options.read_only)
      return Status::failure(
          impl.display_name() + " has schema version " + std::to_string(impl.version) +
          ", older than this werkbank's (" + std::to_string(target) +
          "), and was opened read-only; open it once with a command that writes (e.g. "
          "`werkbank db init --db " +
          impl.display_name() + "`) to bring it up to date");
    for (int attempt = 0;; ++attempt) {
      try {
        impl.sql->exec("BEGIN IMMEDIATE");
        break;
      } catch (const BackendError& e) {
        if (!is_busy(e) || attempt >= impl.options.busy_retries)
          return describe_failure(impl, e, "migrating the schema");
      }
    }
    try {
      const int current = pragma_int(*impl.sql, "PRAGMA user_version");
      if (current == impl.version) {
        impl.sql->exec(std::string(steps[static_cast<std::size_t>(current)]));
        impl.sql->exec("PRAGMA user_version = " + std::to_string(current + 1));
      }
      impl.sql->exec("COMMIT");
      impl.version = current == impl.version ? current + 1 : current;
    } catch (const BackendError& e) {
      try {
        impl.sql->exec("ROLLBACK");
      } catch (const BackendError&) {
      }
      return describe_failure(
          impl, e, "migrating the schema to version " + std::to_string(impl.version + 1));
    }
  }
  return ok_status();
}

}  // namespace

std::unique_ptr<Connection> open_sqlite(const SqliteOpen& how) {
  int flags = how.read_only ? SQLite::OPEN_READONLY : SQLite::OPEN_READWRITE;
  if (how.create && !how.read_only) flags |= SQLite::OPEN_CREATE;
  if (how.file == ":memory:") flags |= SQLite::OPEN_MEMORY;
  if (how.uri) flags |= SQLite::OPEN_URI;
  try {
    return std::make_unique<SqliteConnection>(
        std::make_unique<SQLite::Database>(how.file, flags, how.busy_timeout_ms));
  } catch (const SQLite::Exception& e) {
    rethrow(e);
  }
}

Status configure_sqlite(Database::Impl& impl, bool in_memory) {
  // One statement, so one snapshot: another process may be creating the schema right now,
  // and its tables and its version must be seen together.
  auto& header = impl.sql->statement(
      "SELECT (SELECT user_version FROM pragma_user_version), "
      "(SELECT application_id FROM pragma_application_id), "
      "(SELECT count(*) FROM sqlite_schema)");
  header.executeStep();
  impl.version = header.getColumn(0).getInt();
  const int application = header.getColumn(1).getInt();
  const int objects = header.getColumn(2).getInt();
  header.reset();
  const int supported = Database::schema_version_supported();
  if (impl.version > supported)
    return Status::failure(impl.display_name() + " has schema version " +
                           std::to_string(impl.version) + ", newer than this werkbank knows (" +
                           std::to_string(supported) +
                           "); it was left untouched — use a newer werkbank to open it");
  if (application != 0 && application != kApplicationId)
    return Status::failure(
        impl.display_name() + " is an SQLite database of another program (application id " +
        std::to_string(application) + "), not a werkbank database; it was left untouched");
  if (impl.version == 0 && objects > 0)
    return Status::failure(impl.display_name() +
                           " is an SQLite database, but not a werkbank database (it has tables "
                           "and no werkbank schema version); it was left untouched");
  impl.sql->exec("PRAGMA foreign_keys = ON");
  if (!in_memory && !impl.options.read_only) {
    auto& mode = impl.sql->statement("PRAGMA journal_mode = WAL");
    const std::string kept = mode.executeStep() ? mode.getColumn(0).getString() : "";
    mode.reset();
    if (kept != "wal")
      return Status::failure(impl.display_name() +
                             ": cannot switch to the WAL journal (SQLite kept '" + kept + "')");
    // In WAL mode NORMAL keeps every committed transaction through a crash of the process;
    // only a power loss may cost the last transactions (never the file's integrity).
    impl.sql->exec("PRAGMA synchronous = NORMAL");
  }
  return migrate(impl);
}

}  // namespace werkbank::db::detail
