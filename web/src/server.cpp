// WebServer (server.hpp): routes, limits and JSON errors around cpp-httplib.
#include "werkbank/web/server.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <malloc.h>
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "werkbank/core/data_files.hpp"
#include "werkbank/web/browser_camera.hpp"

namespace werkbank::web {
namespace {

using nlohmann::json;

// A message may quote what the client sent (a path, a method): bytes that are not UTF-8 are
// replaced, never a reason to fail.
std::string error_json(std::string_view message) {
  return json{{"error", message}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

void send_json(httplib::Response& res, const std::string& body, int status = 200) {
  res.status = status;
  res.set_content(body, "application/json");
}

void send_error(httplib::Response& res, int status, std::string_view message) {
  send_json(res, error_json(message), status);
}

std::string mime_type(const std::filesystem::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".json", "application/json"}};
  const auto it = types.find(file.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// A client's socket whose reads end at the request's deadline (and wait at most the read
// timeout each), so a client that trickles its headers or body is dropped however often it
// sends a byte; writes wait at most the write timeout.
class DeadlineStream final : public httplib::Stream {
 public:
  using Clock = std::chrono::steady_clock;
  DeadlineStream(int sock, int read_timeout_ms, int write_timeout_ms)
      : sock_(sock), read_timeout_ms_(read_timeout_ms), write_timeout_ms_(write_timeout_ms) {}
  void set_deadline(Clock::time_point deadline) { deadline_ = deadline; }

  bool is_readable() const override { return wait(POLLIN, read_wait_ms()); }
  bool is_writable() const override { return wait(POLLOUT, write_timeout_ms_); }
  ssize_t read(char* ptr, size_t size) override {
    if (!is_readable()) return -1;
    for (;;) {
      const ssize_t n = ::recv(sock_, ptr, size, 0);
      if (n >= 0 || errno != EINTR) return n;
    }
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    for (;;) {
      const ssize_t n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
      if (n >= 0 || errno != EINTR) return n;
    }
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    address(::getpeername, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    address(::getsockname, ip, port);
  }
  socket_t socket() const override { return sock_; }

 private:
  int read_wait_ms() const {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
    return static_cast<int>(std::clamp<long long>(left, 0, read_timeout_ms_));
  }
  bool wait(short events, int ms) const {
    pollfd fd{sock_, events, 0};
    for (;;) {
      const int r = ::poll(&fd, 1, ms);
      if (r >= 0 || errno != EINTR) return r > 0 && (fd.revents & (events | POLLHUP)) != 0;
    }
  }
  template <typename Get>
  void address(Get get, std::string& ip, int& port) const {
    sockaddr_storage a{};
    socklen_t size = sizeof(a);
    ip.clear();
    port = 0;
    if (get(sock_, reinterpret_cast<sockaddr*>(&a), &size) != 0) return;
    char text[INET6_ADDRSTRLEN] = {};
    if (a.ss_family == AF_INET) {
      const auto* in = reinterpret_cast<const sockaddr_in*>(&a);
      ::inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text));
      port = ntohs(in->sin_port);
    } else if (a.ss_family == AF_INET6) {
      const auto* in = reinterpret_cast<const sockaddr_in6*>(&a);
      ::inet_ntop(AF_INET6, &in->sin6_addr, text, sizeof(text));
      port = ntohs(in->sin6_port);
    }
    ip = text;
  }

  int sock_;
  int read_timeout_ms_, write_timeout_ms_;
  Clock::time_point deadline_ = Clock::now();
};

// httplib's server with the limits its own connection loop lacks (issue 33: 80 clients that
// sent a header line every 2 s held the request threads, and /api/health timed out):
//   - each request's headers and body must arrive within request_deadline_ms of its first
//     byte (of the connection, for the first request);
//   - beyond max_connections open connections a new one gets busy_deadline_ms for its whole
//     request and no keep-alive, so slow clients cannot queue a quick one for long;
//   - setup_request sees each request before routing (the Range check);
//   - when the last connection closes, freed memory goes back to the system.
class LimitedServer final : public httplib::Server {
 public:
  struct Limits {
    int request_deadline_ms = 5000, busy_deadline_ms = 50, max_connections = 48;
    int read_timeout_ms = 5000, write_timeout_ms = 5000, keep_alive_ms = 5000;
    int keep_alive_requests = 100;
  };
  Limits limits;
  std::function<void(httplib::Request&)> setup_request;

 private:
  bool process_and_close_socket(socket_t sock) override {
    using Clock = DeadlineStream::Clock;
    const bool busy = ++open_ > limits.max_connections;
    const int deadline_ms = busy ? limits.busy_deadline_ms : limits.request_deadline_ms;
    DeadlineStream stream(sock, limits.read_timeout_ms, limits.write_timeout_ms);
    bool ok = false;
    for (int left = busy ? 1 : limits.keep_alive_requests; left > 0; --left) {
      // The first request may take its deadline to begin; later ones the keep-alive time.
      const auto wait_until =
          Clock::now() + std::chrono::milliseconds(ok ? limits.keep_alive_ms : deadline_ms);
      if (!readable_before(sock, wait_until)) break;
      stream.set_deadline(Clock::now() + std::chrono::milliseconds(deadline_ms));
      bool closed = false;
      ok = process_request(stream, left == 1, closed, setup_request);
      if (!ok || closed) break;
    }
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    release_unused_stack();
    if (--open_ == 0) ::malloc_trim(0);
    return ok;
  }

  // httplib parses a Range header with std::regex, whose recursion on 2 700 ranges touches
  // megabytes of a request thread's stack; those pages stayed resident (64 threads: hundreds
  // of MB after a burst). Hands back the pages more than 64 KB below this frame.
  static void release_unused_stack() {
    pthread_attr_t attributes;
    if (pthread_getattr_np(pthread_self(), &attributes) != 0) return;
    void* base = nullptr;
    std::size_t size = 0;
    const bool known = pthread_attr_getstack(&attributes, &base, &size) == 0;
    pthread_attr_destroy(&attributes);
    if (!known) return;
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const char here = 0;
    const auto low = (reinterpret_cast<std::uintptr_t>(base) + 2 * page - 1) & ~(page - 1);
    const auto high = (reinterpret_cast<std::uintptr_t>(&here) - 64 * 1024) & ~(page - 1);
    if (high > low) ::madvise(reinterpret_cast<void*>(low), high - low, MADV_DONTNEED);
  }

  // Waits for the client's next bytes in slices, so that stop() is not held up.
  bool readable_before(socket_t sock, DeadlineStream::Clock::time_point until) const {
    for (;;) {
      if (svr_sock_ == INVALID_SOCKET) return false;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            until - DeadlineStream::Clock::now())
                            .count();
      if (left <= 0) return false;
      pollfd fd{sock, POLLIN, 0};
      const int r = ::poll(&fd, 1, static_cast<int>(std::min<long long>(left, 100)));
      if (r > 0) return true;
      if (r < 0 && errno != EINTR) return false;
    }
  }

  std::atomic<int> open_{0};
};

// Set by setup_request when a request asked for more ranges than allowed (its ranges are
// dropped, so nothing is cut from the refusal), read by the pre-routing handler on the same
// thread.
thread_local std::size_t refused_ranges = 0;

}  // namespace

Status WebServerOptions::validate() const {
  if (host.empty()) return Status::failure("web.host must not be empty");
  if (port < 0 || port > 65535)
    return Status::failure("web.port must be in [0,65535], got " + std::to_string(port));
  if (max_body < 64) return Status::failure("web.max_body must be >= 64 bytes");
  if (max_text < 1 || max_text > max_body)
    return Status::failure("web.max_text must be in [1, max_body]");
  if (max_streams < 1) return Status::failure("web.max_streams must be >= 1");
  if (threads < max_streams + 4)
    return Status::failure(
        "web.threads must be >= max_streams + 4 (each event stream holds "
        "a thread), got " +
        std::to_string(threads));
  if (dialog_timeout_ms < 1) return Status::failure("web.dialog_timeout_ms must be >= 1");
  if (read_timeout_ms < 1) return Status::failure("web.read_timeout_ms must be >= 1");
  if (request_deadline_ms < 1) return Status::failure("web.request_deadline_ms must be >= 1");
  if (busy_deadline_ms < 1 || busy_deadline_ms > request_deadline_ms)
    return Status::failure("web.busy_deadline_ms must be in [1, request_deadline_ms]");
  if (max_connections < max_streams + 1 || max_connections >= threads)
    return Status::failure(
        "web.max_connections must be in [max_streams + 1, threads - 1] (room for the event "
        "streams and threads to spare), got " +
        std::to_string(max_connections));
  if (max_ranges < 1) return Status::failure("web.max_ranges must be >= 1");
  return ok_status();
}

struct WebServer::Impl {
  LiveSession& session;
  WebServerOptions options;
  BrowserCamera* camera = nullptr;  // `--camera browser`: POST /api/camera feeds it
  LimitedServer server;
  struct File {
    std::string content, type;
  };
  std::map<std::string, File> files;                     // "/index.html" -> its content
  std::map<std::string, std::set<std::string>> methods;  // path -> the methods it takes
  std::atomic<int> streams{0};
  std::atomic<bool> closing{false};
  std::atomic<bool> serving{false};
  int port = 0;

