// The browser's camera (web/browser_camera.hpp): frames posted as JPEG become the person
// camera's images, the oldest dropped when the chain falls behind, close() ends the round; and
// POST /api/camera on a served session: the person view of the frames posted, a body that is no
// image refused, an utterance still limited to max_body.
#include "werkbank/web/browser_camera.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "werkbank/web/server.hpp"

namespace werkbank::web {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

std::string jpeg_of(int width, int height, int grey) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(grey, grey, grey));
  cv::circle(image, {width / 2, height / 2}, height / 6, cv::Scalar(120, 150, 210), cv::FILLED);
  std::vector<uchar> bytes;
  cv::imencode(".jpg", image, bytes);
  return {bytes.begin(), bytes.end()};
}

TEST(BrowserCamera, APostedFrameIsTheSourcesNextImage) {
  BrowserCamera camera({});
  auto source = camera.source();
  EXPECT_EQ(source->stream(), pipeline::StreamType::image);
  ASSERT_TRUE(camera.post(jpeg_of(320, 240, 40)).ok());
  ASSERT_TRUE(camera.post(jpeg_of(320, 240, 60)).ok());
  auto first = source->next();
  ASSERT_TRUE(first.has_value());
  const auto& image = std::get<pipeline::Image>(*first);
  EXPECT_EQ(image.bgr.cols, 320);
  EXPECT_EQ(image.bgr.rows, 240);
  EXPECT_EQ(image.t, 0.0);  // the round's clock starts at its first frame
  EXPECT_EQ(image.name, "0");
  const auto second = std::get<pipeline::Image>(*source->next());
  EXPECT_GT(second.t, 0.0);
  EXPECT_EQ(second.name, "1");
  const json health = json::parse(camera.health_json());
  EXPECT_EQ(health["received"], 2);
  EXPECT_EQ(health["taken"], 2);
  EXPECT_EQ(health["dropped"], 0);
  EXPECT_EQ(health["width"], 427);
}

TEST(BrowserCamera, BytesThatAreNoImageAreRefused) {
  BrowserCamera camera({});
  const auto refused = camera.post("{\"text\":\"hello\"}");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "the body (16 bytes) is not an image; send one JPEG frame of the camera");
  EXPECT_FALSE(camera.post("").ok());
  EXPECT_EQ(json::parse(camera.health_json())["received"], 0);
}

TEST(BrowserCamera, TheOldestFramesAreDroppedAndCloseEndsTheRound) {
  BrowserCameraOptions options;
  options.max_queued = 2;
  BrowserCamera camera(options);
  auto source = camera.source();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(camera.post(jpeg_of(64, 48, 10 * i)).ok());
  EXPECT_EQ(std::get<pipeline::Image>(*source->next()).name, "3");  // 0, 1, 2 dropped
  EXPECT_EQ(std::get<pipeline::Image>(*source->next()).name, "4");
  EXPECT_EQ(json::parse(camera.health_json())["dropped"], 3);
  // A waiting next() ends when the camera closes.
  std::thread closer([&camera] {
    std::this_thread::sleep_for(20ms);
    camera.close();
  });
  EXPECT_FALSE(source->next().has_value());
  closer.join();
  EXPECT_FALSE(camera.post(jpeg_of(64, 48, 0)).ok());
}

TEST(BrowserCamera, ANewRoundsSourceTakesTheFramesFromThen) {
  BrowserCamera camera({});
  auto first = camera.source();
  ASSERT_TRUE(camera.post(jpeg_of(64, 48, 0)).ok());
  auto second = camera.source();  // the earlier round's queued frame is dropped
  std::thread poster([&camera] {
    std::this_thread::sleep_for(20ms);
    (void)camera.post(jpeg_of(80, 60, 0));
  });
  const auto image = std::get<pipeline::Image>(*second->next());
  poster.join();
  EXPECT_EQ(image.bgr.cols, 80);
  EXPECT_EQ(image.t, 0.0);
  EXPECT_FALSE(first->next().has_value());  // an earlier round's source has ended
}

