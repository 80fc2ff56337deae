// The assembly database: opening, migrations, assemblies, names, subassemblies, plans,
// sessions. Every statement is parameterised; no text from outside is ever spliced into SQL.
#include "werkbank/db/database.hpp"
#include "werkbank/core/enum_words.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "connection.hpp"
#include "schema.hpp"
#include "structure.hpp"

namespace werkbank::db {

using detail::guarded;

// ---- small helpers --------------------------------------------------------------------

namespace {
constexpr core::EnumWords<Source, 4> kSourceWords{{{
    {Source::visual, "visual"},
    {Source::process, "process"},
    {Source::fused, "fused"},
    {Source::typed, "typed"},
}}};
}  // namespace

std::string_view to_string(Source source) { return kSourceWords.word(source); }

std::optional<Source> source_from_string(std::string_view text) { return kSourceWords.parse(text); }

namespace {
constexpr core::EnumWords<SubassemblyRole, 3> kSubassemblyRoleWords{{{
    {SubassemblyRole::bolt, "bolt"},
    {SubassemblyRole::misc, "misc"},
    {SubassemblyRole::nut, "nut"},
}}};
}  // namespace

std::string_view to_string(SubassemblyRole role) { return kSubassemblyRoleWords.word(role); }

std::optional<SubassemblyRole> role_from_string(std::string_view text) {
  return kSubassemblyRoleWords.parse(text);
}

Status OpenOptions::validate() const {
  if (busy_timeout_ms < 0)
    return Status::failure("db.busy_timeout_ms must be >= 0, got " +
                           std::to_string(busy_timeout_ms));
  if (busy_retries < 0)
    return Status::failure("db.busy_retries must be >= 0, got " + std::to_string(busy_retries));
  if (reconnect_ms < 0)
    return Status::failure("db.reconnect_ms must be >= 0, got " + std::to_string(reconnect_ms));
  for (char c : bench) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7F)
      return Status::failure("db.bench must not hold control characters, got '" + bench + "'");
  }
  return ok_status();
}

namespace detail {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) {
    if (!out.empty()) out += '\n';
    out += l;
  }
  return out;
}

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    out.emplace_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return out;
}

std::string now_utc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

Status check_utf8(std::string_view text, std::string_view what) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    std::size_t length = b0 < 0x80             ? 1
                         : (b0 & 0xE0) == 0xC0 ? 2
                         : (b0 & 0xF0) == 0xE0 ? 3
                         : (b0 & 0xF8) == 0xF0 ? 4
                                               : 0;
    bool valid = length != 0 && i + length <= text.size();
    char32_t value = length == 1   ? b0
                     : length == 2 ? (b0 & 0x1F)
                     : length == 3 ? (b0 & 0x0F)
                                   : (b0 & 0x07);
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      valid = (b & 0xC0) == 0x80;
      value = (value << 6) | (b & 0x3F);
    }
    static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (valid)
      valid =
          value >= kSmallest[length] && value <= 0x10FFFF && !(value >= 0xD800 && value <= 0xDFFF);
    if (!valid)
      return Status::failure(std::string(what) + " is not valid UTF-8 text (bad byte at offset " +
                             std::to_string(i) + ")");
    i += length;
  }
  return ok_status();
}

