// `werkbank demo`: every module's demo section, in order, end to end.
#include <algorithm>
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
  DemoContext context{std::cout, options.database, {}};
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
                  "Database file the demo stores its session in (default: the user's "
                  "default database)");
  cmd->add_option("--only", options->only, "Run only the sections whose title contains TEXT");
  on_run(cmd, invocation, [options] { return run_demo(*options); });
}

const CommandRegistration registration{1, &setup};

}  // namespace
}  // namespace werkbank::app