  Impl(LiveSession& s, WebServerOptions o, BrowserCamera* c)
      : session(s), options(std::move(o)), camera(c) {}

  Status load_page() {
    const auto folder = options.page.empty() ? data_file("web") : options.page;
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error))
      return Status::failure("the page folder " + folder.string() + " does not exist");
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream content;
      content << in.rdbuf();
      files["/" + entry.path().filename().string()] = {content.str(), mime_type(entry.path())};
    }
    if (!files.count("/index.html"))
      return Status::failure("the page folder " + folder.string() + " has no index.html");
    return ok_status();
  }

  void get(const std::string& path, httplib::Server::Handler handler) {
    methods[path] = {"GET", "HEAD"};
    server.Get(path, std::move(handler));
  }

  void routes() {
    for (const auto& [path, file] : files) {
      get(path, [this, path = path](const httplib::Request&, httplib::Response& res) {
        res.set_content(files.at(path).content, files.at(path).type);
      });
    }
    get("/", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(files.at("/index.html").content, files.at("/index.html").type);
    });
    get("/api/health", [this](const httplib::Request&, httplib::Response& res) {
      if (!camera) return send_json(res, session.health_json());
      json health = json::parse(session.health_json());
      health["camera"] = json::parse(camera->health_json());
      send_json(res, health.dump());
    });
    get("/api/scene", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, session.scene_json());
    });
    get("/api/assemblies", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, session.assemblies_json());
    });
    get("/api/guide", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, session.guide_json());
    });
    get("/api/person", [this](const httplib::Request&, httplib::Response& res) {
      const auto view = session.person_json();
      if (view.empty()) return send_error(res, 404, "no person-camera frame yet");
      send_json(res, view);
    });
    get("/api/person.jpg", [this](const httplib::Request&, httplib::Response& res) {
      const auto jpeg = session.person_jpeg();
      if (jpeg.empty()) return send_error(res, 404, "no person-camera frame yet");
      res.set_content(jpeg, "image/jpeg");
    });
    get("/api/table", [this](const httplib::Request&, httplib::Response& res) {
      const auto view = session.table_json();
      if (view.empty()) return send_error(res, 404, "no table-camera result yet");
      send_json(res, view);
    });
    get("/api/table.jpg", [this](const httplib::Request&, httplib::Response& res) {
      const auto jpeg = session.table_jpeg();
      if (jpeg.empty()) return send_error(res, 404, "no table image (only with --sim)");
      res.set_content(jpeg, "image/jpeg");
    });
    get("/api/events",
        [this](const httplib::Request& req, httplib::Response& res) { events(req, res); });
    methods["/api/dialog"] = {"POST"};
    server.Post("/api/dialog",
                [this](const httplib::Request& req, httplib::Response& res) { dialog(req, res); });
    if (!camera) return;
    methods["/api/camera"] = {"POST"};
    server.Post("/api/camera", [this](const httplib::Request& req, httplib::Response& res) {
      if (auto posted = camera->post(req.body); !posted)
        return send_error(res, 400, posted.error().message);
      send_json(res, camera->health_json());
    });
  }

  void dialog(const httplib::Request& req, httplib::Response& res) {
    // With a camera the server takes bodies of a frame's size; an utterance's stays max_body.
    if (req.body.size() > options.max_body)
      return send_error(
          res, 413,
          "the request body is larger than " + std::to_string(options.max_body) + " bytes");
    const json body = json::parse(req.body, nullptr, false);
    if (body.is_discarded())
      return send_error(res, 400, "the body is not JSON; send {\"text\":\"…\"}");
    if (!body.is_object() || !body.contains("text") || !body["text"].is_string())
      return send_error(res, 400, "the body must be a JSON object with a string \"text\"");
    const std::string text(trimmed(body["text"].get<std::string>()));
    if (text.empty()) return send_error(res, 400, "\"text\" is empty");
    if (text.size() > options.max_text)
      return send_error(res, 400,
                        "\"text\" is longer than " + std::to_string(options.max_text) + " bytes");
    auto reply = session.say(text, std::chrono::milliseconds(options.dialog_timeout_ms));
    if (!reply) return send_error(res, 503, reply.error().message);
    send_json(res, reply.value());
  }

  void events(const httplib::Request& req, httplib::Response& res) {
    long long after = -1;
    std::string resume;
    if (req.has_header("Last-Event-ID")) resume = req.get_header_value("Last-Event-ID");
    if (req.has_param("after")) resume = req.get_param_value("after");
    if (!resume.empty()) {
      const auto [end, ec] = std::from_chars(resume.data(), resume.data() + resume.size(), after);
      if (ec != std::errc() || end != resume.data() + resume.size() || after < 0)
        return send_error(
            res, 400,
            "after / Last-Event-ID must be a message number, got " + resume.substr(0, 40));
    }
    if (++streams > options.max_streams) {
      --streams;
      return send_error(res, 503,
                        "too many event streams (" + std::to_string(options.max_streams) + ")");
    }
    // A new client gets the scene at once and the messages from now on; a resuming one the
    // messages after the last it saw.
    auto last = std::make_shared<long long>(after >= 0 ? after : session.last_message_id());
    auto first = std::make_shared<bool>(after < 0);
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, last, first](size_t, httplib::DataSink& sink) {
          if (closing || session.stopping()) {
            sink.done();
            return true;
          }
          std::string out;
          if (*first) {
            *first = false;
            // The scene now, unless the session has not built one yet (a page that loaded
            // before the first packet gets it as the first message).
            const auto scene = session.scene_json();
            out =
                "retry: 1000\n" + (scene.empty() ? "\n" : "event: scene\ndata: " + scene + "\n\n");
          }
          const auto messages = session.messages_after(*last, std::chrono::milliseconds(500));
          for (const auto& m : messages) {
            out +=
                "id: " + std::to_string(m.id) + "\nevent: " + m.type + "\ndata: " + m.data + "\n\n";
            *last = m.id;
          }
          if (out.empty()) out = ": keep-alive\n\n";
          return sink.write(out.data(), out.size());
        },
        [this](bool) { --streams; });
  }

  void limits() {
    server.new_task_queue = [n = options.threads] {
      return new httplib::ThreadPool(static_cast<size_t>(n));
    };
    server.set_payload_max_length(
        camera ? std::max(options.max_body, camera->options().max_frame_bytes) : options.max_body);
    // Headers and body go out in two writes: without TCP_NODELAY, Nagle's algorithm and the
    // client's delayed ACK hold every keep-alive answer back ~40 ms.
    server.set_tcp_nodelay(true);
    server.limits.request_deadline_ms = options.request_deadline_ms;
    server.limits.busy_deadline_ms = options.busy_deadline_ms;
    server.limits.max_connections = options.max_connections;
    server.limits.read_timeout_ms = options.read_timeout_ms;
    // Ranges: a few per request (2 700 ranges of a small file made a 45.8 MB reply).
    server.setup_request = [max = options.max_ranges](httplib::Request& req) {
      refused_ranges = req.ranges.size() > max ? req.ranges.size() : 0;
      if (refused_ranges > 0) req.ranges.clear();
    };
    server.set_default_headers(
        {{"Cache-Control", "no-store"}, {"X-Content-Type-Options", "nosniff"}});
    // A known path with another method is a 405; an unknown path a 404 (error handler).
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (refused_ranges > 0) {
        send_error(res, 416,
                   "at most " + std::to_string(options.max_ranges) + " ranges per request, got " +
                       std::to_string(refused_ranges));
        refused_ranges = 0;
        return httplib::Server::HandlerResponse::Handled;
      }
      const auto it = methods.find(req.path);
      if (it == methods.end()) {
        send_error(res, 404, "no such path: " + req.path.substr(0, 200));
        return httplib::Server::HandlerResponse::Handled;
      }
      if (!it->second.count(req.method)) {
        std::string allowed;
        for (const auto& m : it->second) allowed += (allowed.empty() ? "" : ", ") + m;
        res.set_header("Allow", allowed);
        send_error(res, 405, req.path + " takes " + allowed + ", not " + req.method.substr(0, 20));
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    // httplib's own refusals (a malformed request, a body over the limit, …) say so in JSON.
    server.set_error_handler(httplib::Server::HandlerWithResponse(
        [this](const httplib::Request&, httplib::Response& res) {
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          std::string message = "bad request";
          switch (res.status) {
            case 400:
              message = "malformed request";
              break;
            case 404:
              message = "no such path";
              break;
            case 413:
              message =
                  "the request body is larger than " + std::to_string(options.max_body) + " bytes";
              break;
            case 414:
              message = "the request line is longer than 8192 bytes";
              break;
            case 416:
              message = "the Range header is malformed or asks for bytes the file lacks";
              break;
            default:
              message = "request refused (HTTP " + std::to_string(res.status) + ")";
          }
          res.set_content(error_json(message), "application/json");
          return httplib::Server::HandlerResponse::Handled;
        }));
    server.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
          send_error(res, 500, "internal error");
        });
  }
};

