#pragma once
// The db tests on both backends: a fresh SQLite file, or a fresh database on the PostgreSQL
// server named by WERKBANK_TEST_POSTGRES_URI (scripts/test.sh starts a throwaway cluster and
// sets it). Without that variable the PostgreSQL cases are skipped with a message.
#include <gtest/gtest.h>
#include <libpq-fe.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <string>

#include "db_test_support.hpp"

namespace werkbank::db::testing_support {

enum class Backend { sqlite, postgresql };

inline std::string backend_name(const ::testing::TestParamInfo<Backend>& info) {
  return info.param == Backend::sqlite ? "SQLite" : "PostgreSQL";
}

inline std::string server_uri() {
  const char* uri = std::getenv("WERKBANK_TEST_POSTGRES_URI");
  return uri ? uri : "";
}

// Runs one statement on the server's maintenance database; "" or the error.
inline std::string server_sql(const std::string& uri, const std::string& sql) {
  PGconn* conn = PQconnectdb(uri.c_str());
  std::string error;
  if (PQstatus(conn) != CONNECTION_OK) {
    error = PQerrorMessage(conn);
  } else {
    PGresult* r = PQexec(conn, sql.c_str());
    if (PQresultStatus(r) != PGRES_COMMAND_OK && PQresultStatus(r) != PGRES_TUPLES_OK)
      error = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(conn);
  return error;
}

// `uri` with its database name replaced by `name` (postgresql://U@H:P/NAME).
inline std::string with_database_name(const std::string& uri, const std::string& name) {
  const auto query = uri.find('?');
  const std::string base = uri.substr(0, query);
  const auto slash = base.find('/', base.find("://") + 3);
  return base.substr(0, slash) + "/" + name + (query == std::string::npos ? "" : uri.substr(query));
}

// One fresh database for one test: a file in a temporary folder, or a database created on
// the server (and dropped afterwards). location() is what `--db` takes.
class FreshDatabase {
 public:
  explicit FreshDatabase(Backend backend) : backend_(backend) {
    static std::atomic<int> counter{0};
    const int n = counter++;
    if (backend_ == Backend::sqlite) {
      location_ = (folder_ / ("test-" + std::to_string(n) + ".db")).string();
      return;
    }
    const std::string uri = server_uri();
    if (uri.empty()) return;
    name_ = "werkbank_test_" + std::to_string(::getpid()) + "_" + std::to_string(n);
    error_ = server_sql(uri, "CREATE DATABASE " + name_);
    location_ = with_database_name(uri, name_);
  }
  ~FreshDatabase() {
    if (!name_.empty())
      server_sql(server_uri(), "DROP DATABASE IF EXISTS " + name_ + " WITH (FORCE)");
  }
  FreshDatabase(const FreshDatabase&) = delete;
  FreshDatabase& operator=(const FreshDatabase&) = delete;

  // Empty when the backend is not there (the test skips).
  const std::string& location() const { return location_; }
  const std::string& error() const { return error_; }
  const TempFolder& folder() const { return folder_; }

 private:
  Backend backend_;
  TempFolder folder_;
  std::string location_, name_, error_;
};

// In a TEST_P: a fresh database of the test's backend, or GTEST_SKIP with the reason.
#define WERKBANK_FRESH_DATABASE(variable)                                                    \
  ::werkbank::db::testing_support::FreshDatabase variable(GetParam());                       \
  if (variable.location().empty())                                                           \
    GTEST_SKIP() << "no PostgreSQL server: set WERKBANK_TEST_POSTGRES_URI (scripts/test.sh " \
                    "starts one) to run the PostgreSQL cases";                               \
  ASSERT_EQ(variable.error(), "") << "cannot create a test database on the server"

}  // namespace werkbank::db::testing_support