Error describe_failure(const Database::Impl& impl, const BackendError& e, std::string_view doing) {
  impl.last_failure = e.kind;
  const std::string file = impl.display_name();
  const bool server = impl.sql && impl.dialect() == Dialect::postgresql;
  const std::string said = std::string(e.what());
  const std::string backend = server ? "PostgreSQL: " : "SQLite: ";
  // A full disk reaches SQLite as SQLITE_FULL, but a file size limit (ulimit -f: EFBIG, with
  // SIGXFSZ ignored) or a quota as a plain write error, and SQLite does not always keep the
  // errno of the failed write: a failed write is checked against the file size limit and the
  // free space of the file's folder.
  if (!server && (e.kind == FailureKind::disk_full || e.kind == FailureKind::write_failed)) {
    rlimit size_limit{};
    const bool limited =
        ::getrlimit(RLIMIT_FSIZE, &size_limit) == 0 && size_limit.rlim_cur != RLIM_INFINITY;
    struct statvfs space {};
    const bool no_space =
        !impl.path.empty() &&
        ::statvfs(impl.path.parent_path().empty() ? "." : impl.path.parent_path().c_str(),
                  &space) == 0 &&
        static_cast<double>(space.f_bavail) * space.f_frsize < 1024.0 * 1024.0;
    if (e.kind == FailureKind::disk_full || limited || no_space)
      return Error{"the disk holding " + file + " is full (" +
                   (limited ? "the file size limit was reached" : "no space left") + " while " +
                   std::string(doing) + "; SQLite: " + said + ")"};
  }
  switch (e.kind) {
    case FailureKind::not_a_database:
      return Error{file + " is not an SQLite database file (SQLite: " + said + ")"};
    case FailureKind::corrupt:
      return Error{file + " is corrupt (SQLite: " + said + ", while " + std::string(doing) +
                   "); restore a backup, or open another file with --db PATH"};
    case FailureKind::busy:
      return Error{file + " stayed busy while " + std::string(doing) + ": another process held " +
                   "its lock for longer than " + std::to_string(impl.options.busy_timeout_ms) +
                   " ms (tried " + std::to_string(impl.options.busy_retries + 1) +
                   " times); try again"};
    case FailureKind::cannot_open:
      if (server)
        return Error{"cannot connect to the database server " + file + " (" + said +
                     "); check that the server runs, the URI, and PGPASSWORD or ~/.pgpass"};
      return Error{"cannot open the database file " + file + " (SQLite: " + said +
                   "); check that its folder exists and is writable"};
    case FailureKind::read_only:
      return Error{file + " is read-only, so " + std::string(doing) + " failed (" + backend + said +
                   ")"};
    case FailureKind::disk_full:
      return Error{"the disk holding " + file + " is full (" + std::string(doing) + ")"};
    case FailureKind::connection_lost:
      return Error{"the connection to the database server " + file + " was lost while " +
                   std::string(doing) + " (" + said +
                   "); nothing of the unfinished transaction was stored"};
    default:
      return Error{file + ": " + std::string(doing) + " failed (" + backend + said + ")"};
  }
}

}  // namespace detail

std::string Database::Impl::display_name() const {
  return path.empty() ? std::string("the in-memory database") : path.string();
}

// ---- opening ----------------------------------------------------------------------------

int Database::schema_version_supported() {
  return static_cast<int>(detail::sqlite_migrations().size());
}

std::filesystem::path Database::default_path() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg != nullptr && *xdg != '\0' && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "werkbank" / "werkbank.db";
  const char* home = std::getenv("HOME");
  if (home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".local" / "share" / "werkbank" / "werkbank.db";
  return std::filesystem::path("werkbank.db");
}

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;
Database::~Database() = default;

const std::filesystem::path& Database::path() const { return impl_->path; }
int Database::schema_version() const { return impl_->version; }
const std::string& Database::bench() const { return impl_->bench; }

bool Database::is_server(std::string_view location) { return detail::is_postgresql_uri(location); }

std::string default_bench() {
  char buffer[256] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0 || buffer[0] == '\0') return "workbench";
  return buffer;
}

Result<Database> Database::open(const std::filesystem::path& file, const OpenOptions& options) {
  if (auto valid = options.validate(); !valid) return valid.error();
  if (file.empty()) return Error{"no database file given (an empty path)"};
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  impl->options = options;
  impl->bench = options.bench.empty() ? default_bench() : options.bench;
  if (detail::is_postgresql_uri(file.string())) {
    try {
      impl->sql = detail::open_postgresql(file.string(), options.busy_timeout_ms);
    } catch (const detail::BackendError& e) {
      // Not yet a server connection: say so in the server's words.
      return Error{"cannot connect to the database server " + file.string() + " (" + e.what() +
                   "); check that the server runs, the URI, and PGPASSWORD or ~/.pgpass"};
    }
    auto configured =
        guarded(*impl, "opening", [&] { return detail::configure_postgresql(*impl); });
    if (!configured) return configured.error();
    return Database(std::move(impl));
  }
  std::error_code ec;
  const bool exists = std::filesystem::exists(file, ec);
  if (exists && std::filesystem::is_directory(file, ec))
    return Error{file.string() + " is a folder, not a database file"};
  const bool create = options.create && !options.read_only;
  if (!exists) {
    if (!create)
      return Error{"there is no database at " + file.string() +
                   " (create one with `werkbank db init --db " + file.string() + "`)"};
    const auto folder = file.parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) {
      // Only the default database's own folder is made; any other was named by the user,
      // who gets to say where folders are made.
      if (file != default_path())
        return Error{"the folder " + folder.string() + " for the database " + file.string() +
                     " does not exist; create it first (werkbank creates only the default "
                     "database's folder)"};
      std::filesystem::create_directories(folder, ec);
      if (ec)
        return Error{"cannot create the folder " + folder.string() + " for the database (" +
                     ec.message() + ")"};
    }
  }
  auto connect = [&](const std::string& name, bool uri) -> Status {
    impl->last_failure.reset();
    try {
      impl->sql =
          detail::open_sqlite({name, options.read_only, create, options.busy_timeout_ms, uri});
    } catch (const detail::BackendError& e) {
      return detail::describe_failure(*impl, e, "opening");
    }
    return guarded(*impl, "opening", [&] { return detail::configure_sqlite(*impl, false); });
  };
  auto configured = connect(file.string(), false);
  if (!configured && options.read_only && impl->last_failure == detail::FailureKind::read_only) {
    // A WAL file in a folder this user cannot write to: SQLite cannot make its shared-memory
    // file, so the file is read as immutable (nobody may write it meanwhile: it is read-only).
    impl->sql.reset();
    std::string uri = "file:";
    for (char c : std::filesystem::absolute(file, ec).string()) {
      if (c == '%' || c == '?' || c == '#') {
        static constexpr char kHex[] = "0123456789ABCDEF";
        uri += '%';
        uri += kHex[static_cast<unsigned char>(c) >> 4];
        uri += kHex[static_cast<unsigned char>(c) & 15];
      } else {
        uri += c;
      }
    }
    configured = connect(uri + "?immutable=1", true);
  }
  if (!configured) return configured.error();
  return Database(std::move(impl));
}

