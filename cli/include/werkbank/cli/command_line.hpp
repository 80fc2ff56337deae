#pragma once
// What a command line built with CLI11 needs besides its commands (app/ builds werkbank's):
//
//   werkbank assembly explode     -> "werkbank assembly: unknown subcommand "explode"; …"
//   werkbank db lsit              -> "…; did you mean "list"?"
//   werkbank help plan verify     -> the help of `werkbank plan verify`
//   [werkbank db init] + lines    -> "Examples:" at the end of `werkbank db init --help`
//
// Usage errors go to the error stream and return 2 (the command line's exit code for them).

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::cli {

// The candidate closest to `word` by edit distance (at most a third of its letters off, at
// least one), else one that `word` (3 letters or more) begins; "" when none is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

// "PATH: unknown subcommand/flag …; did you mean …?" (or CLI11's message for other errors)
// and "Run 'PATH --help' …" on `err`, for the ParseError `e` of `root.parse(argc, argv)`.
// Returns 2.
int usage_error(const CLI::App& root, const CLI::ParseError& e, int argc, char** argv,
                std::ostream& err);

// The help of the command that `words` name below `root` ("plan", "verify") on `out`, 0; or
// "werkbank help: … has no subcommand …; did you mean …?" on `err`, 2.
int print_help(const CLI::App& root, const std::vector<std::string>& words, std::ostream& out,
               std::ostream& err);

// Ends `cmd`'s --help with "Examples:" and `lines`, after the footer it has.
void examples(CLI::App& cmd, const std::vector<std::string>& lines);

// The sections of an examples file (`file` names it in messages): "[werkbank COMMAND]" lines,
// each followed by 1 to 3 example lines, '#' comments and blank lines between. Adds each
// section's lines to its command's help; an unknown command, an example before any section or
// a section with no or more than 3 lines fails with "FILE:LINE: what is wrong".
Status add_examples(CLI::App& root, std::string_view text, const std::string& file);

// A group of subcommands (`werkbank db`) without examples of its own ends its help with the
// first examples of its first three subcommands that have one; recursively, below `root`.
void add_group_examples(CLI::App& root);

}  // namespace werkbank::cli
