// The assembly database: opening and refusing files, migrations, assemblies by name and by
// structure, names, subassemblies, plans, sessions, export/import.
#include "werkbank/db/database.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>

#include "db_test_support.hpp"

namespace werkbank::db {
namespace {

using testing_support::generated_notation;
using testing_support::raw_sql;
using testing_support::read_bytes;
using testing_support::TempFolder;
using testing_support::write_bytes;

// The three structural descriptions of Fig. 2.5 (docs/streams.md): one assembly.
constexpr const char* kFig25a = "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
constexpr const char* kFig25b = "(bolt#3 nut:(bolt#2 misc:(bolt#1 bar3 cube#1) cube#2))";
constexpr const char* kFig25c = "(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)";

NewAssembly assembly(std::string notation, Source source = Source::typed,
                     std::string recorded_at = "") {
  NewAssembly a;
  a.notation = std::move(notation);
  a.source = source;
  a.recorded_at = std::move(recorded_at);
  return a;
}

Database memory() {
  auto db = Database::open_in_memory();
  EXPECT_TRUE(db.ok()) << (db.ok() ? "" : db.error().message);
  return std::move(db).value();
}

// ---- the file ---------------------------------------------------------------------------

TEST(DatabaseFile, NewFileHasWalForeignKeysAndTheLatestSchema) {
  TempFolder tmp;
  const auto file = tmp / "werkbank.db";
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db.ok()) << db.error().message;
    EXPECT_EQ(db.value().schema_version(), 3);
    EXPECT_EQ(Database::schema_version_supported(), 3);
  }
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(raw_sql(file, "PRAGMA user_version"), "3");
  EXPECT_EQ(raw_sql(file, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(raw_sql(file, "PRAGMA application_id"), "2003987298");
  EXPECT_EQ(raw_sql(file, "SELECT count(*) FROM sqlite_schema WHERE type = 'table'"), "6");
}

TEST(DatabaseFile, ForeignKeysAreEnforced) {
  auto db = memory();
  // A plan for an assembly that does not exist is refused by the API, and a subassembly
  // link to a missing assembly as well.
  auto plan = db.add_plan(42, "no such assembly", "pick bolt");
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("no assembly #42"), std::string::npos);
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto link = db.link_subassembly(a->id, 1, 999, SubassemblyRole::misc);
  ASSERT_FALSE(link.ok());
  EXPECT_NE(link.error().message.find("#999"), std::string::npos);
}

TEST(DatabaseFile, MissingFileWithoutCreateIsAnError) {
  TempFolder tmp;
  auto db = Database::open(tmp / "absent.db", [] {
    OpenOptions o;
    o.create = false;
    return o;
  }());
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("there is no database at"), std::string::npos);
  EXPECT_NE(db.error().message.find("werkbank db init"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp / "absent.db"));
}

TEST(DatabaseFile, OptionsAreValidated) {
  auto bad = Database::open("/nonexistent/x.db", [] {
    OpenOptions o;
    o.busy_timeout_ms = -1;
    return o;
  }());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "db.busy_timeout_ms must be >= 0, got -1");
}

TEST(DatabaseFile, DefaultPathFollowsXdg) {
  const char* old_xdg = std::getenv("XDG_DATA_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "";
  const std::string saved_home = old_home ? old_home : "";
  setenv("XDG_DATA_HOME", "/data/xdg", 1);
  setenv("HOME", "/home/person", 1);
  EXPECT_EQ(Database::default_path(), "/data/xdg/werkbank/werkbank.db");
  setenv("XDG_DATA_HOME", "relative/ignored", 1);  // the spec says: relative paths are invalid
  EXPECT_EQ(Database::default_path(), "/home/person/.local/share/werkbank/werkbank.db");
  unsetenv("XDG_DATA_HOME");
  EXPECT_EQ(Database::default_path(), "/home/person/.local/share/werkbank/werkbank.db");
  if (old_xdg) setenv("XDG_DATA_HOME", saved_xdg.c_str(), 1);
  if (old_home) setenv("HOME", saved_home.c_str(), 1);
}

TEST(DatabaseFile, NewerSchemaIsRefusedAndLeftUntouched) {
  TempFolder tmp;
  const auto file = tmp / "future.db";
  ASSERT_EQ(raw_sql(file,
                    "CREATE TABLE future (x); INSERT INTO future VALUES (1); "
                    "PRAGMA user_version = 7"),
            "");
  const std::string before = read_bytes(file);
  auto db = Database::open(file);
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("schema version 7, newer than this werkbank knows (3)"),
            std::string::npos)
      << db.error().message;
  EXPECT_NE(db.error().message.find("left untouched"), std::string::npos);
  EXPECT_EQ(read_bytes(file), before);
  EXPECT_FALSE(std::filesystem::exists(tmp / "future.db-wal"));
  EXPECT_EQ(raw_sql(file, "PRAGMA journal_mode"), "delete");  // not switched to WAL
}

