// `werkbank db …` and the demo's database section, run as the real command (the binary the
// build made; the tests skip with a message when it has not been built).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "db_test_support.hpp"

namespace werkbank::db {
namespace {

using testing_support::read_bytes;
using testing_support::TempFolder;
using testing_support::write_bytes;

struct CommandRun {
  int exit_code;
  std::string out;
  std::string err;
};

// Single-quotes `text` for the shell.
std::string quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class DatabaseCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    // The db tests depend on the werkbank target (tests/CMakeLists.txt): a missing binary is
    // a broken build, not a reason to skip.
    if (!std::filesystem::exists(WERKBANK_BINARY))
      FAIL() << "the werkbank binary " << WERKBANK_BINARY << " is not built";
  }
  CommandRun werkbank(const std::string& args) { return werkbank_prefixed("", args); }
  // The same as the user nobody when the tests run as root (root may write any file, so a
  // read-only file is read-only only for somebody else).
  CommandRun werkbank_as_reader(const std::string& args) {
    if (::geteuid() != 0) return werkbank(args);
    std::filesystem::permissions(tmp_.path(), std::filesystem::perms::all);  // for out.txt
    return werkbank_prefixed("runuser -u nobody -- ", args);
  }
  CommandRun werkbank_prefixed(const std::string& prefix, const std::string& args) {
    const auto out = tmp_ / "out.txt";
    const auto err = tmp_ / "err.txt";
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    // A private HOME and XDG folder: the default database of these runs is inside tmp_.
    const std::string command = prefix + "env HOME=" + quote(tmp_.path().string()) +
                                " XDG_DATA_HOME= " + std::string(WERKBANK_BINARY) + " " + args +
                                " >" + quote(out.string()) + " 2>" + quote(err.string());
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_bytes(out), read_bytes(err)};
  }
  std::string db() const { return "--db " + quote((tmp_ / "w.db").string()); }
  TempFolder tmp_;
};

TEST_F(DatabaseCommand, AddNameShowListUnname) {
  ASSERT_EQ(werkbank("db init " + db()).exit_code, 0);
  const std::string bobby = "Robert'); DROP TABLE names;--";
  CommandRun add =
      werkbank("db add " + quote("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))") +
               " --name " + quote(bobby) + " " + db());
  ASSERT_EQ(add.exit_code, 0) << add.err;
  EXPECT_EQ(add.out, "stored assembly #3 \"" + bobby + "\"\n");
  // Another description of the same assembly finds it.
  CommandRun again = werkbank(
      "db add " + quote("(bolt#1 misc:(bolt#2 bar3 nut:(bolt#3 cube#2)) cube#1)") + " " + db());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, "already stored: assembly #3\n");
  CommandRun name =
      werkbank("db name " + quote(bobby) + " " + quote("Flugzeug \"Ä\"") + " " + db());
  ASSERT_EQ(name.exit_code, 0) << name.err;
  CommandRun show = werkbank("db show " + quote("FLUGZEUG \"ä\"") + " " + db());
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("assembly #3\n  names:          \"" + bobby + "\", \"Flugzeug \"Ä\"\"\n"),
            std::string::npos)
      << show.out;
  EXPECT_NE(show.out.find("element 1 (misc): #1"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("element 2 (nut): #2"), std::string::npos) << show.out;
  CommandRun list = werkbank("db list " + db());
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("(3 assemblies in "), std::string::npos) << list.out;
  // A taken name: exit 1, one line naming the holder.
  CommandRun taken = werkbank("db name '#1' " + quote("flugzeug \"ä\"") + " " + db());
  EXPECT_EQ(taken.exit_code, 1);
  EXPECT_EQ(taken.err,
            "werkbank db: the name 'Flugzeug \"Ä\"' already belongs to assembly #3 (bolt#2 "
            "misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2)); remove it first with `werkbank db "
            "unname 'Flugzeug \"Ä\"'`\n");
  ASSERT_EQ(werkbank("db unname " + quote(bobby) + " " + db()).exit_code, 0);
  CommandRun gone = werkbank("db show " + quote(bobby) + " " + db());
  EXPECT_EQ(gone.exit_code, 1);
  EXPECT_EQ(gone.err, "werkbank db: no assembly is named '" + bobby +
                          "' (`werkbank db list` shows the names)\n");
}

