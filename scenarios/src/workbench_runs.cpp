// `werkbank run` and the rounds of `werkbank serve` (workbench_runs.hpp).
#include "werkbank/scenarios/workbench_runs.hpp"

#include <ostream>

#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/pipeline/streams.hpp"
#include "werkbank/scenarios/generated_session.hpp"
#include "werkbank/scenarios/simulated_session.hpp"

namespace werkbank::scenarios {

using pipeline::WorkbenchEvent;

int add_sources(const pipeline::SourceOptions& sources, pipeline::Workbench& bench,
                const std::string& command, std::ostream& err, bool* person_failed) {
  if (int code = pipeline::add_sources(sources, bench, command, err, person_failed); code != 0)
    return code;
  if (sources.generate >= 0)
    bench.add_source(generated_session_source(static_cast<unsigned>(sources.generate)));
  return 0;
}

int run_workbench(const RunOptions& o, std::ostream& out, std::ostream& err) {
  pipeline::WorkbenchOptions wo;
  if (auto s = pipeline::apply_camera_options(o.sources, wo); !s) {
    err << "werkbank run: " << s.error().message << "\n";
    return 2;
  }
  wo.session_title = "werkbank run";
  auto bench = pipeline::open_workbench(o.files, "run", wo, err);
  if (!bench) return 1;
  bool person_failed = false;
  if (int code = scenarios::add_sources(o.sources, *bench, "run", err, &person_failed); code != 0)
    return code;
  if (o.sim)
    for (auto& source : simulated_session_sources(static_cast<unsigned>(o.seed)))
      bench->add_source(std::move(source));
  // The dialog reads the Workbench's scene when a text observation arrives; names given
  // in the run are kept in memory for the run.
  assembly::InMemoryAssemblyStore names;
  dialog::Dialog dialog(&names);
  if (o.dialog) pipeline::attach_dialog(*bench, dialog);
  bench->subscribe([&o, &out](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::change || o.changes)
      out << pipeline::to_json_line(e) << "\n";
  });
  if (auto s = bench->run(); !s) {
    err << "werkbank run: " << s.error().message << "\n";
    return 1;
  }
  out << "{\"scene\":" << to_json(bench->scene()) << "}\n";
  return person_failed ? 1 : 0;
}

int ServeSources::check(std::ostream& err) {
  if (!sim && !sources.any()) {
    sim = true;
    err << "werkbank serve: no source given; serving a simulated session (--sim)\n";
  }
  if (sim && sources.any()) {
    err << "werkbank serve: --sim is a source of its own; give it or --person/"
           "--observations/--generate, not both\n";
    return 2;
  }
  if (loop && !sim) {
    err << "werkbank serve: --loop repeats simulated sessions; it needs --sim\n";
    return 2;
  }
  if (guided && (!sim || !files.database.empty())) {
    err << "werkbank serve: --guided guides the person along each simulated session's "
           "plan, kept in memory; it needs --sim and no --db\n";
    return 2;
  }
  return 0;
}

std::function<Result<pipeline::Workbench>(int round)> serve_rounds(const ServeSources& o,
                                                                   std::ostream& err) {
  auto person = o.sim ? simulated_person(static_cast<unsigned>(o.seed)) : nullptr;
  return [o, person, &err](int round) -> Result<pipeline::Workbench> {
    pipeline::WorkbenchOptions wo;
    if (auto s = pipeline::apply_camera_options(o.sources, wo); !s) return s.error();
    wo.session_title = o.sim ? "werkbank serve --sim, seed " + std::to_string(o.seed + round - 1)
                             : "werkbank serve";
    auto bench = pipeline::open_workbench(o.files, "serve", wo, err);
    if (!bench) return Result<pipeline::Workbench>::failure("cannot open the Workbench");
    if (o.sim) {
      for (auto& s : simulated_session_sources(static_cast<unsigned>(o.seed + round - 1), person))
        bench->add_source(std::move(s));
    } else if (scenarios::add_sources(o.sources, *bench, "serve", err) != 0) {
      return Result<pipeline::Workbench>::failure("cannot open the sources");
    }
    return std::move(*bench);
  };
}

std::optional<GuidedOpening> guided_round(int seed, int round,
                                          assembly::InMemoryAssemblyStore& plans,
                                          std::ostream& err) {
  const auto seed_of_round = static_cast<unsigned>(seed + round - 1);
  auto plan = simulated_plan(seed_of_round);
  if (!plan) {
    err << "werkbank serve: round " << round << ": " << plan.error().message << "\n";
    return std::nullopt;
  }
  const std::string name = "model " + std::to_string(round);
  plans.add(name, plan->result);
  if (!plans.add_plan(name, assembly::print_plan(plan->plan))) return std::nullopt;
  return GuidedOpening{plan->first_step, "let's build the " + name};
}

}  // namespace werkbank::scenarios
