#pragma once
// WebServer: the live view of a LiveSession over HTTP (cpp-httplib inside; no httplib type in
// this header). Listens on 127.0.0.1 by default. The page (static files of data/web/, read
// once at start) and the JSON API beside it:
//
//   GET  /                  the page (index.html; the other files of the folder by name)
//   GET  /api/health        {"status":"ok","round","running","done","packets","lag_ms",…}
//   GET  /api/scene         the scene view (live_session.hpp): table, hands, history,
//                           activities, stored assemblies, the dialog's transcript
//   GET  /api/assemblies    every assembly of the scene with its SVG picture and liaison lines
//   GET  /api/guide         the plan the dialog guides along with the step due, or null
//   GET  /api/person        the person camera's last frame: regions, hands, hand tracks
//   GET  /api/person.jpg    that frame as JPEG
//   GET  /api/table         the table camera's last recognition result (and, with --sim, the
//                           boxes of the parts in the rendered table image)
//   GET  /api/table.jpg     that rendered image
//   GET  /api/events        Server-Sent Events: scene, person, table, event, reset messages,
//                           numbered; Last-Event-ID (or ?after=N) resumes after N
//   POST /api/dialog        {"text":"what is in my left hand?"} -> the dialog's JSON reply
//   POST /api/camera        with a BrowserCamera (`--camera browser`) only: one JPEG frame of
//                           the page's webcam -> the camera's counts (browser_camera.hpp); a
//                           body that is no image is a 400. /api/health then has "camera"
//                           (the width and rate the page sends at, frames received, dropped)
//
// Every error is a JSON object {"error":"…"} with a 4xx status (5xx only when the session
// cannot answer): 400 a malformed request, malformed JSON, or a missing, empty or too long
// "text"; 404 an unknown path; 405 a method the path does not take; 413 a body over
// `max_body` bytes; 414 a request line over 8192 bytes (httplib's limit; a header over 8192
// bytes is a 400); 416 more than `max_ranges` byte ranges (or a malformed Range); 503 too
// many event streams, or no answer from the session in time.
//
// Limits against slow or hostile clients (docs/guide.md, "Limits"): a request's headers and
// body must arrive within `request_deadline_ms` of its first byte however often the client
// sends one; beyond `max_connections` open connections a new one has `busy_deadline_ms` for
// its whole request (a health check gets through, a trickling client is dropped); memory freed
// after a burst goes back to the system when the last connection closes.
// Nothing a client sends reaches SQL: the dialog's names go through the assembly store's
// parameterised statements.
//
//   LiveSession live(factory, &store, {});
//   auto server = WebServer::create(live, {}).value();   // binds 127.0.0.1:8080
//   live.start();
//   server.serve();                                      // until stop()

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "werkbank/core/result.hpp"
#include "werkbank/web/live_session.hpp"

namespace werkbank::web {

struct WebServerOptions {
  std::string host = "127.0.0.1";    // "0.0.0.0" for every interface
  int port = 8080;                   // 0: any free port (port() says which)
  std::filesystem::path page;        // the page's folder; "" = data/web
  std::size_t max_body = 16 * 1024;  // bytes of a request body
  std::size_t max_text = 1000;       // bytes of an utterance
  int max_streams = 32;              // concurrent /api/events clients
  int threads = 64;                  // request threads (each event stream holds one)
  int dialog_timeout_ms = 5000;      // the longest POST /api/dialog waits for the session
  int read_timeout_ms = 5000;        // a client that sends nothing for this long is dropped
  int request_deadline_ms = 5000;    // a request's headers and body arrive within this
  int max_connections = 48;          // open connections before new ones count as busy
  int busy_deadline_ms = 50;         // a busy connection's whole request, and no keep-alive
  std::size_t max_ranges = 4;        // byte ranges of one request; more is a 416
  Status validate() const;
};

class BrowserCamera;

class WebServer {
 public:
  // Reads the page's files and binds the address; fails naming what is wrong (a missing
  // folder, an address in use).
  // With `camera` (not owned, outlives the server) POST /api/camera feeds it.
  static Result<WebServer> create(LiveSession& session, WebServerOptions options,
                                  BrowserCamera* camera = nullptr);
  WebServer(WebServer&&) noexcept;
  WebServer& operator=(WebServer&&) noexcept;
  ~WebServer();  // stops

  int port() const;
  std::string url() const;  // "http://127.0.0.1:8080/"
  // Serves until stop() (from another thread or a signal handler's thread).
  Status serve();
  void stop();

 private:
  struct Impl;
  explicit WebServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace werkbank::web
