// `werkbank serve`'s run (serving.hpp).
#include "werkbank/web/serving.hpp"

#include <atomic>
#include <csignal>
#include <ostream>
#include <thread>

#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/web/server.hpp"

namespace werkbank::web {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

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

// Serves until Ctrl-C (or SIGTERM) stops the server.
Status serve_until_stopped(WebServer& server) {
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

}  // namespace

int serve(const ServeOptions& options, LiveSession::RoundFactory rounds, GuidedOpenings guided,
          std::ostream& out, std::ostream& err) {
  if (auto s = options.live.validate(); !s) {
    err << "werkbank serve: " << s.error().message << "\n";
    return 2;
  }
  auto names = open_names(options.database);
  if (!names) {
    err << "werkbank serve: " << names.error().message << "\n";
    return 1;
  }
  // The camera outlives the session and the server; closing it ends a round waiting for a frame.
  BrowserCamera camera(options.camera);
  if (options.browser_camera)
    rounds = [rounds = std::move(rounds), &camera](int round) {
      auto bench = rounds(round);
      if (bench) bench.value().add_source(camera.source());
      return bench;
    };
  LiveSession live(std::move(rounds), names.value()->store.get(), options.live);
  if (guided) live.opening(guided(*names.value()->plans));
  live.on_problem([&err](const std::string& p) { err << "werkbank serve: " << p << "\n"; });
  auto server = WebServer::create(live, options.server, options.browser_camera ? &camera : nullptr);
  if (!server) {
    err << "werkbank serve: " << server.error().message << "\n";
    return 1;
  }
  live.start();
  out << "werkbank serve: " << server.value().url() << " (" << options.description << ", speed "
      << options.live.speed << "); Ctrl-C stops" << std::endl;
  const Status s = serve_until_stopped(server.value());
  camera.close();
  live.stop();
  if (!s) {
    err << "werkbank serve: " << s.error().message << "\n";
    return 1;
  }
  out << "werkbank serve: stopped" << std::endl;
  return 0;
}

}  // namespace werkbank::web
