// Usage errors that say what is wrong and what was probably meant (command_line.hpp).
#include <algorithm>
#include <ostream>

#include "werkbank/cli/command_line.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::cli {

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    // A swap of two neighbours counts once, as in "dialgo".
    const auto distance = static_cast<std::size_t>(core::edit_distance(word, c));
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

namespace {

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

const CLI::App* subcommand_named(const CLI::App& level, const std::string& word) {
  const CLI::App* found = nullptr;
  for (const CLI::App* sub : level.get_subcommands({}))
    if (sub->check_name(word)) found = sub;
  return found;
}

// What the command line names before it goes wrong: the subcommands chosen ("werkbank sim
// person"), the first word that names no subcommand where one is expected ("werkbank
// assembly explode" -> "explode"), and the first flag the chosen subcommand does not have.
struct CommandLine {
  const CLI::App* level = nullptr;
  std::string path;
  std::string unknown_subcommand, unknown_flag;
};

// A flag word at `argv[i]`: notes it when `line.level` lacks it; true when its value is the
// next word.
bool read_flag(CommandLine& line, const std::string& word) {
  const std::string name = word.substr(0, word.find('='));
  const CLI::Option* option = line.level->get_option_no_throw(name);
  if (option == nullptr && name != "-" && !(name.size() > 2 && name[1] != '-')) {
    if (line.unknown_flag.empty()) line.unknown_flag = name;
    return false;
  }
  return option != nullptr && option->get_expected_min() > 0 && word.find('=') == std::string::npos;
}

CommandLine read_command_line(const CLI::App& root, int argc, char** argv) {
  CommandLine line{&root, root.get_name(), "", ""};
  bool words_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") {
      words_only = true;
    } else if (!words_only && word.size() > 1 && word[0] == '-') {
      if (read_flag(line, word)) ++i;  // the option's value
    } else if (const CLI::App* next = subcommand_named(*line.level, word); next != nullptr) {
      line.level = next;
      line.path += " " + next->get_name();
    } else {
      if (!line.level->get_subcommands({}).empty() && line.unknown_subcommand.empty() &&
          line.level->get_options([](const CLI::Option* o) { return o->get_positional(); }).empty())
        line.unknown_subcommand = word;
      if (!line.unknown_subcommand.empty()) return line;
    }
  }
  return line;
}

}  // namespace

int usage_error(const CLI::App& root, const CLI::ParseError& e, int argc, char** argv,
                std::ostream& err) {
  const CommandLine line = read_command_line(root, argc, argv);
  if (!line.unknown_subcommand.empty()) {
    err << line.path << ": unknown subcommand " << core::quote(line.unknown_subcommand);
    if (auto near = closest(line.unknown_subcommand, subcommand_names(*line.level)); !near.empty())
      err << "; did you mean " << core::quote(near) << "?";
    err << "\nRun '" << line.path << " --help' for its subcommands.\n";
    return 2;
  }
  if (!line.unknown_flag.empty()) {
    err << line.path << ": unknown flag " << core::quote(line.unknown_flag);
    if (auto near = closest(line.unknown_flag, flag_names(*line.level)); !near.empty())
      err << "; did you mean " << core::quote(near) << "?";
  } else {
    err << line.path << ": " << core::printable(e.what());
  }
  err << "\nRun '" << line.path << " --help' for its "
      << (line.level->get_subcommands({}).empty() ? "options" : "subcommands and options") << ".\n";
  return 2;
}

int print_help(const CLI::App& root, const std::vector<std::string>& words, std::ostream& out,
               std::ostream& err) {
  const CLI::App* level = &root;
  std::string path = root.get_name();
  for (const auto& word : words) {
    const CLI::App* next = subcommand_named(*level, word);
    if (next == nullptr) {
      err << root.get_name() << " help: " << path << " has no subcommand " << core::quote(word);
      if (auto near = closest(word, subcommand_names(*level)); !near.empty())
        err << "; did you mean " << core::quote(near) << "?";
      err << "\n";
      return 2;
    }
    level = next;
    path += " " + next->get_name();
  }
  // The formatter, not App::help(): the root's help() would show the chosen subcommand's.
  out << level->get_formatter()->make_help(level, path, CLI::AppFormatMode::Normal);
  return 0;
}

}  // namespace werkbank::cli
