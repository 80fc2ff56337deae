// Sources of the Workbench (sources.hpp).
#include "werkbank/pipeline/sources.hpp"

#include <cmath>

#include "werkbank/core/json_lines.hpp"
#include "werkbank/core/text.hpp"
#include "werkbank/perception/tracking/regions_io.hpp"
#include "werkbank/perception/video/frame_source.hpp"

namespace werkbank::pipeline {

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
  LineReading reading;
  Impl(core::Input in, LineReading r)
      : input(std::move(in)), reader(input.stream(), input.name()), reading(std::move(r)) {}
  std::optional<double> last_t;  // of the last line delivered
  void report(const std::string& reason) { reader.report(reason + reading.hint); }
  // Times of a stream are finite and never decrease (issue 33: a stream going back in time
  // gave a wrong scene silently); a line that breaks this is reported and skipped.
  bool in_time(double t) {
    if (!std::isfinite(t)) {
      report("\"t\" is not a finite number of seconds");
      return false;
    }
    if (last_t && t < *last_t) {
      report("\"t\" " + core::format_number(t) + " goes back from " + core::format_number(*last_t) +
             " of the line before; times must not decrease");
      return false;
    }
    last_t = t;
    return true;
  }
  Packet deliver(const std::string& line, Packet packet) const {
    if (reading.on_line) reading.on_line(line);
    return packet;
  }
};

JsonLinesSource::JsonLinesSource(std::unique_ptr<Impl> impl, StreamType stream)
    : impl_(std::move(impl)), stream_(stream) {}
JsonLinesSource::~JsonLinesSource() = default;

Result<std::unique_ptr<JsonLinesSource>> JsonLinesSource::open(const std::string& path,
                                                               StreamType stream,
                                                               LineReading reading) {
  using Opened = Result<std::unique_ptr<JsonLinesSource>>;
  if (stream == StreamType::image || stream == StreamType::events)
    return Opened::failure("a JSON Lines source delivers regions, hands or observations, not " +
                           std::string(to_string(stream)));
  auto input = core::Input::open(path);
  if (!input) return input.error();
  // Impl holds a reader on the Input's stream: built in place, never moved.
  auto impl = std::make_unique<Impl>(std::move(input).value(), std::move(reading));
  return std::unique_ptr<JsonLinesSource>(new JsonLinesSource(std::move(impl), stream));
}

std::string JsonLinesSource::name() const { return impl_->reader.source(); }

std::optional<Packet> JsonLinesSource::next() {
  std::string line;
  while (impl_->reader.next(line)) {
    switch (stream_) {
      case StreamType::regions: {
        // perception's reader; a valid line of another stream is passed over, as
        // `werkbank track -` does.
        auto r = perception::parse_regions_line(line);
        if (!r) {
          impl_->report(r.error().message);
          break;
        }
        if (*r && impl_->in_time((*r)->t))
          return impl_->deliver(line, Packet(std::move(*r).value()));
        break;
      }
      case StreamType::hands: {
        // reasoning's reader of the hands line, the one its writer writes.
        auto o = reasoning::parse_observation_line(line);
        if (!o) {
          impl_->report(o.error().message);
          break;
        }
        if (!impl_->in_time(o->t)) break;
        if (o->stream != reasoning::StreamKind::hands && impl_->reading.other_streams)
          return impl_->deliver(line, Packet(std::move(o).value()));
        if (o->stream != reasoning::StreamKind::hands) {
          impl_->report("not a hands line (expected \"stream\":\"hands\")");
          break;
        }
        return impl_->deliver(line, Packet(ImageHands{o->t, std::move(o).value().hands}));
      }
      default: {
        auto o = reasoning::parse_observation_line(line);
        if (o) {
          if (!impl_->in_time(o->t)) break;
          auto observation = std::move(o).value();
          observation.line = impl_->reader.line_number();
          return impl_->deliver(line, Packet(std::move(observation)));
        }
        impl_->report(o.error().message);
        break;
      }
    }
  }
  return std::nullopt;
}

std::vector<std::string> JsonLinesSource::take_problems() {
  std::vector<std::string> out;
  for (const auto& p : impl_->reader.take_new_problems()) out.push_back(p.message());
  return out;
}

Status JsonLinesSource::verdict() const { return impl_->reader.verdict(); }

