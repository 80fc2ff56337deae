// `werkbank db …`: the assembly database (db/), and the demo's database section.
//
//   werkbank db init                       create (or migrate) the database file
//   werkbank db list [--json]              every stored assembly
//   werkbank db show REF                   one assembly: names, structure, links, plans
//   werkbank db name REF NAME              give an assembly a(nother) name
//   werkbank db unname NAME                take a name away
//   werkbank db add NOTATION [--name NAME] [--plan FILE] [--source S]
//   werkbank db plans REF                  the construction plans of an assembly
//   werkbank db export [--json]            everything (JSON: for `db import`)
//   werkbank db import FILE                a `db export --json` document ("-": stdin)
//
// Every command takes --db PATH (default: Database::default_path(), the XDG data folder).
// REF is a name, #ID, or a notation (found by structure).
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::app {
namespace {

using db::AssemblyRecord;
using db::Database;

struct DbOptions {
  std::string database;  // --db PATH; empty = default
  bool json = false;
  std::string reference;
  std::string name;
  std::string notation;
  std::string plan_file;
  std::string source = "typed";
  std::string file;
};

std::filesystem::path database_path(const DbOptions& options) {
  return options.database.empty() ? Database::default_path()
                                  : std::filesystem::path(options.database);
}

// Opens the database; `create` for the commands that write. Prints the error.
std::optional<Database> open_database(const DbOptions& options, bool create) {
  std::error_code ec;
  if (!create && options.database.empty() &&
      !std::filesystem::exists(Database::default_path(), ec)) {
    std::cerr << "werkbank db: there is no database yet at " << Database::default_path().string()
              << " (`werkbank db init` or `werkbank db add NOTATION` creates it)\n";
    return std::nullopt;
  }
  db::OpenOptions open;
  open.create = create;
  auto opened = Database::open(database_path(options), open);
  if (!opened) {
    std::cerr << "werkbank db: " << opened.error().message << "\n";
    return std::nullopt;
  }
  return std::move(opened).value();
}

int fail(const Error& error) {
  std::cerr << "werkbank db: " << error.message << "\n";
  return 1;
}

std::string structure_text(const AssemblyRecord& r) {
  if (!r.notation.empty()) return r.notation;
  std::string out;
  for (const auto& l : r.liaison_lines) out += (out.empty() ? "" : "; ") + l;
  return out;
}

std::string quoted_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out.empty() ? "-" : out;
}

nlohmann::json record_json(const AssemblyRecord& r) {
  return {{"id", r.id},
          {"names", r.names},
          {"notation", r.notation},
          {"liaison", r.liaison_lines},
          {"canonical_key", r.canonical_key},
          {"source", std::string(to_string(r.source))},
          {"recorded_at", r.recorded_at}};
}

std::string dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// `text` padded with spaces to `width` characters (code points, not bytes), at least one.
std::string pad(const std::string& text, std::size_t width) {
  std::size_t characters = 0;
  for (unsigned char c : text) characters += (c & 0xC0) != 0x80;
  return text + std::string(characters < width ? width - characters : 1, ' ');
}

int run_init(const DbOptions& options) {
  auto database = open_database(options, true);
  if (!database) return 1;
  auto count = database->assembly_count();
  if (!count) return fail(count.error());
  std::cout << "werkbank database " << database->path().string() << ": schema version "
            << database->schema_version() << ", " << *count << " assemblies\n";
  return 0;
}

int run_list(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  auto all = database->list_assemblies();
  if (!all) return fail(all.error());
  if (options.json) {
    for (const auto& r : *all) std::cout << dump(record_json(r)) << "\n";
    return 0;
  }
  if (all->empty()) {
    std::cout << "No assemblies stored in " << database->path().string()
              << " (add one with `werkbank db add NOTATION`).\n";
    return 0;
  }
  std::cout << pad("id", 6) << pad("source", 9) << pad("names", 28) << "structure\n";
  for (const auto& r : *all) {
    std::cout << pad("#" + std::to_string(r.id), 6) << pad(std::string(to_string(r.source)), 9)
              << pad(quoted_names(r.names), 28) << structure_text(r) << "\n";
  }
  std::cout << "(" << all->size() << " assemblies in " << database->path().string() << ")\n";
  return 0;
}

void print_record(Database& database, const AssemblyRecord& r, std::ostream& out) {
  out << "assembly #" << r.id << "\n";
  out << "  names:          " << quoted_names(r.names) << "\n";
  out << "  source:         " << to_string(r.source) << ", recorded " << r.recorded_at << "\n";
  out << "  notation:       "
      << (r.notation.empty() ? "(none: stored as a liaison graph)" : r.notation) << "\n";
  for (std::size_t i = 0; i < r.liaison_lines.size(); ++i)
    out << (i == 0 ? "  liaison graph:  " : "                  ") << r.liaison_lines[i] << "\n";
  out << "  canonical key:  " << r.canonical_key << "\n";
  if (auto links = database.subassemblies_of(r.id); links && !links->empty()) {
    for (std::size_t i = 0; i < links->size(); ++i) {
      const auto& l = (*links)[i];
      auto child = database.find_by_id(l.child);
      out << (i == 0 ? "  subassemblies:  " : "                  ") << "element " << l.position
          << " (" << to_string(l.role) << "): #" << l.child;
      if (child && *child) out << " " << quoted_names((*child)->names);
      out << "\n";
    }
  }
  if (auto parents = database.assemblies_containing(r.id); parents && !parents->empty()) {
    out << "  part of:        ";
    for (std::size_t i = 0; i < parents->size(); ++i)
      out << (i ? ", #" : "#") << (*parents)[i].id << " " << quoted_names((*parents)[i].names);
    out << "\n";
  }
  if (auto plans = database.plans_of(r.id); plans && !plans->empty()) {
    for (std::size_t i = 0; i < plans->size(); ++i)
      out << (i == 0 ? "  plans:          " : "                  ") << "plan " << (*plans)[i].id
          << " \"" << (*plans)[i].title << "\"\n";
  }
}

int run_show(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  auto record = database->resolve(options.reference);
  if (!record) return fail(record.error());
  if (options.json) {
    std::cout << dump(record_json(*record)) << "\n";
    return 0;
  }
  print_record(*database, *record, std::cout);
  return 0;
}

int run_name(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  auto record = database->resolve(options.reference);
  if (!record) return fail(record.error());
  if (auto named = database->name_assembly(record->id, options.name); !named)
    return fail(named.error());
  std::cout << "assembly #" << record->id << " is called \"" << options.name << "\"\n";
  return 0;
}

int run_unname(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  if (auto removed = database->unname(options.name); !removed) return fail(removed.error());
  std::cout << "the name \"" << options.name << "\" is free again\n";
  return 0;
}

Result<std::string> read_text(const std::string& file) {
  if (file == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"cannot read " + file};
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The plan must build the assembly it is stored with: run it on the two-hand model
// (reasoning::run_plan, as `werkbank plan verify` and the dialog's guide do; names resolved
// from the database) and compare the last placed assembly by structure.
Status check_plan(Database& database, const std::string& text, const std::string& file,
                  const std::string& notation) {
  auto plan = assembly::parse_plan(text, file);
  if (!plan) return plan.error();
  db::DatabaseAssemblyStore store(database);
  const auto run = reasoning::run_plan(*plan, &store);
  if (!run.ok()) return Error{file + ": " + run.failure};
  if (!run.result) return Error{file + ": the plan places no assembly on the table"};
  auto wanted = assembly::parse_structure(notation);
  if (!wanted) return wanted.error();
  const auto built = assembly::LiaisonGraph::from_assembly(*run.result);
  if (!assembly::isomorphic(built, wanted.value()))
    return Error{file + ": the plan builds " + run.result->notation() + ", not " + notation};
  return ok_status();
}

int run_add(const DbOptions& options) {
  const auto source = db::source_from_string(options.source);
  if (!source) {
    std::cerr << "werkbank db add: --source must be visual, process, fused or typed, got '"
              << options.source << "'\n";
    return 2;
  }
  auto database = open_database(options, true);
  if (!database) return 1;
  std::string plan_text;
  if (!options.plan_file.empty()) {
    auto text = read_text(options.plan_file);
    if (!text) return fail(text.error());
    plan_text = std::move(text).value();
    if (auto checked = check_plan(*database, plan_text, options.plan_file, options.notation);
        !checked)
      return fail(checked.error());
  }
  db::AddedAssembly added;
  auto status = database->in_transaction([&]() -> Status {
    db::NewAssembly a;
    a.notation = options.notation;
    a.source = *source;
    auto result = database->add_assembly(a);
    if (!result) return result.error();
    added = *result;
    if (!options.name.empty())
      if (auto named = database->name_assembly(added.id, options.name); !named) return named;
    if (!options.plan_file.empty()) {
      const std::string title = std::filesystem::path(options.plan_file).filename().string();
      if (auto plan = database->add_plan(added.id, title, plan_text); !plan) return plan.error();
    }
    return ok_status();
  });
  if (!status) return fail(status.error());
  std::cout << (added.inserted ? "stored" : "already stored:") << " assembly #" << added.id;
  if (!options.name.empty()) std::cout << " \"" << options.name << "\"";
  if (!options.plan_file.empty()) std::cout << " with the plan " << options.plan_file;
  std::cout << "\n";
  return 0;
}

int run_plans(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  auto record = database->resolve(options.reference);
  if (!record) return fail(record.error());
  auto plans = database->plans_of(record->id);
  if (!plans) return fail(plans.error());
  if (plans->empty()) {
    std::cout << "assembly #" << record->id << " " << quoted_names(record->names)
              << " has no construction plan\n";
    return 0;
  }
  for (const auto& p : *plans) {
    std::cout << "# plan " << p.id << " \"" << p.title << "\" for assembly #" << record->id
              << ", recorded " << p.recorded_at << "\n"
              << p.steps << (p.steps.empty() || p.steps.back() == '\n' ? "" : "\n");
  }
  return 0;
}

int run_export(const DbOptions& options) {
  auto database = open_database(options, false);
  if (!database) return 1;
  if (options.json) {
    auto exported = database->export_json();
    if (!exported) return fail(exported.error());
    std::cout << *exported;
    return 0;
  }
  // Text: what a person reads, one block per assembly (use --json to import it again).
  auto all = database->list_assemblies();
  if (!all) return fail(all.error());
  std::cout << "# werkbank database " << database->path().string() << ", schema version "
            << database->schema_version() << ", " << all->size() << " assemblies\n";
  for (const auto& r : *all) {
    std::cout << "\n";
    print_record(*database, r, std::cout);
    if (auto plans = database->plans_of(r.id); plans)
      for (const auto& p : *plans) std::cout << "  plan " << p.id << ":\n" << p.steps;
  }
  if (auto sessions = database->list_sessions(); sessions && !sessions->empty()) {
    std::cout << "\n";
    for (const auto& s : *sessions)
      std::cout << "session #" << s.id << " \"" << s.title << "\", started " << s.started_at << ", "
                << s.event_count << " events\n";
  }
  return 0;
}

int run_import(const DbOptions& options) {
  auto text = read_text(options.file);
  if (!text) return fail(text.error());
  auto database = open_database(options, true);
  if (!database) return 1;
  if (auto imported = database->import_json(*text); !imported)
    return fail(Error{options.file + ": " + imported.error().message});
  auto count = database->assembly_count();
  if (!count) return fail(count.error());
  std::cout << "imported " << options.file << " into " << database->path().string() << " ("
            << *count << " assemblies now)\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "db", "The assembly database: stored assemblies, their names, plans and sessions");
  cmd->require_subcommand(1, 1);
  auto options = std::make_shared<DbOptions>();
  const std::string db_help = "Database file (default: " + Database::default_path().string() +
                              ", i.e. $XDG_DATA_HOME/werkbank/werkbank.db or "
                              "~/.local/share/werkbank/werkbank.db)";
  auto sub = [&](const char* name, const char* help, int (*run)(const DbOptions&)) {
    auto* s = cmd->add_subcommand(name, help);
    s->add_option("--db", options->database, db_help);
    on_run(s, invocation, [options, run] { return run(*options); });
    return s;
  };
  sub("init", "Create the database file (or bring its schema up to date)", &run_init);
  sub("list", "List every stored assembly", &run_list)
      ->add_flag("--json", options->json, "One JSON object per assembly");
  auto* show = sub("show", "Show one assembly: names, structure, subassemblies, plans", &run_show);
  show->add_option("REF", options->reference, "A name, #ID, or a notation")->required();
  show->add_flag("--json", options->json, "As one JSON object");
  auto* name = sub("name", "Give an assembly a name (unique regardless of case)", &run_name);
  name->add_option("REF", options->reference, "A name, #ID, or a notation")->required();
  name->add_option("NAME", options->name, "The new name (any text; quote it)")->required();
  sub("unname", "Take a name away from its assembly", &run_unname)
      ->add_option("NAME", options->name, "The name")
      ->required();
  auto* add = sub("add", "Store an assembly (its subassemblies too)", &run_add);
  add->add_option("NOTATION", options->notation,
                  "Assembly notation, e.g. '(red-round-bolt wood-bar3 yellow-cube)', or liaison "
                  "lines separated by ';'")
      ->required();
  add->add_option("--name", options->name, "Name it");
  add->add_option("--plan", options->plan_file,
                  "Construction plan file to store with it (checked: it must build it)");
  add->add_option("--source", options->source,
                  "Where the structure came from: visual, process, fused or typed (default)");
  sub("plans", "Print the construction plans of an assembly", &run_plans)
      ->add_option("REF", options->reference, "A name, #ID, or a notation")
      ->required();
  sub("export", "Print everything (--json: a document `db import` reads back)", &run_export)
      ->add_flag("--json", options->json, "As one JSON document");
  sub("import", "Add the contents of a `db export --json` document", &run_import)
      ->add_option("FILE", options->file, "The document ('-': standard input)")
      ->required();
}

// The demo: what the session built (the replay section's assembly) is stored in the
// database a new user gets, named, and read back through a fresh connection.
int demo_database(DemoContext& context) {
  const std::filesystem::path file =
      context.database.empty() ? Database::default_path() : context.database;
  const auto fact = context.facts.find("reasoning.assembly");
  const std::string notation = fact != context.facts.end()
                                   ? fact->second
                                   : "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
  context.out << "The database file: " << file.string()
              << (context.database.empty() ? " (the default, XDG data folder)" : " (--db)")
              << ".\n";
  {
    auto opened = Database::open(file);
    if (!opened) {
      context.out << opened.error().message << "\n";
      return 1;
    }
    Database& database = opened.value();
    context.out << "What the session built: " << notation
                << (fact != context.facts.end() ? "" : " (Fig. 2.5; no session ran before)")
                << "\n";
    db::NewAssembly a;
    a.notation = notation;
    a.source = db::Source::process;
    auto added = database.add_assembly(a);
    if (!added) {
      context.out << added.error().message << "\n";
      return 1;
    }
    context.out << (added->inserted ? "Stored as assembly #" : "Already stored as assembly #")
                << added->id << ".\n";
    std::string name = "airplane";
    if (auto named = database.name_assembly(added->id, name); !named) {
      context.out << named.error().message << "\n";
      name = "demo airplane #" + std::to_string(added->id);
      if (auto again = database.name_assembly(added->id, name); !again) {
        context.out << again.error().message << "\n";
        return 1;
      }
    }
    context.out << "Named \"" << name << "\" (\"This is the " << name << "\", thesis p. 135).\n";
    if (auto scene = context.facts.find("reasoning.scene"); scene != context.facts.end()) {
      auto session = database.begin_session("werkbank demo");
      if (session) {
        auto logged = database.append_event(
            *session, 0.0, "{\"event\":\"scene\",\"scene\":" + scene->second + "}");
        if (logged)
          context.out << "The session's final scene is logged as session #" << *session << ".\n";
      }
    }
    context.facts["db.name"] = name;
  }
  // Read back through a new connection, as `take the airplane` tomorrow would.
  auto reopened = Database::open(file);
  if (!reopened) {
    context.out << reopened.error().message << "\n";
    return 1;
  }
  Database& database = reopened.value();
  auto record = database.resolve(context.facts["db.name"]);
  if (!record) {
    context.out << record.error().message << "\n";
    return 1;
  }
  context.out << "\nRead back by name (\"" << context.facts["db.name"] << "\"):\n";
  print_record(database, *record, context.out);
  auto by_structure = database.find_by_structure(notation);
  if (by_structure && *by_structure)
    context.out << "Found by structure (canonical liaison-graph key) as well: #"
                << (*by_structure)->id << ".\n";
  auto count = database.assembly_count();
  if (count) context.out << "The database holds " << *count << " assemblies.\n";
  context.facts["db.assembly"] = std::to_string(record->id);
  return 0;
}

const CommandRegistration registration{40, &setup};
const DemoRegistration demo{40, "The assembly database", &demo_database};

}  // namespace
}  // namespace werkbank::app
