// The server backend: one libpq connection to PostgreSQL. Statements are prepared once per
// connection (again after a reconnect) with their `?` placeholders numbered `$1, $2 …`;
// values travel as text parameters, results come back as text.
#include <libpq-fe.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <unordered_map>
#include <vector>

#include "connection.hpp"
#include "schema.hpp"

namespace werkbank::db::detail {

namespace {

FailureKind kind_of_state(const char* sqlstate) {
  const std::string_view state = sqlstate ? sqlstate : "";
  if (state == "23505") return FailureKind::duplicate;
  if (state == "40001" || state == "40P01") return FailureKind::retry;
  if (state == "53100") return FailureKind::disk_full;
  if (state == "25006") return FailureKind::read_only;
  if (state.substr(0, 2) == "08" || state == "57P01" || state == "57P02" || state == "57P03")
    return FailureKind::connection_lost;
  return FailureKind::other;
}

std::string first_line(const char* text) {
  std::string line = text ? text : "";
  while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
  if (const auto cut = line.find('\n'); cut != std::string::npos) line.resize(cut);
  return line;
}

// `?` -> `$n` (numbered from 1 in order), `?N` -> `$N`. The statements are db/src's own
// literals, which hold no `?` inside quotes.
std::string number_placeholders(const char* text) {
  std::string out;
  int next = 0;
  for (const char* p = text; *p; ++p) {
    if (*p != '?') {
      out += *p;
      continue;
    }
    if (p[1] >= '0' && p[1] <= '9') {
      out += '$';
      while (p[1] >= '0' && p[1] <= '9') out += *++p;
    } else {
      out += '$' + std::to_string(++next);
    }
  }
  return out;
}

class PgConnection;

class PgQuery final : public Query {
 public:
  PgQuery(PgConnection& connection, const char* text, std::string name)
      : connection_(connection), text_(number_placeholders(text)), name_(std::move(name)) {}
  ~PgQuery() override { clear_result(); }

  void bind(int index, std::int64_t value) override { set(index, std::to_string(value)); }
  void bind(int index, double value) override {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    set(index, buffer);
  }
  void bind(int index, const std::string& value) override { set(index, value); }
  void bind(int index) override { set(index, std::nullopt); }
  bool executeStep() override {
    if (!result_) run();
    ++row_;
    return row_ < PQntuples(result_);
  }
  int exec() override {
    run();
    const char* changed = PQcmdTuples(result_);
    const int n = (changed && *changed) ? std::atoi(changed) : 0;
    clear_result();
    return n;
  }
  void reset() override { clear_result(); }
  void clear() {
    clear_result();
    parameters_.clear();
  }
  std::int64_t column_int64(int index) override {
    const std::string text = column_text(index);
    std::int64_t value = 0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
  }
  double column_double(int index) override { return std::strtod(cell(index), nullptr); }
  std::string column_text(int index) override { return cell(index); }
  bool column_null(int index) override { return PQgetisnull(result_, row_, index) != 0; }

  int prepared_generation = -1;  // the connection's generation it was prepared in

 private:
  const char* cell(int index) {
    if (!result_ || row_ < 0 || row_ >= PQntuples(result_) || index >= PQnfields(result_))
      throw BackendError(FailureKind::other, "no such row or column");
    return PQgetvalue(result_, row_, index);
  }
  void set(int index, std::optional<std::string> value) {
    if (index < 1) throw BackendError(FailureKind::other, "parameter index must be >= 1");
    if (parameters_.size() < static_cast<std::size_t>(index)) parameters_.resize(index);
    parameters_[static_cast<std::size_t>(index) - 1] = std::move(value);
  }
  void clear_result() {
    if (result_) PQclear(result_);
    result_ = nullptr;
    row_ = -1;
  }
  void run();

