// The whole database as one JSON document, and back:
//
//   {"format": "werkbank-db", "schema": 3,
//    "assemblies": [{"id": 1, "notation": "(…)", "liaison": ["bolt#1 - …"],
//                    "canonical_key": "…", "source": "fused", "recorded_at": "…",
//                    "names": ["airplane"],
//                    "subassemblies": [{"position": 1, "role": "misc", "id": 2}]}, …],
//    "plans": [{"id": 1, "assembly": 1, "title": "…", "steps": "…", "recorded_at": "…"}],
//    "sessions": [{"id": 1, "title": "…", "started_at": "…", "bench": "…",
//                  "events": [{"t": 12.9, "event": {…}}]}]}
//
// Import re-computes nothing: the stored liaison lines and keys are taken as written, so an
// export imported into an empty database gives the same contents, ids included.
#include <map>
#include <nlohmann/json.hpp>

#include "connection.hpp"
#include "schema.hpp"
#include "structure.hpp"
#include "werkbank/db/database.hpp"

namespace werkbank::db {

using nlohmann::json;

Result<std::string> Database::export_json() {
  return detail::guarded(*impl_, "exporting", [&]() -> Result<std::string> {
    // One read transaction, so the document is one consistent snapshot.
    const bool own = impl_->depth == 0;
    if (own) impl_->sql->exec("BEGIN");
    struct End {
      Database::Impl& impl;
      bool own;
      ~End() {
        if (!own) return;
        try {
          impl.sql->exec("COMMIT");
        } catch (...) {
        }
      }
    } end{*impl_, own};
    json doc{{"format", "werkbank-db"}, {"schema", impl_->version}};
    auto assemblies = list_assemblies();
    if (!assemblies) return assemblies.error();
    json list = json::array();
    for (const auto& a : *assemblies) {
      json subs = json::array();
      auto links = subassemblies_of(a.id);
      if (!links) return links.error();
      for (const auto& l : *links)
        subs.push_back({{"position", l.position}, {"role", to_string(l.role)}, {"id", l.child}});
      list.push_back({{"id", a.id},
                      {"notation", a.notation},
                      {"liaison", a.liaison_lines},
                      {"canonical_key", a.canonical_key},
                      {"source", to_string(a.source)},
                      {"recorded_at", a.recorded_at},
                      {"names", a.names},
                      {"subassemblies", subs}});
    }
    doc["assemblies"] = std::move(list);
    json plans = json::array();
    auto& q = impl_->statement(
        "SELECT id, assembly_id, title, steps, recorded_at FROM plans ORDER BY id");
    while (q.executeStep())
      plans.push_back({{"id", q.getColumn(0).getInt64()},
                       {"assembly", q.getColumn(1).getInt64()},
                       {"title", q.getColumn(2).getString()},
                       {"steps", q.getColumn(3).getString()},
                       {"recorded_at", q.getColumn(4).getString()}});
    q.reset();
    doc["plans"] = std::move(plans);
    json sessions = json::array();
    auto listed = list_sessions();
    if (!listed) return listed.error();
    for (const auto& s : *listed) {
      auto events = session_events(s.id);
      if (!events) return events.error();
      json log = json::array();
      for (const auto& e : *events) log.push_back({{"t", e.t}, {"event", json::parse(e.json)}});
      sessions.push_back({{"id", s.id},
                          {"title", s.title},
                          {"started_at", s.started_at},
                          {"bench", s.bench},
                          {"events", log}});
    }
    doc["sessions"] = std::move(sessions);
    return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  });
}

namespace {

// Reads a required field of an object, with a message that says where.
template <typename T>
Result<T> field(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) return Error{where + " has no \"" + key + "\""};
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    return Error{where + ": \"" + key + "\" has the wrong type (" + it->type_name() + ")"};
  }
}

}  // namespace

