// Frame sources a user hands werkbank: a video cut short, a file that is no video, a folder
// with a broken image. Each is named in one problem or error of werkbank's own.
#include "werkbank/perception/video/frame_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace werkbank::perception {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("werkbank_frame_source_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

cv::Mat frame_number(int i) {
  cv::Mat frame(144, 192, CV_8UC3, cv::Scalar(40, 80, 120));
  cv::rectangle(frame, cv::Rect(5 * i, 20, 30, 30), cv::Scalar(200, 200, 255), cv::FILLED);
  return frame;
}

// A 20-frame MJPEG video, cut to 40 % of its bytes: the header still announces 20 frames.
TEST(FrameSource, AVideoThatEndsEarlySaysHowManyFramesItHad) {
  const fs::path file = scratch("video") / "clip.avi";
  {
    cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25,
                           cv::Size(192, 144));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 20; ++i) writer.write(frame_number(i));
  }
  fs::resize_file(file, fs::file_size(file) * 4 / 10);
  auto opened = FrameSource::open(file.string());
  ASSERT_TRUE(opened) << opened.error().message;
  auto* source = &opened.value();
  EXPECT_EQ(source->total(), 20);
  cv::Mat frame;
  double t = 0;
  std::string name;
  int read = 0;
  while (source->next(frame, t, name)) ++read;
  EXPECT_GT(read, 0);
  EXPECT_LT(read, 20);
  const auto problems = source->take_problems();
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems.back(), file.string() + ": the video ended after " + std::to_string(read) +
                                 " of the 20 frames it announces");
  EXPECT_TRUE(source->verdict());
}

TEST(FrameSource, AFileThatIsNoVideoIsAnErrorNotAWarning) {
  const fs::path file = scratch("novideo") / "clip.mp4";
  std::ofstream(file) << "this is text, not a video\n";
  auto source = FrameSource::open(file.string());
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().message,
            file.string() +
                ": not an image and not a video OpenCV reads (images: .jpg, .png, ...; videos: "
                "what FFmpeg decodes)");
}

TEST(FrameSource, AFolderOfBrokenImagesReadsNoFrameAndSaysSo) {
  const fs::path dir = scratch("broken");
  std::ofstream(dir / "a.png") << "not a png";
  std::ofstream(dir / "b.jpg") << "not a jpeg";
  auto opened = FrameSource::open(dir.string());
  ASSERT_TRUE(opened) << opened.error().message;
  auto* source = &opened.value();
  cv::Mat frame;
  double t = 0;
  std::string name;
  EXPECT_FALSE(source->next(frame, t, name));
  EXPECT_EQ(source->take_problems(),
            (std::vector<std::string>{(dir / "a.png").string() + ": cannot read image - skipped",
                                      (dir / "b.jpg").string() + ": cannot read image - skipped"}));
  const auto verdict = source->verdict();
  ASSERT_FALSE(verdict);
  EXPECT_EQ(verdict.error().message, dir.string() + ": no frame could be read");
}

// A folder of frames with an unreadable "image" and a stray file: the image is named, the
// file passed over, the good frames read.
TEST(FrameSource, AFolderWithABrokenImageGoesOnWithTheOthers) {
  const fs::path dir = scratch("mixed");
  ASSERT_TRUE(cv::imwrite((dir / "frame0000.png").string(), frame_number(0)));
  std::ofstream(dir / "frame0001.png") << "noise, not a png";
  ASSERT_TRUE(cv::imwrite((dir / "frame0002.png").string(), frame_number(2)));
  std::ofstream(dir / "README.txt") << "frames of a generated person\n";
  auto opened = FrameSource::open(dir.string());
  ASSERT_TRUE(opened) << opened.error().message;
  auto* source = &opened.value();
  cv::Mat frame;
  double t = 0;
  std::string name;
  std::vector<std::string> names;
  while (source->next(frame, t, name)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"frame0000", "frame0002"}));
  EXPECT_EQ(source->take_problems(), (std::vector<std::string>{(dir / "frame0001.png").string() +
                                                               ": cannot read image - skipped"}));
  EXPECT_TRUE(source->verdict());
}

}  // namespace
}  // namespace werkbank::perception