TEST_F(DatabaseCommand, PlansAreCheckedAgainstTheirAssembly) {
  const auto plan = tmp_ / "wing.plan";
  write_bytes(
      plan,
      "# the wing\npick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n");
  CommandRun add = werkbank("db add '(red-round-bolt wood-bar3 yellow-cube)' --name wing --plan " +
                            quote(plan.string()) + " " + db());
  ASSERT_EQ(add.exit_code, 0) << add.err;
  CommandRun plans = werkbank("db plans WING " + db());
  ASSERT_EQ(plans.exit_code, 0) << plans.err;
  EXPECT_NE(plans.out.find("pick red-round-bolt\npick wood-bar3\nput\n"), std::string::npos);
  // A plan that builds something else is refused, and nothing is stored.
  CommandRun wrong = werkbank("db add '(blue-round-bolt wood-bar5 red-cube)' --name other --plan " +
                              quote(plan.string()) + " " + db());
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.err.find("the plan builds"), std::string::npos) << wrong.err;
  EXPECT_EQ(werkbank("db show other " + db()).exit_code, 1);
}

TEST_F(DatabaseCommand, ExportJsonImportGivesTheSameContents) {
  ASSERT_EQ(werkbank("db add '(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))' --name "
                     "'Ä \"b\" c' " +
                     db())
                .exit_code,
            0);
  ASSERT_EQ(werkbank("db add 'bolt#1 - rhomb-nut - bar5#1 - cube#2; bolt#2 - bar5#1 - cube#1' "
                     "--source fused " +
                     db())
                .exit_code,
            0);
  CommandRun exported = werkbank("db export --json " + db());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  write_bytes(tmp_ / "all.json", exported.out);
  const std::string copy = "--db " + quote((tmp_ / "copy.db").string());
  CommandRun imported = werkbank("db import " + quote((tmp_ / "all.json").string()) + " " + copy);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  CommandRun again = werkbank("db export --json " + copy);
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, exported.out);
  CommandRun text = werkbank("db export " + copy);
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("(none: stored as a liaison graph)"), std::string::npos) << text.out;
}

TEST_F(DatabaseCommand, BadFilesGiveOneLineAndExit1) {
  const auto text = tmp_ / "notes.txt";
  write_bytes(text, "not a database at all\n");
  CommandRun notdb = werkbank("db list --db " + quote(text.string()));
  EXPECT_EQ(notdb.exit_code, 1);
  EXPECT_EQ(notdb.err, "werkbank db: " + text.string() +
                           " is not an SQLite database file (SQLite: file is not a database)\n");
  EXPECT_EQ(read_bytes(text), "not a database at all\n");
  CommandRun missing = werkbank("db list --db " + quote((tmp_ / "nope.db").string()));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("there is no database at"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp_ / "nope.db"));
  CommandRun bad_import = werkbank("db import " + quote(text.string()) + " " + db());
  EXPECT_EQ(bad_import.exit_code, 1);
  EXPECT_NE(bad_import.err.find("not a JSON object"), std::string::npos) << bad_import.err;
  CommandRun bad_notation = werkbank("db add '(red-round-bolt sprocket)' " + db());
  EXPECT_EQ(bad_notation.exit_code, 1);
  EXPECT_NE(bad_notation.err.find("sprocket"), std::string::npos) << bad_notation.err;
  EXPECT_EQ(std::count(bad_notation.err.begin(), bad_notation.err.end(), '\n'), 1);
  CommandRun bad_source = werkbank("db add '(red-round-bolt red-cube)' --source guessed " + db());
  EXPECT_EQ(bad_source.exit_code, 2);
}

TEST_F(DatabaseCommand, DefaultDatabaseIsInTheXdgDataFolder) {
  CommandRun init = werkbank("db init");
  ASSERT_EQ(init.exit_code, 0) << init.err;
  const auto expected = tmp_.path() / ".local" / "share" / "werkbank" / "werkbank.db";
  EXPECT_EQ(init.out,
            "werkbank database " + expected.string() + ": schema version 3, 0 assemblies\n");
  EXPECT_TRUE(std::filesystem::exists(expected));
}

