// `werkbank eval symbolic` (symbolic_evaluation.hpp).
#include "werkbank/eval/symbolic_evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "werkbank/assembly/plan.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/pipeline/workbench.hpp"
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

std::vector<reasoning::TableFrame> majority_filter(const std::vector<reasoning::TableFrame>& frames,
                                                   int window, double tolerance) {
  std::vector<reasoning::TableFrame> out;
  out.reserve(frames.size());
  struct Cluster {
    const reasoning::TableObject* latest = nullptr;
    std::string colour;
    int last_frame = -1, frames = 0;
    std::vector<std::pair<std::string, int>> votes;  // label, count
  };
  std::vector<Cluster> clusters;
  for (std::size_t t = 0; t < frames.size(); ++t) {
    clusters.clear();
    const std::size_t first = t + 1 >= static_cast<std::size_t>(window) ? t + 1 - window : 0;
    for (std::size_t k = first; k <= t; ++k) {
      for (const auto& o : frames[k].objects) {
        Cluster* c = nullptr;
        for (auto& candidate : clusters) {
          const double dx = candidate.latest->position.x - o.position.x,
                       dy = candidate.latest->position.y - o.position.y;
          if (candidate.colour == o.colour && candidate.last_frame != static_cast<int>(k) &&
              dx * dx + dy * dy <= tolerance * tolerance) {
            c = &candidate;
            break;
          }
        }
        if (c == nullptr) {
          clusters.emplace_back();
          c = &clusters.back();
          c->colour = o.colour;
        }
        c->latest = &o;
        c->last_frame = static_cast<int>(k);
        ++c->frames;
        const std::string label = o.label();
        auto v = std::find_if(c->votes.begin(), c->votes.end(),
                              [&](const auto& p) { return p.first == label; });
        if (v == c->votes.end())
          c->votes.emplace_back(label, 1);
        else
          ++v->second;
      }
    }
    reasoning::TableFrame f;
    f.t = frames[t].t;
    const int span = static_cast<int>(t - first + 1);
    for (const auto& c : clusters) {
      if (2 * c.frames <= span) continue;
      const auto best =
          std::max_element(c.votes.begin(), c.votes.end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      // The majority label's latest detection, at the cluster's latest position.
      const reasoning::TableObject* chosen = c.latest;
      for (std::size_t k = first; k <= t; ++k)
        for (const auto& o : frames[k].objects)
          if (o.colour == c.colour && o.label() == best->first) {
            const double dx = c.latest->position.x - o.position.x,
                         dy = c.latest->position.y - o.position.y;
            if (dx * dx + dy * dy <= tolerance * tolerance) chosen = &o;
          }
      reasoning::TableObject o = *chosen;
      o.position = c.latest->position;
      f.objects.push_back(o);
    }
    out.push_back(std::move(f));
  }
  return out;
}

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
                                             const PartMemoryOptions& memory, int window,
                                             double majority_t_skip) {
  PartMemoryOptions hysteresis = PartMemoryOptions::unfiltered();
  hysteresis.t_skip = majority_t_skip;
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
      s.frames = majority_filter(s.frames, window, memory.position_tolerance);
      score(row.majority, s.truth, detect_actions(s, hysteresis));
    }
    rows.push_back(row);
  }
  return rows;
}

std::string format_evaluation(const std::vector<EvaluationRow>& rows) {
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof line, "| noise level | sessions | %s | %s | %s |\n",
                "with part memory: exact / prec. / recall",
                "majority filter: exact / prec. / recall",
                "without filtering: exact / prec. / recall");
  out << line << "| --- | --- | --- | --- | --- |\n";
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %.2g | %d | %5.1f %% / %5.3f / %5.3f | %5.1f %% / %5.3f / %5.3f | %5.1f %% / "
                  "%5.3f / %5.3f |\n",
                  r.level, r.filtered.sessions, 100 * r.filtered.exact_share(),
                  r.filtered.precision(), r.filtered.recall(), 100 * r.majority.exact_share(),
                  r.majority.precision(), r.majority.recall(), 100 * r.unfiltered.exact_share(),
                  r.unfiltered.precision(), r.unfiltered.recall());
    out << line;
  }
  return out.str();
}

