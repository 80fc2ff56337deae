// `werkbank run` and the rounds of `werkbank serve` (workbench_runs.hpp).
#include "werkbank/scenarios/workbench_runs.hpp"

#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "werkbank/core/text.hpp"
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

namespace {

// What a person reads after the JSON lines of `werkbank run` (workbench_runs.hpp).
struct RunSummary {
  std::map<std::string, int> actions;  // by kind: "pick" -> 5 (no fusions, no errors)
  int total_actions = 0, errors = 0, stored = 0, replies = 0;
  std::optional<double> first, last;

  void take(const WorkbenchEvent& e) {
    if (!first) first = e.t;
    last = e.t;
    // The actions a person did, as `werkbank report` counts them: a fusion is the system's
    // (its stored assembly is counted), an error an action the two-hand model refused.
    if (e.kind == WorkbenchEvent::Kind::action && e.action.kind == reasoning::ActionKind::error) {
      ++errors;
    } else if (e.kind == WorkbenchEvent::Kind::action &&
               e.action.kind != reasoning::ActionKind::fusion) {
      ++actions[std::string(reasoning::to_string(e.action.kind))];
      ++total_actions;
    }
    if (e.kind == WorkbenchEvent::Kind::stored) ++stored;
    if (e.kind == WorkbenchEvent::Kind::reply) ++replies;
  }

  std::string text(const reasoning::SceneState& scene, bool interrupted,
                   const std::string& record) const {
    std::ostringstream s;
    const char* who = "werkbank run: ";
    if (interrupted)
      s << who << "interrupted (Ctrl-C) at t = " << core::format_number(scene.t)
        << " s; what came before is kept\n";
    s << who;
    if (!first) {
      s << "no events";
    } else {
      s << core::format_number(scene.t) << " s of session, " << total_actions
        << (total_actions == 1 ? " action" : " actions");
      if (!actions.empty()) {
        s << " (";
        bool comma = false;
        for (const char* kind : {"new", "pick", "put", "screw", "unscrew", "connect", "place"}) {
          auto it = actions.find(kind);
          if (it == actions.end()) continue;
          s << (comma ? ", " : "") << it->second << " " << kind;
          comma = true;
        }
        for (const auto& [kind, count] : actions)
          if (kind != "new" && kind != "pick" && kind != "put" && kind != "screw" &&
              kind != "unscrew" && kind != "connect" && kind != "place")
            s << (comma ? ", " : "") << count << " " << kind, comma = true;
        s << ")";
      }
      if (errors > 0) s << ", " << errors << " refused by the two-hand model";
      if (stored > 0)
        s << ", " << stored << (stored == 1 ? " assembly" : " assemblies") << " stored";
      if (replies > 0) s << ", " << replies << (replies == 1 ? " reply" : " replies");
    }
    int parts = 0, assemblies = 0;
    for (const auto& item : scene.table) (item.is_assembly ? assemblies : parts)++;
    s << "\n"
      << who << "the table: " << parts << (parts == 1 ? " part, " : " parts, ") << assemblies
      << (assemblies == 1 ? " assembly" : " assemblies") << "; " << reasoning::describe(scene.hands)
      << "\n";
    if (!record.empty())
      s << who << "recorded in " << record << " (werkbank report " << record
        << " --out report.html)\n";
    return s.str();
  }
};

}  // namespace

int run_workbench(const RunOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.sim && !o.sources.any()) {
    err << "werkbank run: no source given: name one with --observations FILE, --person "
           "VIDEO|FOLDER|CAMERA, --table FOLDER, --generate SEED, --replay DIR or --sim\n"
           "Run 'werkbank run --help' for its options.\n";
    return 2;
  }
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
  RunSummary summary;
  bench->subscribe([&o, &out, &summary](const WorkbenchEvent& e) {
    if (e.kind != WorkbenchEvent::Kind::change || o.changes)
      out << pipeline::to_json_line(e) << "\n";
    if (e.kind != WorkbenchEvent::Kind::change) summary.take(e);
  });
  bool interrupted = false;
  const auto before_packet = [&](double) -> Status {
    if (!o.interrupted || !o.interrupted()) return ok_status();
    interrupted = true;
    return Status::failure("interrupted");
  };
  const auto ran = bench->run(before_packet);
  // Ctrl-C while a source waits for input (standard input, say) ends that source instead.
  if (o.interrupted && o.interrupted()) interrupted = true;
  if (!ran && !interrupted) {
    err << "werkbank run: " << ran.error().message << "\n";
    return 1;
  }
  out << "{\"scene\":" << to_json(bench->scene()) << "}\n";
  out.flush();
  auto& said = o.summary_to_out ? out : err;
  said << summary.text(bench->scene(), interrupted, o.files.record);
  // No hands, no actions: say so when the person camera saw none (vtest.avi's street).
  const auto hands = bench->person_camera();
  if (const auto note = hands.no_hand_note(wo.person_camera.min_hand_score); !note.empty())
    said << "werkbank run: " << note << "\n";
  else if (hands.rejected > 0)
    said << "werkbank run: " << hands.rejected << " recognised activit"
         << (hands.rejected == 1 ? "y" : "ies") << " rejected: the hand score stayed below "
         << wo.person_camera.min_hand_score << "\n";
  said << std::flush;
  if (interrupted) return 130;
  return person_failed ? 1 : 0;
}

std::string ServeSources::description() const {
  std::string out =
      sim ? "a simulated session, seed " + std::to_string(seed) + (loop ? " and on" : "")
      : browser_camera ? std::string("the page's webcam as the person camera")
                       : std::string("the sources given");
  // Without trained gesture models the person camera runs until the hands: say so where the
  // user looks (this line on standard output, which the page's address is on too).
  if ((sim || browser_camera || !sources.person.empty()) && sources.models.empty() &&
      sources.person_stream != "hands")
    out +=
        "; activity recognition is off: no --models given (train them once with `werkbank "
        "gestures train --generated --out models.json`, then add --models models.json)";
  return out;
}

int ServeSources::check(std::ostream& err) {
  if (browser_camera && (sim || !sources.person.empty())) {
    err << "werkbank serve: --camera browser is the person camera; give it or --sim/--person, "
           "not both\n";
    return 2;
  }
  if (!sim && !sources.any() && !browser_camera) {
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
  // A stream file that cannot be read, or has no valid line, ends the command before the
  // server starts (a server on a session that cannot run helps nobody): exit 1.
  std::vector<std::string> files = sources.observations;
  files.insert(files.end(), sources.objects.begin(), sources.objects.end());
  for (const auto& file : files) {
    if (file == "-") continue;
    auto lines = pipeline::JsonLinesSource::open(file);
    if (!lines) {
      err << "werkbank serve: " << lines.error().message << "\n";
      return 1;
    }
    while (lines.value()->next()) {
    }
    if (auto valid = lines.value()->verdict(); !valid) {
      err << "werkbank serve: " << valid.error().message << "\n";
      return 1;
    }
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
