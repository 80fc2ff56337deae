#pragma once
// The work of `werkbank db …`, one function per command: each reads or changes the database
// and writes what the command prints to `out`; a failure comes back as the Status whose
// message the command prints after "werkbank db: ".
//
//   auto database = open_for_command("", false);   // the default database, which must exist
//   print_list(*database, false, std::cout);        // id  source  names  structure
//   print_show(*database, "airplane", false, std::cout);

#include <iosfwd>
#include <string>

#include "werkbank/db/database.hpp"

namespace werkbank::db {

// `file` ("" = Database::default_path(), or a PostgreSQL URI), created when `create`; without
// it a missing default database is an error that says which command makes one. `read_only`:
// for the commands that only read (a read-only file works; nothing is written).
Result<Database> open_for_command(const std::string& file, bool create, bool read_only = false);

// "\"a\", \"b\"" or "-" without names.
std::string quoted_names(const std::vector<std::string>& names);
// One assembly: names, source, notation, liaison graph, key, subassemblies, parents, plans.
void print_record(Database& database, const AssemblyRecord& record, std::ostream& out);

// `db init`: "werkbank database FILE: schema version N, K assemblies".
Status print_summary(Database& database, std::ostream& out);
// `db list`: a table (or one JSON line per assembly).
Status print_list(Database& database, bool json, std::ostream& out);
// `db show REF`: print_record (or one JSON line).
Status print_show(Database& database, std::string_view reference, bool json, std::ostream& out);
// `db plans REF`: every plan with a "# plan …" header line.
Status print_plans(Database& database, std::string_view reference, std::ostream& out);
// `db name REF NAME`: "assembly #ID is called \"NAME\"".
Status print_named(Database& database, std::string_view reference, const std::string& name,
                   std::ostream& out);
// `db unname NAME`: "the name \"NAME\" is free again".
Status print_unnamed(Database& database, const std::string& name, std::ostream& out);
// `db sessions [--bench NAME]`: one line per stored session (id, bench, start, events, title).
Status print_sessions(Database& database, std::string_view bench, std::ostream& out);
// `db export`: everything as text (or the JSON document `db import` reads).
Status print_export(Database& database, bool json, std::ostream& out);

// `db add NOTATION [--name N] [--plan FILE]`: in one transaction. The plan must build the
// assembly: it is run on the two-hand model (reasoning::run_plan, names resolved from the
// database) and the last placed assembly compared by structure before anything is stored.
struct AssemblyToStore {
  std::string notation;
  Source source = Source::typed;
  std::string name;       // "" = unnamed
  std::string plan_file;  // "" = no plan; its file name is the plan's title
  std::string plan_text;
};
// Prints "stored assembly #ID …" or "already stored: assembly #ID …".
Status store_assembly(Database& database, const AssemblyToStore& assembly, std::ostream& out);

// `db import FILE`: the document read from `file` ("-" for standard input, in messages).
Status import_document(Database& database, const std::string& file, std::string_view text,
                       std::ostream& out);

}  // namespace werkbank::db
