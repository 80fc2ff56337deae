// `werkbank serve`: the live web view (web/): the Workbench of `werkbank run` on its sources
// (or a simulated session) in real time, a page that shows what it sees and believes and
// talks to its dialog, and the JSON API beside it (web/server.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/scenarios/simulated_session.hpp"
#include "werkbank/scenarios/workbench_runs.hpp"
#include "werkbank/web/serving.hpp"
#include "workbench_flags.hpp"

namespace werkbank::app {
namespace {

struct ServeOptions {
  web::ServeOptions serve;
  scenarios::ServeSources sources;
  WorkbenchFlags workbench;
  std::string camera;
};

int run_serve(ServeOptions o) {
  o.sources.files = o.workbench;
  o.sources.browser_camera = o.serve.browser_camera = o.camera == "browser";
  if (const int bad = o.sources.check(std::cerr); bad != 0) return bad;
  const auto& s = o.sources;
  o.serve.live.rounds = s.loop ? 0 : 1;
  if (s.sim) o.serve.live.table_painter = scenarios::simulated_table_painter();
  o.serve.database = o.workbench.database;
  o.serve.description = s.description();
  web::GuidedOpenings guided;
  if (s.guided)
    guided = [seed = s.seed](assembly::InMemoryAssemblyStore& plans) {
      return [seed, &plans](int round) -> std::optional<web::Opening> {
        auto opening = scenarios::guided_round(seed, round, plans, std::cerr);
        if (!opening) return std::nullopt;
        return web::Opening{opening->t, opening->text};
      };
    };
  return web::serve(o.serve, scenarios::serve_rounds(s, std::cerr), guided, std::cout, std::cerr);
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "serve",
      "A live web page of the workbench: the person camera with skin regions and hand tracks, "
      "the table, the hands, the assemblies as pictures, the actions, and a text box for the "
      "dialog; JSON API under /api/ (docs/guide.md, \"The live web view\")");
  auto o = std::make_shared<ServeOptions>();
  cmd->add_option("--port", o->serve.server.port,
                  "TCP port (default 8080; 0 = any free port, printed)")
      ->check(CLI::Range(0, 65535))
      ->group("Server");
  cmd->add_option("--host", o->serve.server.host,
                  "Address to listen on (default 127.0.0.1, this machine only; 0.0.0.0 = all)")
      ->group("Server");
  cmd->add_flag("--sim", o->sources.sim,
                "Serve a simulated session: sim/'s generated table session and a rendered "
                "person camera (the default when no source is given)")
      ->group("Simulated session");
  cmd->add_option("--seed", o->sources.seed, "Seed of the simulated session (default 1)")
      ->check(CLI::NonNegativeNumber)
      ->group("Simulated session");
  cmd->add_flag("--loop", o->sources.loop,
                "With --sim: one table session after another (seed, seed+1, …), each a new "
                "scene, with the same simulated person")
      ->group("Simulated session");
  cmd->add_flag("--guided", o->sources.guided,
                "With --sim: guided mode; each round's plan is stored as \"model N\" and the "
                "person asks \"let's build the model N\" as its first step is due, so the "
                "page shows the plan with the current step")
      ->group("Simulated session");
  cmd->add_option("--speed", o->serve.live.speed,
                  "Session seconds per wall-clock second (default 1 = real time; 0 = as fast "
                  "as possible)")
      ->check(CLI::NonNegativeNumber)
      ->group("Server");
  cmd->add_option("--page", o->serve.server.page, "Folder of the page's files (default data/web)")
      ->group("Server");
  cmd->add_option("--max-body", o->serve.server.max_body,
                  "Largest request body in bytes (default 16384; larger ones get 413)")
      ->check(CLI::Range(64, 1 << 24))
      ->group("Server");
  cmd->add_option("--camera", o->camera,
                  "browser: the person camera is the webcam of the page's browser, which sends "
                  "its frames (POST /api/camera)")
      ->check(CLI::IsMember({"browser"}));
  add_source_flags(cmd, o->sources.sources);
  add_workbench_flags(cmd, o->workbench, "image, regions, hands, observations, events", false);
  on_run(cmd, invocation, [o] { return run_serve(*o); });
}

const CommandRegistration registration{32, &setup};

}  // namespace
}  // namespace werkbank::app
