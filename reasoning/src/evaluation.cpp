// `werkbank eval symbolic` (evaluation.hpp).
#include "werkbank/reasoning/evaluation.hpp"

#include <cstdio>
#include <sstream>

#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {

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
  SymbolicSession symbolic(memory);
  std::vector<TruthAction> out;
  for (const auto& frame : session.frames)
    for (const auto& step : symbolic.process(frame))
      for (const auto& e : step.events)
        if (e.t >= session.start && e.kind != ActionKind::fusion) out.push_back(comparable(e));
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
      auto s = generate_session(rng, g);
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

}  // namespace werkbank::reasoning
