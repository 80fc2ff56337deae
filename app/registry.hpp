#pragma once
// How the werkbank command is put together without one file that everybody edits:
// each app/cmd_*.cpp registers its subcommands and its demo sections here, at static
// initialisation, e.g.
//
//   namespace {
//   void setup(CLI::App& root, werkbank::app::Invocation& invocation) {
//     auto* cmd = root.add_subcommand("catalogue", "List the baufix part catalogue");
//     auto json = std::make_shared<bool>(false);
//     cmd->add_flag("--json", *json, "One JSON object per part type");
//     werkbank::app::on_run(cmd, invocation, [json] { return list_catalogue(*json); });
//   }
//   const werkbank::app::CommandRegistration registration{10, &setup};
//   }  // namespace
//
// Subcommands are listed in --help by `order`; demo sections run by `order`.
// Exit codes: 0 success, 1 a failure the command reports (bad file, mismatch, …),
// 2 a usage error (unknown subcommand or flag, bad option value).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::app {

// What the parsed command line asks to run; set by the chosen subcommand's callback.
struct Invocation {
  std::function<int()> run;
};

// A group of subcommands that several app/cmd_*.cpp files add to (`sim person`, `sim table`):
// the existing one of that name, or a new one that requires a subcommand.
inline CLI::App* subcommand_group(CLI::App& root, const std::string& name,
                                  const std::string& description) {
  for (auto* s : root.get_subcommands([&](CLI::App* a) { return a->get_name() == name; })) return s;
  auto* g = root.add_subcommand(name, description);
  g->require_subcommand(1);
  return g;
}

// A group `name` that requires one subcommand, each added to it by one of `setups`.
using SubcommandSetup = void (*)(CLI::App* group, Invocation& invocation);
inline CLI::App* command_group(CLI::App& root, const std::string& name,
                               const std::string& description, Invocation& invocation,
                               std::initializer_list<SubcommandSetup> setups) {
  auto* group = root.add_subcommand(name, description);
  group->require_subcommand(1);
  for (auto setup : setups) setup(group, invocation);
  return group;
}

// The two shared groups, one description each: `werkbank eval …` and `werkbank sim …`.
inline CLI::App* eval_group(CLI::App& root) {
  return subcommand_group(root, "eval", "Evaluations on data with known ground truth");
}
inline CLI::App* sim_group(CLI::App& root) {
  return subcommand_group(root, "sim", "Generated data with ground truth (scene simulator)");
}

// Makes `cmd`, when chosen on the command line, run `body` after parsing.
void on_run(CLI::App* cmd, Invocation& invocation, std::function<int()> body);

// Prints "werkbank COMMAND: MESSAGE" on stderr and returns `code` (1: a failure the command
// reports, 2: a usage error).
int fail(const std::string& command, const std::string& message, int code = 1);
// Prints `who` ("werkbank skin fit: ") and the error of a failed result; true when it failed.
//   if (failed(SkinModel::load_file(file), "werkbank skin fit: ")) return 1;
template <typename T>
bool failed(const Result<T>& result, const char* who) {
  if (result) return false;
  std::cerr << who << result.error().message << "\n";
  return true;
}
// Prints `text` and returns 0, or prints `who` and its error on stderr and returns 1.
inline int printed(const Result<std::string>& text, const char* who) {
  if (failed(text, who)) return 1;
  std::cout << *text;
  return 0;
}
// The exit code of a command that ends with `result`: 0, or 1 after failed()'s message.
template <typename T>
int exit_code(const Result<T>& result, const char* who) {
  return failed(result, who) ? 1 : 0;
}
// Lines on standard error after `who` ("werkbank skin eval: "; "" for none): how a library
// function's progress and messages reach the user.
inline std::function<void(const std::string&)> lines_to_stderr(std::string who) {
  return [who = std::move(who)](const std::string& line) { std::cerr << who << line << "\n"; };
}
// The whole of `file` ("-" is standard input when `dash_is_stdin`), or "cannot read FILE".
Result<std::string> read_text(const std::string& file, bool dash_is_stdin = false);
// The lines of the demo script data/demo/NAME, without blank lines and '#' comments; empty
// (after printing why to `out`) when it cannot be read.
std::vector<std::string> demo_script(const std::string& name, std::ostream& out);
// The default database's path after `prefix`: "Assembly database (default: PATH)".
std::string database_help(const std::string& prefix = "Assembly database");

using CommandSetup = void (*)(CLI::App& root, Invocation& invocation);

struct CommandRegistration {
  CommandRegistration(int order, CommandSetup setup);
};

// Shared by the demo's sections, which run in order and may leave facts for later ones
// (the session's assembly for the database section, say).
struct DemoContext {
  std::ostream& out;
  std::filesystem::path database;  // the database file the demo writes (--db, else in folder)
  std::map<std::string, std::string> facts;
  std::filesystem::path folder;  // the temporary folder the demo named; its files go there
};

using DemoBody = int (*)(DemoContext& context);

struct DemoRegistration {
  DemoRegistration(int order, std::string title, DemoBody body);
};

struct RegisteredCommand {
  int order;
  CommandSetup setup;
};
struct RegisteredDemo {
  int order;
  std::string title;
  DemoBody body;
};
std::vector<RegisteredCommand>& registered_commands();
std::vector<RegisteredDemo>& registered_demos();

}  // namespace werkbank::app
