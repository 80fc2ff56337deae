// `werkbank serve`: the live web view (web/): the Workbench of `werkbank run` on its sources
// (or a simulated session) in real time, a page that shows what it sees and believes and
// talks to its dialog, and the JSON API beside it (web/server.hpp).
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "registry.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/scenarios/simulated_session.hpp"
#include "werkbank/web/server.hpp"
#include "workbench_flags.hpp"

namespace werkbank::app {
namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  bool sim = false;
  int seed = 1;
  bool loop = false;
  bool guided = false;
  double speed = 1.0;
  std::string page;
  std::size_t max_body = 16 * 1024;
  SourceFlags sources;
  WorkbenchFlags workbench;
};

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

// The flags that go together; 0 when they do, else the exit code (the message is printed).
int check_serve_flags(ServeOptions& o) {
  if (!o.sim && !o.sources.any()) {
    o.sim = true;
    std::cerr << "werkbank serve: no source given; serving a simulated session (--sim)\n";
  }
  if (o.sim && o.sources.any()) {
    std::cerr << "werkbank serve: --sim is a source of its own; give it or --person/"
                 "--observations/--generate, not both\n";
    return 2;
  }
  if (o.loop && !o.sim) {
    std::cerr << "werkbank serve: --loop repeats simulated sessions; it needs --sim\n";
    return 2;
  }
  if (o.guided && (!o.sim || !o.workbench.database.empty())) {
    std::cerr << "werkbank serve: --guided guides the person along each simulated session's "
                 "plan, kept in memory; it needs --sim and no --db\n";
    return 2;
  }
  return 0;
}

// The dialog's names: the database when there is one, else names of this run only (then
// `plans` points at them, for --guided).
struct Names {
  std::optional<db::Database> database;
  std::unique_ptr<assembly::AssemblyStore> store;
  assembly::InMemoryAssemblyStore* plans = nullptr;
};

Result<std::unique_ptr<Names>> open_names(const std::string& database) {
  auto names = std::make_unique<Names>();
  if (database.empty()) {
    auto in_memory = std::make_unique<assembly::InMemoryAssemblyStore>();
    names->plans = in_memory.get();
    names->store = std::move(in_memory);
    return names;
  }
  auto opened = db::Database::open(database);
  if (!opened) return opened.error();
  names->database.emplace(std::move(opened).value());
  names->store = std::make_unique<db::DatabaseAssemblyStore>(*names->database);
  return names;
}

// Round r's Workbench: one person at every round (rendered once), a new table session each.
web::LiveSession::RoundFactory round_factory(const ServeOptions& o) {
  auto person = o.sim ? scenarios::simulated_person(static_cast<unsigned>(o.seed)) : nullptr;
  return [o, person](int round) -> Result<pipeline::Workbench> {
    pipeline::WorkbenchOptions wo;
    if (auto s = apply_person_camera_flags(o.sources, wo); !s) return s.error();
    wo.session_title = o.sim ? "werkbank serve --sim, seed " + std::to_string(o.seed + round - 1)
                             : "werkbank serve";
    auto bench = open_workbench(o.workbench, "serve", wo);
    if (!bench) return Result<pipeline::Workbench>::failure("cannot open the Workbench");
    if (o.sim) {
      for (auto& s :
           scenarios::simulated_session_sources(static_cast<unsigned>(o.seed + round - 1), person))
        bench->add_source(std::move(s));
    } else if (add_sources(o.sources, *bench, "serve") != 0) {
      return Result<pipeline::Workbench>::failure("cannot open the sources");
    }
    return std::move(*bench);
  };
}

// --guided: round r's assembly is "model r" with the session's plan; the person asks to be
// guided through it as its first step is due. (The session's thread calls this and is the
// only one that uses the store.)
void open_guided_rounds(web::LiveSession& live, int seed, assembly::InMemoryAssemblyStore* plans) {
  live.opening([seed, plans](int round) -> std::optional<web::Opening> {
    const auto seed_of_round = static_cast<unsigned>(seed + round - 1);
    auto plan = scenarios::simulated_plan(seed_of_round);
    if (!plan) {
      std::cerr << "werkbank serve: round " << round << ": " << plan.error().message << "\n";
      return std::nullopt;
    }
    const std::string name = "model " + std::to_string(round);
    plans->add(name, plan->result);
    if (!plans->add_plan(name, assembly::print_plan(plan->plan))) return std::nullopt;
    return web::Opening{plan->first_step, "let's build the " + name};
  });
}

