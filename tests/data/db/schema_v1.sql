-- A werkbank database of schema version 1 (before sessions), as werkbank 0.1 wrote it:
-- the fixture of DatabaseFile.MigratesAVersion1FileForward. Never edit it to match a
-- later schema; it stands for files that exist.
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

INSERT INTO assemblies (id, notation, liaison, canonical_key, source, recorded_at)
VALUES (1, '(red-round-bolt wood-bar3 yellow-cube)', 'red-round-bolt - wood-bar3 - yellow-cube',
        'red-round-bolt - wood-bar3 - yellow-cube', 'visual', '2026-12-01T10:00:00Z');
INSERT INTO names (folded, name, assembly_id) VALUES ('airplane', 'Airplane', 1);
INSERT INTO plans (assembly_id, title, steps, recorded_at)
VALUES (1, 'the v1 plan', 'pick red-round-bolt
pick bar3
put
pick yellow-cube
screw
', '2026-12-01T10:05:00Z');
PRAGMA user_version = 1;
