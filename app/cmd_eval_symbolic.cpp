// `werkbank eval symbolic`: precision and recall of the symbolic action detection on
// generated sessions, per noise level, with and without the part memory's filtering.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/reasoning/evaluation.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::app {
namespace {

using namespace werkbank::reasoning;

// The `eval` group: found when another command file made it already, else created, so
// every evaluation lives under one `werkbank eval`.
CLI::App* eval_group(CLI::App& root) {
  for (auto* sub : root.get_subcommands([](CLI::App* a) { return a->get_name() == "eval"; }))
    return sub;
  auto* eval = root.add_subcommand("eval", "Evaluations with printed tables (see README)");
  eval->require_subcommand(1);
  return eval;
}

struct EvalOptions {
  int sessions = 1000;
  unsigned seed = 1;
  std::vector<double> levels{0, 0.5, 1, 2, 4};
  std::string options_file;
  std::string write_session;
};

int run_eval(const EvalOptions& options) {
  auto memory = PartMemoryOptions::load_file(options.options_file.empty()
                                                 ? data_file("reasoning/part-memory.json")
                                                 : std::filesystem::path(options.options_file));
  if (!memory) {
    std::cerr << "werkbank eval symbolic: " << memory.error().message << "\n";
    return 1;
  }
  if (options.sessions < 1) {
    std::cerr << "werkbank eval symbolic: --sessions must be >= 1, got " << options.sessions
              << "\n";
    return 2;
  }
  GeneratorOptions generator;
  if (!options.write_session.empty()) {
    std::mt19937 rng(options.seed);
    auto session = generate_session(rng, generator);
    std::ofstream out(options.write_session);
    if (!out) {
      std::cerr << "werkbank eval symbolic: cannot write " << options.write_session << "\n";
      return 1;
    }
    for (const auto& frame : session.frames) out << to_json_line(frame) << "\n";
    std::cout << "# session of seed " << options.seed << " written to " << options.write_session
              << "; its plan:\n"
              << assembly::print_plan(session.plan);
    return 0;
  }
  std::cout << "Symbolic action detection on " << options.sessions
            << " generated sessions per noise level (seed " << options.seed
            << "); level 1 is the default noise:\n"
               "occlusions 0.05/part/s of 0.1-0.4 s, label flips 5 %, spurious detections 10 % "
               "of images\n(1-3 images), dropped images 5 %, position jitter 2 mm; rates scale "
               "with the level.\nexact: detected action sequence equals the plan.\n\n";
  auto rows =
      evaluate_symbolic(options.levels, options.sessions, options.seed, generator, memory.value());
  std::cout << format_evaluation(rows);
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = eval_group(root)->add_subcommand(
      "symbolic", "Precision/recall of the symbolic action detection on generated sessions");
  auto options = std::make_shared<EvalOptions>();
  cmd->add_option("--sessions", options->sessions, "Sessions per noise level (default 1000)");
  cmd->add_option("--seed", options->seed, "Seed of the first session (default 1)");
  cmd->add_option("--levels", options->levels,
                  "Noise levels: multiples of the default noise (default 0 0.5 1 2 4)");
  cmd->add_option("--options", options->options_file,
                  "Part memory options (default: data/reasoning/part-memory.json)");
  cmd->add_option("--write-session", options->write_session,
                  "Write the observation stream of the session of --seed to FILE instead");
  on_run(cmd, invocation, [options] { return run_eval(*options); });
}

const CommandRegistration registration{30, &setup};

}  // namespace
}  // namespace werkbank::app
