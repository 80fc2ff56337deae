// Frames from images, folders, videos and cameras (frame_source.hpp).
#include "werkbank/perception/frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <utility>

namespace werkbank::perception {

namespace fs = std::filesystem;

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
  FrameSource s;
  s.input_ = input;
  const bool digits =
      !input.empty() &&
      std::all_of(input.begin(), input.end(), [](unsigned char c) { return std::isdigit(c); });
  if (digits && !fs::exists(input)) {
    s.capture_ = std::make_unique<cv::VideoCapture>(std::stoi(input));
    if (!s.capture_->isOpened()) return Error{"cannot open camera " + input};
    s.camera_ = true;
    return s;
  }
  if (fs::is_directory(input)) {
    for (const auto& e : fs::directory_iterator(input))
      if (e.is_regular_file() && is_image_file(e.path())) s.files_.push_back(e.path());
    std::sort(s.files_.begin(), s.files_.end());
    if (s.files_.empty()) return Error{input + ": no image files (.jpg, .png, ...) in folder"};
    return s;
  }
  if (!fs::exists(input)) return Error{input + ": no such file, folder or camera index"};
  if (is_image_file(input)) {
    s.files_.push_back(input);
    return s;
  }
  s.capture_ = std::make_unique<cv::VideoCapture>(input);
  if (!s.capture_->isOpened()) return Error{input + ": not an image and not a video OpenCV reads"};
  s.fps_ = s.capture_->get(cv::CAP_PROP_FPS);
  if (!(s.fps_ > 0)) s.fps_ = 25.0;
  s.total_ = static_cast<int>(s.capture_->get(cv::CAP_PROP_FRAME_COUNT));
  return s;
}

bool FrameSource::next(cv::Mat& frame, double& t, std::string& name) {
  if (capture_) {
    if (!capture_->read(frame) || frame.empty()) return false;
    t = camera_ ? index_ / 25.0 : index_ / fps_;
    name = "frame" + std::to_string(index_);
    ++index_;
    return true;
  }
  while (index_ < static_cast<int>(files_.size())) {
    const fs::path p = files_[static_cast<size_t>(index_)];
    frame = cv::imread(p.string(), cv::IMREAD_COLOR);
    t = index_ / 25.0;
    name = p.stem().string();
    ++index_;
    if (!frame.empty()) return true;
    problems_.push_back(p.string() + ": cannot read image - skipped");
  }
  return false;
}

std::vector<std::string> FrameSource::take_problems() { return std::exchange(problems_, {}); }

std::string FrameSource::name() const { return camera_ ? "camera " + input_ : input_; }

int FrameSource::total() const {
  return capture_ ? (camera_ ? -1 : total_) : static_cast<int>(files_.size());
}

double FrameSource::fps() const { return capture_ && !camera_ ? fps_ : 25.0; }

}  // namespace werkbank::perception
