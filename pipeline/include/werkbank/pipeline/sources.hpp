#pragma once
// Sources: where the Workbench's data come from. A source delivers packets of one stream in
// time order; the Workbench enters each packet into the chain at its stream's boundary (an
// image at skin segmentation, a regions frame at tracking, hands at activity recognition, an
// observation at the symbolic layer), so a recorded stream replays from where it was taken.
//
//   kind                        what                                   stream
//   VideoSource::open(spec)     a video file, an image folder (sorted  image (person camera)
//                               by name), an image or a camera index
//                               ("0"): perception::FrameSource, the
//                               source `werkbank skin run` reads
//   VideoSource::open(spec,     the same, of the top-down table        image (table camera)
//     Camera::table)            camera: `werkbank objects detect`'s
//                               input
//   JsonLinesSource::open(p, s) a JSON Lines file, or "-" for stdin    s: regions, hands or
//                               (regions: perception's reader, lines   observations (table
//                               of other streams passed over; hands    camera, text, activities)
//                               and observations: reasoning's)
//   GeneratorSource(name, s, f) packets from a function (scenarios/'s   any
//                               generated sessions, tests)
//
// A malformed line is not fatal: the source reports "FILE:LINE: reason - skipped" through
// take_problems() (the first few, then one summary) and goes on with the next line; a
// stream with lines but no valid one fails its verdict(), and Workbench::run() with it.
//
//   auto source = JsonLinesSource::open("data/sessions/demo-session.jsonl").value();
//   while (auto packet = source->next()) workbench.push(*packet);

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/person_camera.hpp"
#include "werkbank/pipeline/streams.hpp"
#include "werkbank/reasoning/observation.hpp"

namespace werkbank::pipeline {

// One datum of one stream.
using Packet = std::variant<Image, RegionsFrame, ImageHands, reasoning::Observation>;
double time_of(const Packet& packet);
StreamType stream_of(const Packet& packet);

class Source {
 public:
  virtual ~Source() = default;
  // Names the source in messages: "demo-session.jsonl", "camera 0", "generated session 7".
  virtual std::string name() const = 0;
  virtual StreamType stream() const = 0;
  // The next packet, or nullopt at the end.
  virtual std::optional<Packet> next() = 0;
  // Problems found since the last call ("FILE:LINE: reason - skipped"), in order.
  virtual std::vector<std::string> take_problems() { return {}; }
  // After the end: a failure when the source delivered nothing it should have (a JSON
  // Lines stream whose every line was skipped, a video with no readable frame).
  virtual Status verdict() const { return ok_status(); }
};

// How a command that passes its input on reads a JsonLinesSource: `on_line` sees the text of each
// line a packet is made of, just before the packet is delivered (so the line can be written on byte
// for byte); with `other_streams` a hands source delivers a valid line of another stream as an
// observation instead of reporting it (`werkbank gestures recognise` passes every line on); `hint`
// follows the reason of each skipped line (what a valid one is).
struct LineReading {
  std::function<void(const std::string& line)> on_line;
  bool other_streams = false;
  std::string hint;
};

class JsonLinesSource : public Source {
 public:
  // `path` is a file or "-" (standard input); `stream` what its lines are.
  static Result<std::unique_ptr<JsonLinesSource>> open(const std::string& path,
                                                       StreamType stream = StreamType::observations,
                                                       LineReading reading = {});
  ~JsonLinesSource() override;
  std::string name() const override;
  StreamType stream() const override { return stream_; }
  std::optional<Packet> next() override;
  std::vector<std::string> take_problems() override;
  Status verdict() const override;

 private:
  struct Impl;
  JsonLinesSource(std::unique_ptr<Impl> impl, StreamType stream);
  std::unique_ptr<Impl> impl_;
  StreamType stream_;
};

class VideoSource : public Source {
 public:
  // A camera index ("0"), an image folder, an image file or a video file OpenCV reads
  // (perception::FrameSource; its messages). Frame times: the video's frame rate, else 25 Hz
  // (the thesis's camera). Its images are `camera`'s: a table camera's enter the Workbench at
  // object recognition (TableObjectStage), a person camera's at skin segmentation.
  // `max_frames` > 0: the source ends after that many frames. `fps` > 0: frame times at that
  // rate instead (an image folder's frames taken at 12 Hz, a video that says a wrong rate).
  static Result<std::unique_ptr<VideoSource>> open(const std::string& spec,
                                                   Camera camera = Camera::person,
                                                   int max_frames = 0, double fps = 0);
  // The frames the source holds (-1: a camera or a video that does not say) and its frame
  // rate (perception::FrameSource).
  int total() const;
  double fps() const;
  ~VideoSource() override;
  std::string name() const override;
  StreamType stream() const override { return StreamType::image; }
  std::optional<Packet> next() override;
  std::vector<std::string> take_problems() override;
  Status verdict() const override;

 private:
  struct Impl;
  explicit VideoSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class GeneratorSource : public Source {
 public:
  using Generate = std::function<std::optional<Packet>()>;
  GeneratorSource(std::string name, StreamType stream, Generate generate)
      : name_(std::move(name)), stream_(stream), generate_(std::move(generate)) {}
  // Delivers `packets` in order.
  static std::unique_ptr<GeneratorSource> of(std::string name, StreamType stream,
                                             std::vector<Packet> packets);
  std::string name() const override { return name_; }
  StreamType stream() const override { return stream_; }
  std::optional<Packet> next() override { return generate_(); }

 private:
  std::string name_;
  StreamType stream_;
  Generate generate_;
};

// The sources that replay the recording `dir` (WorkbenchOptions::record) from the stage that
// reads `from` (`werkbank run --replay DIR --from STAGE`): regions (tracking on), hands
// (activity recognition on) or observations (the symbolic layer on). The person camera's
// stream of that stage comes first, then the observations the person camera did not make
// (the table, text and actions; with `from` = observations, all of them, activities included,
// in the order recorded), so a packet's ties fall as in the recorded run: the same later
// streams and the same events. The image stream cannot be replayed (its pixels are not
// recorded); a missing file is an error naming it.
Result<std::vector<std::unique_ptr<Source>>> recorded_sources(const std::filesystem::path& dir,
                                                              StreamType from);

}  // namespace werkbank::pipeline
