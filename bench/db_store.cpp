// The assembly database (db/) on both backends in the same run, against the targets, each
// with a baseline in the same run:
//   - 100 000 assemblies inserted (parsed, canonicalised, stored with their nut subassembly
//     and a name) in transactions of 1000: SQLite target < 10 s; PostgreSQL (loopback
//     server) <= 3x SQLite's time. Baseline: the same inserts one transaction each
//     (autocommit), on 2 000 assemblies — compare items_per_second.
//   - lookups by name and by structure with those 100 000 stored: target median < 200 µs on
//     SQLite, <= 1 ms over loopback on PostgreSQL (counter median_us, each lookup timed on its
//     own). Baseline: the same name lookup without the index (SQLite's NOT INDEXED).
//   - benches at once: 1 and 8 processes, each storing its session's events one transaction
//     per event (as `werkbank run --db` does); target: 8 benches >= 4x one bench's events/s
//     on PostgreSQL (counter events_per_s).
//
//   build/bench/werkbank_bench_db_store                       SQLite only
//   WERKBANK_BENCH_POSTGRES_URI=postgresql://USER@127.0.0.1:PORT/DB
//   build/bench/werkbank_bench_db_store
//
// (scripts/postgres-cluster.sh start DIR prints such a URI for a throwaway cluster.) The
// SQLite file lives in $TMPDIR (or /tmp); the PostgreSQL database is a fresh one created on
// that server; both are removed at the end. Benchmarks are named .../SQLite and .../PostgreSQL.
#include <benchmark/benchmark.h>
#include <libpq-fe.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/db/database.hpp"

namespace {

using werkbank::Status;
using werkbank::db::Database;

// The i-th of millions of pairwise non-isomorphic assemblies (the same generator as
// tests/db/db_test_support.hpp): an outer bolt with 0-2 misc parts screwed into the cube of
// an inner assembly whose bolt carries exactly three misc parts.
std::string generated_notation(long i) {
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
  long sequence = take(43);
  if (sequence >= 7) {
    sequence -= 7;
    outer += std::string(" ") + miscs[sequence / 6] + " " + miscs[sequence % 6];
  } else if (sequence >= 1) {
    outer += std::string(" ") + miscs[sequence - 1];
  }
  return outer + " nut:" + inner + ")";
}

std::filesystem::path scratch(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
         ("werkbank_bench_" + name + "_" + std::to_string(::getpid()) + ".db");
}

void remove_database(const std::filesystem::path& file) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);
}

constexpr long kStored = 100000;
constexpr long kBatch = 1000;

// One backend of the run: where its database is (a file, or a PostgreSQL URI).
struct Backend {
  std::string name;      // "SQLite", "PostgreSQL"
  std::string location;  // what --db takes
  std::string admin;     // PostgreSQL: the server URI the bench database was created through
  std::string database;  // PostgreSQL: the bench database's name
};

