// `werkbank eval symbolic` (symbolic_evaluation.hpp).
#include "werkbank/eval/symbolic_evaluation.hpp"

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/reasoning/observation.hpp"
#include "werkbank/reasoning/session.hpp"

namespace werkbank::eval {

using reasoning::ActionKind;
using reasoning::PartMemoryOptions;
using sim::GeneratedSession;
using sim::GeneratorOptions;
using sim::TruthAction;

namespace {

long common_subsequence(const std::vector<TruthAction>& a, const std::vector<TruthAction>& b) {
  std::vector<std::vector<long>> l(a.size() + 1, std::vector<long>(b.size() + 1, 0));
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j)
      l[i][j] = a[i - 1] == b[j - 1] ? l[i - 1][j - 1] + 1 : std::max(l[i - 1][j], l[i][j - 1]);
  return l[a.size()][b.size()];
}

void score(EvaluationScore& s, const std::vector<TruthAction>& truth,
           const std::vector<TruthAction>& detected) {
  ++s.sessions;
  s.truth += static_cast<long>(truth.size());
  s.detected += static_cast<long>(detected.size());
  s.matched += common_subsequence(truth, detected);
  if (truth == detected) ++s.exact;
}

}  // namespace

std::vector<TruthAction> detect_actions(const GeneratedSession& session,
                                        const PartMemoryOptions& memory) {
  reasoning::SymbolicSession symbolic(memory);
  std::vector<TruthAction> out;
  for (const auto& frame : session.frames)
    for (const auto& step : symbolic.process(frame))
      for (const auto& e : step.events)
        if (e.t >= session.start && e.kind != ActionKind::fusion) out.push_back(sim::comparable(e));
  return out;
}

std::vector<EvaluationRow> evaluate_symbolic(const std::vector<double>& levels, int sessions,
                                             unsigned seed, const GeneratorOptions& generator,
                                             const PartMemoryOptions& memory) {
  std::vector<EvaluationRow> rows;
  for (double level : levels) {
    EvaluationRow row;
    row.level = level;
    GeneratorOptions g = generator;
    g.noise = generator.noise.scaled(level);
    for (int i = 0; i < sessions; ++i) {
      std::mt19937 rng(seed + static_cast<unsigned>(i));
      auto s = sim::generate_session(rng, g);
      score(row.filtered, s.truth, detect_actions(s, memory));
      score(row.unfiltered, s.truth, detect_actions(s, PartMemoryOptions::unfiltered()));
    }
    rows.push_back(row);
  }
  return rows;
}

std::string format_evaluation(const std::vector<EvaluationRow>& rows) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "| noise level | sessions | %-36s | %-36s |\n",
                "with part memory: exact / prec. / recall",
                "without filtering: exact / prec. / recall");
  out << line << "| --- | --- | --- | --- |\n";
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %.2g | %d | %5.1f %% / %5.3f / %5.3f | %5.1f %% / %5.3f / %5.3f |\n", r.level,
                  r.filtered.sessions, 100 * r.filtered.exact_share(), r.filtered.precision(),
                  r.filtered.recall(), 100 * r.unfiltered.exact_share(), r.unfiltered.precision(),
                  r.unfiltered.recall());
    out << line;
  }
  return out.str();
}

Status SymbolicEvaluationOptions::validate() const {
  if (sessions < 1)
    return Status::failure("--sessions must be >= 1, got " + std::to_string(sessions));
  if (levels.empty()) return Status::failure("--levels needs at least one noise level");
  for (double level : levels)
    if (!(level >= 0))
      return Status::failure("--levels must be >= 0, got " + std::to_string(level));
  return memory.validate();
}

Status run_symbolic_evaluation(const SymbolicEvaluationOptions& options, std::ostream& out) {
  if (auto valid = options.validate(); !valid) return valid;
  out << "Symbolic action detection on " << options.sessions
      << " generated sessions per noise level (seed " << options.seed
      << "); level 1 is the default noise:\n"
         "occlusions 0.05/part/s of 0.1-0.4 s, label flips 5 %, spurious detections 10 % "
         "of images\n(1-3 images), dropped images 5 %, position jitter 2 mm; rates scale "
         "with the level.\nexact: detected action sequence equals the plan.\n\n";
  out << format_evaluation(evaluate_symbolic(options.levels, options.sessions, options.seed,
                                             options.generator, options.memory));
  return ok_status();
}

Status write_generated_session(unsigned seed, const GeneratorOptions& generator,
                               const std::filesystem::path& file, std::ostream& out) {
  std::mt19937 rng(seed);
  const auto session = sim::generate_session(rng, generator);
  std::ofstream stream(file);
  if (!stream) return Status::failure("cannot write " + file.string());
  for (const auto& frame : session.frames) stream << reasoning::to_json_line(frame) << "\n";
  out << "# session of seed " << seed << " written to " << file.string() << "; its plan:\n"
      << assembly::print_plan(session.plan);
  return ok_status();
}

}  // namespace werkbank::eval
