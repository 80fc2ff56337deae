#include "schema.hpp"

namespace werkbank::db::detail {

namespace {

// Version 1: assemblies, their names, subassembly links and construction plans.
// Names are unique by their folded form (fold_name), not by SQLite's ASCII-only NOCASE.
constexpr std::string_view kVersion1 = R"sql(
CREATE TABLE assemblies (
  id            INTEGER PRIMARY KEY,
  notation      TEXT NOT NULL,
  liaison       TEXT NOT NULL,
  canonical_key TEXT NOT NULL,
  source        TEXT NOT NULL CHECK (source IN ('visual', 'process', 'fused', 'typed')),
  recorded_at   TEXT NOT NULL
);
CREATE INDEX assemblies_by_canonical_key ON assemblies (canonical_key);

CREATE TABLE names (
  folded      TEXT NOT NULL PRIMARY KEY,
  name        TEXT NOT NULL,
  assembly_id INTEGER NOT NULL REFERENCES assemblies (id) ON DELETE CASCADE
);
CREATE INDEX names_by_assembly ON names (assembly_id);

CREATE TABLE subassemblies (
  parent_id INTEGER NOT NULL REFERENCES assemblies (id) ON DELETE CASCADE,
  position  INTEGER NOT NULL CHECK (position >= 0),
  child_id  INTEGER NOT NULL REFERENCES assemblies (id),
  role      TEXT NOT NULL CHECK (role IN ('bolt', 'misc', 'nut')),
  PRIMARY KEY (parent_id, position)
);
CREATE INDEX subassemblies_by_child ON subassemblies (child_id);

CREATE TABLE plans (
  id          INTEGER PRIMARY KEY,
  assembly_id INTEGER NOT NULL REFERENCES assemblies (id) ON DELETE CASCADE,
  title       TEXT NOT NULL,
  steps       TEXT NOT NULL,
  recorded_at TEXT NOT NULL
);
CREATE INDEX plans_by_assembly ON plans (assembly_id);
)sql";

// Version 2: sessions and their event logs (one JSON object per event), and the
// application id that marks the file as werkbank's.
constexpr std::string_view kVersion2 = R"sql(
CREATE TABLE sessions (
  id         INTEGER PRIMARY KEY,
  title      TEXT NOT NULL,
  started_at TEXT NOT NULL
);

CREATE TABLE session_events (
  session_id INTEGER NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
  sequence   INTEGER NOT NULL CHECK (sequence >= 0),
  t          REAL NOT NULL,
  event      TEXT NOT NULL CHECK (json_valid(event) AND json_type(event) = 'object'),
  PRIMARY KEY (session_id, sequence)
);

PRAGMA application_id = 2003987298;
)sql";

}  // namespace

const std::vector<std::string_view>& migrations() {
  static const std::vector<std::string_view> all{kVersion1, kVersion2};
  return all;
}

}  // namespace werkbank::db::detail
