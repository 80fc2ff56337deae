// werkbank: the command line. Subcommands come from app/cmd_*.cpp through registry.hpp.
#include <algorithm>
#include <csignal>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <vector>

#include "registry.hpp"
#include "werkbank/cli/command_line.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank_version.hpp"

namespace werkbank::app {

std::vector<RegisteredCommand>& registered_commands() {
  static std::vector<RegisteredCommand> commands;
  return commands;
}

std::vector<RegisteredDemo>& registered_demos() {
  static std::vector<RegisteredDemo> demos;
  return demos;
}

CommandRegistration::CommandRegistration(int order, CommandSetup setup) {
  registered_commands().push_back({order, setup});
}

DemoRegistration::DemoRegistration(int order, std::string title, DemoBody body) {
  registered_demos().push_back({order, std::move(title), body});
}

void on_run(CLI::App* cmd, Invocation& invocation, std::function<int()> body) {
  cmd->callback([&invocation, body = std::move(body)] { invocation.run = body; });
}

int fail(const std::string& command, const std::string& message, int code) {
  std::cerr << "werkbank " << command << ": " << message << "\n";
  return code;
}

Result<std::string> read_text(const std::string& file, bool dash_is_stdin) {
  if (dash_is_stdin && file == "-")
    return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"cannot read " + file};
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> demo_script(const std::string& name, std::ostream& out) {
  auto text = read_text(data_file("demo/" + name).string());
  if (!text) out << text.error().message << "\n";
  std::vector<std::string> lines;
  std::istringstream in(text ? *text : "");
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

std::string database_help(const std::string& prefix) {
  return prefix + " (default: " + db::Database::default_path().string() +
         "; or postgresql://USER@HOST:PORT/DBNAME, the password from PGPASSWORD or ~/.pgpass)";
}

// `werkbank help [COMMAND …]`: the help of the command named, as `COMMAND --help`.
void setup_help(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("help", "Show the help of werkbank or of one command");
  auto words = std::make_shared<std::vector<std::string>>();
  cmd->add_option("COMMAND", *words, "The command, e.g. plan verify");
  on_run(cmd, invocation,
         [&root, words] { return cli::print_help(root, *words, std::cout, std::cerr); });
}

// Every command's help ends with its examples from data/help-examples.txt; a group's with its
// subcommands' first ones. A broken file leaves the help without them and says why.
void add_help_examples(CLI::App& root) {
  const auto file = data_file("help-examples.txt").string();
  auto text = read_text(file);
  Status added = text ? cli::add_examples(root, *text, file) : Status(text.error());
  if (!added) std::cerr << "werkbank: " << added.error().message << "\n";
  cli::add_group_examples(root);
}

}  // namespace werkbank::app

int main(int argc, char** argv) {
  using namespace werkbank::app;
  // Under a file size limit (ulimit -f) a write past it fails (EFBIG) instead of killing the
  // process, as on a full disk: the command says which file it could not write.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "werkbank - an assembly assistant for the baufix workbench.\n"
      "It follows the hands, knows what they hold, how baufix assemblies are built,\n"
      "remembers named assemblies and plans, and talks about them in text.",
      "werkbank"};
  app.set_version_flag("--version", std::string("werkbank ") + WERKBANK_VERSION);
  app.require_subcommand(0, 1);

  Invocation invocation;
  auto commands = registered_commands();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& c : commands) c.setup(app, invocation);
  setup_help(app, invocation);
  // After the subcommands, which would inherit it.
  app.footer(
      "Run 'werkbank help COMMAND' (or 'werkbank COMMAND --help') for the options of a "
      "command.");
  add_help_examples(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return werkbank::cli::usage_error(app, e, argc, argv, std::cerr);
  }
  if (!invocation.run) {
    std::cout << app.help();
    return 0;
  }
  int code = 0;
  try {
    code = invocation.run();
  } catch (const std::exception& e) {
    std::cerr << "werkbank: internal error: " << werkbank::core::printable(e.what()) << "\n";
    return 3;
  }
  // Output that could not be written (a full disk under `> file`) is a failure too.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "werkbank: cannot write the output (is the disk full?)\n";
    return 1;
  }
  return code;
}
