#pragma once
// Person-camera frames from an image, an image folder (sorted by name), a video file or a
// camera index — the sources of the skin segmentation (the video sources of docs/architecture.md).
//
//   auto source = FrameSource::open("/tmp/person");   // or "clip.avi", "0", "photo.jpg"
//   cv::Mat frame; double t; std::string name;
//   while (source->next(frame, t, name)) segmenter.process(frame, t);
//   for (const auto& p : source->take_problems()) std::cerr << p << "\n";
//
// Times: a video's own frame rate (cv::CAP_PROP_FPS; 25 Hz when it does not say); image
// folders and cameras at 25 Hz (the thesis's rate); set_fps() gives any source another rate
// (`werkbank run --fps`).
// A file-backed fake camera (tests, demos, a machine without a device): when the environment
// variable WERKBANK_CAMERA_<N> names a video or an image folder, camera index N reads it
// instead of /dev/video (`WERKBANK_CAMERA_0=/tmp/person werkbank run --person 0`); its
// messages name the camera and the variable. Without the variable an index opens the device.
// The one implementation of these sources: `werkbank skin run` reads it directly, the
// Workbench through pipeline::VideoSource (pipeline/sources.hpp).

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"

namespace cv {
class VideoCapture;
}

namespace werkbank::perception {

// .jpg .jpeg .png .bmp .ppm .tif .tiff, any case.
bool is_image_file(const std::filesystem::path& path);

class FrameSource {
 public:
  // Digits that name no file are a camera index. Fails naming the input and what it is not.
  static Result<FrameSource> open(const std::string& input);
  ~FrameSource();
  FrameSource(FrameSource&&) noexcept;
  FrameSource& operator=(FrameSource&&) noexcept;

  // The next frame, its time and name (the image's stem, or frameN); false at the end. An
  // unreadable image in a folder, or a frame of a video that does not decode, is skipped
  // and noted for take_problems(); so is a video that ends before the frames it announced.
  // OpenCV's own warnings are silenced: the problems say what went wrong.
  bool next(cv::Mat& frame, double& t, std::string& name);
  // What was skipped since the last call ("FILE: cannot read image - skipped", "clip.avi:
  // the video ended after 40 of the 100 frames it announces"), in order.
  std::vector<std::string> take_problems();
  // After the end: a failure "SOURCE: no frame could be read" when not one frame was read.
  Status verdict() const;
  // Names the source in messages: "camera 0", else the input as given.
  std::string name() const;
  // Frames in all: -1 for a camera (or a video that does not say).
  int total() const;
  // The rate the frames' times are counted at (Hz).
  double fps() const;
  // Frame times at `fps` Hz from now on (a folder's frames were taken at 12 Hz, say); fails
  // outside (0,1000].
  Status set_fps(double fps);

 private:
  FrameSource();
  bool next_captured(cv::Mat& frame, double& t, std::string& name);
  std::string name_of_source() const;
  std::string input_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::string> problems_;
  std::unique_ptr<cv::VideoCapture> capture_;
  bool camera_ = false;
  std::string camera_name_;  // a fake camera's name: "camera 0 (WERKBANK_CAMERA_0=DIR)"
  double fps_ = 25.0;
  int total_ = -1;
  int index_ = 0;
  int delivered_ = 0;
  bool ended_ = false;
};

}  // namespace werkbank::perception
