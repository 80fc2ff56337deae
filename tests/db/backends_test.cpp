// The database on both backends: the same calls, the same answers, on an SQLite file and on
// a PostgreSQL server (WERKBANK_TEST_POSTGRES_URI; skipped with a message without one).
// Then many benches at once: sessions, names and plans written by several processes with
// nothing lost and no name twice, a bench killed inside its transactions, and (PostgreSQL)
// the server restarted under load.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "backend_support.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {
namespace {

using testing_support::Backend;
using testing_support::generated_notation;

class Backends : public ::testing::TestWithParam<Backend> {};

INSTANTIATE_TEST_SUITE_P(Both, Backends, ::testing::Values(Backend::sqlite, Backend::postgresql),
                         testing_support::backend_name);

Database open_or_fail(const std::string& location, const OpenOptions& options = {}) {
  auto opened = Database::open(location, options);
  if (!opened) ADD_FAILURE() << opened.error().message;
  return std::move(opened).value();
}

// Fig. 2.5: three descriptions of one assembly.
constexpr const char* kFig25[] = {
    "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))",
    "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))",
    "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)",
};

TEST_P(Backends, SchemaIsCurrentAndReopens) {
  WERKBANK_FRESH_DATABASE(fresh);
  {
    Database db = open_or_fail(fresh.location());
    EXPECT_EQ(db.schema_version(), Database::schema_version_supported());
    EXPECT_EQ(db.schema_version(), 3);
    ASSERT_TRUE(db.add_assembly(kFig25[0]).ok());
  }
  Database again = open_or_fail(fresh.location());
  EXPECT_EQ(again.schema_version(), 3);
  EXPECT_EQ(*again.assembly_count(), 3);  // the assembly and its two subassemblies
  EXPECT_TRUE(again.check_integrity().ok());
}

TEST_P(Backends, AnyDescriptionFindsTheOneAssembly) {
  WERKBANK_FRESH_DATABASE(fresh);
  Database db = open_or_fail(fresh.location());
  auto first = db.add_assembly(kFig25[0]);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_TRUE(first->inserted);
  for (const char* other : {kFig25[1], kFig25[2]}) {
    auto again = db.add_assembly(other);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_FALSE(again->inserted);
    EXPECT_EQ(again->id, first->id);
    auto found = db.find_by_structure(other);
    ASSERT_TRUE(found.ok() && found->has_value());
    EXPECT_EQ((*found)->id, first->id);
  }
  auto record = db.find_by_id(first->id);
  ASSERT_TRUE(record.ok() && record->has_value());
  auto by_key = db.find_by_canonical_key((*record)->canonical_key);
  ASSERT_TRUE(by_key.ok() && by_key->has_value());
  EXPECT_EQ((*by_key)->id, first->id);
  auto links = db.subassemblies_of(first->id);
  ASSERT_TRUE(links.ok());
  ASSERT_EQ(links->size(), 2u);
  EXPECT_EQ((*links)[0].position, 1);
  EXPECT_EQ((*links)[0].role, SubassemblyRole::misc);
  EXPECT_EQ((*links)[1].role, SubassemblyRole::nut);
  auto parents = db.assemblies_containing((*links)[0].child);
  ASSERT_TRUE(parents.ok());
  ASSERT_EQ(parents->size(), 1u);
  EXPECT_EQ((*parents)[0].id, first->id);
}

TEST_P(Backends, NamesAreUniqueRegardlessOfCase) {
  WERKBANK_FRESH_DATABASE(fresh);
  Database db = open_or_fail(fresh.location());
  auto wing = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  auto other = db.add_assembly("(blue-round-bolt wood-bar5 green-cube)");
  ASSERT_TRUE(wing.ok() && other.ok());
  ASSERT_TRUE(db.name_assembly(wing->id, "Flugzeug-Flügel").ok());
  ASSERT_TRUE(db.name_assembly(wing->id, "wing").ok());
  auto found = db.find_by_name("FLUGZEUG-FLÜGEL");
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_EQ((*found)->id, wing->id);
  EXPECT_EQ((*found)->names, (std::vector<std::string>{"Flugzeug-Flügel", "wing"}));
  auto taken = db.name_assembly(other->id, "WING");
  ASSERT_FALSE(taken.ok());
  EXPECT_NE(taken.error().message.find("the name 'wing' already belongs to assembly #" +
                                       std::to_string(wing->id)),
            std::string::npos)
      << taken.error().message;
  ASSERT_TRUE(db.unname("Wing").ok());
  EXPECT_TRUE(db.name_assembly(other->id, "wing").ok());
  auto listed = db.list_assemblies();
  ASSERT_TRUE(listed.ok());
  ASSERT_EQ(listed->size(), 2u);
  EXPECT_EQ((*listed)[0].names, std::vector<std::string>{"Flugzeug-Flügel"});
  EXPECT_EQ((*listed)[1].names, std::vector<std::string>{"wing"});
  auto resolved = db.resolve("#" + std::to_string(other->id));
  ASSERT_TRUE(resolved.ok());
  EXPECT_EQ(resolved->names, std::vector<std::string>{"wing"});
}

TEST_P(Backends, PlansAndSessionsWithTheirBench) {
  WERKBANK_FRESH_DATABASE(fresh);
  OpenOptions at_a;
  at_a.bench = "bench-a";
  Database a = open_or_fail(fresh.location(), at_a);
  OpenOptions at_b;
  at_b.bench = "bench-b";
  Database b = open_or_fail(fresh.location(), at_b);
  EXPECT_EQ(a.bench(), "bench-a");
  auto wing = a.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(wing.ok());
  ASSERT_TRUE(a.name_assembly(wing->id, "wing").ok());
  auto plan = a.add_plan(wing->id, "wing.plan", "pick red-round-bolt\npick wood-bar3\nput\n");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  // Bench B sees A's plan at once, through its own connection.
  auto seen = b.find_by_name("wing");
  ASSERT_TRUE(seen.ok() && seen->has_value());
  auto plans = b.plans_of((*seen)->id);
  ASSERT_TRUE(plans.ok());
  ASSERT_EQ(plans->size(), 1u);
  EXPECT_EQ((*plans)[0].steps, "pick red-round-bolt\npick wood-bar3\nput\n");
  // … and so does bench B's dialog, through its store.
  DatabaseAssemblyStore dialog_store(b);
  auto dialog_plans = dialog_store.plans_of("WING");
  ASSERT_TRUE(dialog_plans.ok()) << dialog_plans.error().message;
  EXPECT_EQ(*dialog_plans, std::vector<std::string>{"pick red-round-bolt\npick wood-bar3\nput\n"});
  auto session_a = a.begin_session("at a", "2026-12-24T10:00:00Z");
  auto session_b = b.begin_session("at b", "2026-12-24T10:00:01Z");
  ASSERT_TRUE(session_a.ok() && session_b.ok());
  ASSERT_TRUE(a.append_event(*session_a, 1.5, R"({"event":"pick","hand":"left"})").ok());
  ASSERT_TRUE(a.append_event(*session_a, 2.25, R"({"event":"place","hand":"left"})").ok());
  ASSERT_TRUE(b.append_event(*session_b, 0.5, R"({"event":"pick","hand":"right"})").ok());
  EXPECT_FALSE(a.append_event(*session_a, 3.0, "[1, 2]").ok());
  auto only_a = b.list_sessions("bench-a");
  ASSERT_TRUE(only_a.ok());
  ASSERT_EQ(only_a->size(), 1u);
  EXPECT_EQ((*only_a)[0].title, "at a");
  EXPECT_EQ((*only_a)[0].bench, "bench-a");
  EXPECT_EQ((*only_a)[0].event_count, 2);
  auto all = a.list_sessions();
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->size(), 2u);
  EXPECT_TRUE(a.list_sessions("bench-c")->empty());
  auto events = b.session_events(*session_a);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 2u);
  EXPECT_EQ((*events)[1].sequence, 1);
  EXPECT_DOUBLE_EQ((*events)[1].t, 2.25);
  EXPECT_EQ((*events)[1].bench, "bench-a");
  EXPECT_EQ((*events)[1].json, R"({"event":"place","hand":"left"})");
}