std::string server_sql(const std::string& uri, const std::string& sql) {
  PGconn* conn = PQconnectdb(uri.c_str());
  std::string error;
  if (PQstatus(conn) != CONNECTION_OK) {
    error = PQerrorMessage(conn);
  } else {
    PGresult* r = PQexec(conn, sql.c_str());
    if (PQresultStatus(r) != PGRES_COMMAND_OK) error = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(conn);
  return error;
}

// A fresh, empty database of the backend (the SQLite file removed, the PostgreSQL database
// dropped and created again).
bool reset(const Backend& b) {
  if (b.admin.empty()) {
    remove_database(b.location);
    return true;
  }
  server_sql(b.admin, "DROP DATABASE IF EXISTS " + b.database + " WITH (FORCE)");
  return server_sql(b.admin, "CREATE DATABASE " + b.database).empty();
}

void drop(const Backend& b) {
  if (b.admin.empty())
    remove_database(b.location);
  else
    server_sql(b.admin, "DROP DATABASE IF EXISTS " + b.database + " WITH (FORCE)");
}

Backend postgres_backend(const std::string& uri, const std::string& suffix) {
  Backend b;
  b.name = "PostgreSQL";
  b.admin = uri;
  b.database = "werkbank_bench_" + suffix + "_" + std::to_string(::getpid());
  const auto query = uri.find('?');
  const std::string base = uri.substr(0, query);
  const auto slash = base.find('/', base.find("://") + 3);
  b.location = base.substr(0, slash) + "/" + b.database +
               (query == std::string::npos ? "" : uri.substr(query));
  return b;
}

// Inserts assemblies [first, first + n), named "wing <i>", in transactions of `batch`
// (batch 1: every insert commits on its own).
bool insert(Database& db, long first, long n, long batch, benchmark::State& state) {
  for (long start = first; start < first + n; start += batch) {
    auto status = db.in_transaction([&]() -> Status {
      for (long i = start; i < std::min(start + batch, first + n); ++i) {
        auto added = db.add_assembly(generated_notation(i), werkbank::db::Source::process);
        if (!added) return added.error();
        if (auto named = db.name_assembly(added->id, "wing " + std::to_string(i)); !named)
          return named;
      }
      return werkbank::ok_status();
    });
    if (!status) {
      state.SkipWithError(status.error().message.c_str());
      return false;
    }
  }
  return true;
}

void insert_batched(benchmark::State& state, const Backend& b, long stored) {
  for (auto _ : state) {
    if (!reset(b)) return state.SkipWithError("cannot create the bench database");
    auto opened = Database::open(b.location);
    if (!opened) return state.SkipWithError(opened.error().message.c_str());
    if (!insert(opened.value(), 0, stored, kBatch, state)) return;
  }
  state.SetItemsProcessed(state.iterations() * stored);
  state.counters["assemblies"] = static_cast<double>(stored);
}

// What part of an insert is assembly/'s work, not the database's: parsing the notation and
// computing the liaison graph and its canonical key (for the assembly and its nut
// subassembly, as add_assembly does).
void BM_ParseAndCanonicalKeyOnly(benchmark::State& state) {
  long i = 0;
  for (auto _ : state) {
    auto parsed = werkbank::assembly::parse_assembly(generated_notation(i++));
    if (!parsed) return state.SkipWithError(parsed.error().message.c_str());
    const auto& a = parsed.value();
    benchmark::DoNotOptimize(werkbank::assembly::LiaisonGraph::from_assembly(a).canonical_key());
    auto inner = werkbank::assembly::parse_assembly(
        werkbank::assembly::print_notation(a.components().back()));
    benchmark::DoNotOptimize(
        werkbank::assembly::LiaisonGraph::from_assembly(inner.value()).canonical_key());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseAndCanonicalKeyOnly)->Iterations(20000)->Unit(benchmark::kMicrosecond);

void insert_autocommit(benchmark::State& state, const Backend& b) {
  const long n = 2000;
  for (auto _ : state) {
    if (!reset(b)) return state.SkipWithError("cannot create the bench database");
    auto opened = Database::open(b.location);
    if (!opened) return state.SkipWithError(opened.error().message.c_str());
    if (!insert(opened.value(), 0, n, 1, state)) return;
  }
  state.SetItemsProcessed(state.iterations() * n);
}

// Times every lookup on its own; reports the median and the 99th percentile in µs.
template <typename Lookup>
void timed_lookups(benchmark::State& state, long stored, Lookup&& lookup) {
  std::mt19937 rng(2003);
  std::uniform_int_distribution<long> pick(0, stored - 1);
  std::vector<double> micros;
  for (auto _ : state) {
    const long i = pick(rng);
    const auto start = std::chrono::steady_clock::now();
    const bool found = lookup(i);
    const auto end = std::chrono::steady_clock::now();
    if (!found) {
      state.SkipWithError(("lookup " + std::to_string(i) + " found nothing").c_str());
      return;
    }
    micros.push_back(std::chrono::duration<double, std::micro>(end - start).count());
  }
  std::sort(micros.begin(), micros.end());
  if (micros.empty()) return;
  state.counters["median_us"] = micros[micros.size() / 2];
  state.counters["p99_us"] = micros[micros.size() * 99 / 100];
}

void find_by_name(benchmark::State& state, const Backend& b, long stored) {
  auto opened = Database::open(b.location, {.create = false});
  if (!opened) return state.SkipWithError(opened.error().message.c_str());
  Database& db = opened.value();
  timed_lookups(state, stored, [&](long i) {
    auto found = db.find_by_name("WING " + std::to_string(i));  // another case: folded
    return found.ok() && found->has_value();
  });
}

void find_by_structure(benchmark::State& state, const Backend& b, long stored) {
  auto opened = Database::open(b.location, {.create = false});
  if (!opened) return state.SkipWithError(opened.error().message.c_str());
  Database& db = opened.value();
  timed_lookups(state, stored, [&](long i) {
    auto found = db.find_by_structure(generated_notation(i));  // parse, canonicalise, find
    return found.ok() && found->has_value();
  });
}

// Baseline: the same name lookup without the index, straight on the file (a full scan).
void find_by_name_without_index(benchmark::State& state, const Backend& b, long stored) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(b.location.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(raw);
    return state.SkipWithError("cannot open the database");
  }
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(raw, "SELECT assembly_id FROM names NOT INDEXED WHERE folded = ?", -1, &q,
                     nullptr);
  timed_lookups(state, stored, [&](long i) {
    const std::string folded = werkbank::db::fold_name("WING " + std::to_string(i));
    sqlite3_reset(q);
    sqlite3_bind_text(q, 1, folded.c_str(), static_cast<int>(folded.size()), SQLITE_TRANSIENT);
    return sqlite3_step(q) == SQLITE_ROW;
  });
  sqlite3_finalize(q);
  sqlite3_close(raw);
}

// `benches` processes at once, each storing a session of `events` events, one transaction
// per event (the way a running Workbench logs); events_per_s over all of them, from the start
// signal to the last one done.
void concurrent_benches(benchmark::State& state, const Backend& b, int benches, int events) {
  for (auto _ : state) {
    int start[2];
    if (::pipe(start) != 0) return state.SkipWithError("pipe");
    std::vector<pid_t> children;
    for (int k = 0; k < benches; ++k) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(start[1]);
        werkbank::db::OpenOptions options;
        options.bench = "bench-" + std::to_string(k);
        auto opened = Database::open(b.location, options);
        if (!opened) ::_exit(2);
        Database& db = opened.value();
        char go = 0;
        if (::read(start[0], &go, 1) != 1) ::_exit(3);
        auto session = db.begin_session("bench");
        if (!session) ::_exit(4);
        for (int i = 0; i < events; ++i)
          if (!db.append_event(*session, i * 0.04, R"({"event":"pick","hand":"left"})")) ::_exit(5);
        ::_exit(0);
      }
      children.push_back(pid);
    }
    ::close(start[0]);
    ::usleep(300000);  // every bench connected
    const auto begin = std::chrono::steady_clock::now();
    const std::string go(static_cast<std::size_t>(benches), 'g');
    if (::write(start[1], go.data(), go.size()) != static_cast<ssize_t>(go.size()))
      return state.SkipWithError("start");
    ::close(start[1]);
    bool failed = false;
    for (pid_t pid : children) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      failed = failed || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (failed) return state.SkipWithError("a bench failed");
    state.SetIterationTime(seconds);
    state.counters["events_per_s"] = benches * events / seconds;
  }
  state.SetItemsProcessed(state.iterations() * benches * events);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Backend> backends;
  Backend sqlite;
  sqlite.name = "SQLite";
  sqlite.location = scratch("db_store").string();
  backends.push_back(sqlite);
  const char* uri = std::getenv("WERKBANK_BENCH_POSTGRES_URI");
  if (uri && *uri) backends.push_back(postgres_backend(uri, "store"));
  // How many assemblies the insert stores and the lookups search (the targets: 100 000).
  const char* count = std::getenv("WERKBANK_BENCH_DB_STORED");
  const long stored = count && *count ? std::atol(count) : kStored;
  for (const Backend& b : backends) {
    benchmark::RegisterBenchmark(("BM_InsertBatched/" + b.name).c_str(),
                                 [b, stored](benchmark::State& s) { insert_batched(s, b, stored); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_FindByName/" + b.name).c_str(),
                                 [b, stored](benchmark::State& s) { find_by_name(s, b, stored); })
        ->Iterations(20000)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(
        ("BM_FindByStructure/" + b.name).c_str(),
        [b, stored](benchmark::State& s) { find_by_structure(s, b, stored); })
        ->Iterations(20000)
        ->Unit(benchmark::kMicrosecond);
    if (b.admin.empty())
      benchmark::RegisterBenchmark(
          ("BM_FindByNameWithoutIndex_Baseline/" + b.name).c_str(),
          [b, stored](benchmark::State& s) { find_by_name_without_index(s, b, stored); })
          ->Iterations(200)
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_InsertAutocommit_Baseline/" + b.name).c_str(),
                                 [b](benchmark::State& s) { insert_autocommit(s, b); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
    for (int benches : {1, 8})
      benchmark::RegisterBenchmark(
          ("BM_ConcurrentBenches/" + b.name + "/" + std::to_string(benches)).c_str(),
          [b, benches](benchmark::State& s) { concurrent_benches(s, b, benches, 400); })
          ->Iterations(1)
          ->Unit(benchmark::kSecond)
          ->UseManualTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const Backend& b : backends) drop(b);
  return 0;
}