Result<WebServer> WebServer::create(LiveSession& session, WebServerOptions options,
                                    BrowserCamera* camera) {
  if (auto s = options.validate(); !s) return s.error();
  if (camera)
    if (auto s = camera->options().validate(); !s) return s.error();
  auto impl = std::make_unique<Impl>(session, std::move(options), camera);
  if (auto s = impl->load_page(); !s) return s.error();
  impl->limits();
  impl->routes();
  auto& o = impl->options;
  if (o.port == 0) {
    impl->port = impl->server.bind_to_any_port(o.host);
    if (impl->port < 0) return Result<WebServer>::failure("cannot listen on " + o.host);
  } else {
    if (!impl->server.bind_to_port(o.host, o.port))
      return Result<WebServer>::failure("cannot listen on " + o.host + ":" +
                                        std::to_string(o.port) +
                                        " (in use, or not an address "
                                        "of this machine)");
    impl->port = o.port;
  }
  return WebServer(std::move(impl));
}

WebServer::WebServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WebServer::WebServer(WebServer&&) noexcept = default;
WebServer& WebServer::operator=(WebServer&&) noexcept = default;
WebServer::~WebServer() {
  if (impl_) stop();
}

int WebServer::port() const { return impl_->port; }

std::string WebServer::url() const {
  return "http://" + impl_->options.host + ":" + std::to_string(impl_->port) + "/";
}

Status WebServer::serve() {
  impl_->serving = true;
  const bool listened = impl_->closing || impl_->server.listen_after_bind();
  impl_->serving = false;
  if (!listened && !impl_->closing)
    return Status::failure("the server stopped listening on " + url());
  return ok_status();
}

void WebServer::stop() {
  impl_->closing = true;
  if (!impl_->serving) return;  // serve() sees `closing` and returns at once
  // serve() may not be listening yet: wait until it is, then stop it.
  for (int i = 0; i < 2000 && impl_->serving && !impl_->server.is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  impl_->server.stop();
}

}  // namespace werkbank::web
