#pragma once
// The assembly database: what was built, what it is called, how it was built (thesis p. 135,
// 137-141, Fig. 7.2 "assembly database (plans + names)").
//
// One embedded SQLite file (the default) or one PostgreSQL database (a plant with many
// workbenches, `postgresql://USER@HOST:PORT/DBNAME`) holds
//   - assemblies: the notation as given, its liaison graph (one line per bolt, docs/streams.md),
//     the canonical key of that graph (assembly/'s canonical form, the key under which an
//     assembly is found by structure), where the structure came from (visual, process,
//     fused or typed) and when it was recorded;
//   - names: an assembly may have several; a name is unique regardless of case (Unicode
//     simple case folding) and may hold any text, quotes included;
//   - subassembly links with their role (bolt, misc, nut), so that fusion can retrieve the
//     structure of a subassembly built earlier (thesis p. 140, step 1);
//   - construction plans, each linked to the assembly it builds;
//   - sessions with their event logs (one JSON object per event), each row with the
//     workbench that wrote it (OpenOptions::bench).
//
// Nothing outside db/ sees SQL, an SQLite or a libpq type. Every failure the caller can do
// something about (a file that is not a database, a newer schema, a duplicate name, a busy database
// that stayed busy) is a Result with a one-line message; lookups that find nothing return
// an empty optional.
//
//   auto opened = werkbank::db::Database::open(werkbank::db::Database::default_path());
//   if (!opened) { std::cerr << opened.error().message << '\n'; return 1; }
//   werkbank::db::Database& db = opened.value();
//   auto added = db.add_assembly("(red-round-bolt#1 wood-bar3#1 yellow-cube#1)");
//   db.name_assembly(added->id, "Flugzeug-Flügel");
//   auto wing = db.find_by_name("FLUGZEUG-FLÜGEL");   // the same assembly
//
// A Database is one connection; it is movable, not copyable, and not to be shared between
// threads without a lock. Several processes may open the same file at once (WAL journal,
// busy timeout, write transactions that take the write lock up front and retry when busy),
// and many benches the same PostgreSQL database (a write transaction that lost a race for a
// name, or its connection, is run again; two benches storing one structure store it once).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::db {

using AssemblyId = std::int64_t;
using PlanId = std::int64_t;
using SessionId = std::int64_t;

// Where a stored structure came from (thesis Fig. 7.2): syntactic assembly recognition on
// the table image (visual), the observed construction actions (process), their fusion
// (fused), or a person who typed the notation (typed, e.g. `werkbank db add`).
enum class Source { visual, process, fused, typed };
std::string_view to_string(Source source);
std::optional<Source> source_from_string(std::string_view text);

// The role a subassembly plays in the assembly it is part of (grammar of Fig. 2.5:
// ASSEMBLY -> BOLT-PART MISC-PART* NUT-PART).
enum class SubassemblyRole { bolt, misc, nut };
std::string_view to_string(SubassemblyRole role);
std::optional<SubassemblyRole> role_from_string(std::string_view text);

// An assembly as stored.
struct AssemblyRecord {
  AssemblyId id = 0;
  std::string notation;  // as it was added, e.g. "(bolt#1 bar3 cube#1)"; empty when the
                         // structure was stored as liaison lines only (fusion results)
  std::vector<std::string> liaison_lines;  // one per bolt: "bolt#1 - bar3 - cube#1"
  std::string canonical_key;               // canonical liaison-graph text (assembly/)
  Source source = Source::typed;
  std::string recorded_at;         // ISO 8601 UTC, "2026-12-14T03:45:00Z"
  std::vector<std::string> names;  // as given, in the order they were given
};

// A subassembly of `parent`: the element at `position` (0 = bolt part) is the assembly
// `child`, in role `role`.
struct SubassemblyLink {
  AssemblyId parent = 0;
  int position = 0;
  AssemblyId child = 0;
  SubassemblyRole role = SubassemblyRole::misc;
};

// What to store. The liaison lines and the canonical key are computed from the notation
// (assembly/'s parser and canonical form); the caller gives only what it knows.
struct NewAssembly {
  // The assembly notation, e.g. "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
  // or, for a structure known only as a liaison graph (a fusion result, thesis p. 141),
  // its liaison lines separated by newlines or "; " — then the stored notation is empty.
  std::string notation;
  Source source = Source::typed;
  // When it was recorded, ISO 8601 UTC; empty = now (system clock). Tests inject a time.
  std::string recorded_at;
  // Store every nested assembly of the notation ("misc:( … )") as an assembly of its own
  // (or find it, when its structure is stored already) and link it with its role.
  bool store_subassemblies = true;
};