  PgConnection& connection_;
  std::string text_;
  std::string name_;
  std::vector<std::optional<std::string>> parameters_;
  PGresult* result_ = nullptr;
  int row_ = -1;
};

void ignore_notice(void*, const char*) {}

class PgConnection final : public Connection {
 public:
  PgConnection(PGconn* conn, std::string uri) : conn_(conn), uri_(std::move(uri)) {
    PQsetNoticeProcessor(conn_, ignore_notice, nullptr);
  }
  ~PgConnection() override {
    statements_.clear();
    PQfinish(conn_);
  }

  Dialect dialect() const override { return Dialect::postgresql; }

  void exec(const std::string& sql) override {
    PGresult* result = PQexec(conn_, sql.c_str());
    check(result);
    PQclear(result);
  }

  Query& statement(const char* text) override {
    // Between transactions a lost connection is taken up again before the next statement.
    if (lost() && PQtransactionStatus(conn_) != PQTRANS_INTRANS) reconnect();
    auto& slot = statements_[text];
    if (!slot)
      slot = std::make_unique<PgQuery>(*this, text, "w" + std::to_string(statements_.size()));
    else
      slot->clear();
    return *slot;
  }

  void begin_write() override { exec("BEGIN"); }

  bool lost() const override { return PQstatus(conn_) != CONNECTION_OK; }

  void reconnect() override {
    PQreset(conn_);
    if (PQstatus(conn_) != CONNECTION_OK)
      throw BackendError(FailureKind::connection_lost,
                         "cannot reconnect: " + first_line(PQerrorMessage(conn_)));
    PQsetNoticeProcessor(conn_, ignore_notice, nullptr);
    ++generation_;  // every statement is prepared again
  }

  // Throws unless `result` is a success; frees it when throwing.
  void check(PGresult* result) {
    const ExecStatusType status = result ? PQresultStatus(result) : PGRES_FATAL_ERROR;
    if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return;
    const std::string message =
        first_line(result ? PQresultErrorMessage(result) : PQerrorMessage(conn_));
    FailureKind kind =
        kind_of_state(result ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr);
    if (lost()) kind = FailureKind::connection_lost;
    if (result) PQclear(result);
    throw BackendError(kind, message.empty() ? std::string("no answer from the server") : message);
  }

  PGconn* raw() { return conn_; }
  int generation() const { return generation_; }