// --- video, image folders, cameras: perception's FrameSource ------------------------------

struct VideoSource::Impl {
  perception::FrameSource frames;
  Camera camera;
  int max_frames = 0;
  int delivered = 0;
};

VideoSource::VideoSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoSource::~VideoSource() = default;

Result<std::unique_ptr<VideoSource>> VideoSource::open(const std::string& spec, Camera camera,
                                                       int max_frames, double fps) {
  auto frames = perception::FrameSource::open(spec);
  if (!frames) return frames.error();
  if (fps != 0)
    if (auto set = frames.value().set_fps(fps); !set) return set.error();
  return std::unique_ptr<VideoSource>(new VideoSource(
      std::make_unique<Impl>(Impl{std::move(frames).value(), camera, max_frames, 0})));
}

int VideoSource::total() const { return impl_->frames.total(); }

double VideoSource::fps() const { return impl_->frames.fps(); }

std::string VideoSource::name() const { return impl_->frames.name(); }

std::optional<Packet> VideoSource::next() {
  Image image;
  image.camera = impl_->camera;
  std::string name;
  if (impl_->max_frames > 0 && impl_->delivered >= impl_->max_frames) return std::nullopt;
  if (!impl_->frames.next(image.bgr, image.t, name)) return std::nullopt;
  ++impl_->delivered;
  image.name = std::move(name);
  return Packet(std::move(image));
}

std::vector<std::string> VideoSource::take_problems() { return impl_->frames.take_problems(); }

Status VideoSource::verdict() const { return impl_->frames.verdict(); }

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

// --- a recording, from one stage ---------------------------------------------------------

namespace {

// The packets of `inner` that `keep` accepts.
class FilteredSource : public Source {
 public:
  FilteredSource(std::unique_ptr<Source> inner, std::function<bool(const Packet&)> keep)
      : inner_(std::move(inner)), keep_(std::move(keep)) {}
  std::string name() const override { return inner_->name(); }
  StreamType stream() const override { return inner_->stream(); }
  std::optional<Packet> next() override {
    while (auto packet = inner_->next())
      if (keep_(*packet)) return packet;
    return std::nullopt;
  }
  std::vector<std::string> take_problems() override { return inner_->take_problems(); }
  Status verdict() const override { return inner_->verdict(); }

 private:
  std::unique_ptr<Source> inner_;
  std::function<bool(const Packet&)> keep_;
};

}  // namespace

Result<std::vector<std::unique_ptr<Source>>> recorded_sources(const std::filesystem::path& dir,
                                                              StreamType from) {
  using Sources = Result<std::vector<std::unique_ptr<Source>>>;
  if (from == StreamType::image || from == StreamType::events)
    return Sources::failure("a recording replays from regions, hands or observations, not " +
                            std::string(to_string(from)) +
                            (from == StreamType::image
                                 ? " (image.jsonl holds frame times and sizes, not pixels)"
                                 : ""));
  if (!std::filesystem::is_directory(dir))
    return Sources::failure(dir.string() + " is not a recording folder (werkbank run --record)");
  const auto file = [&](StreamType s) { return dir / (std::string(to_string(s)) + ".jsonl"); };
  std::vector<std::unique_ptr<Source>> sources;
  if (from != StreamType::observations) {
    if (!std::filesystem::exists(file(from)))
      return Sources::failure(file(from).string() + " is missing: the recorded run had no " +
                              std::string(to_string(from)) + " stream (no person camera)");
    auto stage = JsonLinesSource::open(file(from).string(), from);
    if (!stage) return stage.error();
    sources.push_back(std::move(stage).value());
  }
  const auto observations = file(StreamType::observations);
  if (std::filesystem::exists(observations)) {
    auto lines = JsonLinesSource::open(observations.string());
    if (!lines) return lines.error();
    if (from == StreamType::observations) {
      sources.push_back(std::move(lines).value());
    } else {
      // The activities are the person camera's: the replayed stages make them again.
      sources.push_back(
          std::make_unique<FilteredSource>(std::move(lines).value(), [](const Packet& p) {
            return std::get<reasoning::Observation>(p).stream != reasoning::StreamKind::activity;
          }));
    }
  } else if (from == StreamType::observations) {
    return Sources::failure(observations.string() + " is missing: nothing to replay");
  }
  return sources;
}

}  // namespace werkbank::pipeline
