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
#include "werkbank/core/data_files.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/lexicon.hpp"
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

// The candidate closest to `word` (at most a third of its letters off, at least one), or
// one that `word` begins; "" when none is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    // The dialog's edit distance (a swap of two neighbours counts once, as in "dialgo").
    const auto distance = static_cast<std::size_t>(dialog::edit_distance(word, c));
    if (distance < best_distance) {
      best = c;
      best_distance = distance;
    }
  }
  if (best.empty())
    for (const auto& c : candidates)
      if (word.size() >= 3 && c.rfind(word, 0) == 0) return c;
  return best;
}

std::vector<std::string> subcommand_names(const CLI::App& level) {
  std::vector<std::string> names;
  for (const CLI::App* sub : level.get_subcommands({})) {
    names.push_back(sub->get_name());
    for (const auto& alias : sub->get_aliases()) names.push_back(alias);
  }
  return names;
}

std::vector<std::string> flag_names(const CLI::App& level) {
  std::vector<std::string> names;
  for (const CLI::Option* option : level.get_options())
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
  return names;
}

// What the command line names before it goes wrong: the subcommands chosen ("werkbank sim
// person"), the first word that names no subcommand where one is expected ("werkbank
// assembly explode" -> "explode"), and the first flag the chosen subcommand does not have.
struct CommandLine {
  const CLI::App* level = nullptr;
  std::string path = "werkbank";
  std::string unknown_subcommand, unknown_flag;
};

CommandLine read_command_line(const CLI::App& root, int argc, char** argv) {
  CommandLine line;
  line.level = &root;
  bool words_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") {
      words_only = true;
      continue;
    }
    if (!words_only && word.size() > 1 && word[0] == '-') {
      const std::string name = word.substr(0, word.find('='));
      const CLI::Option* option = line.level->get_option_no_throw(name);
      if (option == nullptr && name != "-" && !(name.size() > 2 && name[1] != '-')) {
        if (line.unknown_flag.empty()) line.unknown_flag = name;
      } else if (option != nullptr && option->get_expected_min() > 0 &&
                 word.find('=') == std::string::npos) {
        ++i;  // the option's value
      }
      continue;
    }
    const CLI::App* next = nullptr;
    for (const CLI::App* sub : line.level->get_subcommands({}))
      if (sub->check_name(word)) next = sub;
    if (next == nullptr) {
      if (!line.level->get_subcommands({}).empty() && line.unknown_subcommand.empty() &&
          line.level->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty())
        line.unknown_subcommand = word;
      if (!line.unknown_subcommand.empty()) return line;
      continue;
    }
    line.level = next;
    line.path += " " + next->get_name();
  }
  return line;
}

// "werkbank COMMAND: what is wrong" and where to read more, on stderr; exit code 2.
int usage_error(const CLI::App& root, const CLI::ParseError& e, int argc, char** argv) {
  const CommandLine line = read_command_line(root, argc, argv);
  if (!line.unknown_subcommand.empty()) {
    std::cerr << line.path << ": unknown subcommand " << core::quote(line.unknown_subcommand);
    if (auto near = closest(line.unknown_subcommand, subcommand_names(*line.level)); !near.empty())
      std::cerr << "; did you mean " << core::quote(near) << "?";
    std::cerr << "\nRun '" << line.path << " --help' for its subcommands.\n";
    return 2;
  }
  if (!line.unknown_flag.empty()) {
    std::cerr << line.path << ": unknown flag " << core::quote(line.unknown_flag);
    if (auto near = closest(line.unknown_flag, flag_names(*line.level)); !near.empty())
      std::cerr << "; did you mean " << core::quote(near) << "?";
  } else {
    std::cerr << line.path << ": " << core::printable(e.what());
  }
  std::cerr << "\nRun '" << line.path << " --help' for its "
            << (line.level->get_subcommands({}).empty() ? "options" : "subcommands and options")
            << ".\n";
  return 2;
}

// The first example in a command's help footer, or "".
std::string first_example(const CLI::App& cmd) {
  const std::string footer = cmd.get_footer();
  const auto at = footer.find("Examples:\n  ");
  if (at == std::string::npos) return "";
  const auto from = at + std::string("Examples:\n  ").size();
  return footer.substr(from, footer.find('\n', from) - from);
}

// A group of subcommands (`werkbank db`, `werkbank sim`) without examples of its own ends its
// help with the first examples of its first three subcommands that have one.
void add_group_examples(CLI::App& group) {
  std::vector<std::string> lines;
  for (CLI::App* sub : group.get_subcommands({})) {
    if (!sub->get_subcommands({}).empty()) add_group_examples(*sub);
    if (const auto line = first_example(*sub); !line.empty() && lines.size() < 3)
      lines.push_back(line);
  }
  if (group.get_parent() != nullptr && !group.get_subcommands({}).empty() &&
      first_example(group).empty() && !lines.empty()) {
    std::string text = group.get_footer();
    if (!text.empty()) text += "\n\n";
    text += "Examples:";
    for (const auto& line : lines) text += "\n  " + line;
    group.footer(text);
  }
}

// `werkbank help [COMMAND …]`: the help of the command named, as `COMMAND --help`.
void setup_help(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("help", "Show the help of werkbank or of one command");
  auto words = std::make_shared<std::vector<std::string>>();
  cmd->add_option("COMMAND", *words, "The command, e.g. plan verify");
  examples(cmd, {"werkbank help", "werkbank help plan verify"});
  on_run(cmd, invocation, [&root, words] {
    const CLI::App* level = &root;
    std::string prefix;
    for (const auto& word : *words) {
      const CLI::App* next = nullptr;
      for (const CLI::App* sub : level->get_subcommands({}))
        if (sub->check_name(word)) next = sub;
      if (next == nullptr) {
        std::cerr << "werkbank help: " << (prefix.empty() ? "werkbank" : prefix)
                  << " has no subcommand " << core::quote(word);
        if (auto near = closest(word, subcommand_names(*level)); !near.empty())
          std::cerr << "; did you mean " << core::quote(near) << "?";
        std::cerr << "\n";
        return 2;
      }
      prefix = prefix.empty() ? "werkbank" : prefix + " " + level->get_name();
      level = next;
    }
    // The formatter, not App::help(): the root's help() would show the chosen subcommand's.
    const std::string name = prefix.empty() ? "werkbank" : prefix + " " + level->get_name();
    std::cout << level->get_formatter()->make_help(level, name, CLI::AppFormatMode::Normal);
    return 0;
  });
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
  add_group_examples(app);
  // After the subcommands, which would inherit it.
  app.footer(
      "Run 'werkbank help COMMAND' (or 'werkbank COMMAND --help') for the options of a "
      "command.");
  examples(&app, {"werkbank demo", "werkbank help dialog", "werkbank plan verify --help"});

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(app, e, argc, argv);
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