TEST_P(Backends, AFailedTransactionLeavesNothing) {
  WERKBANK_FRESH_DATABASE(fresh);
  Database db = open_or_fail(fresh.location());
  auto status = db.in_transaction([&]() -> Status {
    auto added = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
    if (!added) return added.error();
    if (auto named = db.name_assembly(added->id, "gone"); !named) return named;
    return Status::failure("changed my mind");
  });
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "changed my mind");
  EXPECT_EQ(*db.assembly_count(), 0);
  auto gone = db.find_by_name("gone");
  ASSERT_TRUE(gone.ok());
  EXPECT_FALSE(gone->has_value());
  // A failing part inside a transaction undoes only itself.
  auto kept = db.in_transaction([&]() -> Status {
    auto added = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
    if (!added) return added.error();
    EXPECT_FALSE(db.name_assembly(added->id, "").ok());
    EXPECT_FALSE(db.link_subassembly(added->id, 0, 999, SubassemblyRole::bolt).ok());
    return db.name_assembly(added->id, "kept");
  });
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  EXPECT_TRUE(db.find_by_name("kept")->has_value());
}

TEST_P(Backends, ExportImportsIntoAFreshDatabaseWithTheSameIds) {
  WERKBANK_FRESH_DATABASE(fresh);
  WERKBANK_FRESH_DATABASE(copy);
  std::string exported;
  {
    OpenOptions at;
    at.bench = "bench-x";
    Database db = open_or_fail(fresh.location(), at);
    auto added = db.add_assembly(kFig25[0]);
    ASSERT_TRUE(added.ok());
    ASSERT_TRUE(db.name_assembly(added->id, "airplane").ok());
    ASSERT_TRUE(db.add_plan(added->id, "airplane.plan", "place\n", "2026-12-24T00:00:00Z").ok());
    auto session = db.begin_session("s", "2026-12-24T00:00:00Z");
    ASSERT_TRUE(db.append_event(*session, 1.0, R"({"event":"pick"})").ok());
    auto json = db.export_json();
    ASSERT_TRUE(json.ok()) << json.error().message;
    exported = *json;
  }
  Database target = open_or_fail(copy.location());
  auto imported = target.import_json(exported);
  ASSERT_TRUE(imported.ok()) << imported.error().message << " " << fresh.location() << " "
                             << copy.location();
  auto again = target.export_json();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, exported);
  EXPECT_NE(exported.find("\"bench\": \"bench-x\""), std::string::npos);
  // Fresh ids continue after the imported ones.
  auto next = target.add_assembly("(blue-round-bolt wood-bar5 green-cube)");
  ASSERT_TRUE(next.ok()) << next.error().message;
  EXPECT_EQ(next->id, 4);
  auto plan = target.add_plan(next->id, "p", "place\n");
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(*plan, 2);
}

