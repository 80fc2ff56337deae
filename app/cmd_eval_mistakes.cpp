// `werkbank eval mistakes`: how well guided building explains mistakes — one injected mistake
// of each kind per generated plan: injected, detected, right kind, right advice, precision and
// recall per kind. Flags only: the evaluation is eval/mistake_evaluation.hpp.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/mistake_evaluation.hpp"

namespace werkbank::app {
namespace {

int run_mistakes(const eval::MistakeEvaluationOptions& options) {
  std::cout << "Mistakes explained in guided building: " << options.sessions
            << " generated plans from seed " << options.seed
            << ", one mistake of each kind injected per plan where it can happen.\n\n"
            << std::flush;
  auto evaluation = eval::evaluate_mistakes(options);
  if (!evaluation) {
    std::cerr << "werkbank eval mistakes: " << evaluation.error().message << "\n";
    return 2;
  }
  std::cout << eval::format_mistakes(*evaluation);
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "mistakes", "Mistake detection and advice of guided building on generated plans");
  auto options = std::make_shared<eval::MistakeEvaluationOptions>();
  cmd->add_option("--sessions", options->sessions, "Generated plans (default 200)");
  cmd->add_option("--seed", options->seed, "Seed of the first plan (default 1)");
  on_run(cmd, invocation, [options] { return run_mistakes(*options); });
}

const CommandRegistration registration{32, &setup};

}  // namespace
}  // namespace werkbank::app