// Serves until Ctrl-C (or SIGTERM) stops the server.
Status serve_until_stopped(web::WebServer& server) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::atomic<bool> served{false};
  std::thread watcher([&server, &served] {
    while (!interrupted && !served) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  const Status s = server.serve();
  served = true;
  watcher.join();
  return s;
}

int run_serve(ServeOptions o) {
  if (const int bad = check_serve_flags(o); bad != 0) return bad;
  web::LiveSessionOptions live_options;
  live_options.speed = o.speed;
  live_options.rounds = o.loop ? 0 : 1;
  if (o.sim) live_options.table_painter = scenarios::simulated_table_painter();
  if (auto s = live_options.validate(); !s) {
    std::cerr << "werkbank serve: " << s.error().message << "\n";
    return 2;
  }
  auto names = open_names(o.workbench.database);
  if (!names) {
    std::cerr << "werkbank serve: " << names.error().message << "\n";
    return 1;
  }
  web::LiveSession live(round_factory(o), names.value()->store.get(), live_options);
  if (o.guided) open_guided_rounds(live, o.seed, names.value()->plans);
  live.on_problem([](const std::string& p) { std::cerr << "werkbank serve: " << p << "\n"; });
  web::WebServerOptions server_options;
  server_options.host = o.host;
  server_options.port = o.port;
  server_options.page = o.page;
  server_options.max_body = o.max_body;
  auto server = web::WebServer::create(live, server_options);
  if (!server) {
    std::cerr << "werkbank serve: " << server.error().message << "\n";
    return 1;
  }
  live.start();
  std::cout << "werkbank serve: " << server.value().url() << " ("
            << (o.sim ? "a simulated session, seed " + std::to_string(o.seed) +
                            (o.loop ? " and on" : "")
                      : std::string("the sources given"))
            << ", speed " << o.speed << "); Ctrl-C stops" << std::endl;
  const Status s = serve_until_stopped(server.value());
  live.stop();
  if (!s) {
    std::cerr << "werkbank serve: " << s.error().message << "\n";
    return 1;
  }
  std::cout << "werkbank serve: stopped" << std::endl;
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "serve",
      "A live web page of the workbench: the person camera with skin regions and hand tracks, "
      "the table, the hands, the assemblies as pictures, the actions, and a text box for the "
      "dialog; JSON API under /api/ (docs/guide.md, \"The live web view\")");
  auto o = std::make_shared<ServeOptions>();
  cmd->add_option("--port", o->port, "TCP port (default 8080; 0 = any free port, printed)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--host", o->host,
                  "Address to listen on (default 127.0.0.1, this machine only; 0.0.0.0 = all)");
  cmd->add_flag("--sim", o->sim,
                "Serve a simulated session: sim/'s generated table session and a rendered "
                "person camera (the default when no source is given)");
  cmd->add_option("--seed", o->seed, "Seed of the simulated session (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--loop", o->loop,
                "With --sim: one table session after another (seed, seed+1, …), each a new "
                "scene, with the same simulated person");
  cmd->add_flag("--guided", o->guided,
                "With --sim: guided mode; each round's plan is stored as \"model N\" and the "
                "person asks \"let's build the model N\" as its first step is due, so the "
                "page shows the plan with the current step");
  cmd->add_option("--speed", o->speed,
                  "Session seconds per wall-clock second (default 1 = real time; 0 = as fast "
                  "as possible)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--page", o->page, "Folder of the page's files (default data/web)");
  cmd->add_option("--max-body", o->max_body,
                  "Largest request body in bytes (default 16384; larger ones get 413)")
      ->check(CLI::Range(64, 1 << 24));
  add_source_flags(cmd, o->sources);
  add_workbench_flags(cmd, o->workbench, "image, regions, hands, observations, events", false);
  on_run(cmd, invocation, [o] { return run_serve(*o); });
}

const CommandRegistration registration{32, &setup};

}  // namespace
}  // namespace werkbank::app