TEST(DatabaseFile, TextFileIsNotADatabaseAndStaysAsItWas) {
  TempFolder tmp;
  const auto file = tmp / "notes.txt";
  const std::string text = "These are my notes, not a database.\n" + std::string(2000, 'x');
  write_bytes(file, text);
  auto db = Database::open(file);
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.error().message, file.string() +
                                    " is not an SQLite database file (SQLite: file is not a "
                                    "database)");
  EXPECT_EQ(read_bytes(file), text);
}

TEST(DatabaseFile, ForeignSqliteDatabaseIsRefused) {
  TempFolder tmp;
  const auto file = tmp / "other.db";
  ASSERT_EQ(raw_sql(file, "CREATE TABLE customers (name TEXT)"), "");
  auto db = Database::open(file);
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.error().message.find("not a werkbank database"), std::string::npos);
  const auto other_app = tmp / "app.db";
  ASSERT_EQ(raw_sql(other_app, "PRAGMA application_id = 1234; PRAGMA user_version = 1"), "");
  auto refused = Database::open(other_app);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("application id 1234"), std::string::npos);
}

TEST(DatabaseFile, CorruptFileGivesOneLineError) {
  TempFolder tmp;
  const auto file = tmp / "corrupt.db";
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db.ok()) << db.error().message;
    auto status = db.value().in_transaction([&]() -> Status {
      for (int i = 0; i < 300; ++i) {
        auto a = db.value().add_assembly(generated_notation(i));
        if (!a) return a.error();
      }
      return ok_status();
    });
    ASSERT_TRUE(status.ok()) << status.error().message;
  }
  ASSERT_EQ(raw_sql(file, "PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE"),
            "delete");
  std::string bytes = read_bytes(file);
  ASSERT_GT(bytes.size(), 4096u * 6);
  // Pages 3 to the end (the tables' b-trees) overwritten with garbage, the header intact.
  std::mt19937 rng(5);
  for (std::size_t i = 4096 * 2; i < bytes.size(); ++i) bytes[i] = static_cast<char>(rng());
  write_bytes(file, bytes);
  auto db = Database::open(file);
  std::string message;
  if (!db.ok()) {
    message = db.error().message;
  } else {
    auto listed = db.value().list_assemblies();
    auto checked = db.value().check_integrity();
    message = !listed.ok() ? listed.error().message
                           : (!checked.ok() ? checked.error().message : std::string());
  }
  ASSERT_FALSE(message.empty()) << "a corrupt file went unnoticed";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

