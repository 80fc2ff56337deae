// `werkbank db …`: the assembly database (db/commands.hpp does the work), and the demo's
// database section. Every command takes --db PATH or postgresql://…; the commands that only
// read open it read-only. REF is a name, #ID, or a notation (found by structure).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/bounded_lines.hpp"
#include "werkbank/db/built_assembly.hpp"
#include "werkbank/db/commands.hpp"

namespace werkbank::app {
namespace {

using db::Database;

struct DbOptions {
  std::string database;  // --db PATH; empty = default
  bool json = false;
  std::string reference, name, file;
  db::AssemblyToStore add;
  std::string source = "typed";
  std::string bench;  // db sessions --bench
};

int done(const Status& status) {
  if (status) return 0;
  std::cerr << "werkbank db: " << status.error().message << "\n";
  return 1;
}

// How a command opens the database.
enum class Access { read, write, create };

// Opens the database (read-only, for writing, or created when missing) and runs `body` on it.
int with_database(const DbOptions& o, Access access, const std::function<Status(Database&)>& body) {
  auto database =
      db::open_for_command(o.database, access == Access::create, access == Access::read);
  return done(database ? body(database.value()) : Status(database.error()));
}

int run_add(DbOptions o) {
  const auto source = db::source_from_string(o.source);
  if (!source) {
    std::cerr << "werkbank db add: --source must be visual, process, fused or typed, got '"
              << o.source << "'\n";
    return 2;
  }
  o.add.source = *source;
  return with_database(o, Access::create, [&](Database& database) -> Status {
    if (!o.add.plan_file.empty()) {
      auto text = core::read_text_lines(o.add.plan_file);
      if (!text) return text.error();
      o.add.plan_text = std::move(text).value();
    }
    return db::store_assembly(database, o.add, std::cout);
  });
}

int run_import(const DbOptions& o) {
  auto text = read_text(o.file, true);
  if (!text) return done(text.error());
  return with_database(o, Access::create, [&](Database& database) {
    return db::import_document(database, o.file, *text, std::cout);
  });
}

using Body = std::function<Status(const DbOptions&, Database&)>;

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "db", "The assembly database: stored assemblies, their names, plans and sessions");
  cmd->require_subcommand(1, 1);
  auto o = std::make_shared<DbOptions>();
  const std::string db_help = "Database file (default: " + Database::default_path().string() +
                              ", i.e. $XDG_DATA_HOME/werkbank/werkbank.db or "
                              "~/.local/share/werkbank/werkbank.db), or a PostgreSQL server: "
                              "postgresql://USER@HOST:PORT/DBNAME (password from PGPASSWORD or "
                              "~/.pgpass)";
  const auto sub = [&](const char* name, const char* help, std::function<int()> run) {
    auto* s = cmd->add_subcommand(name, help);
    s->add_option("--db", o->database, db_help);
    on_run(s, invocation, std::move(run));
    return s;
  };
  // A command that opens the database and runs `body`.
  const auto on = [o](Access access, Body body) {
    return [o, access, body] {
      return with_database(*o, access, [&](Database& d) { return body(*o, d); });
    };
  };
  const auto ref = [&](CLI::App* s) {
    s->add_option("REF", o->reference, "A name, #ID, or a notation")->required();
  };
  sub("init", "Create the database file (or bring its schema up to date)",
      on(Access::create, [](auto&, Database& d) { return db::print_summary(d, std::cout); }));
  sub("list", "List every stored assembly",
      on(Access::read, [](auto& o, Database& d) { return db::print_list(d, o.json, std::cout); }))
      ->add_flag("--json", o->json, "One JSON object per assembly");
  auto* show = sub("show", "Show one assembly: names, structure, subassemblies, plans",
                   on(Access::read, [](auto& o, Database& d) {
                     return db::print_show(d, o.reference, o.json, std::cout);
                   }));
  ref(show);
  show->add_flag("--json", o->json, "As one JSON object");
  auto* name = sub("name", "Give an assembly a name (unique regardless of case)",
                   on(Access::write, [](auto& o, Database& d) {
                     return db::print_named(d, o.reference, o.name, std::cout);
                   }));
  ref(name);
  name->add_option("NAME", o->name, "The new name (any text; quote it)")->required();
  sub("unname", "Take a name away from its assembly",
      on(Access::write,
         [](auto& o, Database& d) { return db::print_unnamed(d, o.name, std::cout); }))
      ->add_option("NAME", o->name, "The name")
      ->required();
  auto* add = sub("add", "Store an assembly (its subassemblies too)", [o] { return run_add(*o); });
  add->add_option("NOTATION", o->add.notation,
                  "Assembly notation, e.g. '(red-round-bolt wood-bar3 yellow-cube)', or liaison "
                  "lines separated by ';'")
      ->required();
  add->add_option("--name", o->add.name, "Name it");
  add->add_option("--plan", o->add.plan_file,
                  "Construction plan file to store with it (checked: it must build it)");
  add->add_option("--source", o->source,
                  "Where the structure came from: visual, process, fused or typed (default)");
  ref(sub("plans", "Print the construction plans of an assembly",
          on(Access::read,
             [](auto& o, auto& d) { return db::print_plans(d, o.reference, std::cout); })));
  sub("export", "Print everything (--json: a document `db import` reads back)",
      on(Access::read, [](auto& o, Database& d) { return db::print_export(d, o.json, std::cout); }))
      ->add_flag("--json", o->json, "As one JSON document");
  sub("sessions", "List the stored sessions: id, bench, start, events, title",
      on(Access::read,
         [](auto& o, Database& d) { return db::print_sessions(d, o.bench, std::cout); }))
      ->add_option("--bench", o->bench, "Only the sessions of this workbench");
  sub("import", "Add the contents of a `db export --json` document", [o] { return run_import(*o); })
      ->add_option("FILE", o->file, "The document ('-': standard input)")
      ->required();
}

// The demo: what the session built is stored in the database a new user gets, named, and
// read back through a fresh connection (db/built_assembly.hpp).
int demo_database(DemoContext& context) {
  const auto fact = [&](const char* key) -> std::optional<std::string> {
    auto it = context.facts.find(key);
    return it == context.facts.end() ? std::nullopt : std::optional(it->second);
  };
  auto kept = db::keep_built_assembly(
      {context.database, fact("reasoning.assembly"), fact("reasoning.scene")}, context.out);
  if (!kept) return 1;
  context.facts["db.name"] = kept->name;
  context.facts["db.assembly"] = std::to_string(kept->id);
  return 0;
}

const CommandRegistration registration{40, &setup};
const DemoRegistration demo{40, "The assembly database", &demo_database};

}  // namespace
}  // namespace werkbank::app
