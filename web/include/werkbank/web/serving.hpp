#pragma once
// `werkbank serve`'s run: a LiveSession of the rounds given, its dialog's names (the
// database, or names of this run only), the WebServer on it (with the browser's camera when
// asked), served until Ctrl-C (or SIGTERM). The start line goes to `out`, problems to `err` as
// `werkbank serve: …`.
//
//   ServeOptions options;
//   options.description = "the sources given";
//   return serve(options, rounds, {}, std::cout, std::cerr);   // the exit code

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "werkbank/assembly/store.hpp"
#include "werkbank/web/browser_camera.hpp"
#include "werkbank/web/live_session.hpp"
#include "werkbank/web/server.hpp"

namespace werkbank::web {

struct ServeOptions {
  WebServerOptions server;
  LiveSessionOptions live;
  std::string database;  // the dialog's names; "" = in memory for this run
  // What is served, in the start line: "a simulated session, seed 1", "the sources given".
  std::string description;
  // `--camera browser`: the person camera is the page's webcam (browser_camera.hpp); each
  // round's Workbench gets its source beside the rounds' own.
  bool browser_camera = false;
  BrowserCameraOptions camera;
};

// The opening of each round, given the names kept in memory (`--guided` stores its plans
// there); none without a database only.
using GuidedOpenings = std::function<std::function<std::optional<Opening>(int round)>(
    assembly::InMemoryAssemblyStore&)>;

int serve(const ServeOptions& options, LiveSession::RoundFactory rounds, GuidedOpenings guided,
          std::ostream& out, std::ostream& err);

}  // namespace werkbank::web