// Hostile input: random bytes, random bytes behind a real SQLite header, and real
// databases with random bytes flipped. Opening, listing and checking must not crash.
TEST(DatabaseFile, FuzzedFilesNeverCrash) {
  TempFolder tmp;
  const auto good = tmp / "good.db";
  {
    auto db = Database::open(good);
    ASSERT_TRUE(db.ok());
    for (int i = 0; i < 40; ++i) {
      auto a = db.value().add_assembly(generated_notation(i * 7919));
      ASSERT_TRUE(a.ok()) << a.error().message;
      ASSERT_TRUE(db.value().name_assembly(a->id, "name " + std::to_string(i)).ok());
    }
  }
  ASSERT_EQ(raw_sql(good, "PRAGMA wal_checkpoint(TRUNCATE)"), "0");
  const std::string valid = read_bytes(good);
  std::mt19937 rng(2003);
  int refused = 0;
  for (int round = 0; round < 60; ++round) {
    std::string bytes;
    if (round % 3 == 0) {
      bytes.resize(rng() % 9000);
      for (auto& b : bytes) b = static_cast<char>(rng());
    } else if (round % 3 == 1) {
      bytes = valid.substr(0, 100);
      bytes.resize(4096 * (1 + rng() % 4));
      for (std::size_t i = 100; i < bytes.size(); ++i) bytes[i] = static_cast<char>(rng());
    } else {
      bytes = valid;
      for (int flips = 0; flips < 20; ++flips)
        bytes[100 + rng() % (bytes.size() - 100)] = static_cast<char>(rng());
    }
    const auto file = tmp / ("fuzz" + std::to_string(round) + ".db");
    write_bytes(file, bytes);
    auto db = Database::open(file);
    if (!db.ok()) {
      ++refused;
      EXPECT_EQ(db.error().message.find('\n'), std::string::npos);
      continue;
    }
    auto listed = db.value().list_assemblies();
    auto found = db.value().find_by_name("name 3");
    auto checked = db.value().check_integrity();
    if (!listed.ok() || !found.ok() || !checked.ok()) ++refused;
  }
  EXPECT_GT(refused, 20);  // at least the 20 files of pure noise
}

TEST(DatabaseFile, MigratesAVersion1FileForward) {
  TempFolder tmp;
  const auto file = tmp / "v1.db";
  const std::string v1 =
      read_bytes(std::filesystem::path(WERKBANK_TEST_DATA_DIR) / "db" / "schema_v1.sql");
  ASSERT_FALSE(v1.empty());
  ASSERT_EQ(raw_sql(file, v1), "");
  ASSERT_EQ(raw_sql(file, "PRAGMA user_version"), "1");
  auto db = Database::open(file);
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_EQ(db.value().schema_version(), 3);
  auto plane = db.value().find_by_name("AIRPLANE");
  ASSERT_TRUE(plane.ok());
  ASSERT_TRUE(plane->has_value());
  EXPECT_EQ((*plane)->notation, "(red-round-bolt wood-bar3 yellow-cube)");
  EXPECT_EQ((*plane)->source, Source::visual);
  auto plans = db.value().plans_of((*plane)->id);
  ASSERT_TRUE(plans.ok());
  ASSERT_EQ(plans->size(), 1u);
  EXPECT_EQ(plans->front().title, "the v1 plan");
  // Version 2's tables are there, with version 3's bench.
  auto session = db.value().begin_session("after the migration", "2026-12-14T04:00:00Z");
  ASSERT_TRUE(session.ok()) << session.error().message;
  EXPECT_TRUE(db.value().append_event(*session, 1.5, R"({"event":"pick"})").ok());
  EXPECT_EQ(raw_sql(file, "PRAGMA user_version"), "3");
  EXPECT_EQ(raw_sql(file, "SELECT bench FROM sessions"), db.value().bench());
  EXPECT_EQ(raw_sql(file, "SELECT bench FROM session_events"), db.value().bench());
}

// Issue 30: `--db /nonexistent-dir/sub/w.db` made /nonexistent-dir at the root. Only the
// default database's own folder is created; any other missing folder is an error.
TEST(DatabaseFile, AMissingFolderTheUserNamedIsAnErrorNotCreated) {
  TempFolder tmp;
  const auto file = tmp / "nonexistent-dir" / "sub" / "w.db";
  auto db = Database::open(file);
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.error().message, "the folder " + (tmp / "nonexistent-dir" / "sub").string() +
                                    " for the database " + file.string() +
                                    " does not exist; create it first (werkbank creates only "
                                    "the default database's folder)");
  EXPECT_FALSE(std::filesystem::exists(tmp / "nonexistent-dir"));
}

