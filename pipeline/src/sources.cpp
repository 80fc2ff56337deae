// Sources of the Workbench (sources.hpp).
#include "werkbank/pipeline/sources.hpp"

#include <algorithm>
#include <cctype>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/sim/session_generator.hpp"

namespace werkbank::pipeline {

namespace fs = std::filesystem;

double time_of(const Packet& packet) {
  return std::visit([](const auto& p) { return p.t; }, packet);
}

StreamType stream_of(const Packet& packet) {
  switch (packet.index()) {
    case 0:
      return StreamType::image;
    case 1:
      return StreamType::regions;
    case 2:
      return StreamType::hands;
    default:
      return StreamType::observations;
  }
}

// --- JSON Lines -------------------------------------------------------------------------

struct JsonLinesSource::Impl {
  core::Input input;
  core::JsonLinesReader reader;
  size_t reported = 0;
  explicit Impl(core::Input in) : input(std::move(in)), reader(input.stream(), input.name()) {}
};

JsonLinesSource::JsonLinesSource(std::unique_ptr<Impl> impl, StreamType stream)
    : impl_(std::move(impl)), stream_(stream) {}
JsonLinesSource::~JsonLinesSource() = default;

Result<std::unique_ptr<JsonLinesSource>> JsonLinesSource::open(const std::string& path,
                                                               StreamType stream) {
  using Opened = Result<std::unique_ptr<JsonLinesSource>>;
  if (stream == StreamType::image || stream == StreamType::events)
    return Opened::failure("a JSON Lines source delivers regions, hands or observations, not " +
                           std::string(to_string(stream)));
  auto input = core::Input::open(path);
  if (!input) return input.error();
  // Impl holds a reader on the Input's stream: built in place, never moved.
  auto impl = std::make_unique<Impl>(std::move(input).value());
  return std::unique_ptr<JsonLinesSource>(new JsonLinesSource(std::move(impl), stream));
}

std::string JsonLinesSource::name() const { return impl_->reader.source(); }

std::optional<Packet> JsonLinesSource::next() {
  std::string line;
  while (impl_->reader.next(line)) {
    switch (stream_) {
      case StreamType::regions: {
        auto r = parse_regions_line(line);
        if (r) return Packet(std::move(r).value());
        impl_->reader.report(r.error().message);
        break;
      }
      case StreamType::hands: {
        auto h = parse_image_hands_line(line);
        if (h) return Packet(std::move(h).value());
        impl_->reader.report(h.error().message);
        break;
      }
      default: {
        auto o = reasoning::parse_observation_line(line);
        if (o) {
          auto observation = std::move(o).value();
          observation.line = impl_->reader.line_number();
          return Packet(std::move(observation));
        }
        impl_->reader.report(o.error().message);
        break;
      }
    }
  }
  return std::nullopt;
}

std::vector<std::string> JsonLinesSource::take_problems() {
  std::vector<std::string> out;
  const auto& all = impl_->reader.problems().list();
  for (; impl_->reported < all.size(); ++impl_->reported)
    out.push_back(all[impl_->reported].message());
  return out;
}

// --- video, image folders, cameras ------------------------------------------------------

namespace {

bool is_image_file(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == ".jpg" || e == ".jpeg" || e == ".png" || e == ".bmp" || e == ".ppm" || e == ".tif" ||
         e == ".tiff";
}

}  // namespace

struct VideoSource::Impl {
  std::string spec;
  std::vector<fs::path> files;
  std::unique_ptr<cv::VideoCapture> capture;
  bool camera = false;
  double fps = 25.0;
  int index = 0;
  std::vector<std::string> problems;
};

VideoSource::VideoSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoSource::~VideoSource() = default;

Result<std::unique_ptr<VideoSource>> VideoSource::open(const std::string& spec) {
  using Opened = Result<std::unique_ptr<VideoSource>>;
  auto s = std::make_unique<Impl>();
  s->spec = spec;
  const bool digits = !spec.empty() && std::all_of(spec.begin(), spec.end(),
                                                   [](unsigned char c) { return std::isdigit(c); });
  if (digits && !fs::exists(spec)) {
    s->capture = std::make_unique<cv::VideoCapture>(std::stoi(spec));
    if (!s->capture->isOpened()) return Opened::failure("cannot open camera " + spec);
    s->camera = true;
  } else if (fs::is_directory(spec)) {
    for (const auto& e : fs::directory_iterator(spec))
      if (e.is_regular_file() && is_image_file(e.path())) s->files.push_back(e.path());
    std::sort(s->files.begin(), s->files.end());
    if (s->files.empty())
      return Opened::failure(spec + ": no image files (.jpg, .png, ...) in folder");
  } else if (!fs::exists(spec)) {
    return Opened::failure(spec + ": no such file, folder or camera index");
  } else if (is_image_file(spec)) {
    s->files.push_back(spec);
  } else {
    s->capture = std::make_unique<cv::VideoCapture>(spec);
    if (!s->capture->isOpened())
      return Opened::failure(spec + ": not an image and not a video OpenCV reads");
    s->fps = s->capture->get(cv::CAP_PROP_FPS);
    if (!(s->fps > 0)) s->fps = 25.0;
  }
  return std::unique_ptr<VideoSource>(new VideoSource(std::move(s)));
}

std::string VideoSource::name() const {
  return impl_->camera ? "camera " + impl_->spec : impl_->spec;
}

std::optional<Packet> VideoSource::next() {
  auto& s = *impl_;
  Image image;
  if (s.capture) {
    if (!s.capture->read(image.bgr) || image.bgr.empty()) return std::nullopt;
    image.t = s.index++ / s.fps;
    return Packet(std::move(image));
  }
  while (s.index < static_cast<int>(s.files.size())) {
    const fs::path p = s.files[static_cast<size_t>(s.index)];
    image.bgr = cv::imread(p.string(), cv::IMREAD_COLOR);
    image.t = s.index++ / s.fps;
    if (!image.bgr.empty()) return Packet(std::move(image));
    s.problems.push_back(p.string() + ": cannot read image - skipped");
  }
  return std::nullopt;
}

std::vector<std::string> VideoSource::take_problems() { return std::exchange(impl_->problems, {}); }

// --- generators -------------------------------------------------------------------------

std::unique_ptr<GeneratorSource> GeneratorSource::of(std::string name, StreamType stream,
                                                     std::vector<Packet> packets) {
  auto shared = std::make_shared<std::vector<Packet>>(std::move(packets));
  auto next = std::make_shared<size_t>(0);
  return std::make_unique<GeneratorSource>(std::move(name), stream,
                                           [shared, next]() -> std::optional<Packet> {
                                             if (*next >= shared->size()) return std::nullopt;
                                             return (*shared)[(*next)++];
                                           });
}

std::unique_ptr<GeneratorSource> GeneratorSource::generated_session(
    unsigned seed, const sim::GeneratorOptions& options) {
  std::mt19937 rng(seed);
  const auto session = sim::generate_session(rng, options);
  std::vector<Packet> packets;
  for (const auto& frame : session.frames) {
    reasoning::Observation o;
    o.t = frame.t;
    o.stream = reasoning::StreamKind::table;
    o.table = frame;
    packets.push_back(std::move(o));
  }
  return of("generated session " + std::to_string(seed), StreamType::observations,
            std::move(packets));
}

}  // namespace werkbank::pipeline
