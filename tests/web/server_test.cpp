// The web view's JSON API against a real server on a free port (web/server.hpp), run on a
// scripted session without pacing: the scene, the dialog, the assemblies, the event stream,
// every documented error as JSON, and 1000 malformed and oversized requests after which the
// server still answers /api/health.
#include "werkbank/web/server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/store.hpp"

namespace werkbank::web {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;

reasoning::Observation table(double t, std::vector<reasoning::TableObject> objects) {
  reasoning::Observation o;
  o.t = t;
  o.stream = reasoning::StreamKind::table;
  o.table = {t, std::move(objects)};
  return o;
}

reasoning::TableObject part(std::string colour, std::string type, double x, double y) {
  reasoning::TableObject o;
  o.colour = std::move(colour);
  o.type = std::move(type);
  o.position = {x, y};
  return o;
}

// A red bolt and a bar on the table; then the bolt is gone: the left hand picked it.
std::vector<pipeline::Packet> picking_session() {
  const auto bolt = part("red", "round-bolt", 100, 100);
  const auto bar = part("wood", "bar3", 220, 100);
  return {table(0.0, {bolt, bar}), table(0.1, {bolt, bar}), table(0.2, {bar}), table(0.3, {bar})};
}

// A live session on `packets` (no pacing) from `scene_file` ("" = an empty table), served on
// a free port of 127.0.0.1 until the test ends.
class Served {
 public:
  // `prepare` sees the session and its store before the session starts (a plan to guide
  // along, an opening utterance).
  using Prepare = std::function<void(LiveSession&, assembly::InMemoryAssemblyStore&)>;
  explicit Served(std::vector<pipeline::Packet> packets, fs::path scene_file = {},
                  WebServerOptions options = {}, Prepare prepare = {})
      : live_(
            [packets, scene_file](int) -> Result<pipeline::Workbench> {
              pipeline::WorkbenchOptions o;
              o.memory = reasoning::PartMemoryOptions::unfiltered();
              o.scene = scene_file;
              auto bench = pipeline::Workbench::create(o);
              if (!bench) return bench.error();
              bench.value().add_source(pipeline::GeneratorSource::of(
                  "scripted", pipeline::StreamType::observations, packets));
              return std::move(bench).value();
            },
            &store_, live_options()) {
    options.port = 0;
    auto server = WebServer::create(live_, options);
    EXPECT_TRUE(server.ok()) << (server.ok() ? "" : server.error().message);
    server_.emplace(std::move(server).value());
    if (prepare) prepare(live_, store_);
    live_.start();
    thread_ = std::thread([this] { (void)server_->serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    client_->set_read_timeout(5, 0);
    // The scripted session runs at once; wait until its round is done.
    for (int i = 0; i < 500; ++i) {
      if (json::parse(live_.health_json())["done"].get<bool>()) break;
      std::this_thread::sleep_for(5ms);
    }
  }
  ~Served() {
    server_->stop();
    thread_.join();
    live_.stop();
  }
  httplib::Client& client() { return *client_; }
  int port() const { return server_->port(); }

 private:
  static LiveSessionOptions live_options() {
    LiveSessionOptions o;
    o.speed = 0;
    return o;
  }
  assembly::InMemoryAssemblyStore store_;
  LiveSession live_;
  std::optional<WebServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

json body_of(const httplib::Result& r) {
  EXPECT_TRUE(r) << "no response";
  if (!r) return nullptr;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << r->body;
  return json::parse(r->body, nullptr, false);
}

TEST(WebApi, HealthSceneAndThePickTheSessionShowed) {
  Served served(picking_session());
  const auto health = body_of(served.client().Get("/api/health"));
  EXPECT_EQ(health["status"], "ok");
  EXPECT_EQ(health["round"], 1);
  EXPECT_EQ(health["done"], true);
  EXPECT_EQ(health["packets"], 4);

  const auto r = served.client().Get("/api/scene");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const auto view = body_of(r);
  EXPECT_EQ(view["scene"]["hands"]["left"]["part"], "red-round-bolt#1");
  EXPECT_TRUE(view["scene"]["hands"]["right"].is_null());
  ASSERT_EQ(view["scene"]["table"].size(), 1u);
  EXPECT_EQ(view["scene"]["table"][0]["part"], "wood-bar3");
  ASSERT_EQ(view["scene"]["history"].size(), 3u);  // new, new, pick
  EXPECT_EQ(view["scene"]["history"][2]["event"], "pick");
  EXPECT_EQ(view["observations"], 4);
  EXPECT_EQ(view["transcript"].size(), 0u);

  const auto table_view = body_of(served.client().Get("/api/table"));
  ASSERT_EQ(table_view["objects"].size(), 1u);
  EXPECT_EQ(table_view["objects"][0]["label"], "wood-bar3");
  // No person camera in this session.
  const auto person = served.client().Get("/api/person");
  ASSERT_TRUE(person);
  EXPECT_EQ(person->status, 404);
  EXPECT_EQ(body_of(person)["error"], "no person-camera frame yet");
}

TEST(WebApi, TheDialogAnswersOnTheLiveSceneAndTheTranscriptKeepsIt) {
  Served served(picking_session());
  const auto r = served.client().Post("/api/dialog", R"({"text":"what is in my left hand?"})",
                                      "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto reply = body_of(r);
  EXPECT_EQ(reply["input"], "what is in my left hand?");
  EXPECT_EQ(reply["act"], "answer");
  const std::string text = reply["reply"];
  EXPECT_NE(text.find("red"), std::string::npos) << text;
  EXPECT_NE(text.find("bolt"), std::string::npos) << text;
  EXPECT_EQ(reply["hands"]["left"]["part"], "red-round-bolt#1");
  const auto view = body_of(served.client().Get("/api/scene"));
  ASSERT_EQ(view["transcript"].size(), 1u);
  EXPECT_EQ(view["transcript"][0]["text"], "what is in my left hand?");
  EXPECT_EQ(view["transcript"][0]["reply"], text);
}

TEST(WebApi, GuidedModeShowsThePlanWithTheStepDue) {
  // The propeller's plan; the person asks to be guided at t = 0.1, then picks the bolt.
  Served served(
      picking_session(), {}, {}, [](LiveSession& live, assembly::InMemoryAssemblyStore& store) {
        store.add("propeller",
                  assembly::parse_assembly("(red-round-bolt wood-bar3 yellow-cube)").value());
        ASSERT_TRUE(store.add_plan("propeller",
                                   "pick red-round-bolt\npick wood-bar3\nput\n"
                                   "pick yellow-cube\nscrew\nplace\n"));
        live.opening([](int round) -> std::optional<Opening> {
          if (round != 1) return std::nullopt;
          return Opening{0.1, "let's build the propeller"};
        });
      });
  const auto guide = body_of(served.client().Get("/api/guide"));
  ASSERT_TRUE(guide.is_object()) << guide.dump();
  EXPECT_EQ(guide["name"], "propeller");
  ASSERT_EQ(guide["steps"].size(), 6u);
  EXPECT_EQ(guide["steps"][0]["step"], "pick");
  EXPECT_EQ(guide["steps"][0]["argument"], "red-round-bolt");
  EXPECT_EQ(guide["steps"][1]["said"], "pick up a three-hole bar");
  EXPECT_EQ(guide["current"], 1);  // the bolt was picked: step 2 is due
  EXPECT_EQ(guide["mistake"], "");
  const auto scene = body_of(served.client().Get("/api/scene"));
  EXPECT_EQ(scene["guide"], guide);
  // The opening and the guide's feedback on the pick are in the transcript.
  ASSERT_EQ(scene["transcript"].size(), 2u) << scene["transcript"].dump();
  EXPECT_EQ(scene["transcript"][0]["text"], "let's build the propeller");
  EXPECT_EQ(scene["transcript"][0]["t"], 0.1);
  EXPECT_EQ(scene["transcript"][1]["reply"], "Good. Step 2 of 6: pick up a three-hole bar.");
}

TEST(WebApi, WithoutAPlanTheGuideIsNull) {
  Served served(picking_session());
  const auto r = served.client().Get("/api/guide");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->body, "null");
}

TEST(WebApi, AssembliesOfTheSceneComeWithTheirPictures) {
  const auto dir = fs::path(testing::TempDir()) / ("werkbank_web_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const auto scene = dir / "scene.json";
  std::ofstream(scene) << R"x({"t":0,"table":[{"id":"a1","assembly":)x"
                          R"x("(red-round-bolt#1 wood-bar3#2 yellow-cube#3)","x":400,"y":200}],)x"
                          R"x("hands":{"left":null,"right":null}})x";
  Served served({}, scene);
  const auto answer = body_of(served.client().Get("/api/assemblies"));
  ASSERT_EQ(answer["assemblies"].size(), 1u) << answer.dump();
  const auto& a = answer["assemblies"][0];
  EXPECT_EQ(a["id"], "a1");
  EXPECT_EQ(a["where"], "table");
  EXPECT_EQ(a["complete"], true);
  EXPECT_EQ(a["parts"], 3);
  EXPECT_EQ(a["liaison"], json::array({"red-round-bolt#1 - wood-bar3#2 - yellow-cube#3"}));
  EXPECT_EQ(a["svg"].get<std::string>().rfind("<svg", 0), 0u);
  fs::remove_all(dir);
}

TEST(WebApi, ThePageAndItsFilesAreServed) {
  Served served(picking_session());
  const auto page = served.client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("<script src=\"/app.js\">"), std::string::npos);
  const auto script = served.client().Get("/app.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
}

TEST(WebApi, EveryErrorIsJsonWithItsStatus) {
  WebServerOptions options;
  options.max_body = 1024;
  options.max_text = 100;
  Served served(picking_session(), {}, options);
  auto& c = served.client();
  const auto expect_error = [](const httplib::Result& r, int status, const std::string& part) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    const auto body = json::parse(r->body, nullptr, false);
    ASSERT_TRUE(body.is_object()) << r->body;
    const std::string message = body.value("error", "");
    EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  expect_error(c.Post("/api/dialog", "not json", "application/json"), 400, "not JSON");
  expect_error(c.Post("/api/dialog", R"(["text"])", "application/json"), 400, "string \"text\"");
  expect_error(c.Post("/api/dialog", R"({"text":5})", "application/json"), 400, "string \"text\"");
  expect_error(c.Post("/api/dialog", R"({"text":"  "})", "application/json"), 400, "empty");
  expect_error(
      c.Post("/api/dialog", json{{"text", std::string(101, 'a')}}.dump(), "application/json"), 400,
      "longer than 100 bytes");
  expect_error(
      c.Post("/api/dialog", json{{"text", std::string(2000, 'a')}}.dump(), "application/json"), 413,
      "larger than 1024 bytes");
  expect_error(c.Get("/api/nothing"), 404, "no such path: /api/nothing");
  expect_error(c.Get("/../etc/passwd"), 404, "no such path");
  expect_error(c.Delete("/api/scene"), 405, "/api/scene takes GET, HEAD, not DELETE");
  expect_error(c.Post("/api/scene", "{}", "application/json"), 405, "not POST");
  expect_error(c.Get("/api/dialog"), 405, "takes POST");
  expect_error(c.Get("/api/events?after=abc"), 400, "message number");
  const auto r = c.Delete("/api/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->get_header_value("Allow"), "GET, HEAD");
}

TEST(WebApi, TheEventStreamNumbersItsMessagesAndResumesAfterOne) {
  Served served(picking_session());
  std::string received;
  httplib::Client c("127.0.0.1", served.port());
  c.set_read_timeout(5, 0);
  // From the beginning: the round's reset, the events of the session, the views.
  c.Get("/api/events?after=0", [&](const char* data, size_t length) {
    received.append(data, length);
    return received.find("\"done\":true") == std::string::npos;  // until the round's end
  });
  EXPECT_EQ(received.rfind("id: 1\nevent: reset\ndata: {\"round\":1}\n\n", 0), 0u)
      << received.substr(0, 200);
  EXPECT_NE(received.find("event: scene\ndata: {"), std::string::npos);
  EXPECT_NE(received.find("event: table\ndata: {"), std::string::npos);
  EXPECT_NE(received.find("event: event\ndata: {\"event\":\"pick\""), std::string::npos)
      << received;
  // Resuming after message 1 starts at message 2.
  std::string resumed;
  c.Get("/api/events", {{"Last-Event-ID", "1"}}, [&](const char* data, size_t length) {
    resumed.append(data, length);
    return resumed.size() < 10;
  });
  EXPECT_EQ(resumed.rfind("id: 2\n", 0), 0u) << resumed.substr(0, 100);
}

// One raw request on a fresh connection; the status code of the answer, 0 for none. A request
// `cut` short is followed by the end of the client's side (the server sees the end at once
// instead of waiting for its read timeout).
int raw_request(int port, const std::string& bytes, bool cut) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  if (s < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{2, 0};
  setsockopt(s, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  if (connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(s);
    return -1;
  }
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const auto n = send(s, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close early (an oversized request)
    sent += static_cast<std::size_t>(n);
  }
  if (cut) shutdown(s, SHUT_WR);
  // The status line is enough (the server keeps a connection open after a 4xx); a request
  // that never completes is dropped by the server after its read timeout.
  std::string answer;
  char buffer[4096];
  while (answer.find("\r\n") == std::string::npos) {
    const auto n = recv(s, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  close(s);
  if (answer.rfind("HTTP/1.1 ", 0) != 0 || answer.size() < 12) return 0;
  return std::stoi(answer.substr(9, 3));
}

struct RawRequest {
  std::string bytes;
  bool cut = false;
};

// Malformed and oversized requests of many kinds, `n` of them (seeded): every kind once,
// then at random cut short or with one byte replaced.
std::vector<RawRequest> malformed_requests(int n) {
  std::mt19937 rng(16);
  const std::string big(20000, 'x');
  const std::vector<std::string> kinds = {
      "garbage\r\n\r\n",
      "GET\r\n\r\n",
      "GET / HTTP/9.9\r\n\r\n",
      "GET /" + std::string(9000, 'a') + " HTTP/1.1\r\nHost: x\r\n\r\n",
      "GET /api/scene HTTP/1.1\r\nHost: x\r\nX-Big: " + big + "\r\n\r\n",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 100000000\r\n\r\n{",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: abc\r\n\r\n",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: " + std::to_string(big.size() + 11) +
          "\r\n\r\n{\"text\":\"" + big + "\"}",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\nabc\r\n",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n" +
          std::string("4000\r\n") + std::string(0x4000, 'y') + "\r\n0\r\n\r\n",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 9\r\n\r\n{\"text\":}",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 14\r\n\r\n{\"text\":\"\xff\xfe\"}",
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 2000\r\n\r\n" +
          std::string(1000, '[') + std::string(1000, ']'),
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 12\r\n\r\n{\"text\":[1]}",
      "GET /api/events?after=-3 HTTP/1.1\r\nHost: x\r\n\r\n",
      "GET /api/events?after=99999999999999999999999 HTTP/1.1\r\nHost: x\r\n\r\n",
      "BREW /api/scene HTTP/1.1\r\nHost: x\r\n\r\n",
      "DELETE /api/health HTTP/1.1\r\nHost: x\r\n\r\n",
      "GET /%00%ff/../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n",
      std::string("\0\1\2\3\4 GET\r\n\r\n", 12),
      "POST /api/dialog HTTP/1.1\r\nHost: x\r\nContent-Length: 17\r\n\r\n{\"text\":\"\\ud800\"}",
  };
  std::vector<RawRequest> requests;
  for (int i = 0; i < n; ++i) {
    RawRequest r{kinds[static_cast<std::size_t>(i) % kinds.size()]};
    if (i >= static_cast<int>(kinds.size())) {
      std::uniform_int_distribution<std::size_t> at(0, r.bytes.size() - 1);
      if (rng() % 2 == 0) {
        r.bytes.resize(at(rng));
        r.cut = true;
      } else {
        r.bytes[at(rng)] = static_cast<char>(rng() % 256);
      }
    }
    requests.push_back(std::move(r));
  }
  return requests;
}

TEST(WebApi, AThousandMalformedRequestsLeaveTheServerAnswering) {
  WebServerOptions options;
  options.read_timeout_ms = 100;  // an incomplete request is dropped after 0.1 s
  Served served(picking_session(), {}, options);
  const auto requests = malformed_requests(1000);
  std::vector<int> statuses(requests.size(), 0);
  std::vector<std::thread> threads;
  constexpr int kThreads = 16;
  for (int k = 0; k < kThreads; ++k)
    threads.emplace_back([&, k] {
      for (std::size_t i = static_cast<std::size_t>(k); i < requests.size(); i += kThreads)
        statuses[i] = raw_request(served.port(), requests[i].bytes, requests[i].cut);
    });
  for (auto& t : threads) t.join();
  int refused = 0, server_errors = 0, unanswered = 0;
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    if (statuses[i] >= 400 && statuses[i] < 500) ++refused;
    if (statuses[i] >= 500) ++server_errors;
    if (statuses[i] <= 0) ++unanswered;
  }
  // The first pass of every kind is refused with a 4xx (none is a valid request).
  for (std::size_t i = 0; i < 22; ++i)
    EXPECT_TRUE((statuses[i] >= 400 && statuses[i] < 500) || statuses[i] == 0)
        << "request kind " << i << " got " << statuses[i];
  std::cout << requests.size() << " malformed requests: " << refused << " refused with a 4xx, "
            << unanswered << " dropped unanswered, " << server_errors << " 5xx\n";
  EXPECT_EQ(server_errors, 0);
  // 516 of the 1000 when written; a cut request may race the end of the connection.
  EXPECT_GT(refused, 450) << unanswered << " unanswered";
  for (std::size_t i = 0; i < statuses.size(); ++i)
    EXPECT_LT(statuses[i], 500) << "request " << i << ": " << requests[i].bytes.substr(0, 80);
  const auto health = served.client().Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(body_of(health)["status"], "ok");
  const auto reply = served.client().Post("/api/dialog", R"({"text":"what is in my left hand?"})",
                                          "application/json");
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->status, 200);
}

// Issue 33: `Range: bytes=0-,0-,…` (2 700 ranges in 8 KB) made a 45.8 MB reply of app.js, and
// 64 of them at once took the server to 3.56 GB. At most max_ranges ranges now, else a 416.
TEST(WebLimits, ARequestGetsAFewRangesAtMost) {
  Served served(picking_session());
  std::string many = "bytes=0-";
  for (int i = 1; i < 2700; ++i) many += ",0-";
  const auto refused = served.client().Get("/app.js", {{"Range", many}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 416);
  EXPECT_EQ(body_of(refused)["error"], "at most 4 ranges per request, got 2700");
  const auto few = served.client().Get("/app.js", {{"Range", "bytes=0-9,20-29"}});
  ASSERT_TRUE(few);
  EXPECT_EQ(few->status, 206);
  EXPECT_LT(few->body.size(), 1000u);
  const auto one = served.client().Get("/index.html", {{"Range", "bytes=0-14"}});
  ASSERT_TRUE(one);
  EXPECT_EQ(one->status, 206);
  EXPECT_EQ(one->body, "<!DOCTYPE html>");
}

long resident_kilobytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(WebLimits, MemoryGoesBackAfterABurstOfRangeRequests) {
  Served served(picking_session());
  std::string many = "bytes=0-";
  for (int i = 1; i < 2700; ++i) many += ",0-";
  const long before = resident_kilobytes();
  std::vector<std::thread> clients;
  std::atomic<int> refused{0};
  for (int k = 0; k < 64; ++k)
    clients.emplace_back([&] {
      httplib::Client c("127.0.0.1", served.port());
      for (int i = 0; i < 4; ++i) {
        const auto r = c.Get("/app.js", {{"Range", many}});
        if (r && r->status == 416) ++refused;
      }
    });
  for (auto& c : clients) c.join();
  std::this_thread::sleep_for(200ms);
  const long after = resident_kilobytes();
  EXPECT_GE(refused, 200);  // beyond max_connections a connection serves one request
  // The burst used to leave 700-860 MB behind.
  EXPECT_LT(after - before, 64 * 1024) << before << " kB before, " << after << " kB after";
  std::cout << "resident: " << before << " kB before 256 requests of 2 700 ranges, " << after
            << " kB after\n";
}

// 80 clients that sent a header line every 2 s made /api/health time out for 8 s. Now 200 of
// them: each is dropped at its request deadline (or at once, beyond max_connections), and
// health checks keep their answers coming.
TEST(WebLimits, HealthAnswersWhileTwoHundredClientsTrickleTheirHeaders) {
  WebServerOptions options;
  options.request_deadline_ms = 1500;
  Served served(picking_session(), {}, options);
  std::atomic<bool> stop{false};
  std::atomic<int> dropped{0};
  std::vector<std::thread> slow;
  for (int k = 0; k < 200; ++k)
    slow.emplace_back([&] {
      const int s = socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in address{};
      address.sin_family = AF_INET;
      address.sin_port = htons(static_cast<uint16_t>(served.port()));
      address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      if (connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
        std::string line = "GET /api/health HTTP/1.1\r\n";
        for (int i = 0; !stop && i < 40; ++i) {
          if (send(s, line.data(), line.size(), MSG_NOSIGNAL) <= 0) {
            ++dropped;
            break;
          }
          line = "X-Slow-" + std::to_string(i) + ": 1\r\n";
          std::this_thread::sleep_for(250ms);
        }
      }
      close(s);
    });
  std::this_thread::sleep_for(300ms);
  int answered = 0;
  double slowest = 0;
  for (int i = 0; i < 10; ++i) {
    httplib::Client c("127.0.0.1", served.port());
    c.set_read_timeout(5, 0);
    const auto start = std::chrono::steady_clock::now();
    const auto r = c.Get("/api/health");
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slowest = std::max(slowest, s);
    if (r && r->status == 200) ++answered;
    std::this_thread::sleep_for(200ms);
  }
  stop = true;
  for (auto& t : slow) t.join();
  EXPECT_EQ(answered, 10);
  EXPECT_LT(slowest, 2.0);
}

}  // namespace
}  // namespace werkbank::web