TEST(DatabaseFile, TheDefaultDatabasesFolderIsCreated) {
  TempFolder tmp;
  const char* old_xdg = std::getenv("XDG_DATA_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  ::setenv("XDG_DATA_HOME", (tmp / "xdg").c_str(), 1);
  auto db = Database::open(Database::default_path());
  if (old_xdg)
    ::setenv("XDG_DATA_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_DATA_HOME");
  ASSERT_TRUE(db.ok()) << db.error().message;
  EXPECT_TRUE(std::filesystem::exists(tmp / "xdg" / "werkbank" / "werkbank.db"));
}

// Issue 30: a read-only database was refused even for `db list` and `plan verify`. Opened
// read-only it is read, and nothing is written; as root (who may write any file) the reader
// runs as the user nobody, for whom the file is really read-only.
TEST(DatabaseFile, AReadOnlyFileIsReadWhenOpenedReadOnly) {
  TempFolder tmp;
  const auto file = tmp / "shelf.db";
  {
    auto db = Database::open(file);
    ASSERT_TRUE(db.ok());
    auto added = db.value().add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
    ASSERT_TRUE(added.ok());
    ASSERT_TRUE(db.value().name_assembly(added->id, "wing").ok());
  }
  const std::string before = read_bytes(file);
  std::filesystem::permissions(file, std::filesystem::perms::owner_read |
                                         std::filesystem::perms::group_read |
                                         std::filesystem::perms::others_read);
  std::filesystem::permissions(
      tmp.path(), std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                      std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                      std::filesystem::perms::others_exec);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(10);
    // Writable, the open fails: the file is really read-only for this user.
    if (Database::open(file).ok()) ::_exit(11);
    OpenOptions read;
    read.read_only = true;
    auto db = Database::open(file, read);
    if (!db) {
      std::fprintf(stderr, "%s\n", db.error().message.c_str());
      ::_exit(12);
    }
    auto wing = db.value().find_by_name("WING");
    if (!wing || !wing->has_value()) ::_exit(13);
    auto listed = db.value().list_assemblies();
    if (!listed || listed->size() != 1) ::_exit(14);
    // A write says why it cannot.
    auto refused = db.value().name_assembly((*wing)->id, "other");
    if (refused || refused.error().message.find("read-only") == std::string::npos) ::_exit(15);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 setuid, 11 writable, 12 refused, 13-15 contents";
  EXPECT_EQ(read_bytes(file), before);
  std::filesystem::permissions(file, std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::add);
}

// ---- assemblies -------------------------------------------------------------------------

TEST(DatabaseAssemblies, ThreeDescriptionsOfFig25AreOneStoredAssembly) {
  auto db = memory();
  auto first = db.add_assembly(kFig25a, Source::visual);
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_TRUE(first->inserted);
  for (const char* other : {kFig25b, kFig25c}) {
    auto again = db.add_assembly(other);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_FALSE(again->inserted) << other;
    EXPECT_EQ(again->id, first->id) << other;
    auto found = db.find_by_structure(other);
    ASSERT_TRUE(found.ok());
    ASSERT_TRUE(found->has_value()) << other;
    EXPECT_EQ((*found)->id, first->id);
  }
  auto record = db.find_by_id(first->id);
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->notation, kFig25a);
  EXPECT_EQ((*record)->source, Source::visual);
  EXPECT_EQ((*record)->liaison_lines.size(), 3u);  // three bolts, three lines
  EXPECT_FALSE((*record)->canonical_key.empty());
  // A different assembly is not found by structure.
  auto other = db.find_by_structure("(bolt#1 bar5 cube#1)");
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->has_value());
}

