// Frames from images, folders, videos and cameras (frame_source.hpp).
#include "werkbank/perception/video/frame_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <utility>

namespace werkbank::perception {

namespace fs = std::filesystem;

namespace {

// OpenCV's own log (its GStreamer and V4L2 warnings: "[ WARN:0@0.01] global cap_gstreamer.cpp
// …") and what the decoders below it write to standard error themselves (FFmpeg's "[msmpeg4 @
// 0x…] Error at MB: 546" on a corrupt frame) are silenced while a source opens or reads:
// werkbank says in one line of its own what went wrong (take_problems()).
class QuietOpenCv {
 public:
  QuietOpenCv() : level_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietOpenCv() {
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
    cv::utils::logging::setLogLevel(level_);
  }
  QuietOpenCv(const QuietOpenCv&) = delete;
  QuietOpenCv& operator=(const QuietOpenCv&) = delete;

 private:
  cv::utils::logging::LogLevel level_;
  int saved_ = -1;
};

// Frames a video may fail to decode in a row before it counts as ended (a corrupt stretch
// is skipped and noted; a file cut short ends).
constexpr int kUnreadableFramesTolerated = 25;

}  // namespace

bool is_image_file(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == ".jpg" || e == ".jpeg" || e == ".png" || e == ".bmp" || e == ".ppm" || e == ".tif" ||
         e == ".tiff";
}

FrameSource::FrameSource() = default;
FrameSource::~FrameSource() = default;
FrameSource::FrameSource(FrameSource&&) noexcept = default;
FrameSource& FrameSource::operator=(FrameSource&&) noexcept = default;

Result<FrameSource> FrameSource::open(const std::string& input) {
  QuietOpenCv quiet;
  FrameSource s;
  s.input_ = input;
  const bool digits =
      !input.empty() &&
      std::all_of(input.begin(), input.end(), [](unsigned char c) { return std::isdigit(c); });
  if (digits && !fs::exists(input)) {
    // The seam for tests and demos without a device: WERKBANK_CAMERA_<N> backs camera N with
    // a video or an image folder (frame_source.hpp). Read here only.
    const std::string variable = "WERKBANK_CAMERA_" + input;
    if (const char* backing = std::getenv(variable.c_str()); backing && *backing) {
      auto fake = open(backing);
      const std::string name = "camera " + input + " (" + variable + "=" + backing + ")";
      if (!fake) return Error{name + ": " + fake.error().message};
      fake.value().camera_name_ = name;
      return fake;
    }
    // V4L2 directly: OpenCV's default order would try GStreamer first and print its warnings.
    s.capture_ = std::make_unique<cv::VideoCapture>(std::stoi(input), cv::CAP_V4L2);
    if (!s.capture_->isOpened())
      return Error{"cannot open camera " + input +
                   " (no camera with that index; cameras are /dev/video*)"};
    s.camera_ = true;
    return s;
  }
  if (fs::is_directory(input)) {
    int others = 0;
    for (const auto& e : fs::directory_iterator(input)) {
      if (!e.is_regular_file()) continue;
      if (is_image_file(e.path()))
        s.files_.push_back(e.path());
      else
        ++others;
    }
    std::sort(s.files_.begin(), s.files_.end());
    if (s.files_.empty())
      return Error{input + ": no image files (.jpg, .png, ...) in folder" +
                   (others > 0
                        ? " (" + std::to_string(others) + " other file" + (others == 1 ? ")" : "s)")
                        : "")};
    // Other files beside the images (notes, labels) are passed over without a word.
    return s;
  }
  if (!fs::exists(input)) return Error{input + ": no such file, folder or camera index"};
  if (is_image_file(input)) {
    s.files_.push_back(input);
    return s;
  }
  // FFmpeg directly, for the same reason as V4L2 above.
  s.capture_ = std::make_unique<cv::VideoCapture>(input, cv::CAP_FFMPEG);
  if (!s.capture_->isOpened() || !(s.capture_->get(cv::CAP_PROP_FRAME_WIDTH) > 0))
    return Error{input +
                 ": not an image and not a video OpenCV reads (images: .jpg, .png, ...; "
                 "videos: what FFmpeg decodes)"};
  s.fps_ = s.capture_->get(cv::CAP_PROP_FPS);
  if (!(s.fps_ > 0)) s.fps_ = 25.0;
  s.total_ = static_cast<int>(s.capture_->get(cv::CAP_PROP_FRAME_COUNT));
  return s;
}

bool FrameSource::next(cv::Mat& frame, double& t, std::string& name) {
  QuietOpenCv quiet;
  if (capture_) return next_captured(frame, t, name);
  while (index_ < static_cast<int>(files_.size())) {
    const fs::path p = files_[static_cast<size_t>(index_)];
    frame = cv::imread(p.string(), cv::IMREAD_COLOR);
    t = index_ / fps_;
    name = p.stem().string();
    ++index_;
    if (!frame.empty()) {
      ++delivered_;
      return true;
    }
    problems_.push_back(p.string() + ": cannot read image - skipped");
  }
  return false;
}

bool FrameSource::next_captured(cv::Mat& frame, double& t, std::string& name) {
  if (ended_) return false;
  // A frame that does not decode is skipped (its time stays its own); a run of them ends
  // the video, which is noted when the video promised more frames.
  int unreadable = 0;
  while (!capture_->read(frame) || frame.empty()) {
    ++unreadable;
    ++index_;
    if (camera_ || unreadable >= kUnreadableFramesTolerated || (total_ > 0 && index_ >= total_)) {
      ended_ = true;
      const int frames_read = delivered_;
      if (camera_)
        problems_.push_back(name_of_source() + ": the camera stopped delivering frames after " +
                            std::to_string(frames_read));
      else if (total_ > 0 && frames_read < total_)
        problems_.push_back(input_ + ": the video ended after " + std::to_string(frames_read) +
                            " of the " + std::to_string(total_) + " frames it announces");
      return false;
    }
  }
  if (unreadable > 0)
    problems_.push_back(input_ + ": " + std::to_string(unreadable) + " unreadable frame" +
                        (unreadable == 1 ? "" : "s") + " before frame " + std::to_string(index_) +
                        " - skipped");
  t = index_ / fps_;
  name = "frame" + std::to_string(index_);
  ++index_;
  ++delivered_;
  return true;
}

Status FrameSource::verdict() const {
  if (delivered_ > 0) return ok_status();
  return Status::failure(name_of_source() + ": no frame could be read");
}

std::vector<std::string> FrameSource::take_problems() { return std::exchange(problems_, {}); }

std::string FrameSource::name() const { return name_of_source(); }

std::string FrameSource::name_of_source() const {
  if (!camera_name_.empty()) return camera_name_;
  return camera_ ? "camera " + input_ : input_;
}

int FrameSource::total() const {
  return capture_ ? (camera_ ? -1 : total_) : static_cast<int>(files_.size());
}

double FrameSource::fps() const { return fps_; }

Status FrameSource::set_fps(double fps) {
  if (!(fps > 0 && fps <= 1000))
    return Status::failure(name_of_source() + ": the frame rate must be in (0,1000] Hz, got " +
                           std::to_string(fps));
  fps_ = fps;
  return ok_status();
}

}  // namespace werkbank::perception