TEST(BrowserCameraApi, PostedFramesGoThroughThePersonCamerasChain) {
  BrowserCamera camera({});
  LiveSessionOptions live_options;
  live_options.speed = 0;
  LiveSession live(
      [&camera](int) -> Result<pipeline::Workbench> {
        pipeline::WorkbenchOptions o;
        o.stages.person_until = pipeline::StreamType::hands;
        o.stages.symbolic = false;
        auto bench = pipeline::Workbench::create(o);
        if (!bench) return bench.error();
        bench.value().add_source(camera.source());
        return std::move(bench).value();
      },
      nullptr, live_options);
  WebServerOptions options;
  options.port = 0;
  auto server = WebServer::create(live, options, &camera);
  ASSERT_TRUE(server.ok()) << server.error().message;
  live.start();
  std::thread serving([&server] { (void)server.value().serve(); });
  httplib::Client client("127.0.0.1", server.value().port());
  client.set_read_timeout(5, 0);

  const json health = json::parse(client.Get("/api/health")->body);
  EXPECT_EQ(health["camera"]["width"], 427);
  EXPECT_EQ(health["camera"]["fps"], 12.5);
  // Frames larger than max_body (16 KB) are taken; an utterance of that size is not.
  const std::string frame = jpeg_of(427, 240, 200);
  for (int i = 0; i < 3; ++i) {
    const auto posted = client.Post("/api/camera", frame, "image/jpeg");
    ASSERT_TRUE(posted);
    EXPECT_EQ(posted->status, 200) << posted->body;
    EXPECT_EQ(json::parse(posted->body)["received"], i + 1);
    std::this_thread::sleep_for(100ms);  // a person view per frame (person_interval 80 ms)
  }
  const auto refused = client.Post("/api/camera", "not a picture", "image/jpeg");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 400);
  EXPECT_EQ(json::parse(refused->body)["error"],
            "the body (13 bytes) is not an image; send one JPEG frame of the camera");
  const auto long_text = client.Post("/api/dialog", json{{"text", std::string(20000, 'a')}}.dump(),
                                     "application/json");
  ASSERT_TRUE(long_text);
  EXPECT_EQ(long_text->status, 413);

  // The view of a frame is built before the next one is taken: the second frame's, at least.
  json person;
  for (int i = 0; i < 400 && (person.is_null() || person["t"] == 0.0); ++i) {
    std::this_thread::sleep_for(10ms);
    if (const auto view = live.person_json(); !view.empty()) person = json::parse(view);
  }
  ASSERT_FALSE(person.is_null()) << "no person view of the frames posted";
  EXPECT_EQ(person["width"], 427);
  EXPECT_EQ(person["height"], 240);
  EXPECT_GT(person["t"].get<double>(), 0.05);
  EXPECT_EQ(json::parse(camera.health_json())["taken"], 3);
  camera.close();
  server.value().stop();
  serving.join();
  live.stop();
}

TEST(BrowserCameraApi, WithoutACameraThePathIsUnknown) {
  LiveSession live([](int) { return pipeline::Workbench::create({}); }, nullptr, {});
  WebServerOptions options;
  options.port = 0;
  auto server = WebServer::create(live, options);
  ASSERT_TRUE(server.ok());
  std::thread serving([&server] { (void)server.value().serve(); });
  httplib::Client client("127.0.0.1", server.value().port());
  const auto posted = client.Post("/api/camera", jpeg_of(64, 48, 0), "image/jpeg");
  ASSERT_TRUE(posted);
  EXPECT_EQ(posted->status, 404);
  EXPECT_FALSE(json::parse(client.Get("/api/health")->body).contains("camera"));
  server.value().stop();
  serving.join();
}

}  // namespace
}  // namespace werkbank::web