// --- many benches at once ------------------------------------------------------------

bool write_all(int fd, const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// One bench process: waits for the start byte, then stores a session of `events` events,
// its own assembly (named "bench K", and the contested name "the one"), and a plan for
// it; writes one line per committed result on `out` ("event K N", "named K", "taken K
// MESSAGE", "plan K ID").
[[noreturn]] void bench_process(const std::string& location, int k, int events, int start,
                                int out) {
  OpenOptions options;
  options.bench = "bench-" + std::to_string(k);
  auto opened = Database::open(location, options);
  if (!opened) {
    write_all(out, "open-failed " + opened.error().message + "\n");
    ::_exit(2);
  }
  Database& db = opened.value();
  char go = 0;
  if (::read(start, &go, 1) != 1) ::_exit(3);
  auto session = db.begin_session("bench " + std::to_string(k));
  if (!session) ::_exit(4);
  auto added = db.add_assembly(generated_notation(k));
  if (!added) {
    write_all(out, "add-failed " + added.error().message + "\n");
    ::_exit(5);
  }
  // Everyone also stores one shared structure: it must be stored once.
  auto shared = db.add_assembly("(red-round-bolt wood-bar7 red-cube)");
  if (!shared) ::_exit(6);
  write_all(out, "shared " + std::to_string(shared->id) + "\n");
  for (int i = 0; i < events; ++i) {
    if (!db.append_event(*session, i * 0.04, R"({"event":"pick","hand":"left"})")) ::_exit(7);
    write_all(out, "event " + std::to_string(k) + " " + std::to_string(i) + "\n");
    if (i == events / 2) {
      if (auto own = db.name_assembly(added->id, "bench " + std::to_string(k)); !own) ::_exit(8);
      auto contested = db.name_assembly(added->id, "the one");
      write_all(out, contested
                         ? "named " + std::to_string(k) + "\n"
                         : "taken " + std::to_string(k) + " " + contested.error().message + "\n");
      auto plan = db.add_plan(added->id, "plan " + std::to_string(k), "place\n");
      if (!plan) ::_exit(9);
      write_all(out, "plan " + std::to_string(k) + " " + std::to_string(*plan) + "\n");
    }
  }
  ::_exit(0);
}

TEST_P(Backends, ManyBenchesAtOnceLoseNothingAndNameOnce) {
  WERKBANK_FRESH_DATABASE(fresh);
  ASSERT_TRUE(Database::open(fresh.location()).ok());
  constexpr int kBenches = 6;
  constexpr int kEvents = 60;
  int start[2];
  ASSERT_EQ(::pipe(start), 0);
  std::vector<std::pair<pid_t, int>> children;
  for (int k = 0; k < kBenches; ++k) {
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(start[1]);
      ::close(out[0]);
      bench_process(fresh.location(), k, kEvents, start[0], out[1]);
    }
    ::close(out[1]);
    children.emplace_back(pid, out[0]);
  }
  ::close(start[0]);
  ASSERT_EQ(::write(start[1], std::string(kBenches, 'g').data(), kBenches), kBenches);
  ::close(start[1]);
  int named = 0, taken = 0;
  std::set<std::string> shared_ids;
  for (auto& [pid, fd] : children) {
    for (const auto& line : lines_of(read_all(fd))) {
      if (line.rfind("named ", 0) == 0) ++named;
      if (line.rfind("taken ", 0) == 0) {
        ++taken;
        EXPECT_NE(line.find("the name 'the one' already belongs to assembly #"), std::string::npos)
            << line;
      }
      if (line.rfind("shared ", 0) == 0) shared_ids.insert(line.substr(7));
      EXPECT_EQ(line.find("failed"), std::string::npos) << line;
    }
    ::close(fd);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "bench exit " << status;
  }
  EXPECT_EQ(named, 1);
  EXPECT_EQ(taken, kBenches - 1);
  EXPECT_EQ(shared_ids.size(), 1u) << "the shared structure was stored more than once";
  Database db = open_or_fail(fresh.location());
  auto sessions = db.list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), static_cast<std::size_t>(kBenches));
  std::set<std::string> benches;
  for (const auto& s : *sessions) {
    EXPECT_EQ(s.event_count, kEvents) << s.bench;
    benches.insert(s.bench);
  }
  EXPECT_EQ(benches.size(), static_cast<std::size_t>(kBenches));
  for (int k = 0; k < kBenches; ++k) {
    auto own = db.find_by_name("bench " + std::to_string(k));
    ASSERT_TRUE(own.ok() && own->has_value()) << k;
    EXPECT_EQ(db.plans_of((*own)->id)->size(), 1u);
  }
  auto one = db.find_by_name("the one");
  ASSERT_TRUE(one.ok() && one->has_value());
  EXPECT_TRUE(db.check_integrity().ok());
}