TEST(DatabaseAssemblies, NestedAssembliesAreStoredAndLinkedWithTheirRoles) {
  auto db = memory();
  auto whole = db.add_assembly(assembly(kFig25a, Source::typed, "2026-12-14T04:10:00Z"));
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  auto links = db.subassemblies_of(whole->id);
  ASSERT_TRUE(links.ok());
  ASSERT_EQ(links->size(), 2u);
  EXPECT_EQ((*links)[0].position, 1);
  EXPECT_EQ((*links)[0].role, SubassemblyRole::misc);
  EXPECT_EQ((*links)[1].position, 2);
  EXPECT_EQ((*links)[1].role, SubassemblyRole::nut);
  auto misc = db.find_by_id((*links)[0].child);
  ASSERT_TRUE(misc.ok() && misc->has_value());
  auto expected_misc = db.find_by_structure("(bolt#1 bar3 cube#1)");
  ASSERT_TRUE(expected_misc.ok() && expected_misc->has_value());
  EXPECT_EQ((*expected_misc)->id, (*links)[0].child);
  EXPECT_EQ((*misc)->recorded_at, "2026-12-14T04:10:00Z");
  auto nut = db.find_by_structure("(bolt#3 cube#2)");
  ASSERT_TRUE(nut.ok() && nut->has_value());
  EXPECT_EQ((*nut)->id, (*links)[1].child);
  // Which stored assemblies contain the nut subassembly: the whole one.
  auto parents = db.assemblies_containing((*nut)->id);
  ASSERT_TRUE(parents.ok());
  ASSERT_EQ(parents->size(), 1u);
  EXPECT_EQ(parents->front().id, whole->id);
  auto count = db.assembly_count();
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 3);
}

TEST(DatabaseAssemblies, BadNotationSaysWhere) {
  auto db = memory();
  auto bad = db.add_assembly("(red-round-bolt sprocket yellow-cube)");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("sprocket"), std::string::npos) << bad.error().message;
  auto count = db.assembly_count();
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 0);
}

// Issue 33: ten separate bars were stored as one assembly.
TEST(DatabaseAssemblies, SeparateAssembliesAreRefusedNotStoredAsOne) {
  auto db = memory();
  auto bad = db.add_assembly(
      "red-round-bolt - wood-bar7#1; red-round-bolt - wood-bar7#1; red-round-bolt - wood-bar7#2; "
      "blue-round-bolt - yellow-cube");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("these are 3 assemblies, not one"), std::string::npos)
      << bad.error().message;
  auto count = db.assembly_count();
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 0);
}

TEST(DatabaseAssemblies, LiaisonLinesOnlyAreStoredWithoutNotation) {
  auto db = memory();
  auto added = db.add_assembly("bolt#1 - rhomb-nut - bar5#1 - cube#2; bolt#2 - bar5#1 - cube#1",
                               Source::fused);
  ASSERT_TRUE(added.ok()) << added.error().message;
  auto record = db.find_by_id(added->id);
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->notation, "");
  EXPECT_EQ((*record)->source, Source::fused);
  EXPECT_EQ((*record)->liaison_lines.size(), 2u);
  // Renamed identities and swapped lines: the same structure.
  auto found =
      db.find_by_structure("bolt#7 - bar5#3 - cube#9\nbolt#4 - rhomb-nut - bar5#3 - cube#8");
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_TRUE(found->has_value());
  EXPECT_EQ((*found)->id, added->id);
}

TEST(DatabaseAssemblies, ResolveTakesIdsNamesAndNotations) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(db.name_assembly(a->id, "wing").ok());
  for (const std::string& ref :
       {"#" + std::to_string(a->id), std::to_string(a->id), std::string("WING"),
        std::string(" wing "), std::string("(red-round-bolt wood-bar3 yellow-cube)")}) {
    auto r = db.resolve(ref);
    ASSERT_TRUE(r.ok()) << ref << ": " << r.error().message;
    EXPECT_EQ(r->id, a->id) << ref;
  }
  auto missing = db.resolve("tail");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            "no assembly is named 'tail' (`werkbank db list` shows the names)");
  auto unknown = db.resolve("#77");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message, "there is no assembly #77");
  auto not_stored = db.resolve("(blue-round-bolt red-cube)");
  ASSERT_FALSE(not_stored.ok());
  EXPECT_NE(not_stored.error().message.find("is not stored"), std::string::npos);
}

// ---- names ------------------------------------------------------------------------------

