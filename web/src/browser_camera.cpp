// BrowserCamera (browser_camera.hpp): the frames a page posts, as a person-camera Source.
#include "werkbank/web/browser_camera.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

namespace werkbank::web {

Status BrowserCameraOptions::validate() const {
  if (max_queued < 1) return Status::failure("camera.max_queued must be >= 1");
  if (width < 16) return Status::failure("camera.width must be >= 16 pixels");
  if (!(fps > 0 && fps <= 60)) return Status::failure("camera.fps must be in (0, 60]");
  if (max_frame_bytes < 1024) return Status::failure("camera.max_frame_bytes must be >= 1024");
  return ok_status();
}

struct BrowserCamera::State {
  using Clock = std::chrono::steady_clock;
  explicit State(BrowserCameraOptions o) : options(o) {}
  BrowserCameraOptions options;
  mutable std::mutex mutex;
  std::condition_variable changed;
  std::deque<pipeline::Image> queue;
  std::optional<Clock::time_point> first;  // the round's first frame
  long long generation = 0;                // the round whose source takes the frames
  bool closed = false;
  long long received = 0, taken = 0, dropped = 0;
  int last_width = 0, last_height = 0;
};

namespace {

class BrowserCameraSource final : public pipeline::Source {
 public:
  BrowserCameraSource(std::shared_ptr<BrowserCamera::State> state, long long generation)
      : state_(std::move(state)), generation_(generation) {}
  std::string name() const override { return "the browser's camera"; }
  pipeline::StreamType stream() const override { return pipeline::StreamType::image; }
  std::optional<pipeline::Packet> next() override {
    std::unique_lock lock(state_->mutex);
    state_->changed.wait(lock, [this] {
      return state_->closed || state_->generation != generation_ || !state_->queue.empty();
    });
    if (state_->closed || state_->generation != generation_) return std::nullopt;
    pipeline::Image image = std::move(state_->queue.front());
    state_->queue.pop_front();
    ++state_->taken;
    return pipeline::Packet{std::move(image)};
  }

 private:
  std::shared_ptr<BrowserCamera::State> state_;
  long long generation_;
};

}  // namespace

BrowserCamera::BrowserCamera(BrowserCameraOptions options)
    : state_(std::make_shared<State>(options)) {}

BrowserCamera::~BrowserCamera() { close(); }

Status BrowserCamera::post(std::string_view bytes) {
  if (bytes.size() > state_->options.max_frame_bytes)
    return Status::failure("the frame has " + std::to_string(bytes.size()) +
                           " bytes, more than camera.max_frame_bytes " +
                           std::to_string(state_->options.max_frame_bytes));
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1,
                        const_cast<char*>(bytes.data()));
  cv::Mat bgr = bytes.empty() ? cv::Mat() : cv::imdecode(encoded, cv::IMREAD_COLOR);
  if (bgr.empty())
    return Status::failure("the body (" + std::to_string(bytes.size()) +
                           " bytes) is not an image; send one JPEG frame of the camera");
  const auto now = State::Clock::now();
  {
    std::lock_guard lock(state_->mutex);
    if (state_->closed) return Status::failure("the camera is closed (the server is stopping)");
    if (!state_->first) state_->first = now;
    pipeline::Image image;
    image.t = std::chrono::duration<double>(now - *state_->first).count();
    image.name = std::to_string(state_->received);
    image.bgr = std::move(bgr);
    state_->last_width = image.bgr.cols;
    state_->last_height = image.bgr.rows;
    ++state_->received;
    state_->queue.push_back(std::move(image));
    while (static_cast<int>(state_->queue.size()) > state_->options.max_queued) {
      state_->queue.pop_front();
      ++state_->dropped;
    }
  }
  state_->changed.notify_all();
  return ok_status();
}

std::unique_ptr<pipeline::Source> BrowserCamera::source() {
  long long generation = 0;
  {
    std::lock_guard lock(state_->mutex);
    generation = ++state_->generation;
    state_->queue.clear();
    state_->first.reset();
  }
  state_->changed.notify_all();
  return std::make_unique<BrowserCameraSource>(state_, generation);
}

void BrowserCamera::close() {
  {
    std::lock_guard lock(state_->mutex);
    state_->closed = true;
  }
  state_->changed.notify_all();
}

const BrowserCameraOptions& BrowserCamera::options() const { return state_->options; }

std::string BrowserCamera::health_json() const {
  std::lock_guard lock(state_->mutex);
  return nlohmann::json{{"width", state_->options.width},    {"fps", state_->options.fps},
                        {"received", state_->received},      {"taken", state_->taken},
                        {"dropped", state_->dropped},        {"last_width", state_->last_width},
                        {"last_height", state_->last_height}}
      .dump();
}

}  // namespace werkbank::web
