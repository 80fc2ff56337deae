// Nothing lost: two processes writing one file at the same time, and a writer killed with
// SIGKILL in the middle of its loop of inserts.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <vector>

#include "db_test_support.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {
namespace {

using testing_support::generated_notation;
using testing_support::raw_sql;
using testing_support::TempFolder;

// What a child writer reports through its pipe after each committed insert.
struct Committed {
  long index;
  AssemblyId id;
};

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A child process: opens `file`, waits for the start signal on `start_fd`, then inserts
// generated assemblies first..first+count-1 (count < 0: forever), each in its own
// transaction, and reports every committed one on `report_fd`. Never returns.
[[noreturn]] void writer(const std::filesystem::path& file, long first, long count, int start_fd,
                         int report_fd) {
  auto opened = Database::open(file);
  if (!opened) {
    std::fprintf(stderr, "writer %ld: %s\n", first, opened.error().message.c_str());
    ::_exit(2);
  }
  Database& db = opened.value();
  char go = 0;
  if (start_fd >= 0 && ::read(start_fd, &go, 1) != 1) ::_exit(3);
  for (long i = first; count < 0 || i < first + count; ++i) {
    auto added = db.add_assembly(generated_notation(i), Source::process);
    if (!added) {
      std::fprintf(stderr, "writer %ld: %s\n", first, added.error().message.c_str());
      ::_exit(1);
    }
    const Committed report{i, added->id};
    if (!write_all(report_fd, &report, sizeof report)) ::_exit(4);
  }
  ::_exit(0);
}

std::vector<Committed> read_reports(int fd, std::size_t stop_after, pid_t kill_pid) {
  std::vector<Committed> reports;
  Committed report{};
  std::size_t have = 0;
  while (true) {
    const ssize_t n = ::read(fd, reinterpret_cast<char*>(&report) + have, sizeof report - have);
    if (n <= 0) break;
    have += static_cast<std::size_t>(n);
    if (have < sizeof report) continue;
    reports.push_back(report);
    have = 0;
    if (kill_pid > 0 && reports.size() == stop_after) ::kill(kill_pid, SIGKILL);
  }
  return reports;
}

// Two writers, each inserting `each` assemblies at the same moment; `create_first`: the
// file and its schema exist before they start, else both race to create it.
void two_writers(bool create_first, long each) {
  TempFolder tmp;
  const auto file = tmp / "shared.db";
  if (create_first) {
    ASSERT_TRUE(Database::open(file).ok());
  }
  int start[2];
  int reports[2][2];
  ASSERT_EQ(::pipe(start), 0);
  const long kEach = each;
  std::vector<pid_t> children;
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(::pipe(reports[k]), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(start[1]);
      ::close(reports[k][0]);
      if (!create_first) {  // open only after the start signal: both create the file at once
        char go = 0;
        if (::read(start[0], &go, 1) != 1) ::_exit(3);
        writer(file, 100000L * (k + 1), kEach, -1, reports[k][1]);
      }
      writer(file, 100000L * (k + 1), kEach, start[0], reports[k][1]);
    }
    ::close(reports[k][1]);
    children.push_back(pid);
  }
  ::close(start[0]);
  ASSERT_EQ(::write(start[1], "gg", 2), 2);  // both start at the same moment
  ::close(start[1]);
  std::vector<Committed> all;
  for (int k = 0; k < 2; ++k) {
    auto got = read_reports(reports[k][0], 0, 0);
    ::close(reports[k][0]);
    EXPECT_EQ(got.size(), static_cast<std::size_t>(kEach)) << "writer " << k;
    all.insert(all.end(), got.begin(), got.end());
  }
  for (pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
  }
  auto opened = Database::open(file);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Database& db = opened.value();
  EXPECT_TRUE(db.check_integrity().ok());
  for (const auto& c : all) {
    auto record = db.find_by_id(c.id);
    ASSERT_TRUE(record.ok() && record->has_value()) << c.index;
    EXPECT_EQ((*record)->notation, generated_notation(c.index));
  }
  auto count = db.assembly_count();
  ASSERT_TRUE(count.ok());
  // 300 assemblies and their nut subassemblies (several share one), nothing else.
  EXPECT_GE(*count, 2 * kEach + 1);
  EXPECT_EQ(raw_sql(file,
                    "SELECT count(*) FROM assemblies WHERE source = 'process' AND "
                    "notation LIKE '% nut:(%'"),
            std::to_string(2 * kEach));
}

TEST(DatabaseConcurrency, TwoWritersAtOnceLoseNothing) { two_writers(true, 150); }

TEST(DatabaseConcurrency, TwoProcessesCreatingTheFileAtOnceBothSucceed) { two_writers(false, 50); }

TEST(DatabaseConcurrency, WriterKilledMidLoopLosesNoCommittedInsert) {
  TempFolder tmp;
  const auto file = tmp / "killed.db";
  ASSERT_TRUE(Database::open(file).ok());
  int reports[2];
  ASSERT_EQ(::pipe(reports), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(reports[0]);
    writer(file, 0, -1, -1, reports[1]);
  }
  ::close(reports[1]);
  // Kill it after 200 reported inserts, while it is in the middle of the next ones; then
  // read what it reported up to its death.
  const auto committed = read_reports(reports[0], 200, pid);
  ::close(reports[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer was not killed";
  ASSERT_GE(committed.size(), 200u);
  EXPECT_EQ(raw_sql(file, "PRAGMA integrity_check"), "ok");
  auto opened = Database::open(file);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  Database& db = opened.value();
  EXPECT_TRUE(db.check_integrity().ok());
  for (const auto& c : committed) {
    auto record = db.find_by_id(c.id);
    ASSERT_TRUE(record.ok() && record->has_value()) << "insert " << c.index << " lost";
    EXPECT_EQ((*record)->notation, generated_notation(c.index));
  }
  // The database still takes writes after the crash.
  auto after = db.add_assembly(generated_notation(999999));
  ASSERT_TRUE(after.ok()) << after.error().message;
}

}  // namespace
}  // namespace werkbank::db