std::string format_repeated_evaluation(const std::vector<std::vector<EvaluationRow>>& blocks) {
  std::ostringstream out;
  if (blocks.empty()) return {};
  out << "| noise level | blocks x sessions | with part memory: exact mean / min, prec., recall "
         "| majority filter: exact mean / min, prec., recall | without filtering: exact mean / "
         "min, prec., recall |\n| --- | --- | --- | --- | --- |\n";
  char cell[160];
  for (std::size_t l = 0; l < blocks[0].size(); ++l) {
    out << "| " << core::format_number(blocks[0][l].level) << " | " << blocks.size() << " x "
        << blocks[0][l].filtered.sessions;
    for (auto member :
         {&EvaluationRow::filtered, &EvaluationRow::majority, &EvaluationRow::unfiltered}) {
      double mean = 0, least = 1, precision = 0, recall = 0;
      for (const auto& b : blocks) {
        const EvaluationScore& s = b[l].*member;
        mean += s.exact_share() / static_cast<double>(blocks.size());
        least = std::min(least, s.exact_share());
        precision += s.precision() / static_cast<double>(blocks.size());
        recall += s.recall() / static_cast<double>(blocks.size());
      }
      std::snprintf(cell, sizeof cell, " | %5.1f %% / %5.1f %%, %5.3f, %5.3f", 100 * mean,
                    100 * least, precision, recall);
      out << cell;
    }
    out << " |\n";
  }
  return out.str();
}

Status SymbolicEvaluationOptions::validate() const {
  if (sessions < 1)
    return Status::failure("--sessions must be >= 1, got " + std::to_string(sessions));
  if (levels.empty()) return Status::failure("--levels needs at least one noise level");
  if (blocks < 1) return Status::failure("--blocks must be >= 1, got " + std::to_string(blocks));
  if (window < 1) return Status::failure("--window must be >= 1, got " + std::to_string(window));
  if (!(majority_t_skip >= 0))
    return Status::failure("--majority-t-skip must be >= 0, got " +
                           std::to_string(majority_t_skip));
  for (double level : levels)
    if (!(level >= 0))
      return Status::failure("--levels must be >= 0, got " + std::to_string(level));
  return memory.validate();
}

Status run_symbolic_evaluation(const SymbolicEvaluationOptions& options, std::ostream& out) {
  if (auto valid = options.validate(); !valid) return valid;
  out << "Symbolic action detection on ";
  if (options.blocks > 1) out << options.blocks << " blocks of ";
  out << options.sessions << " generated sessions per noise level (seed " << options.seed
      << "); level 1 is the default noise:\n"
         "occlusions 0.05/part/s of 0.1-0.4 s, label flips 5 %, spurious detections 10 % "
         "of images\n(1-3 images), dropped images 5 %, position jitter 2 mm; rates scale "
         "with the level.\n"
      << (options.generator.noise.misread_rate > 0
              ? "With memory (issue 28): misreads 0.02/part/s of 1-4 s (half of them colour "
                "errors), long occlusions 0.01/part/s of 1.5-4 s, touching parts merged "
                "0.1/pair/s for 0.5-3 s.\n"
              : "")
      << "exact: detected action sequence equals the plan. Majority filter: a "
         "part is seen when detected in more than half of the last "
      << options.window << " images, with its most frequent label, then a detector with T_skip "
      << options.majority_t_skip << " s and no N_rec.\n\n";
  if (options.blocks == 1) {
    out << format_evaluation(evaluate_symbolic(options.levels, options.sessions, options.seed,
                                               options.generator, options.memory, options.window,
                                               options.majority_t_skip));
    return ok_status();
  }
  std::vector<std::vector<EvaluationRow>> blocks;
  for (int b = 0; b < options.blocks; ++b)
    blocks.push_back(evaluate_symbolic(
        options.levels, options.sessions,
        options.seed + static_cast<unsigned>(b) * static_cast<unsigned>(options.sessions),
        options.generator, options.memory, options.window, options.majority_t_skip));
  out << format_repeated_evaluation(blocks);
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

Result<SymbolicEvaluationOptions> symbolic_options(const SymbolicRequest& request) {
  auto memory = pipeline::load_part_memory_options(request.options_file);
  if (!memory) return memory.error();
  SymbolicEvaluationOptions e = request.evaluation;
  e.memory = memory.value();
  if (request.n_rec > 0) e.memory.n_rec = request.n_rec;
  if (request.t_skip >= 0) e.memory.t_skip = request.t_skip;
  if (request.noise_memory) e.generator.noise = sim::NoiseOptions::with_memory();
  return e;
}

}  // namespace werkbank::eval
