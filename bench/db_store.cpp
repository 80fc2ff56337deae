// The assembly database (db/) against the targets, each with a baseline in the same
// run:
//   - 100 000 assemblies inserted (parsed, canonicalised, stored with their nut subassembly
//     and a name) in transactions of 1000: target < 10 s. Baseline: the same inserts one
//     transaction each (autocommit), on 2 000 assemblies — compare items_per_second.
//   - lookups by name and by structure with those 100 000 stored: target median < 200 µs
//     (counter median_us, each lookup timed on its own). Baseline: the same name lookup
//     without the index (SQLite's NOT INDEXED: a full scan of the names table).
//
//   build-db/bench/werkbank_bench_db_store
//
// The database file lives in $TMPDIR (or /tmp) and is removed at the end.
#include <benchmark/benchmark.h>
#include <sqlite3.h>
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

// The 100 000-assembly database the lookups use, filled by BM_InsertBatched.
std::filesystem::path& stored_file() {
  static std::filesystem::path file = scratch("db_store");
  return file;
}

void BM_InsertBatched(benchmark::State& state) {
  for (auto _ : state) {
    remove_database(stored_file());
    auto opened = Database::open(stored_file());
    if (!opened) {
      state.SkipWithError(opened.error().message.c_str());
      return;
    }
    if (!insert(opened.value(), 0, kStored, kBatch, state)) return;
  }
  state.SetItemsProcessed(state.iterations() * kStored);
  state.counters["assemblies"] = static_cast<double>(kStored);
}
BENCHMARK(BM_InsertBatched)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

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

void BM_InsertAutocommit_Baseline(benchmark::State& state) {
  const long n = state.range(0);
  const auto file = scratch("db_autocommit");
  for (auto _ : state) {
    remove_database(file);
    auto opened = Database::open(file);
    if (!opened) {
      state.SkipWithError(opened.error().message.c_str());
      return;
    }
    if (!insert(opened.value(), 0, n, 1, state)) return;
  }
  remove_database(file);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_InsertAutocommit_Baseline)
    ->Arg(2000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// Times every lookup on its own; reports the median and the 99th percentile in µs.
template <typename Lookup>
void timed_lookups(benchmark::State& state, Lookup&& lookup) {
  std::mt19937 rng(2003);
  std::uniform_int_distribution<long> pick(0, kStored - 1);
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

std::optional<Database>& lookup_database() {
  static std::optional<Database> db;
  if (!db) {
    auto opened = Database::open(stored_file());
    if (opened) db.emplace(std::move(opened).value());
  }
  return db;
}

void BM_FindByName(benchmark::State& state) {
  auto& db = lookup_database();
  if (!db) return state.SkipWithError("no database (BM_InsertBatched did not run)");
  timed_lookups(state, [&](long i) {
    auto found = db->find_by_name("WING " + std::to_string(i));  // another case: folded
    return found.ok() && found->has_value();
  });
}
BENCHMARK(BM_FindByName)->Iterations(20000)->Unit(benchmark::kMicrosecond);

void BM_FindByStructure(benchmark::State& state) {
  auto& db = lookup_database();
  if (!db) return state.SkipWithError("no database (BM_InsertBatched did not run)");
  timed_lookups(state, [&](long i) {
    auto found = db->find_by_structure(generated_notation(i));  // parse, canonicalise, find
    return found.ok() && found->has_value();
  });
}
BENCHMARK(BM_FindByStructure)->Iterations(20000)->Unit(benchmark::kMicrosecond);

// Baseline: the same name lookup without the index, straight on the file (a full scan).
void BM_FindByNameWithoutIndex_Baseline(benchmark::State& state) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(stored_file().c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(raw);
    return state.SkipWithError("cannot open the database");
  }
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(raw, "SELECT assembly_id FROM names NOT INDEXED WHERE folded = ?", -1, &q,
                     nullptr);
  timed_lookups(state, [&](long i) {
    const std::string folded = werkbank::db::fold_name("WING " + std::to_string(i));
    sqlite3_reset(q);
    sqlite3_bind_text(q, 1, folded.c_str(), static_cast<int>(folded.size()), SQLITE_TRANSIENT);
    return sqlite3_step(q) == SQLITE_ROW;
  });
  sqlite3_finalize(q);
  sqlite3_close(raw);
}
BENCHMARK(BM_FindByNameWithoutIndex_Baseline)->Iterations(200)->Unit(benchmark::kMicrosecond);

void BM_Cleanup(benchmark::State& state) {
  for (auto _ : state) {
    lookup_database().reset();
    remove_database(stored_file());
  }
}
BENCHMARK(BM_Cleanup)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
