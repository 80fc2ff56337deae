// `werkbank eval symbolic`: precision and recall of the symbolic action detection on
// generated sessions, per noise level, with and without the part memory's filtering. Flags
// only: the evaluation is eval/symbolic_evaluation.hpp, the sessions sim/session_generator.hpp.
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/eval/symbolic_evaluation.hpp"
#include "werkbank/pipeline/workbench.hpp"

namespace werkbank::app {
namespace {

struct EvalFlags {
  eval::SymbolicEvaluationOptions evaluation;
  std::string options_file;
  std::string write_session;
  int n_rec = 0;  // overrides of the options file (0 / negative = the file's)
  double t_skip = -1;
};

int run_eval(EvalFlags flags) {
  auto memory = pipeline::load_part_memory_options(flags.options_file);
  if (!memory) {
    std::cerr << "werkbank eval symbolic: " << memory.error().message << "\n";
    return 1;
  }
  flags.evaluation.memory = memory.value();
  if (flags.n_rec > 0) flags.evaluation.memory.n_rec = flags.n_rec;
  if (flags.t_skip >= 0) flags.evaluation.memory.t_skip = flags.t_skip;
  if (!flags.write_session.empty()) {
    auto written = eval::write_generated_session(flags.evaluation.seed, flags.evaluation.generator,
                                                 flags.write_session, std::cout);
    if (!written) std::cerr << "werkbank eval symbolic: " << written.error().message << "\n";
    return written ? 0 : 1;
  }
  if (auto run = eval::run_symbolic_evaluation(flags.evaluation, std::cout); !run) {
    std::cerr << "werkbank eval symbolic: " << run.error().message << "\n";
    return 2;
  }
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "symbolic", "Precision/recall of the symbolic action detection on generated sessions");
  auto flags = std::make_shared<EvalFlags>();
  auto& e = flags->evaluation;
  cmd->add_option("--sessions", e.sessions, "Sessions per noise level (default 1000)");
  cmd->add_option("--seed", e.seed, "Seed of the first session (default 1)");
  cmd->add_option("--levels", e.levels,
                  "Noise levels: multiples of the default noise (default 0 0.5 1 2 4)");
  cmd->add_option("--blocks", e.blocks,
                  "Blocks of --sessions sessions (block b starts at seed + b * sessions); more "
                  "than 1: mean and minimum over the blocks (default 1)");
  cmd->add_option("--window", e.window,
                  "Images of the majority-filter baseline (default 5, chosen on seeds 1-3000)");
  cmd->add_option("--n-rec", flags->n_rec, "N_rec instead of the options file's");
  cmd->add_option("--t-skip", flags->t_skip, "T_skip (s) instead of the options file's");
  cmd->add_option("--options", flags->options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_option("--write-session", flags->write_session,
                  "Write the observation stream of the session of --seed to FILE instead");
  on_run(cmd, invocation, [flags] { return run_eval(*flags); });
}

const CommandRegistration registration{30, &setup};

}  // namespace
}  // namespace werkbank::app
