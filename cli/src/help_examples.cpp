// The help examples: from a data file onto the commands' help footers (command_line.hpp).
#include <sstream>

#include "werkbank/cli/command_line.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::cli {

void examples(CLI::App& cmd, const std::vector<std::string>& lines) {
  std::string text = cmd.get_footer();
  if (!text.empty()) text += "\n\n";
  text += "Examples:";
  for (const auto& line : lines) text += "\n  " + line;
  cmd.footer(text);
}

namespace {

// The command `path` ("werkbank db init") names below `root`, or null.
CLI::App* command_at(CLI::App& root, const std::string& path) {
  std::istringstream words(path);
  std::string word;
  if (!(words >> word) || word != root.get_name()) return nullptr;
  CLI::App* level = &root;
  while (words >> word) {
    CLI::App* next = nullptr;
    for (CLI::App* sub : level->get_subcommands({}))
      if (sub->get_name() == word) next = sub;
    if (next == nullptr) return nullptr;
    level = next;
  }
  return level;
}

struct Section {
  CLI::App* command = nullptr;
  std::size_t line = 0;  // of its "[…]"
  std::vector<std::string> lines;
};

Status section_done(const Section& s, const std::string& file) {
  if (s.command == nullptr) return ok_status();
  if (s.lines.empty() || s.lines.size() > 3)
    return Error{file + ":" + std::to_string(s.line) + ": a section needs 1 to 3 examples, got " +
                 std::to_string(s.lines.size())};
  examples(*s.command, s.lines);
  return ok_status();
}

}  // namespace

Status add_examples(CLI::App& root, std::string_view text, const std::string& file) {
  std::istringstream in{std::string(text)};
  Section section;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = file + ":" + std::to_string(number) + ": ";
    if (line.front() == '[') {
      if (auto done = section_done(section, file); !done) return done;
      if (line.back() != ']') return Error{where + "a section line ends with ']'"};
      const std::string path = line.substr(1, line.size() - 2);
      section = {command_at(root, path), number, {}};
      if (section.command == nullptr) return Error{where + "no command " + core::quote(path)};
    } else if (section.command == nullptr) {
      return Error{where + "an example before the first [COMMAND] line"};
    } else {
      section.lines.push_back(line);
    }
  }
  return section_done(section, file);
}

namespace {

// The first example in a command's help footer, or "".
std::string first_example(const CLI::App& cmd) {
  const std::string footer = cmd.get_footer();
  const std::string marker = "Examples:\n  ";
  const auto at = footer.find(marker);
  if (at == std::string::npos) return "";
  const auto from = at + marker.size();
  return footer.substr(from, footer.find('\n', from) - from);
}

}  // namespace

void add_group_examples(CLI::App& group) {
  std::vector<std::string> lines;
  for (CLI::App* sub : group.get_subcommands({})) {
    if (!sub->get_subcommands({}).empty()) add_group_examples(*sub);
    if (const auto line = first_example(*sub); !line.empty() && lines.size() < 3)
      lines.push_back(line);
  }
  if (group.get_parent() != nullptr && !group.get_subcommands({}).empty() &&
      first_example(group).empty() && !lines.empty())
    examples(group, lines);
}

}  // namespace werkbank::cli