// A bench killed with SIGKILL while it commits one transaction after another: every
// transaction it reported committed is there, the half-done one is not, and the database
// takes writes afterwards.
TEST_P(Backends, BenchKilledInsideItsTransactionsLosesNothingCommitted) {
  WERKBANK_FRESH_DATABASE(fresh);
  ASSERT_TRUE(Database::open(fresh.location()).ok());
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(out[0]);
    auto opened = Database::open(fresh.location());
    if (!opened) ::_exit(2);
    Database& db = opened.value();
    for (long i = 0;; ++i) {
      // An assembly, its name and a plan in one transaction: all three or none.
      AssemblyId id = 0;
      auto status = db.in_transaction([&]() -> Status {
        auto added = db.add_assembly(generated_notation(i));
        if (!added) return added.error();
        id = added->id;
        if (auto named = db.name_assembly(id, "n" + std::to_string(i)); !named) return named;
        auto plan = db.add_plan(id, "p", "place\n");
        if (!plan) return plan.error();
        return ok_status();
      });
      if (!status) ::_exit(3);
      if (!write_all(out[1], std::to_string(i) + " " + std::to_string(id) + "\n")) ::_exit(4);
    }
  }
  ::close(out[1]);
  std::string seen;
  char buffer[256];
  std::size_t reported = 0;
  while (reported < 150) {
    const ssize_t n = ::read(out[0], buffer, sizeof buffer);
    ASSERT_GT(n, 0) << "the bench stopped on its own";
    seen.append(buffer, static_cast<std::size_t>(n));
    reported = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), '\n'));
  }
  ::kill(pid, SIGKILL);
  seen += read_all(out[0]);
  ::close(out[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  Database db = open_or_fail(fresh.location());
  EXPECT_TRUE(db.check_integrity().ok());
  long committed = 0;
  for (const auto& line : lines_of(seen)) {
    if (line.empty() || line.back() == '\n') continue;
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;  // cut off by the kill
    const long i = std::stol(line.substr(0, space));
    auto named = db.find_by_name("n" + std::to_string(i));
    ASSERT_TRUE(named.ok() && named->has_value()) << "transaction " << i << " lost";
    EXPECT_EQ((*named)->notation, generated_notation(i));
    EXPECT_EQ(db.plans_of((*named)->id)->size(), 1u);
    ++committed;
  }
  EXPECT_GE(committed, 150);
  // No half transaction: every stored assembly that is not a subassembly has its name.
  auto all = db.list_assemblies();
  ASSERT_TRUE(all.ok());
  for (const auto& a : *all) {
    const bool outer = a.notation.find(" nut:(") != std::string::npos;
    EXPECT_TRUE(!outer || a.names.size() == 1u) << "assembly #" << a.id << " has no name";
  }
  auto after = db.add_assembly(generated_notation(999999));
  ASSERT_TRUE(after.ok()) << after.error().message;
}

// The server restarted while benches write: each bench reconnects and goes on, or — when the
// connection went during a commit, whose outcome no client can know — says so clearly and
// stops; nothing it reported committed is lost, nothing is stored twice.
TEST(PostgresServer, RestartUnderLoadBenchesReconnect) {
  const char* restart = std::getenv("WERKBANK_TEST_POSTGRES_RESTART");
  if (testing_support::server_uri().empty() || !restart || !*restart)
    GTEST_SKIP() << "no PostgreSQL server to restart: set WERKBANK_TEST_POSTGRES_URI and "
                    "WERKBANK_TEST_POSTGRES_RESTART (scripts/test.sh sets both)";
  testing_support::FreshDatabase fresh(Backend::postgresql);
  ASSERT_EQ(fresh.error(), "");
  ASSERT_TRUE(Database::open(fresh.location()).ok());
  constexpr int kBenches = 3;
  std::vector<std::pair<pid_t, int>> children;
  for (int k = 0; k < kBenches; ++k) {
    int out[2];
    ASSERT_EQ(::pipe(out), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(out[0]);
      OpenOptions options;
      options.reconnect_ms = 30000;
      auto opened = Database::open(fresh.location(), options);
      if (!opened) ::_exit(2);
      Database& db = opened.value();
      for (long i = 100000L * k; i < 100000L * k + 400; ++i) {
        auto added = db.add_assembly(generated_notation(i), Source::process);
        if (!added) {
          write_all(out[1], "failed " + added.error().message + "\n");
          ::_exit(1);
        }
        if (!write_all(out[1], std::to_string(i) + " " + std::to_string(added->id) + "\n"))
          ::_exit(4);
      }
      ::_exit(0);
    }
    ::close(out[1]);
    children.emplace_back(pid, out[0]);
  }
  // Restart once the benches are under way.
  std::string first;
  char buffer[256];
  while (std::count(first.begin(), first.end(), '\n') < 50) {
    const ssize_t n = ::read(children[0].second, buffer, sizeof buffer);
    ASSERT_GT(n, 0);
    first.append(buffer, static_cast<std::size_t>(n));
  }
  ASSERT_EQ(std::system(restart), 0) << restart;
  Database db = open_or_fail(fresh.location());
  long reported = 0;
  int finished = 0, failed_at_commit = 0;
  for (std::size_t c = 0; c < children.size(); ++c) {
    auto [pid, fd] = children[c];
    const std::string text = (c == 0 ? first : std::string()) + read_all(fd);
    ::close(fd);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    std::string failure;
    long mine = 0;
    for (const auto& line : lines_of(text)) {
      if (line.rfind("failed ", 0) == 0) {
        failure = line;
        continue;
      }
      const auto space = line.find(' ');
      if (space == std::string::npos) continue;
      const long i = std::stol(line.substr(0, space));
      const AssemblyId id = std::stoll(line.substr(space + 1));
      auto record = db.find_by_id(id);
      ASSERT_TRUE(record.ok() && record->has_value()) << "insert " << i << " lost";
      EXPECT_EQ((*record)->notation, generated_notation(i));
      ++mine;
    }
    reported += mine;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      EXPECT_EQ(mine, 400) << "bench " << c;
      ++finished;  // reconnected and went on
      continue;
    }
    // Or it failed clearly: only a connection lost during the commit itself is not run
    // again (whether that one transaction was stored cannot be known).
    EXPECT_NE(failure.find("was lost while committing"), std::string::npos)
        << "bench " << c << ": status " << status << " " << failure;
    ++failed_at_commit;
  }
  EXPECT_GE(finished, 1) << "no bench reconnected";
  auto all = db.list_assemblies();
  ASSERT_TRUE(all.ok());
  long outer = 0;
  std::set<std::string> distinct;
  for (const auto& a : *all) {
    if (a.notation.find(" nut:(") == std::string::npos) continue;
    ++outer;
    distinct.insert(a.notation);
  }
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(outer)) << "an assembly stored twice";
  // Everything reported is there; at most the one unknown commit of each failed bench more.
  EXPECT_GE(outer, reported);
  EXPECT_LE(outer, reported + failed_at_commit);
  EXPECT_TRUE(db.check_integrity().ok());
}

}  // namespace
}  // namespace werkbank::db
