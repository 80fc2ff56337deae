// werkbank: the command line. Subcommands come from app/cmd_*.cpp through registry.hpp.
#include <algorithm>
#include <exception>
#include <iostream>

#include "registry.hpp"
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

CLI::App* subcommand_group(CLI::App& root, const std::string& name,
                           const std::string& description) {
  for (auto* s : root.get_subcommands([&](CLI::App* a) { return a->get_name() == name; })) return s;
  return root.add_subcommand(name, description);
}

void on_run(CLI::App* cmd, Invocation& invocation, std::function<int()> body) {
  cmd->callback([&invocation, body = std::move(body)] { invocation.run = body; });
}

// The first word on the command line that names no subcommand where one is expected
// ("werkbank assembly explode" -> "explode"), or "" when there is none.
std::string unknown_subcommand(const CLI::App& root, int argc, char** argv) {
  const CLI::App* level = &root;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return "";
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : level->get_subcommands({})) {
      if (sub->check_name(word)) next = sub;
    }
    if (next == nullptr) return level->get_subcommands({}).empty() ? "" : word;
    level = next;
  }
  return "";
}

}  // namespace werkbank::app

int main(int argc, char** argv) {
  using namespace werkbank::app;
  CLI::App app{
      "werkbank - an assembly assistant for the baufix workbench.\n"
      "It follows the hands, knows what they hold, how baufix assemblies are built,\n"
      "remembers named assemblies and plans, and talks about them in text.",
      "werkbank"};
  app.set_version_flag("--version", std::string("werkbank ") + WERKBANK_VERSION);
  app.require_subcommand(0, 1);
  app.footer("Run 'werkbank SUBCOMMAND --help' for the options of a subcommand.");

  Invocation invocation;
  auto commands = registered_commands();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& c : commands) c.setup(app, invocation);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string word = unknown_subcommand(app, argc, argv); !word.empty()) {
      std::cerr << "werkbank: unknown subcommand '" << word << "'\n";
    } else {
      std::cerr << "werkbank: " << e.what() << "\n";
    }
    std::cerr << "Run 'werkbank --help' for the subcommands and their options.\n";
    return 2;
  }
  if (!invocation.run) {
    std::cout << app.help();
    return 0;
  }
  try {
    return invocation.run();
  } catch (const std::exception& e) {
    std::cerr << "werkbank: internal error: " << e.what() << "\n";
    return 3;
  }
}
