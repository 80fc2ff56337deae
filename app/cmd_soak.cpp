// `werkbank soak [--minutes M] [--window S] [--json]`: a generated session of M minutes of
// stream time through every stage of the Workbench (eval/soak.hpp), one line per window of
// S seconds with the resident memory and the time per person-camera frame. Exit 1 when the
// memory at the end is more than 5 % above that after the first window (docs/results.md's
// target), 2 on an error.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/soak_lines.hpp"

namespace werkbank::app {
namespace {

struct SoakFlags {
  eval::SoakOptions options;
  double minutes = 60;
  bool json = false;
};

int run_soak(SoakFlags flags) {
  flags.options.seconds = flags.minutes * 60;
  return eval::print_soak(flags.options, flags.json, std::cout, std::cerr);
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "soak", "A long generated session through every stage: memory and time per frame");
  auto flags = std::make_shared<SoakFlags>();
  cmd->add_option("--minutes", flags->minutes, "Stream time, minutes (default 60)");
  cmd->add_option("--window", flags->options.window,
                  "Stream time per reported window, seconds (default 60)");
  cmd->add_option("--seed", flags->options.seed, "Seed of persons, sessions, noise (default 1)");
  cmd->add_option("--db", flags->options.database,
                  "Database to fuse and log into (default: a temporary one)");
  cmd->add_option("--models", flags->options.models,
                  "Trained gesture models (default: trained first on 3 generated persons)");
  cmd->add_option("--history-limit", flags->options.history_limit,
                  "Action events and activities the scene keeps (default 2000; a small one "
                  "reaches the cap in a short run)");
  cmd->add_flag("--json", flags->json, "One JSON line per window, then a summary line");
  on_run(cmd, invocation, [flags] { return run_soak(*flags); });
}

const CommandRegistration registration{95, &setup};

}  // namespace
}  // namespace werkbank::app