Result<Database> Database::open_in_memory() {
  auto impl = std::make_unique<Impl>();
  impl->bench = default_bench();
  try {
    impl->sql = detail::open_sqlite({":memory:", false, true, 5000});
  } catch (const detail::BackendError& e) {
    return detail::describe_failure(*impl, e, "opening");
  }
  auto configured =
      guarded(*impl, "opening", [&] { return detail::configure_sqlite(*impl, true); });
  if (!configured) return configured.error();
  return Database(std::move(impl));
}

// ---- transactions -----------------------------------------------------------------------

namespace {

// Whether a failed write transaction may simply be run again: another bench took the same
// key a moment earlier (PostgreSQL reports the unique violation only at the insert; run
// again, the transaction finds the winner's row), the server chose it as a deadlock's victim,
// or the connection was lost before the commit.
bool worth_another_try(std::optional<detail::FailureKind> kind) {
  return kind == detail::FailureKind::duplicate || kind == detail::FailureKind::retry ||
         kind == detail::FailureKind::connection_lost;
}

}  // namespace

Status Database::in_transaction(const std::function<Status()>& body) {
  Impl& impl = *impl_;
  if (impl.depth > 0) {
    // Inside a transaction: a savepoint, so that a failed part undoes only itself.
    try {
      impl.statement("SAVEPOINT werkbank_nested").exec();
    } catch (const detail::BackendError& e) {
      return detail::describe_failure(impl, e, "starting a write transaction");
    }
    ++impl.depth;
    Status result = guarded(impl, "writing", body);
    --impl.depth;
    try {
      if (result) {
        impl.statement("RELEASE werkbank_nested").exec();
        return result;
      }
      impl.sql->exec("ROLLBACK TO werkbank_nested");
      impl.sql->exec("RELEASE werkbank_nested");
    } catch (const detail::BackendError& e) {
      if (result) return detail::describe_failure(impl, e, "committing");
    }
    return result;
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(impl.options.reconnect_ms);
  for (int attempt = 0;; ++attempt) {
    impl.last_failure.reset();
    Status result = ok_status();
    bool began = false;
    try {
      if (impl.sql->lost()) impl.sql->reconnect();
      impl.sql->begin_write();
      began = true;
    } catch (const detail::BackendError& e) {
      result = detail::describe_failure(impl, e, "starting a write transaction");
    }
    if (began) {
      ++impl.depth;
      result = guarded(impl, "writing", body);
      --impl.depth;
      if (result) {
        try {
          impl.statement("COMMIT").exec();
          return result;
        } catch (const detail::BackendError& e) {
          result = detail::describe_failure(impl, e, "committing");
          if (e.kind == detail::FailureKind::connection_lost)
            return Error{"the connection to the database server " + impl.display_name() +
                         " was lost while committing (" + e.what() +
                         "); whether the last change was stored is unknown — look before "
                         "repeating it"};
        }
      }
      try {
        if (!impl.sql->lost()) impl.sql->exec("ROLLBACK");
      } catch (const detail::BackendError&) {
        // SQLite may have rolled back on its own (e.g. after SQLITE_FULL); nothing left to undo.
      }
    }
    const bool busy = impl.last_failure == detail::FailureKind::busy;
    const bool server = impl.dialect() == detail::Dialect::postgresql;
    const bool again = busy ? attempt < impl.options.busy_retries
                            : server && worth_another_try(impl.last_failure) &&
                                  (impl.last_failure != detail::FailureKind::connection_lost
                                       ? attempt < 20
                                       : std::chrono::steady_clock::now() < deadline);
    if (!again) return result;
    if (impl.last_failure == detail::FailureKind::connection_lost)
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

// ---- assemblies -------------------------------------------------------------------------

namespace {

constexpr const char* kSelectAssembly =
    "SELECT id, notation, liaison, canonical_key, source, recorded_at FROM assemblies "
    "WHERE id = ?";
constexpr const char* kSelectNames = "SELECT name FROM names WHERE assembly_id = ? ORDER BY rowid";
constexpr const char* kSelectByKey = "SELECT id, liaison FROM assemblies WHERE canonical_key = ?";

std::optional<AssemblyRecord> load_assembly(Database::Impl& impl, AssemblyId id) {
  auto& q = impl.statement(kSelectAssembly);
  q.bind(1, static_cast<std::int64_t>(id));
  if (!q.executeStep()) return std::nullopt;
  AssemblyRecord r;
  r.id = q.getColumn(0).getInt64();
  r.notation = q.getColumn(1).getString();
  r.liaison_lines = detail::split_lines(q.getColumn(2).getString());
  r.canonical_key = q.getColumn(3).getString();
  r.source = source_from_string(q.getColumn(4).getString()).value_or(Source::typed);
  r.recorded_at = q.getColumn(5).getString();
  q.reset();
  auto& n = impl.statement(kSelectNames);
  n.bind(1, static_cast<std::int64_t>(id));
  while (n.executeStep()) r.names.push_back(n.getColumn(0).getString());
  n.reset();
  return r;
}

std::vector<AssemblyId> ids_of(detail::Query& q) {
  std::vector<AssemblyId> ids;
  while (q.executeStep()) ids.push_back(q.getColumn(0).getInt64());
  q.reset();
  return ids;
}

// The stored assembly whose canonical key is `key` and whose liaison graph is exactly
// `lines` (the key finds the candidates through its index; the comparison confirms).
std::optional<AssemblyId> find_structure(Database::Impl& impl, const std::string& key,
                                         const std::vector<std::string>& lines) {
  auto& q = impl.statement(kSelectByKey);
  q.bind(1, key);
  std::vector<std::pair<AssemblyId, std::string>> candidates;
  while (q.executeStep())
    candidates.emplace_back(q.getColumn(0).getInt64(), q.getColumn(1).getString());
  q.reset();
  for (const auto& [id, liaison] : candidates)
    if (detail::same_structure(detail::split_lines(liaison), lines)) return id;
  return std::nullopt;
}

bool looks_like_id(std::string_view text, AssemblyId& id) {
  if (!text.empty() && text.front() == '#') text.remove_prefix(1);
  if (text.empty() || text.size() > 18) return false;
  AssemblyId value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  id = value;
  return true;
}

std::string describe_assembly(const AssemblyRecord& r) {
  std::string text = "#" + std::to_string(r.id) + " " + r.notation;
  return text;
}

}  // namespace

namespace {

// Stores `structure` (and, with `subassemblies`, its nested assemblies, linked with their
// roles), or finds the stored one, inside the caller's transaction. One statement per step
// and no savepoints: on a server every statement is a round trip, and a failure here fails
// the caller's whole transaction anyway.
Result<AddedAssembly> store_structure(Database::Impl& impl, const detail::Structure& structure,
                                      Source source, const std::string& recorded,
                                      bool subassemblies) {
  detail::lock_key(impl, structure.canonical_key);
  if (auto existing = find_structure(impl, structure.canonical_key, structure.liaison_lines))
    return AddedAssembly{*existing, false};
  std::vector<std::pair<const detail::NestedAssembly*, AssemblyId>> children;
  if (subassemblies) {
    for (const auto& nested : structure.nested) {
      auto described = detail::describe(nested.notation);
      if (!described) return described.error();
      auto child = store_structure(impl, *described, source, recorded, true);
      if (!child) return child.error();
      children.emplace_back(&nested, child->id);
    }
  }
  auto& insert = impl.statement(
      "INSERT INTO assemblies (notation, liaison, canonical_key, source, recorded_at) "
      "VALUES (?, ?, ?, ?, ?) RETURNING id");
  insert.bind(1, structure.notation);
  insert.bind(2, detail::join_lines(structure.liaison_lines));
  insert.bind(3, structure.canonical_key);
  insert.bind(4, std::string(to_string(source)));
  insert.bind(5, recorded);
  insert.executeStep();
  const AddedAssembly added{insert.getColumn(0).getInt64(), true};
  insert.reset();
  // The parent is new: none of its elements is linked yet.
  for (const auto& [nested, child] : children) {
    auto& link = impl.statement(
        "INSERT INTO subassemblies (parent_id, position, child_id, role) VALUES (?, ?, ?, ?)");
    link.bind(1, static_cast<std::int64_t>(added.id));
    link.bind(2, nested->position);
    link.bind(3, static_cast<std::int64_t>(child));
    link.bind(4, std::string(to_string(nested->role)));
    link.exec();
  }
  return added;
}

}  // namespace

Result<AddedAssembly> Database::add_assembly(const NewAssembly& assembly) {
  if (auto utf8 = detail::check_utf8(assembly.notation, "the notation"); !utf8) return utf8.error();
  auto structure = detail::describe(assembly.notation);
  if (!structure) return structure.error();
  const std::string recorded =
      assembly.recorded_at.empty() ? detail::now_utc() : assembly.recorded_at;
  if (auto utf8 = detail::check_utf8(recorded, "the time"); !utf8) return utf8.error();
  AddedAssembly added;
  auto status = in_transaction([&]() -> Status {
    auto stored = store_structure(*impl_, *structure, assembly.source, recorded,
                                  assembly.store_subassemblies);
    if (!stored) return stored.error();
    added = *stored;
    return ok_status();
  });
  if (!status) return status.error();
  return added;
}

Result<AddedAssembly> Database::add_assembly(std::string_view notation, Source source) {
  NewAssembly assembly;
  assembly.notation = std::string(notation);
  assembly.source = source;
  return add_assembly(assembly);
}

Result<std::optional<AssemblyRecord>> Database::find_by_id(AssemblyId id) {
  return guarded(*impl_, "reading an assembly", [&]() -> Result<std::optional<AssemblyRecord>> {
    return load_assembly(*impl_, id);
  });
}

Result<std::optional<AssemblyRecord>> Database::find_by_name(std::string_view name) {
  return guarded(*impl_, "finding a name", [&]() -> Result<std::optional<AssemblyRecord>> {
    auto& q = impl_->statement("SELECT assembly_id FROM names WHERE folded = ?");
    q.bind(1, fold_name(name));
    if (!q.executeStep()) return std::optional<AssemblyRecord>{};
    const AssemblyId id = q.getColumn(0).getInt64();
    q.reset();
    return load_assembly(*impl_, id);
  });
}

Result<std::optional<AssemblyRecord>> Database::find_by_structure(std::string_view notation) {
  auto structure = detail::describe(notation);
  if (!structure) return structure.error();
  return guarded(*impl_, "finding a structure", [&]() -> Result<std::optional<AssemblyRecord>> {
    auto id = find_structure(*impl_, structure->canonical_key, structure->liaison_lines);
    if (!id) return std::optional<AssemblyRecord>{};
    return load_assembly(*impl_, *id);
  });
}

Result<std::optional<AssemblyRecord>> Database::find_by_canonical_key(std::string_view key) {
  return guarded(*impl_, "finding a canonical key", [&]() -> Result<std::optional<AssemblyRecord>> {
    auto& q = impl_->statement("SELECT id FROM assemblies WHERE canonical_key = ? ORDER BY id");
    q.bind(1, std::string(key));
    const auto ids = ids_of(q);
    if (ids.empty()) return std::optional<AssemblyRecord>{};
    return load_assembly(*impl_, ids.front());
  });
}

Result<std::vector<AssemblyRecord>> Database::assemblies_with_key(std::string_view key) {
  return guarded(*impl_, "finding a canonical key", [&]() -> Result<std::vector<AssemblyRecord>> {
    auto& q = impl_->statement("SELECT id FROM assemblies WHERE canonical_key = ? ORDER BY id");
    q.bind(1, std::string(key));
    std::vector<AssemblyRecord> out;
    for (AssemblyId id : ids_of(q))
      if (auto r = load_assembly(*impl_, id)) out.push_back(std::move(*r));
    return out;
  });
}

Result<AssemblyRecord> Database::resolve(std::string_view reference) {
  const std::string ref = detail::trim_name(reference);
  if (ref.empty()) return Error{"an empty reference: give a name, #ID or a notation"};
  AssemblyId id = 0;
  const bool numeric = looks_like_id(ref, id);
  if (ref.front() != '#') {
    auto named = find_by_name(ref);
    if (!named) return named.error();
    if (*named) return std::move(**named);
  }
  if (numeric) {
    auto found = find_by_id(id);
    if (!found) return found.error();
    if (*found) return std::move(**found);
    return Error{"there is no assembly #" + std::to_string(id) +
                 (ref.front() == '#' ? "" : " and no assembly named '" + ref + "'")};
  }
  if (ref.front() == '(' || ref.front() == '[') {
    auto found = find_by_structure(ref);
    if (!found) return found.error();
    if (*found) return std::move(**found);
    return Error{"the assembly " + ref + " is not stored (store it with `werkbank db add '" + ref +
                 "'`)"};
  }
  return Error{"no assembly is named '" + ref + "' (`werkbank db list` shows the names)"};
}

Result<std::vector<AssemblyRecord>> Database::list_assemblies() {
  return guarded(*impl_, "listing assemblies", [&]() -> Result<std::vector<AssemblyRecord>> {
    std::vector<AssemblyRecord> out;
    auto& q = impl_->statement(
        "SELECT a.id, a.notation, a.liaison, a.canonical_key, a.source, a.recorded_at, n.name "
        "FROM assemblies a LEFT JOIN names n ON n.assembly_id = a.id ORDER BY a.id, n.rowid");
    while (q.executeStep()) {
      const AssemblyId id = q.getColumn(0).getInt64();
      if (out.empty() || out.back().id != id) {
        AssemblyRecord r;
        r.id = id;
        r.notation = q.getColumn(1).getString();
        r.liaison_lines = detail::split_lines(q.getColumn(2).getString());
        r.canonical_key = q.getColumn(3).getString();
        r.source = source_from_string(q.getColumn(4).getString()).value_or(Source::typed);
        r.recorded_at = q.getColumn(5).getString();
        out.push_back(std::move(r));
      }
      if (!q.getColumn(6).isNull()) out.back().names.push_back(q.getColumn(6).getString());
    }
    q.reset();
    return out;
  });
}

Result<std::int64_t> Database::assembly_count() {
  return guarded(*impl_, "counting assemblies", [&]() -> Result<std::int64_t> {
    auto& q = impl_->statement("SELECT count(*) FROM assemblies");
    q.executeStep();
    const std::int64_t n = q.getColumn(0).getInt64();
    q.reset();
    return n;
  });
}

// ---- subassemblies ----------------------------------------------------------------------

Status Database::link_subassembly(AssemblyId parent, int position, AssemblyId child,
                                  SubassemblyRole role) {
  if (position < 0)
    return Status::failure("a subassembly position must be >= 0, got " + std::to_string(position));
  if (parent == child)
    return Status::failure("assembly #" + std::to_string(parent) +
                           " cannot be a subassembly of itself");
  return in_transaction([&]() -> Status {
    for (AssemblyId id : {parent, child}) {
      auto& q = impl_->statement("SELECT 1 FROM assemblies WHERE id = ?");
      q.bind(1, static_cast<std::int64_t>(id));
      const bool found = q.executeStep();
      q.reset();
      if (!found) return Status::failure("there is no assembly #" + std::to_string(id));
    }
    auto& existing = impl_->statement(
        "SELECT child_id, role FROM subassemblies WHERE parent_id = ? AND position = ?");
    existing.bind(1, static_cast<std::int64_t>(parent));
    existing.bind(2, position);
    if (existing.executeStep()) {
      const AssemblyId other = existing.getColumn(0).getInt64();
      const std::string other_role = existing.getColumn(1).getString();
      existing.reset();
      if (other == child && other_role == to_string(role)) return ok_status();
      return Status::failure("element " + std::to_string(position) + " of assembly #" +
                             std::to_string(parent) + " is already linked to assembly #" +
                             std::to_string(other) + " (" + other_role + ")");
    }
    existing.reset();
    auto& insert = impl_->statement(
        "INSERT INTO subassemblies (parent_id, position, child_id, role) VALUES (?, ?, ?, ?)");
    insert.bind(1, static_cast<std::int64_t>(parent));
    insert.bind(2, position);
    insert.bind(3, static_cast<std::int64_t>(child));
    insert.bind(4, std::string(to_string(role)));
    insert.exec();
    return ok_status();
  });
}

Result<std::vector<SubassemblyLink>> Database::subassemblies_of(AssemblyId parent) {
  return guarded(*impl_, "reading subassemblies", [&]() -> Result<std::vector<SubassemblyLink>> {
    std::vector<SubassemblyLink> out;
    auto& q = impl_->statement(
        "SELECT position, child_id, role FROM subassemblies WHERE parent_id = ? ORDER BY position");
    q.bind(1, static_cast<std::int64_t>(parent));
    while (q.executeStep()) {
      out.push_back({parent, q.getColumn(0).getInt(), q.getColumn(1).getInt64(),
                     role_from_string(q.getColumn(2).getString()).value_or(SubassemblyRole::misc)});
    }
    q.reset();
    return out;
  });
}

Result<std::vector<AssemblyRecord>> Database::assemblies_containing(AssemblyId child) {
  return guarded(*impl_, "finding parents", [&]() -> Result<std::vector<AssemblyRecord>> {
    auto& q = impl_->statement(
        "SELECT DISTINCT parent_id FROM subassemblies WHERE child_id = ? ORDER BY parent_id");
    q.bind(1, static_cast<std::int64_t>(child));
    std::vector<AssemblyRecord> out;
    for (AssemblyId id : ids_of(q))
      if (auto r = load_assembly(*impl_, id)) out.push_back(std::move(*r));
    return out;
  });
}

// ---- names ------------------------------------------------------------------------------

Status Database::name_assembly(AssemblyId id, std::string_view name) {
  if (auto utf8 = detail::check_utf8(name, "the name"); !utf8) return utf8;
  const std::string trimmed = detail::trim_name(name);
  if (trimmed.empty()) return Status::failure("a name must not be empty");
  for (char c : trimmed) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7F)
      return Status::failure("a name must not hold control characters (line breaks, tabs): '" +
                             std::string(trimmed) + "'");
  }
  AssemblyId numeric = 0;
  if (trimmed.front() == '#' && looks_like_id(trimmed, numeric))
    return Status::failure("'" + trimmed + "' would read as assembly number " +
                           std::to_string(numeric) + "; choose a name that is not #NUMBER");
  const std::string folded = fold_name(trimmed);
  return in_transaction([&]() -> Status {
    auto& exists = impl_->statement("SELECT 1 FROM assemblies WHERE id = ?");
    exists.bind(1, static_cast<std::int64_t>(id));
    const bool found = exists.executeStep();
    exists.reset();
    if (!found) return Status::failure("there is no assembly #" + std::to_string(id));
    auto& q = impl_->statement("SELECT assembly_id, name FROM names WHERE folded = ?");
    q.bind(1, folded);
    if (q.executeStep()) {
      const AssemblyId holder = q.getColumn(0).getInt64();
      const std::string held = q.getColumn(1).getString();
      q.reset();
      if (holder == id) return ok_status();
      auto other = load_assembly(*impl_, holder);
      return Status::failure("the name '" + held + "' already belongs to assembly " +
                             (other ? describe_assembly(*other) : "#" + std::to_string(holder)) +
                             "; remove it first with `werkbank db unname '" + held + "'`");
    }
    q.reset();
    auto& insert =
        impl_->statement("INSERT INTO names (folded, name, assembly_id) VALUES (?, ?, ?)");
    insert.bind(1, folded);
    insert.bind(2, trimmed);
    insert.bind(3, static_cast<std::int64_t>(id));
    insert.exec();
    return ok_status();
  });
}

Status Database::unname(std::string_view name) {
  const std::string folded = fold_name(name);
  return in_transaction([&]() -> Status {
    auto& q = impl_->statement("DELETE FROM names WHERE folded = ?");
    q.bind(1, folded);
    if (q.exec() == 0)
      return Status::failure("no assembly is named '" + detail::trim_name(name) + "'");
    return ok_status();
  });
}

// ---- plans ------------------------------------------------------------------------------

Result<PlanId> Database::add_plan(AssemblyId assembly, std::string_view title,
                                  std::string_view steps, std::string_view recorded_at) {
  if (auto utf8 = detail::check_utf8(title, "the plan title"); !utf8) return utf8.error();
  if (auto utf8 = detail::check_utf8(steps, "the plan"); !utf8) return utf8.error();
  const std::string when = recorded_at.empty() ? detail::now_utc() : std::string(recorded_at);
  PlanId id = 0;
  auto status = in_transaction([&]() -> Status {
    if (!load_assembly(*impl_, assembly))
      return Status::failure("there is no assembly #" + std::to_string(assembly) +
                             " for the plan to build");
    auto& insert = impl_->statement(
        "INSERT INTO plans (assembly_id, title, steps, recorded_at) VALUES (?, ?, ?, ?) "
        "RETURNING id");
    insert.bind(1, static_cast<std::int64_t>(assembly));
    insert.bind(2, std::string(title));
    insert.bind(3, std::string(steps));
    insert.bind(4, when);
    insert.executeStep();
    id = insert.getColumn(0).getInt64();
    insert.reset();
    return ok_status();
  });
  if (!status) return status.error();
  return id;
}

Result<std::vector<PlanRecord>> Database::plans_of(AssemblyId assembly) {
  return guarded(*impl_, "reading plans", [&]() -> Result<std::vector<PlanRecord>> {
    std::vector<PlanRecord> out;
    auto& q = impl_->statement(
        "SELECT id, title, steps, recorded_at FROM plans WHERE assembly_id = ? ORDER BY id");
    q.bind(1, static_cast<std::int64_t>(assembly));
    while (q.executeStep())
      out.push_back({q.getColumn(0).getInt64(), assembly, q.getColumn(1).getString(),
                     q.getColumn(2).getString(), q.getColumn(3).getString()});
    q.reset();
    return out;
  });
}

// ---- sessions ---------------------------------------------------------------------------

Result<SessionId> Database::begin_session(std::string_view title, std::string_view started_at) {
  if (auto utf8 = detail::check_utf8(title, "the session title"); !utf8) return utf8.error();
  const std::string when = started_at.empty() ? detail::now_utc() : std::string(started_at);
  SessionId id = 0;
  auto status = in_transaction([&]() -> Status {
    auto& insert = impl_->statement(
        "INSERT INTO sessions (title, started_at, bench) VALUES (?, ?, ?) RETURNING id");
    insert.bind(1, std::string(title));
    insert.bind(2, when);
    insert.bind(3, impl_->bench);
    insert.executeStep();
    id = insert.getColumn(0).getInt64();
    insert.reset();
    return ok_status();
  });
  if (!status) return status.error();
  return id;
}

Status Database::append_event(SessionId session, double t, std::string_view event_json) {
  if (!std::isfinite(t)) return Status::failure("an event time must be a finite number of seconds");
  const auto parsed = nlohmann::json::parse(event_json, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object())
    return Status::failure("an event must be one JSON object, got: " +
                           std::string(event_json.substr(0, 80)));
  const std::string compact = parsed.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return in_transaction([&]() -> Status {
    auto& exists = impl_->statement("SELECT 1 FROM sessions WHERE id = ?");
    exists.bind(1, static_cast<std::int64_t>(session));
    const bool found = exists.executeStep();
    exists.reset();
    if (!found) return Status::failure("there is no session #" + std::to_string(session));
    auto& insert = impl_->statement(
        "INSERT INTO session_events (session_id, sequence, t, event, bench) VALUES (?1, "
        "(SELECT coalesce(max(sequence) + 1, 0) FROM session_events WHERE session_id = ?1), ?2, "
        "?3, ?4)");
    insert.bind(1, static_cast<std::int64_t>(session));
    insert.bind(2, t);
    insert.bind(3, compact);
    insert.bind(4, impl_->bench);
    insert.exec();
    return ok_status();
  });
}

Result<std::vector<SessionEvent>> Database::session_events(SessionId session) {
  return guarded(*impl_, "reading a session", [&]() -> Result<std::vector<SessionEvent>> {
    std::vector<SessionEvent> out;
    auto& q = impl_->statement(
        "SELECT sequence, t, event, bench FROM session_events WHERE session_id = ? ORDER BY "
        "sequence");
    q.bind(1, static_cast<std::int64_t>(session));
    while (q.executeStep())
      out.push_back({q.getColumn(0).getInt(), q.getColumn(1).getDouble(),
                     q.getColumn(2).getString(), q.getColumn(3).getString()});
    q.reset();
    return out;
  });
}

Result<std::vector<SessionRecord>> Database::list_sessions(std::string_view bench) {
  return guarded(*impl_, "listing sessions", [&]() -> Result<std::vector<SessionRecord>> {
    std::vector<SessionRecord> out;
    auto& q = impl_->statement(
        "SELECT s.id, s.title, s.started_at, (SELECT count(*) FROM session_events e WHERE "
        "e.session_id = s.id), s.bench FROM sessions s WHERE ?1 = '' OR s.bench = ?1 "
        "ORDER BY s.id");
    q.bind(1, std::string(bench));
    while (q.executeStep())
      out.push_back({q.getColumn(0).getInt64(), q.getColumn(1).getString(),
                     q.getColumn(2).getString(), q.getColumn(3).getInt(),
                     q.getColumn(4).getString()});
    q.reset();
    return out;
  });
}

// ---- integrity --------------------------------------------------------------------------

Status Database::check_integrity() {
  return guarded(*impl_, "checking integrity", [&]() -> Status {
    auto& q = impl_->statement(impl_->dialect() == detail::Dialect::sqlite
                                   ? "PRAGMA integrity_check"
                                   : "SELECT 'ok' FROM werkbank_schema");
    std::string first = q.executeStep() ? q.getColumn(0).getString() : "no answer";
    q.reset();
    if (first == "ok") return ok_status();
    return Status::failure(impl_->display_name() + " failed the integrity check: " + first);
  });
}

}  // namespace werkbank::db
