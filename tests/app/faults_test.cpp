// Faults a running workbench must survive: SIGKILL at any moment of `werkbank run --record
// --db` (every recorded stream is valid JSON Lines up to its last complete line, the
// database passes PRAGMA integrity_check and keeps every event committed before, the
// recording replays), and a full disk (a file size limit: one clear error, exit 1, nothing
// committed lost).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "run_werkbank.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing_support::spawn_werkbank;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("werkbank_faults_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::string slurp(const fs::path& file) { return testing_support::slurp(file.string()); }

// Every complete line of a recorded stream is one JSON object; the text after the last
// newline (a line cut by the kill) is allowed. Returns the number of complete lines.
int expect_valid_up_to_last_complete_line(const fs::path& file) {
  const std::string text = slurp(file);
  int lines = 0;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    const auto j = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
    EXPECT_TRUE(j.is_object()) << file << ": line " << lines + 1 << " is not a JSON object";
    ++lines;
  }
  return lines;
}

std::map<db::SessionId, int> event_counts(const fs::path& database) {
  std::map<db::SessionId, int> counts;
  if (!fs::exists(database)) return counts;
  auto opened = db::Database::open(database, {.create = false});
  EXPECT_TRUE(opened) << opened.error().message;
  if (!opened) return counts;
  auto sessions = opened.value().list_sessions();
  EXPECT_TRUE(sessions) << sessions.error().message;
  if (sessions)
    for (const auto& s : *sessions) counts[s.id] = s.event_count;
  return counts;
}

// One werkbank process of the kill test and when it is killed: `delay` after it started
// (while it starts, creates the database, …), or, when `after_first_line`, `delay` after its
// recording appeared (while it records).
struct Victim {
  pid_t pid = -1;
  fs::path record, err;
  bool after_first_line = false;
  std::chrono::microseconds delay{0};
  Clock::time_point started, recording_seen;
  bool seen = false, done = false, killed = false;
};

