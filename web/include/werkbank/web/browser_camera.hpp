#pragma once
// BrowserCamera: the person camera of `werkbank serve --camera browser`. The page asks for the
// user's webcam (getUserMedia), shows it, and posts its frames as JPEG (POST /api/camera,
// server.hpp); each decoded frame becomes an image packet of a pipeline::Source, so the
// Workbench runs its person-camera chain (skin segmentation, tracking, activities) on it as
// on a video file's frames, and the page's person view shows the regions and hands found.
//
// Inputs: the posted bytes (any image OpenCV decodes). Output: per round one Source of
// stream image whose next() waits for the next frame (or close()). A frame's time is the
// server's clock at its arrival, in seconds since the round's first frame. Frames the chain
// has not taken yet are queued up to `max_queued`; beyond that the oldest is dropped (a slow
// chain sees the newest frames, the counts say how many were dropped).
//
//   BrowserCamera camera({});
//   workbench.add_source(camera.source());    // the round's person camera
//   camera.post(jpeg_bytes);                  // from the server's thread, per frame
//   camera.close();                           // ends the source: the round ends

#include <memory>
#include <string>
#include <string_view>

#include "werkbank/core/result.hpp"
#include "werkbank/pipeline/sources.hpp"

namespace werkbank::web {

struct BrowserCameraOptions {
  // Frames waiting for the chain before the oldest is dropped.
  int max_queued = 4;
  // The width (pixels) the page scales its frames down to, keeping the aspect (a webcam's
  // 640 or 1280 to the 427 pixels of the shared real clips, docs/results.md, "Real frames",
  // on which the person camera's options were chosen); the page reads it from /api/health.
  int width = 427;
  // Frames per second the page sends (it reads it from /api/health too).
  double fps = 12.5;
  // The largest frame accepted (bytes of one POST /api/camera body).
  std::size_t max_frame_bytes = 1 << 20;
  Status validate() const;
};

class BrowserCamera {
 public:
  explicit BrowserCamera(BrowserCameraOptions options);
  BrowserCamera(const BrowserCamera&) = delete;
  BrowserCamera& operator=(const BrowserCamera&) = delete;
  ~BrowserCamera();

  // A frame the page posted: decoded and queued. Fails (the server's 400) on bytes that are not
  // an image, naming what arrived.
  Status post(std::string_view bytes);
  // The person camera of a new round: its clock starts at its first frame; frames queued for
  // an earlier round are dropped.
  std::unique_ptr<pipeline::Source> source();
  // Ends every source's waiting next() (nullopt): the session can stop.
  void close();

  const BrowserCameraOptions& options() const;
  // {"width","fps","received","taken","dropped","last_width","last_height"}: /api/health's
  // "camera".
  std::string health_json() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace werkbank::web