// The result of add_assembly: the id, and whether a new row was written (false: an
// assembly with the same structure was stored already, and that one is returned).
struct AddedAssembly {
  AssemblyId id = 0;
  bool inserted = false;
};

// A construction plan (docs/streams.md, "Construction plans": one step per line).
struct PlanRecord {
  PlanId id = 0;
  AssemblyId assembly = 0;  // the assembly the plan builds
  std::string title;
  std::string steps;  // the plan text, lines as given
  std::string recorded_at;
};

// One entry of a session's event log: the time `t` in seconds, and the event as one JSON
// object (e.g. reasoning's events written as JSON, {"t":12.9,"event":"pick",...}).
struct SessionEvent {
  int sequence = 0;  // 0, 1, 2 … in the order appended
  double t = 0.0;
  std::string json;
  std::string bench;  // the workbench that wrote it ("" in databases from before benches)
};

struct SessionRecord {
  SessionId id = 0;
  std::string title;
  std::string started_at;  // ISO 8601 UTC
  int event_count = 0;
  std::string bench;  // the workbench that recorded it
};

// How a database is opened. Defaults are the ones the werkbank command uses.
struct OpenOptions {
  // Create the file when it does not exist. false: a missing file is an error, e.g. for
  // `werkbank db list` on a typo'd --db path. Only the default database's own folder
  // (default_path()'s) is ever created; any other missing folder is an error.
  bool create = true;
  // Open for reading only (`db list`, `plan verify` …): a read-only file works, nothing is
  // written, an older schema is an error rather than migrated. Implies create = false.
  bool read_only = false;
  // The workbench written into every session and event row; "" = the host name.
  std::string bench{};
  // PostgreSQL: how long a bench keeps trying to reconnect after the server went away
  // (restart) before a write reports the failure, in milliseconds. Must be >= 0.
  int reconnect_ms = 10000;
  // How long a statement waits for another process's lock before it reports busy, in
  // milliseconds (SQLite busy timeout). Must be >= 0.
  int busy_timeout_ms = 5000;
  // How often a write transaction is retried when it still finds the database busy after
  // the timeout. Must be >= 0.
  int busy_retries = 3;
  Status validate() const;
};

class Database {
 public:
  // The schema version this program writes (PRAGMA user_version). Older files are migrated
  // forward when opened; newer ones are refused and left untouched.
  static int schema_version_supported();

  // The default file a new user gets (XDG base directory convention):
  // $XDG_DATA_HOME/werkbank/werkbank.db when XDG_DATA_HOME is set and absolute, else
  // $HOME/.local/share/werkbank/werkbank.db, else ./werkbank.db.
  static std::filesystem::path default_path();

  // Opens (and, with options.create, creates) the database file: foreign keys on, WAL
  // journal, busy timeout, schema migrated to schema_version_supported(). Fails with one
  // line naming the file when it is not an SQLite database, is corrupt, has a newer schema,
  // or cannot be created.
  //
  // A location "postgresql://USER@HOST:PORT/DBNAME" (or "postgres://…", any libpq URI
  // without a password: that comes from PGPASSWORD or ~/.pgpass) opens that PostgreSQL
  // database instead, with the same schema, migrated the same way.
  static Result<Database> open(const std::filesystem::path& file, const OpenOptions& options = {});
  // Whether `location` (a --db value) names a PostgreSQL server rather than a file.
  static bool is_server(std::string_view location);
  // A private database in memory (tests, scratch work); same schema, no file.
  static Result<Database> open_in_memory();

  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  // The file or URI ("" in memory), the schema version it has after opening, and the
  // workbench this connection writes into session rows.
  const std::filesystem::path& path() const;
  int schema_version() const;
  const std::string& bench() const;

  // --- assemblies ---------------------------------------------------------------------
  // Stores an assembly (parsed and canonicalised by assembly/), or returns the stored one
  // with the same structure. A notation that does not parse is an error with the parser's
  // message.
  Result<AddedAssembly> add_assembly(const NewAssembly& assembly);
  // The same for a notation (or liaison lines) recorded now, with its subassemblies.
  Result<AddedAssembly> add_assembly(std::string_view notation, Source source = Source::typed);

