// The command line's machinery on a small command tree shaped like werkbank's.
#include "werkbank/cli/command_line.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace werkbank::cli {
namespace {

struct Tree {
  CLI::App root{"test tool", "werkbank"};
  std::string db;
  bool json = false;
  Tree() {
    auto* group = root.add_subcommand("db", "The database");
    group->require_subcommand(1);
    auto* list = group->add_subcommand("list", "List");
    list->add_option("--db", db, "Database");
    list->add_flag("--json", json, "JSON");
    group->add_subcommand("init", "Create");
    root.add_subcommand("dialog", "Talk");
  }
  // What usage_error prints for `words` (root.parse must fail on them).
  std::string error_for(std::vector<std::string> words) {
    words.insert(words.begin(), "werkbank");
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    std::ostringstream err;
    try {
      root.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
      EXPECT_EQ(usage_error(root, e, static_cast<int>(argv.size()), argv.data(), err), 2);
      return err.str();
    }
    ADD_FAILURE() << "parsed";
    return "";
  }
};

TEST(Closest, TyposAndPrefixes) {
  const std::vector<std::string> names{"list", "init", "dialog", "sessions"};
  EXPECT_EQ(closest("lsit", names), "list");  // a swap counts once
  EXPECT_EQ(closest("dialgo", names), "dialog");
  EXPECT_EQ(closest("sess", names), "sessions");  // a beginning
  EXPECT_EQ(closest("xyz", names), "");
  EXPECT_EQ(closest("li", names), "");  // too short for a beginning, 2 letters off
}

TEST(UsageError, UnknownSubcommandWithSuggestion) {
  Tree t;
  EXPECT_EQ(t.error_for({"db", "lsit"}),
            "werkbank db: unknown subcommand \"lsit\"; did you mean \"list\"?\n"
            "Run 'werkbank db --help' for its subcommands.\n");
}

TEST(UsageError, UnknownFlagOfTheChosenSubcommand) {
  Tree t;
  EXPECT_EQ(t.error_for({"db", "list", "--jsno"}),
            "werkbank db list: unknown flag \"--jsno\"; did you mean \"--json\"?\n"
            "Run 'werkbank db list --help' for its options.\n");
  // The value of --db is no flag of its own.
  EXPECT_EQ(t.error_for({"db", "list", "--db", "x.db", "--nothing-like-it"}),
            "werkbank db list: unknown flag \"--nothing-like-it\"\n"
            "Run 'werkbank db list --help' for its options.\n");
}

TEST(Help, OfANamedCommandOrWhyNot) {
  Tree t;
  std::ostringstream out, err;
  EXPECT_EQ(print_help(t.root, {"db", "list"}, out, err), 0);
  EXPECT_NE(out.str().find("werkbank db list"), std::string::npos);
  EXPECT_NE(out.str().find("--json"), std::string::npos);
  std::ostringstream out2, err2;
  EXPECT_EQ(print_help(t.root, {"db", "lst"}, out2, err2), 2);
  EXPECT_EQ(err2.str(),
            "werkbank help: werkbank db has no subcommand \"lst\"; did you mean \"list\"?\n");
}

TEST(HelpExamples, SectionsOntoTheirCommandsAndGroups) {
  Tree t;
  ASSERT_TRUE(add_examples(t.root,
                           "# comment\n\n[werkbank db list]\nwerkbank db list --json\n"
                           "[werkbank]\nwerkbank dialog\n",
                           "ex.txt"));
  add_group_examples(t.root);
  EXPECT_EQ(t.root.get_subcommand("db")->get_subcommand("list")->get_footer(),
            "Examples:\n  werkbank db list --json");
  // The group has none of its own: its first subcommand's first example.
  EXPECT_EQ(t.root.get_subcommand("db")->get_footer(), "Examples:\n  werkbank db list --json");
  EXPECT_EQ(t.root.get_footer(), "Examples:\n  werkbank dialog");
}

TEST(HelpExamples, BrokenFilesNameTheirLine) {
  const auto error = [](const std::string& text) {
    Tree t;
    auto s = add_examples(t.root, text, "ex.txt");
    return s ? std::string("ok") : s.error().message;
  };
  EXPECT_EQ(error("[werkbank db lst]\nwerkbank db lst\n"),
            "ex.txt:1: no command \"werkbank db lst\"");
  EXPECT_EQ(error("# c\nwerkbank db list\n"),
            "ex.txt:2: an example before the first [COMMAND] line");
  EXPECT_EQ(error("[werkbank db list]\n[werkbank db init]\nx\n"),
            "ex.txt:1: a section needs 1 to 3 examples, got 0");
  EXPECT_EQ(error("[werkbank]\na\nb\nc\nd\n"), "ex.txt:1: a section needs 1 to 3 examples, got 4");
  EXPECT_EQ(error("[werkbank db\nx\n"), "ex.txt:1: a section line ends with ']'");
}

}  // namespace
}  // namespace werkbank::cli
