// `werkbank demo`: every module's demo section, in order, end to end.
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "registry.hpp"

namespace werkbank::app {
namespace {

struct DemoOptions {
  std::string database;
  std::string only;
};

int run_demo(const DemoOptions& options) {
  auto demos = registered_demos();
  std::stable_sort(demos.begin(), demos.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  // Everything the demo writes goes into a new temporary folder it names first (the
  // database too, unless --db names one): never the user's default database.
  std::string pattern = (std::filesystem::temp_directory_path() / "werkbank-demo-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    std::cerr << "werkbank demo: cannot make a temporary folder " << pattern << "\n";
    return 1;
  }
  const std::filesystem::path folder = pattern;
  const std::filesystem::path database =
      options.database.empty() ? folder / "werkbank.db" : std::filesystem::path(options.database);
  std::cout << "The demo writes its files into " << folder.string()
            << " (remove it when you are done)";
  if (!options.database.empty()) std::cout << "; its session goes into " << database.string();
  std::cout << ".\n";
  DemoContext context{std::cout, database, {}, folder};
  int shown = 0;
  for (const auto& d : demos) {
    if (!options.only.empty() && d.title.find(options.only) == std::string::npos) continue;
    ++shown;
    std::cout << "\n== " << d.title << " ==\n\n";
    if (int rc = d.body(context); rc != 0) {
      std::cerr << "werkbank demo: section '" << d.title << "' failed (exit " << rc << ")\n";
      return rc;
    }
  }
  if (shown == 0) {
    std::cerr << "werkbank demo: no section matches '" << options.only << "'\n";
    return 2;
  }
  std::cout << "\n(" << shown << " demo sections)\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand("demo", "Show end to end what werkbank can do");
  auto options = std::make_shared<DemoOptions>();
  cmd->add_option("--db", options->database,
                  "Database file the demo stores its session in (default: werkbank.db in the "
                  "temporary folder the demo names at its start)");
  cmd->add_option("--only", options->only, "Run only the sections whose title contains TEXT");
  on_run(cmd, invocation, [options] { return run_demo(*options); });
}

const CommandRegistration registration{1, &setup};

}  // namespace
}  // namespace werkbank::app