  Result<std::optional<AssemblyRecord>> find_by_id(AssemblyId id);
  // By name, regardless of case: "airplane", "Airplane" and "AIRPLANE" are one name.
  Result<std::optional<AssemblyRecord>> find_by_name(std::string_view name);
  // By structure: the canonical key of the liaison graph of `structure` (a notation, or
  // liaison lines separated by newlines or "; "), confirmed by an exact comparison of the
  // liaison graphs (isomorphism). Any description of the same assembly finds it (the three
  // descriptions of Fig. 2.5 find one row).
  Result<std::optional<AssemblyRecord>> find_by_structure(std::string_view structure);
  // By a canonical key as computed by assembly/ (exact text comparison).
  Result<std::optional<AssemblyRecord>> find_by_canonical_key(std::string_view key);
  // Every stored assembly with canonical key `key` (one, unless rows were imported or linked
  // by hand), by id.
  Result<std::vector<AssemblyRecord>> assemblies_with_key(std::string_view key);
  // A reference as a person types it: "#12" or "12" (an id), a name, or a notation (by
  // structure). An error says what was tried.
  Result<AssemblyRecord> resolve(std::string_view reference);

  // Every stored assembly, by id.
  Result<std::vector<AssemblyRecord>> list_assemblies();
  Result<std::int64_t> assembly_count();

  // --- subassemblies ------------------------------------------------------------------
  // Links `child` as the element at `position` of `parent`, in `role`. add_assembly does
  // this for nested notations; use this for structures known otherwise (process view).
  Status link_subassembly(AssemblyId parent, int position, AssemblyId child, SubassemblyRole role);
  // The subassemblies of `parent`, by position.
  Result<std::vector<SubassemblyLink>> subassemblies_of(AssemblyId parent);
  // The stored assemblies that contain `child` directly as a subassembly, by id.
  Result<std::vector<AssemblyRecord>> assemblies_containing(AssemblyId child);

  // --- names --------------------------------------------------------------------------
  // Gives `id` the name `name` (trimmed of surrounding white space; must not be empty).
  // Naming an assembly with a name it already has is fine; a name another assembly holds
  // is an error that says which assembly has it.
  Status name_assembly(AssemblyId id, std::string_view name);
  // Removes a name (regardless of case); an unknown name is an error.
  Status unname(std::string_view name);

  // --- plans --------------------------------------------------------------------------
  Result<PlanId> add_plan(AssemblyId assembly, std::string_view title, std::string_view steps,
                          std::string_view recorded_at = {});
  // The plans that build `assembly`, oldest first.
  Result<std::vector<PlanRecord>> plans_of(AssemblyId assembly);

  // --- sessions -----------------------------------------------------------------------
  // A new session of this connection's bench (OpenOptions::bench).
  Result<SessionId> begin_session(std::string_view title, std::string_view started_at = {});
  // Appends one event (a JSON object; anything else is an error) to the session's log.
  Status append_event(SessionId session, double t, std::string_view event_json);
  Result<std::vector<SessionEvent>> session_events(SessionId session);
  // Every session, by id; with `bench`, only that workbench's.
  Result<std::vector<SessionRecord>> list_sessions(std::string_view bench = {});

  // --- transactions -------------------------------------------------------------------
  // Runs `body` in one write transaction (BEGIN IMMEDIATE): committed when it returns ok,
  // rolled back when it returns an error. Calls inside a transaction join it. Use it to
  // batch many inserts (100 000 inserts in batches of 1000 take about a second).
  Status in_transaction(const std::function<Status()>& body);

  // --- whole contents -----------------------------------------------------------------
  // Everything as one JSON document (format "werkbank-db", with the schema version).
  // import_json of it into an empty database gives the same contents, ids included; into
  // a non-empty one the ids are renumbered and a name already present is an error (and
  // nothing is imported).
  Result<std::string> export_json();
  Status import_json(std::string_view json);

  // PRAGMA integrity_check: ok, or the first problem SQLite reports. PostgreSQL: every
  // foreign key and check is enforced by the server; this checks that it answers.
  Status check_integrity();

  struct Impl;  // defined in db/src; holds the backend's connection

 private:
  explicit Database(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The workbench name a bench gets without `--bench`: the host name ("workbench" when it has
// none).
std::string default_bench();

// The case folding names are compared under: Unicode simple lower-case mapping of every
// code point (so "Ä" and "ä", "Σ" and "σ" are the same), leading and trailing white space
// removed. Invalid UTF-8 bytes are kept as they are.
std::string fold_name(std::string_view name);

}  // namespace werkbank::db