TEST(DatabaseNames, NamesAreUniqueRegardlessOfCaseInAnyScript) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  auto b = db.add_assembly("(blue-round-bolt wood-bar5 red-cube)");
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(db.name_assembly(a->id, "Flügel").ok());
  ASSERT_TRUE(db.name_assembly(a->id, "ΣΊΣΥΦΟΣ").ok());
  ASSERT_TRUE(db.name_assembly(a->id, "Самолёт").ok());
  ASSERT_TRUE(db.name_assembly(a->id, "飛行機").ok());
  for (const char* spelling : {"flügel", "FLÜGEL", "σίσυφος", "σίσυφοσ", "САМОЛЁТ", "飛行機"}) {
    auto found = db.find_by_name(spelling);
    ASSERT_TRUE(found.ok());
    ASSERT_TRUE(found->has_value()) << spelling;
    EXPECT_EQ((*found)->id, a->id) << spelling;
  }
  auto record = db.find_by_id(a->id);
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->names, (std::vector<std::string>{"Flügel", "ΣΊΣΥΦΟΣ", "Самолёт", "飛行機"}));
  // The same name in another case for another assembly: refused, naming the holder.
  auto duplicate = db.name_assembly(b->id, "FLÜGEL");
  ASSERT_FALSE(duplicate.ok());
  EXPECT_EQ(duplicate.error().message,
            "the name 'Flügel' already belongs to assembly #" + std::to_string(a->id) +
                " (red-round-bolt wood-bar3 yellow-cube); remove it first with `werkbank db "
                "unname 'Flügel'`");
  // Naming it again with the same name is fine.
  EXPECT_TRUE(db.name_assembly(a->id, "flügel").ok());
  EXPECT_EQ(fold_name("  Straße  "), "straße");
  EXPECT_EQ(fold_name("ÀÉÎÕÜ"), "àéîõü");
}

TEST(DatabaseNames, HostileNamesRoundTripAsText) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a.ok());
  const std::vector<std::string> hostile = {"Robert'); DROP TABLE assemblies;--",
                                            "\"quoted\" and 'single'",
                                            "a;b;c",
                                            "%_%",
                                            "\\0 x",
                                            "name with\xC2\xA0no-break space",
                                            "😀 emoji",
                                            "?1 ?2 :name @x $y"};
  for (const auto& name : hostile) {
    auto named = db.name_assembly(a->id, name);
    ASSERT_TRUE(named.ok()) << name << ": " << named.error().message;
  }
  for (const auto& name : hostile) {
    auto found = db.find_by_name(name);
    ASSERT_TRUE(found.ok());
    ASSERT_TRUE(found->has_value()) << name;
    EXPECT_EQ((*found)->id, a->id);
  }
  auto record = db.find_by_id(a->id);
  ASSERT_TRUE(record.ok() && record->has_value());
  EXPECT_EQ((*record)->names, hostile);
  auto count = db.assembly_count();  // the table is still there
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 1);
  // A LIKE pattern does not match other names.
  auto like = db.find_by_name("%");
  ASSERT_TRUE(like.ok());
  EXPECT_FALSE(like->has_value());
}

TEST(DatabaseNames, BadNamesAreRefusedWithReasons) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a.ok());
  auto empty = db.name_assembly(a->id, "   ");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().message, "a name must not be empty");
  auto line_break = db.name_assembly(a->id, "two\nlines");
  ASSERT_FALSE(line_break.ok());
  EXPECT_NE(line_break.error().message.find("control characters"), std::string::npos);
  auto number = db.name_assembly(a->id, "#12");
  ASSERT_FALSE(number.ok());
  EXPECT_NE(number.error().message.find("assembly number 12"), std::string::npos);
  auto invalid = db.name_assembly(a->id, std::string("bad \xFF byte"));
  ASSERT_FALSE(invalid.ok());
  EXPECT_EQ(invalid.error().message, "the name is not valid UTF-8 text (bad byte at offset 4)");
  auto nobody = db.name_assembly(99, "ghost");
  ASSERT_FALSE(nobody.ok());
  EXPECT_EQ(nobody.error().message, "there is no assembly #99");
}