 private:
  PGconn* conn_;
  std::string uri_;
  int generation_ = 0;
  std::unordered_map<const char*, std::unique_ptr<PgQuery>> statements_;
};

void PgQuery::run() {
  clear_result();
  PGconn* conn = connection_.raw();
  if (prepared_generation != connection_.generation()) {
    PGresult* prepared = PQprepare(conn, name_.c_str(), text_.c_str(), 0, nullptr);
    connection_.check(prepared);  // frees it when it throws
    PQclear(prepared);
    prepared_generation = connection_.generation();
  }
  std::vector<const char*> values;
  values.reserve(parameters_.size());
  for (const auto& p : parameters_) values.push_back(p ? p->c_str() : nullptr);
  PGresult* result = PQexecPrepared(conn, name_.c_str(), static_cast<int>(values.size()),
                                    values.data(), nullptr, nullptr, 0);
  connection_.check(result);
  result_ = result;
  row_ = -1;
}

// FNV-1a: the advisory lock number of a text (a canonical key).
std::int64_t lock_number(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return static_cast<std::int64_t>(h);
}

}  // namespace

bool is_postgresql_uri(std::string_view location) {
  return location.substr(0, 13) == "postgresql://" || location.substr(0, 11) == "postgres://";
}

std::unique_ptr<Connection> open_postgresql(const std::string& uri, int connect_timeout_ms) {
  char* parse_error = nullptr;
  PQconninfoOption* options = PQconninfoParse(uri.c_str(), &parse_error);
  if (!options) {
    const std::string why = first_line(parse_error);
    PQfreemem(parse_error);
    throw BackendError(FailureKind::cannot_open, "not a PostgreSQL connection URI: " + why);
  }
  bool has_password = false;
  for (PQconninfoOption* o = options; o->keyword; ++o)
    if (std::string_view(o->keyword) == "password" && o->val && *o->val) has_password = true;
  PQconninfoFree(options);
  if (has_password)
    throw BackendError(FailureKind::cannot_open,
                       "the URI holds a password; give it in PGPASSWORD or ~/.pgpass instead "
                       "(a password on the command line is visible to every user of the machine)");
  const std::string timeout = std::to_string(std::max(1, (connect_timeout_ms + 999) / 1000));
  const char* keywords[] = {"dbname", "connect_timeout", "application_name", nullptr};
  const char* values[] = {uri.c_str(), timeout.c_str(), "werkbank", nullptr};
  PGconn* conn = PQconnectdbParams(keywords, values, 1);
  if (!conn) throw BackendError(FailureKind::cannot_open, "out of memory");
  if (PQstatus(conn) != CONNECTION_OK) {
    const std::string why = first_line(PQerrorMessage(conn));
    PQfinish(conn);
    throw BackendError(FailureKind::cannot_open, why);
  }
  return std::make_unique<PgConnection>(conn, uri);
}

void lock_key(Database::Impl& impl, std::string_view key) {
  if (impl.dialect() != Dialect::postgresql) return;
  auto& q = impl.statement("SELECT pg_advisory_xact_lock(?)");
  q.bind(1, lock_number(key));
  q.executeStep();
  q.reset();
}

Status configure_postgresql(Database::Impl& impl) {
  const auto& steps = postgresql_migrations();
  const int target = static_cast<int>(steps.size());
  // One transaction for the check and every migration, under an advisory lock: benches
  // starting at once migrate one after the other, and the second finds the work done.
  auto& sql = *impl.sql;
  sql.exec("BEGIN");
  try {
    if (!impl.options.read_only) {
      auto& lock = sql.statement("SELECT pg_advisory_xact_lock(?)");
      lock.bind(1, static_cast<std::int64_t>(kApplicationId));
      lock.executeStep();
      lock.reset();
    }
    auto& has = sql.statement(
        "SELECT to_regclass('werkbank_schema') IS NOT NULL, (SELECT count(*) FROM "
        "pg_catalog.pg_tables WHERE schemaname = current_schema())");
    has.executeStep();
    const bool ours = has.getColumn(0).getString() == "t";
    const std::int64_t tables = has.getColumn(1).getInt64();
    has.reset();
    impl.version = 0;
    if (ours) {
      auto& version = sql.statement("SELECT version FROM werkbank_schema");
      if (version.executeStep()) impl.version = version.getColumn(0).getInt();
      version.reset();
    } else if (tables > 0) {
      sql.exec("ROLLBACK");
      return Status::failure(impl.display_name() +
                             " is a PostgreSQL database with tables of another program (no "
                             "werkbank_schema table); it was left untouched");
    }
    if (impl.version > target) {
      sql.exec("ROLLBACK");
      return Status::failure(impl.display_name() + " has schema version " +
                             std::to_string(impl.version) + ", newer than this werkbank knows (" +
                             std::to_string(target) +
                             "); it was left untouched — use a newer werkbank to open it");
    }
    if (impl.version < target && impl.options.read_only) {
      sql.exec("ROLLBACK");
      return Status::failure(impl.display_name() + " has schema version " +
                             std::to_string(impl.version) + ", older than this werkbank's (" +
                             std::to_string(target) +
                             "); open it once with a command that writes to bring it up to date");
    }
    while (impl.version < target) {
      sql.exec(std::string(steps[static_cast<std::size_t>(impl.version)]));
      ++impl.version;
      sql.exec("UPDATE werkbank_schema SET version = " + std::to_string(impl.version));
    }
    sql.exec("COMMIT");
  } catch (const BackendError& e) {
    try {
      sql.exec("ROLLBACK");
    } catch (const BackendError&) {
    }
    return describe_failure(impl, e, "migrating the schema");
  }
  if (impl.options.read_only) sql.exec("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY");
  return ok_status();
}

}  // namespace werkbank::db::detail
