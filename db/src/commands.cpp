// The work of `werkbank db …` (commands.hpp).
#include "werkbank/db/commands.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::db {
namespace {

std::string structure_text(const AssemblyRecord& r) {
  if (!r.notation.empty()) return r.notation;
  std::string out;
  for (const auto& l : r.liaison_lines) out += (out.empty() ? "" : "; ") + l;
  return out;
}

std::string record_json(const AssemblyRecord& r) {
  const nlohmann::json j{{"id", r.id},
                         {"names", r.names},
                         {"notation", r.notation},
                         {"liaison", r.liaison_lines},
                         {"canonical_key", r.canonical_key},
                         {"source", std::string(to_string(r.source))},
                         {"recorded_at", r.recorded_at}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// `text` padded with spaces to `width` characters (code points, not bytes), at least one.
std::string pad(const std::string& text, std::size_t width) {
  std::size_t characters = 0;
  for (unsigned char c : text) characters += (c & 0xC0) != 0x80;
  return text + std::string(characters < width ? width - characters : 1, ' ');
}

// The plan must build the assembly it is stored with (commands.hpp, store_assembly).
Status check_plan(Database& database, const std::string& text, const std::string& file,
                  const std::string& notation) {
  auto plan = assembly::parse_plan(text, file);
  if (!plan) return plan.error();
  DatabaseAssemblyStore store(database);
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

// What print_record says about an assembly's links: subassemblies, parents, plans.
void print_links(Database& database, const AssemblyRecord& r, std::ostream& out) {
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

}  // namespace

Result<Database> open_for_command(const std::string& file, bool create, bool read_only) {
  std::error_code ec;
  if (!create && file.empty() && !std::filesystem::exists(Database::default_path(), ec))
    return Error{"there is no database yet at " + Database::default_path().string() +
                 " (`werkbank db init` or `werkbank db add NOTATION` creates it)"};
  OpenOptions open;
  open.create = create && !read_only;
  open.read_only = read_only;
  return Database::open(file.empty() ? Database::default_path() : std::filesystem::path(file),
                        open);
}

std::string quoted_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out.empty() ? "-" : out;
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
  print_links(database, r, out);
}

Status print_summary(Database& database, std::ostream& out) {
  auto count = database.assembly_count();
  if (!count) return count.error();
  out << "werkbank database " << database.path().string() << ": schema version "
      << database.schema_version() << ", " << *count << " assemblies\n";
  return ok_status();
}

Status print_list(Database& database, bool json, std::ostream& out) {
  auto all = database.list_assemblies();
  if (!all) return all.error();
  if (json) {
    for (const auto& r : *all) out << record_json(r) << "\n";
    return ok_status();
  }
  if (all->empty()) {
    out << "No assemblies stored in " << database.path().string()
        << " (add one with `werkbank db add NOTATION`).\n";
    return ok_status();
  }
  out << pad("id", 6) << pad("source", 9) << pad("names", 28) << "structure\n";
  for (const auto& r : *all)
    out << pad("#" + std::to_string(r.id), 6) << pad(std::string(to_string(r.source)), 9)
        << pad(quoted_names(r.names), 28) << structure_text(r) << "\n";
  out << "(" << all->size() << " assemblies in " << database.path().string() << ")\n";
  return ok_status();
}

Status print_show(Database& database, std::string_view reference, bool json, std::ostream& out) {
  auto record = database.resolve(reference);
  if (!record) return record.error();
  if (json)
    out << record_json(*record) << "\n";
  else
    print_record(database, *record, out);
  return ok_status();
}

Status print_named(Database& database, std::string_view reference, const std::string& name,
                   std::ostream& out) {
  auto record = database.resolve(reference);
  if (!record) return record.error();
  if (auto named = database.name_assembly(record->id, name); !named) return named;
  out << "assembly #" << record->id << " is called \"" << name << "\"\n";
  return ok_status();
}

Status print_unnamed(Database& database, const std::string& name, std::ostream& out) {
  auto removed = database.unname(name);
  if (removed) out << "the name \"" << name << "\" is free again\n";
  return removed;
}

Status print_plans(Database& database, std::string_view reference, std::ostream& out) {
  auto record = database.resolve(reference);
  if (!record) return record.error();
  auto plans = database.plans_of(record->id);
  if (!plans) return plans.error();
  if (plans->empty())
    out << "assembly #" << record->id << " " << quoted_names(record->names)
        << " has no construction plan\n";
  for (const auto& p : *plans)
    out << "# plan " << p.id << " \"" << p.title << "\" for assembly #" << record->id
        << ", recorded " << p.recorded_at << "\n"
        << p.steps << (p.steps.empty() || p.steps.back() == '\n' ? "" : "\n");
  return ok_status();
}

Status print_export(Database& database, bool json, std::ostream& out) {
  if (json) {
    auto exported = database.export_json();
    if (!exported) return exported.error();
    out << *exported;
    return ok_status();
  }
  // Text: what a person reads, one block per assembly (use --json to import it again).
  auto all = database.list_assemblies();
  if (!all) return all.error();
  out << "# werkbank database " << database.path().string() << ", schema version "
      << database.schema_version() << ", " << all->size() << " assemblies\n";
  for (const auto& r : *all) {
    out << "\n";
    print_record(database, r, out);
    if (auto plans = database.plans_of(r.id); plans)
      for (const auto& p : *plans) out << "  plan " << p.id << ":\n" << p.steps;
  }
  if (auto sessions = database.list_sessions(); sessions && !sessions->empty()) {
    out << "\n";
    for (const auto& s : *sessions)
      out << "session #" << s.id << " \"" << s.title << "\", started " << s.started_at << ", "
          << s.event_count << " events" << (s.bench.empty() ? "" : ", bench " + s.bench) << "\n";
  }
  return ok_status();
}

Status print_sessions(Database& database, std::string_view bench, std::ostream& out) {
  auto sessions = database.list_sessions(bench);
  if (!sessions) return sessions.error();
  if (sessions->empty()) {
    out << "No sessions" << (bench.empty() ? "" : " of bench " + std::string(bench))
        << " stored in " << database.path().string() << "\n";
    return ok_status();
  }
  out << "id  bench  started  events  title\n";
  for (const auto& s : *sessions)
    out << s.id << "  " << (s.bench.empty() ? "-" : s.bench) << "  " << s.started_at << "  "
        << s.event_count << "  " << s.title << "\n";
  return ok_status();
}

Status store_assembly(Database& database, const AssemblyToStore& a, std::ostream& out) {
  const bool with_plan = !a.plan_file.empty();
  if (with_plan)
    if (auto checked = check_plan(database, a.plan_text, a.plan_file, a.notation); !checked)
      return checked;
  AddedAssembly added;
  auto status = database.in_transaction([&]() -> Status {
    NewAssembly assembly;
    assembly.notation = a.notation;
    assembly.source = a.source;
    auto result = database.add_assembly(assembly);
    if (!result) return result.error();
    added = *result;
    if (!a.name.empty())
      if (auto named = database.name_assembly(added.id, a.name); !named) return named;
    const std::string title = std::filesystem::path(a.plan_file).filename().string();
    if (with_plan)
      if (auto plan = database.add_plan(added.id, title, a.plan_text); !plan) return plan.error();
    return ok_status();
  });
  if (!status) return status;
  out << (added.inserted ? "stored" : "already stored:") << " assembly #" << added.id;
  if (!a.name.empty()) out << " \"" << a.name << "\"";
  if (with_plan) out << " with the plan " << a.plan_file;
  out << "\n";
  return ok_status();
}

Status import_document(Database& database, const std::string& file, std::string_view text,
                       std::ostream& out) {
  if (auto imported = database.import_json(text); !imported)
    return Error{file + ": " + imported.error().message};
  auto count = database.assembly_count();
  if (!count) return count.error();
  out << "imported " << file << " into " << database.path().string() << " (" << *count
      << " assemblies now)\n";
  return ok_status();
}

}  // namespace werkbank::db
