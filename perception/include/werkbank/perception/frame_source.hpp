#pragma once
// Person-camera frames from an image, an image folder (sorted by name), a video file or a
// camera index — the sources of the skin segmentation (DESIGN.md, perception: "video sources").
//
//   auto source = FrameSource::open("/tmp/person");   // or "clip.avi", "0", "photo.jpg"
//   cv::Mat frame; double t; std::string name;
//   while (source->next(frame, t, name)) segmenter.process(frame, t);
//
// Times: a video's own frame rate; image folders and cameras at 25 Hz (the thesis's rate).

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
  // unreadable image in a folder is reported on stderr and skipped.
  bool next(cv::Mat& frame, double& t, std::string& name);
  // Frames in all: -1 for a camera (or a video that does not say).
  int total() const;
  double fps() const;

 private:
  FrameSource();
  std::vector<std::filesystem::path> files_;
  std::unique_ptr<cv::VideoCapture> capture_;
  bool camera_ = false;
  double fps_ = 25.0;
  int total_ = -1;
  int index_ = 0;
};

}  // namespace werkbank::perception
