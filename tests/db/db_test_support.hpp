#pragma once
// Shared by the db tests: temporary files, raw SQLite access (to look at what the Database
// wrote, or to make files it must refuse), and generated distinct assemblies.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace werkbank::db::testing_support {

// A fresh folder for one test, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("werkbank_db_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// Runs SQL on a file directly (not through Database); returns the first column of the
// first row of the last statement, "" when none, or "error: …".
inline std::string raw_sql(const std::filesystem::path& file, const std::string& sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    return "error: open";
  }
  std::string result;
  const char* tail = sql.c_str();
  while (tail && *tail) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, tail, -1, &stmt, &tail) != SQLITE_OK) {
      result = std::string("error: ") + sqlite3_errmsg(db);
      break;
    }
    if (!stmt) continue;
    result.clear();
    int rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW && sqlite3_column_text(stmt, 0))
      result = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    while (rc == SQLITE_ROW) rc = sqlite3_step(stmt);
    if (rc != SQLITE_DONE) result = std::string("error: ") + sqlite3_errmsg(db);
    sqlite3_finalize(stmt);
  }
  sqlite3_close(db);
  return result;
}

// The i-th of millions of distinct (pairwise non-isomorphic) assemblies: an outer bolt with
// 0-2 misc parts screwed into the cube of an inner assembly whose bolt carries exactly three
// misc parts (so the two bolt lines can never be swapped by an isomorphism).
inline std::string generated_notation(long i) {
  static const char* bolts[] = {"red-round-bolt",      "yellow-round-bolt", "blue-round-bolt",
                                "green-round-bolt",    "orange-round-bolt", "red-hexagon-bolt",
                                "yellow-hexagon-bolt", "blue-hexagon-bolt", "green-hexagon-bolt",
                                "orange-hexagon-bolt"};
  static const char* miscs[] = {"wood-bar3", "wood-bar5",    "wood-bar7",
                                "red-felly", "ivory-socket", "red-socket"};
  static const char* cubes[] = {"red-cube", "yellow-cube", "blue-cube", "green-cube"};
  auto take = [&i](long n) {
    const long d = i % n;
    i /= n;
    return d;
  };
  std::string inner = std::string("(") + bolts[take(10)];
  for (int k = 0; k < 3; ++k) inner += std::string(" ") + miscs[take(6)];
  inner += std::string(" ") + cubes[take(4)] + ")";
  std::string outer = std::string("(") + bolts[take(10)];
  long sequence = take(43);  // 1 + 6 + 36 sequences of 0, 1 or 2 misc parts
  if (sequence >= 7) {
    sequence -= 7;
    outer += std::string(" ") + miscs[sequence / 6] + " " + miscs[sequence % 6];
  } else if (sequence >= 1) {
    outer += std::string(" ") + miscs[sequence - 1];
  }
  return outer + " nut:" + inner + ")";
}

}  // namespace werkbank::db::testing_support