TEST_F(DatabaseCommand, DemoStoresNamesAndReadsBackTheSessionsAssembly) {
  const auto file = tmp_ / "demo.db";
  CommandRun demo = werkbank("demo --only 'database' --db " + quote(file.string()));
  ASSERT_EQ(demo.exit_code, 0) << demo.out << demo.err;
  EXPECT_NE(demo.out.find("Named \"airplane\""), std::string::npos) << demo.out;
  EXPECT_NE(demo.out.find("Read back by name"), std::string::npos) << demo.out;
  EXPECT_TRUE(std::filesystem::exists(file));
  // Twice: the same assembly, the same name, no error.
  CommandRun twice = werkbank("demo --only 'database' --db " + quote(file.string()));
  ASSERT_EQ(twice.exit_code, 0) << twice.out << twice.err;
  EXPECT_NE(twice.out.find("Already stored as assembly #"), std::string::npos) << twice.out;
  CommandRun show = werkbank("db show airplane --db " + quote(file.string()));
  EXPECT_EQ(show.exit_code, 0) << show.err;
}

// Issue 30: `db list` and `plan verify` on a database the user may only read.
TEST_F(DatabaseCommand, ReadOnlyDatabaseServesTheCommandsThatRead) {
  ASSERT_EQ(
      werkbank("db add '(red-round-bolt wood-bar3 yellow-cube)' --name wing " + db()).exit_code, 0);
  const auto plan = tmp_ / "wing.plan";
  write_bytes(plan, "pick red-round-bolt\npick wood-bar3\nput\npick yellow-cube\nscrew\nplace\n");
  std::filesystem::permissions(tmp_ / "w.db", std::filesystem::perms::owner_read |
                                                  std::filesystem::perms::group_read |
                                                  std::filesystem::perms::others_read);
  const std::string before = read_bytes(tmp_ / "w.db");
  CommandRun list = werkbank_as_reader("db list " + db());
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("\"wing\""), std::string::npos) << list.out;
  CommandRun verify =
      werkbank_as_reader("plan verify " + quote(plan.string()) + " --against wing " + db());
  EXPECT_EQ(verify.exit_code, 0) << verify.err;
  EXPECT_EQ(verify.out, "match\n");
  CommandRun name = werkbank_as_reader("db name wing other " + db());
  EXPECT_EQ(name.exit_code, 1);
  EXPECT_NE(name.err.find("is read-only"), std::string::npos) << name.err;
  EXPECT_EQ(read_bytes(tmp_ / "w.db"), before);
}

// Issue 30: `--db /nonexistent-dir/sub/w.db` created /nonexistent-dir.
TEST_F(DatabaseCommand, AFolderTheUserNamedIsNeverCreated) {
  const auto file = tmp_ / "nonexistent-dir" / "sub" / "w.db";
  CommandRun add =
      werkbank("db add '(red-round-bolt wood-bar3 yellow-cube)' --db " + quote(file.string()));
  EXPECT_EQ(add.exit_code, 1);
  EXPECT_EQ(add.err, "werkbank db: the folder " + file.parent_path().string() +
                         " for the database " + file.string() +
                         " does not exist; create it first (werkbank creates only the default "
                         "database's folder)\n");
  EXPECT_FALSE(std::filesystem::exists(tmp_ / "nonexistent-dir"));
}

// Issue 32: the sessions of one bench.
TEST_F(DatabaseCommand, SessionsOfOneBench) {
  const std::string session =
      std::string(WERKBANK_SOURCE_DIR) + "/data/sessions/demo-session.jsonl";
  ASSERT_EQ(werkbank("run --observations " + quote(session) + " --bench bench-a " + db()).exit_code,
            0);
  ASSERT_EQ(werkbank("run --observations " + quote(session) + " --bench bench-b " + db()).exit_code,
            0);
  CommandRun a = werkbank("db sessions --bench bench-a " + db());
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 2) << a.out;  // header + one
  EXPECT_EQ(a.out.rfind("id  bench  started  events  title\n1  bench-a  ", 0), 0u) << a.out;
  EXPECT_NE(a.out.find("  werkbank run\n"), std::string::npos) << a.out;
  CommandRun all = werkbank("db sessions " + db());
  EXPECT_NE(all.out.find("\n2  bench-b  "), std::string::npos) << all.out;
  CommandRun none = werkbank("db sessions --bench bench-c " + db());
  EXPECT_EQ(none.out, "No sessions of bench bench-c stored in " + (tmp_ / "w.db").string() + "\n");
}

}  // namespace
}  // namespace werkbank::db