// Kills run in rounds of four processes at once on the same database, until 100 were killed
// landed (a process that ends before its kill arrives is not counted, and must end cleanly).
TEST(Faults, KilledAtRandomMomentsTheRecordingAndTheDatabaseStayValid) {
  const auto dir = scratch("kill");
  const fs::path database = dir / "werkbank.db";
  const std::string session =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";
  auto args = [&](const fs::path& record) {
    return std::vector<std::string>{"run",  "--observations",  session,    "--generate",   "3",
                                    "--db", database.string(), "--record", record.string()};
  };
  // One whole run: how long it takes to start recording and to end, and that it works.
  const fs::path whole_record = dir / "whole";
  auto started = Clock::now();
  const pid_t whole = spawn_werkbank(args(whole_record), dir / "whole.out", dir / "whole.err");
  auto first_line = Clock::now();
  while (!fs::exists(whole_record / "observations.jsonl") &&
         Clock::now() - started < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  first_line = Clock::now();
  ASSERT_EQ(wait_for(whole), 0) << slurp(dir / "whole.err");
  const auto to_first = std::chrono::duration_cast<std::chrono::microseconds>(first_line - started);
  const auto recording =
      std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - first_line);
  ASSERT_GT(event_counts(database).size(), 0u);

  std::mt19937 rng(19);
  // A kill counts once it landed: a SIGKILL sent in the last moments of a run can arrive after
  // the process has finished (then it must have finished cleanly), and the round goes on
  // until a hundred kills have landed.
  int kills = 0, too_late = 0, replayed = 0;
  for (int round = 0; kills < 100 && round < 60; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const auto before = event_counts(database);
    std::vector<Victim> victims(static_cast<std::size_t>(std::min(4, 100 - kills)));
    for (std::size_t i = 0; i < victims.size(); ++i) {
      auto& v = victims[i];
      v.record = dir / ("record" + std::to_string(i));
      fs::remove_all(v.record);
      v.after_first_line = (round + static_cast<int>(i)) % 2 == 1;
      const long span = (v.after_first_line ? recording : to_first).count();
      v.delay = std::chrono::microseconds(std::uniform_int_distribution<long>(0, span)(rng));
      v.started = Clock::now();
      v.err = dir / ("err" + std::to_string(i));
      v.pid = spawn_werkbank(args(v.record), dir / ("out" + std::to_string(i)), v.err);
      ASSERT_GT(v.pid, 0);
    }
    for (bool all_done = false; !all_done;) {
      all_done = true;
      for (auto& v : victims) {
        if (v.done) continue;
        all_done = false;
        const auto now = Clock::now();
        if (!v.seen && fs::exists(v.record / "observations.jsonl")) {
          v.seen = true;
          v.recording_seen = now;
        }
        const bool due = v.after_first_line ? v.seen && now - v.recording_seen >= v.delay
                                            : now - v.started >= v.delay;
        int status = 0;
        if (due && !v.killed) {
          kill(v.pid, SIGKILL);
          v.killed = true;
        }
        if (waitpid(v.pid, &status, v.killed ? 0 : WNOHANG) == v.pid) {
          v.done = true;
          if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
            ++kills;
          } else {
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
                << "a run that was not killed failed: " << slurp(v.err);
            if (v.killed) ++too_late;
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }

    // Every session committed before is still there with every event it had.
    const auto after = event_counts(database);
    for (const auto& [id, count] : before) {
      ASSERT_TRUE(after.count(id)) << "session " << id << " lost";
      EXPECT_EQ(after.at(id), count) << "session " << id;
    }
    auto opened = db::Database::open(database, {.create = false});
    ASSERT_TRUE(opened) << opened.error().message;
    const auto integrity = opened.value().check_integrity();
    EXPECT_TRUE(integrity) << integrity.error().message;

    for (const auto& v : victims) {
      if (!fs::exists(v.record / "observations.jsonl")) continue;
      for (const auto& e : fs::directory_iterator(v.record))
        if (e.path().extension() == ".jsonl") expect_valid_up_to_last_complete_line(e.path());
      // The recorded observations replay (a stream cut before its first line has nothing).
      if (expect_valid_up_to_last_complete_line(v.record / "observations.jsonl") == 0) continue;
      auto source = pipeline::JsonLinesSource::open((v.record / "observations.jsonl").string());
      ASSERT_TRUE(source);
      auto bench = pipeline::Workbench::create({});
      ASSERT_TRUE(bench);
      bench.value().add_source(std::move(source).value());
      const auto run = bench.value().run();
      EXPECT_TRUE(run) << run.error().message;
      ++replayed;
    }
  }
  // A hundred kills landed while the process ran (within 60 rounds of four, so most kills
  // land), many of them while it recorded.
  std::cout << kills << " kills landed, " << too_late << " arrived after the run ended, "
            << replayed << " recordings replayed\n";
  EXPECT_EQ(kills, 100);
  EXPECT_GE(replayed, 25);
}

// `werkbank ARGS` under `ulimit -f BLOCKS` (512-byte blocks; SIGXFSZ is left to werkbank,
// which ignores it, so a write past the limit fails as on a full disk), standard output to
// /dev/null (no regular file, so no limit); the exit code and standard error.
testing_support::CommandRun werkbank_under_limit(const fs::path& dir, long blocks,
                                                 const std::string& args) {
  const fs::path err = dir / "limited.err";
  const std::string command = "ulimit -f " + std::to_string(blocks) + "; exec " +
                              std::string(WERKBANK_BINARY) + " " + args + " >/dev/null 2>" +
                              err.string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", slurp(err)};
}

std::uintmax_t size_or_zero(const fs::path& file) {
  std::error_code error;
  const auto size = fs::file_size(file, error);
  return error ? 0 : size;
}

TEST(Faults, AFullDiskStopsTheRecordingWithOneClearError) {
  const auto dir = scratch("full_recording");
  const std::string session =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";
  const auto run = werkbank_under_limit(
      dir, 16, "run --observations " + session + " --record " + (dir / "rec").string());
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("werkbank run: cannot write the recording "), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("(is the disk full?); the run stops here"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  // What was written is valid up to its last complete line.
  EXPECT_GT(expect_valid_up_to_last_complete_line(dir / "rec" / "observations.jsonl"), 10);
}

TEST(Faults, AFullDiskLosesNoCommittedAssembly) {
  const auto dir = scratch("full_database");
  const std::string db = (dir / "w.db").string();
  ASSERT_EQ(testing_support::werkbank("db add '(red-round-bolt wood-bar3 yellow-cube)' --name "
                                      "airplane --db " +
                                      db)
                .exit_code,
            0);
  const auto size = size_or_zero(db) + size_or_zero(db + "-wal");
  // A session log of many events does not fit under the limit: it stops with one error.
  const std::string session =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";
  const auto run = werkbank_under_limit(dir, static_cast<long>(size / 512 + 8),
                                        "run --observations " + session + " --db " + db);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find("werkbank run: "), std::string::npos) << run.err;
  // Issue 33: the message said only "committing failed (SQLite: disk I/O error)".
  EXPECT_NE(run.err.find(" is full (the file size limit was reached while "), std::string::npos)
      << run.err;
  auto opened = db::Database::open(db, {.create = false});
  ASSERT_TRUE(opened) << opened.error().message;
  EXPECT_TRUE(opened.value().check_integrity());
  auto airplane = opened.value().find_by_name("airplane");
  ASSERT_TRUE(airplane) << airplane.error().message;
  EXPECT_TRUE(airplane->has_value());
}

}  // namespace
}  // namespace werkbank