Status Database::import_json(std::string_view text) {
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    return Status::failure(
        "the import is not a JSON object (expected a `werkbank db export "
        "--json` document)");
  if (doc.value("format", std::string()) != "werkbank-db")
    return Status::failure(
        "the import is not a werkbank-db export (its \"format\" is not "
        "\"werkbank-db\")");
  const int schema = doc.value("schema", 0);
  if (schema > schema_version_supported())
    return Status::failure("the import was written with schema version " + std::to_string(schema) +
                           ", newer than this werkbank knows (" +
                           std::to_string(schema_version_supported()) + ")");
  for (const char* key : {"assemblies", "plans", "sessions"})
    if (doc.contains(key) && !doc[key].is_array())
      return Status::failure(std::string("the import's \"") + key + "\" is not a list");
  static const json empty = json::array();
  const json& assemblies = doc.contains("assemblies") ? doc["assemblies"] : empty;
  const json& plans = doc.contains("plans") ? doc["plans"] : empty;
  const json& sessions = doc.contains("sessions") ? doc["sessions"] : empty;

  return in_transaction([&]() -> Status {
    auto& count = impl_->statement(
        "SELECT (SELECT count(*) FROM assemblies) + (SELECT count(*) FROM plans) + "
        "(SELECT count(*) FROM sessions)");
    count.executeStep();
    const bool keep_ids = count.getColumn(0).getInt64() == 0;
    count.reset();
    std::map<std::int64_t, AssemblyId> ids;  // exported id -> id here

    // Assemblies first (without links: a link may point forward), then names and links.
    for (std::size_t i = 0; i < assemblies.size(); ++i) {
      const json& a = assemblies[i];
      const std::string where = "assembly " + std::to_string(i + 1) + " of the import";
      if (!a.is_object()) return Status::failure(where + " is not an object");
      auto id = field<std::int64_t>(a, "id", where);
      auto notation = field<std::string>(a, "notation", where);
      auto liaison = field<std::vector<std::string>>(a, "liaison", where);
      auto key = field<std::string>(a, "canonical_key", where);
      auto source = field<std::string>(a, "source", where);
      auto recorded = field<std::string>(a, "recorded_at", where);
      for (const Error* e :
           {id ? nullptr : &id.error(), notation ? nullptr : &notation.error(),
            liaison ? nullptr : &liaison.error(), key ? nullptr : &key.error(),
            source ? nullptr : &source.error(), recorded ? nullptr : &recorded.error()})
        if (e) return *e;
      if (!source_from_string(*source))
        return Status::failure(where + ": unknown source '" + *source +
                               "' (visual, process, fused or typed)");
      if (ids.count(*id)) return Status::failure(where + ": id " + std::to_string(*id) + " twice");
      // COALESCE(NULL, …) gives a fresh id on both backends (an identity column refuses a
      // NULL; SQLite's rowid takes it as "next").
      auto& insert = impl_->statement(
          "INSERT INTO assemblies (id, notation, liaison, canonical_key, source, recorded_at) "
          "VALUES (COALESCE(?, (SELECT coalesce(max(id), 0) + 1 FROM assemblies)), ?, ?, ?, ?, ?) "
          "RETURNING id");
      if (keep_ids)
        insert.bind(1, static_cast<std::int64_t>(*id));
      else
        insert.bind(1);  // NULL: a fresh id
      insert.bind(2, *notation);
      insert.bind(3, detail::join_lines(*liaison));
      insert.bind(4, *key);
      insert.bind(5, *source);
      insert.bind(6, *recorded);
      insert.executeStep();
      ids[*id] = insert.getColumn(0).getInt64();
      insert.reset();
    }
    for (std::size_t i = 0; i < assemblies.size(); ++i) {
      const json& a = assemblies[i];
      const std::string where = "assembly " + std::to_string(i + 1) + " of the import";
      const AssemblyId here = ids.at(a["id"].get<std::int64_t>());
      if (a.contains("names")) {
        auto names = field<std::vector<std::string>>(a, "names", where);
        if (!names) return names.error();
        for (const auto& n : *names)
          if (auto named = name_assembly(here, n); !named)
            return Status::failure(where + ": " + named.error().message);
      }
      if (a.contains("subassemblies")) {
        if (!a["subassemblies"].is_array())
          return Status::failure(where + ": \"subassemblies\" is not a list");
        for (const json& s : a["subassemblies"]) {
          if (!s.is_object()) return Status::failure(where + ": a subassembly is not an object");
          auto position = field<int>(s, "position", where + ", subassembly");
          auto role = field<std::string>(s, "role", where + ", subassembly");
          auto child = field<std::int64_t>(s, "id", where + ", subassembly");
          if (!position) return position.error();
          if (!role) return role.error();
          if (!child) return child.error();
          const auto r = role_from_string(*role);
          if (!r) return Status::failure(where + ": unknown subassembly role '" + *role + "'");
          const auto target = ids.find(*child);
          if (target == ids.end())
            return Status::failure(where + ": subassembly id " + std::to_string(*child) +
                                   " is not in the import");
          if (auto linked = link_subassembly(here, *position, target->second, *r); !linked)
            return linked;
        }
      }
    }
    for (std::size_t i = 0; i < plans.size(); ++i) {
      const json& p = plans[i];
      const std::string where = "plan " + std::to_string(i + 1) + " of the import";
      if (!p.is_object()) return Status::failure(where + " is not an object");
      auto assembly = field<std::int64_t>(p, "assembly", where);
      auto title = field<std::string>(p, "title", where);
      auto steps = field<std::string>(p, "steps", where);
      auto recorded = field<std::string>(p, "recorded_at", where);
      if (!assembly) return assembly.error();
      if (!title) return title.error();
      if (!steps) return steps.error();
      if (!recorded) return recorded.error();
      const auto target = ids.find(*assembly);
      if (target == ids.end())
        return Status::failure(where + ": assembly " + std::to_string(*assembly) +
                               " is not in the import");
      auto& insert = impl_->statement(
          "INSERT INTO plans (id, assembly_id, title, steps, recorded_at) VALUES (COALESCE(?, "
          "(SELECT coalesce(max(id), 0) + 1 FROM plans)), ?, ?, ?, ?)");
      if (keep_ids && p.contains("id") && p["id"].is_number_integer())
        insert.bind(1, p["id"].get<std::int64_t>());
      else
        insert.bind(1);
      insert.bind(2, static_cast<std::int64_t>(target->second));
      insert.bind(3, *title);
      insert.bind(4, *steps);
      insert.bind(5, *recorded);
      insert.exec();
    }
    for (std::size_t i = 0; i < sessions.size(); ++i) {
      const json& s = sessions[i];
      const std::string where = "session " + std::to_string(i + 1) + " of the import";
      if (!s.is_object()) return Status::failure(where + " is not an object");
      auto title = field<std::string>(s, "title", where);
      auto started = field<std::string>(s, "started_at", where);
      if (!title) return title.error();
      if (!started) return started.error();
      auto& insert = impl_->statement(
          "INSERT INTO sessions (id, title, started_at, bench) VALUES (COALESCE(?, (SELECT "
          "coalesce(max(id), 0) + 1 FROM sessions)), ?, ?, ?) RETURNING id");
      if (keep_ids && s.contains("id") && s["id"].is_number_integer())
        insert.bind(1, s["id"].get<std::int64_t>());
      else
        insert.bind(1);
      insert.bind(2, *title);
      insert.bind(3, *started);
      insert.bind(4, s.value("bench", std::string()));
      insert.executeStep();
      const SessionId here = insert.getColumn(0).getInt64();
      insert.reset();
      if (!s.contains("events")) continue;
      if (!s["events"].is_array()) return Status::failure(where + ": \"events\" is not a list");
      for (const json& e : s["events"]) {
        auto t = field<double>(e, "t", where + ", event");
        if (!t) return t.error();
        if (!e.contains("event") || !e["event"].is_object())
          return Status::failure(where + ": an event has no \"event\" object");
        if (auto appended = append_event(here, *t, e["event"].dump()); !appended) return appended;
      }
    }
    // PostgreSQL's identity columns count on their own: after ids were taken from the
    // import, the next fresh id must come after them.
    if (impl_->dialect() == detail::Dialect::postgresql)
      impl_->sql->exec(
          "SELECT setval(pg_get_serial_sequence('assemblies', 'id'), "
          "(SELECT coalesce(max(id), 0) + 1 FROM assemblies), false);"
          "SELECT setval(pg_get_serial_sequence('plans', 'id'), "
          "(SELECT coalesce(max(id), 0) + 1 FROM plans), false);"
          "SELECT setval(pg_get_serial_sequence('sessions', 'id'), "
          "(SELECT coalesce(max(id), 0) + 1 FROM sessions), false)");
    return ok_status();
  });
}

}  // namespace werkbank::db