TEST(DatabaseNames, UnnameRemovesOnlyThatName) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(db.name_assembly(a->id, "airplane").ok());
  ASSERT_TRUE(db.name_assembly(a->id, "plane").ok());
  ASSERT_TRUE(db.unname("AIRPLANE").ok());
  auto gone = db.find_by_name("airplane");
  ASSERT_TRUE(gone.ok());
  EXPECT_FALSE(gone->has_value());
  auto kept = db.find_by_name("plane");
  ASSERT_TRUE(kept.ok());
  EXPECT_TRUE(kept->has_value());
  auto again = db.unname("airplane");
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().message, "no assembly is named 'airplane'");
  // The name is free for another assembly now.
  auto b = db.add_assembly("(blue-round-bolt red-cube)");
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(db.name_assembly(b->id, "Airplane").ok());
}

// ---- plans and sessions -----------------------------------------------------------------

TEST(DatabasePlans, PlansBelongToTheAssemblyTheyBuild) {
  auto db = memory();
  auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  auto b = db.add_assembly("(blue-round-bolt red-cube)");
  ASSERT_TRUE(a.ok() && b.ok());
  const std::string steps =
      "# the wing\npick red-round-bolt\npick bar3\nput\npick yellow-cube\nscrew\nplace\n";
  auto p1 = db.add_plan(a->id, "wing, bolt first", steps, "2026-12-14T04:20:00Z");
  auto p2 = db.add_plan(a->id, "wing, bar first", "pick bar3\n", "2026-12-14T04:21:00Z");
  auto p3 = db.add_plan(b->id, "other", "pick bolt\n");
  ASSERT_TRUE(p1.ok() && p2.ok() && p3.ok());
  auto plans = db.plans_of(a->id);
  ASSERT_TRUE(plans.ok());
  ASSERT_EQ(plans->size(), 2u);
  EXPECT_EQ((*plans)[0].id, *p1);
  EXPECT_EQ((*plans)[0].steps, steps);
  EXPECT_EQ((*plans)[0].recorded_at, "2026-12-14T04:20:00Z");
  EXPECT_EQ((*plans)[1].title, "wing, bar first");
  EXPECT_EQ((*plans)[1].assembly, a->id);
}

TEST(DatabaseSessions, EventLogsKeepOrderAndRefuseNonObjects) {
  auto db = memory();
  auto s = db.begin_session("demo session", "2026-12-14T04:30:00Z");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(db.append_event(*s, 12.9, R"({"t":12.9,"event":"pick","hand":"left"})").ok());
  ASSERT_TRUE(db.append_event(*s, 20.0, R"({"t":20.0,"event":"place"})").ok());
  auto bad = db.append_event(*s, 21.0, "[1,2]");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "an event must be one JSON object, got: [1,2]");
  auto nowhere = db.append_event(*s + 5, 1.0, "{}");
  ASSERT_FALSE(nowhere.ok());
  auto events = db.session_events(*s);
  ASSERT_TRUE(events.ok());
  ASSERT_EQ(events->size(), 2u);
  EXPECT_EQ((*events)[0].sequence, 0);
  EXPECT_EQ((*events)[0].json, R"({"event":"pick","hand":"left","t":12.9})");
  EXPECT_DOUBLE_EQ((*events)[1].t, 20.0);
  auto sessions = db.list_sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 1u);
  EXPECT_EQ(sessions->front().event_count, 2);
  EXPECT_EQ(sessions->front().started_at, "2026-12-14T04:30:00Z");
}

// ---- transactions, export, import -------------------------------------------------------

TEST(DatabaseTransactions, AFailedBodyLeavesNothingBehind) {
  auto db = memory();
  auto status = db.in_transaction([&]() -> Status {
    auto a = db.add_assembly("(red-round-bolt wood-bar3 yellow-cube)");
    if (!a) return a.error();
    if (auto named = db.name_assembly(a->id, "kept?"); !named) return named;
    return Status::failure("changed my mind");
  });
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "changed my mind");
  auto count = db.assembly_count();
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 0);
  auto named = db.find_by_name("kept?");
  ASSERT_TRUE(named.ok());
  EXPECT_FALSE(named->has_value());
}

void fill(Database& db) {
  auto whole = db.add_assembly(assembly(kFig25a, Source::fused, "2026-12-14T04:40:00Z"));
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  ASSERT_TRUE(db.name_assembly(whole->id, "Robert'); DROP TABLE names;--").ok());
  ASSERT_TRUE(db.name_assembly(whole->id, "Flugzeug \"Ä\"").ok());
  auto lines =
      db.add_assembly(assembly("bolt#1 - rhomb-nut", Source::process, "2026-12-14T04:41:00Z"));
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  ASSERT_TRUE(
      db.add_plan(whole->id, "the plan", "pick bolt\npick bar3\nput\n", "2026-12-14T04:42:00Z")
          .ok());
  auto s = db.begin_session("session", "2026-12-14T04:43:00Z");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(db.append_event(*s, 1.25, R"({"event":"pick","part":"red-round-bolt#3"})").ok());
}

TEST(DatabaseExport, ExportImportIntoAnEmptyDatabaseGivesTheSameContents) {
  auto db = memory();
  fill(db);
  auto exported = db.export_json();
  ASSERT_TRUE(exported.ok()) << exported.error().message;
  const auto doc = nlohmann::json::parse(*exported);
  EXPECT_EQ(doc["format"], "werkbank-db");
  EXPECT_EQ(doc["assemblies"].size(), 4u);  // the whole, its two subassemblies, the lines
  EXPECT_EQ(doc["plans"].size(), 1u);
  auto copy = memory();
  auto imported = copy.import_json(*exported);
  ASSERT_TRUE(imported.ok()) << imported.error().message;
  auto again = copy.export_json();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *exported);
  auto found = copy.find_by_name("robert'); drop table names;--");
  ASSERT_TRUE(found.ok() && found->has_value());
  auto links = copy.subassemblies_of((*found)->id);
  ASSERT_TRUE(links.ok());
  EXPECT_EQ(links->size(), 2u);
}

TEST(DatabaseExport, ImportWithATakenNameImportsNothing) {
  auto db = memory();
  fill(db);
  auto exported = db.export_json();
  ASSERT_TRUE(exported.ok());
  auto other = memory();
  auto mine = other.add_assembly("(blue-round-bolt red-cube)");
  ASSERT_TRUE(mine.ok());
  ASSERT_TRUE(other.name_assembly(mine->id, "FLUGZEUG \"ä\"").ok());
  auto imported = other.import_json(*exported);
  ASSERT_FALSE(imported.ok());
  EXPECT_NE(imported.error().message.find("already belongs to assembly #1"), std::string::npos)
      << imported.error().message;
  auto count = other.assembly_count();
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(*count, 1);
}

TEST(DatabaseExport, MalformedImportsAreRefusedWithReasons) {
  auto db = memory();
  struct Case {
    const char* json;
    const char* message;
  };
  for (const Case& c : std::vector<Case>{
           {"not json", "the import is not a JSON object"},
           {R"({"format":"other"})", "the import is not a werkbank-db export"},
           {R"({"format":"werkbank-db","schema":9})", "newer than this werkbank knows"},
           {R"({"format":"werkbank-db","assemblies":[{"id":1}]})",
            "assembly 1 of the import has no \"notation\""},
           {R"({"format":"werkbank-db","assemblies":[{"id":1,"notation":"","liaison":[],)"
            R"("canonical_key":"k","source":"guessed","recorded_at":"t"}]})",
            "unknown source 'guessed'"},
           {R"({"format":"werkbank-db","plans":[{"assembly":5,"title":"t","steps":"s",)"
            R"("recorded_at":"t"}]})",
            "plan 1 of the import: assembly 5 is not in the import"}}) {
    auto imported = db.import_json(c.json);
    ASSERT_FALSE(imported.ok()) << c.json;
    EXPECT_NE(imported.error().message.find(c.message), std::string::npos)
        << imported.error().message;
  }
  // Random mutations of a good export never crash.
  fill(db);
  auto exported = db.export_json();
  ASSERT_TRUE(exported.ok());
  std::mt19937 rng(141);
  for (int round = 0; round < 200; ++round) {
    std::string text = *exported;
    for (int k = 0; k < 3; ++k) text[rng() % text.size()] = "{}[]\",:0a\\"[rng() % 10];
    auto fresh = memory();
    (void)fresh.import_json(text);
  }
}

}  // namespace
}  // namespace werkbank::db
