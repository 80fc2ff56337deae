#include "werkbank/perception/skin/moving_skin.hpp"

#include <opencv2/imgproc.hpp>

namespace werkbank::perception {

std::string to_string(MotionMode mode) {
  switch (mode) {
    case MotionMode::none:
      return "none";
    case MotionMode::filter:
      return "filter";
    case MotionMode::restrict:
      return "restrict";
  }
  return "?";
}

Result<MotionMode> parse_motion_mode(const std::string& word) {
  if (word == "none") return MotionMode::none;
  if (word == "filter") return MotionMode::filter;
  if (word == "restrict") return MotionMode::restrict;
  return Result<MotionMode>::failure("motion mode " + word +
                                     " is not one of none, filter, restrict");
}

Status MotionOptions::validate() const {
  if (difference < 0 || difference > 765)
    return Error{"motion difference must lie in 0..765, got " + std::to_string(difference)};
  if (dilate < 1 || dilate % 2 == 0)
    return Error{"motion dilate must be odd and >= 1, got " + std::to_string(dilate)};
  if (min_area < 1) return Error{"motion min_area must be >= 1"};
  if (min_moving_share < 0.0 || min_moving_share > 1.0)
    return Error{"motion min_moving_share must lie in 0..1"};
  if (max_frame_share <= 0.0 || max_frame_share > 1.0)
    return Error{"motion max_frame_share must lie in (0, 1]"};
  return ok_status();
}

MovingSkin::MovingSkin(MotionOptions options) : options_(options) {}

const cv::Mat& MovingSkin::motion(const cv::Mat& bgr) {
  if (previous_.empty() || previous_.size() != bgr.size()) {
    motion_ = cv::Mat::zeros(bgr.size(), CV_8U);
  } else {
    cv::absdiff(bgr, previous_, diff_);
    cv::transform(diff_, sum_, cv::Matx13f(1, 1, 1));
    cv::compare(sum_, options_.difference, motion_, cv::CMP_GT);
    if (options_.dilate > 1)
      cv::dilate(motion_, motion_,
                 cv::getStructuringElement(cv::MORPH_RECT, {options_.dilate, options_.dilate}));
  }
  bgr.copyTo(previous_);
  frame_share_ =
      motion_.empty() ? 0.0 : double(cv::countNonZero(motion_)) / double(motion_.total());
  return motion_;
}

std::vector<SkinRegion> MovingSkin::regions(const cv::Mat& bgr, const cv::Mat& skin_mask) {
  motion(bgr);
  cv::bitwise_and(skin_mask, motion_, moving_skin_);
  const bool camera_moves = frame_share_ > options_.max_frame_share;
  switch (camera_moves ? MotionMode::none : options_.mode) {
    case MotionMode::none:
      return extract_regions(skin_mask, options_.min_area);
    case MotionMode::restrict:
      return extract_regions(moving_skin_, options_.min_area);
    case MotionMode::filter:
      break;
  }
  std::vector<SkinRegion> kept;
  cv::Mat one;
  for (auto& r : extract_regions(skin_mask, options_.min_area)) {
    // The region's pixels: its filled contour, as the tracker reads it (regions_io.hpp).
    one = cv::Mat::zeros(r.box.size(), CV_8U);
    cv::fillPoly(one, std::vector<std::vector<cv::Point>>{r.polygon}, 255, cv::LINE_8, 0,
                 -r.box.tl());
    cv::bitwise_and(one, skin_mask(r.box), one);
    const int all = cv::countNonZero(one);
    cv::bitwise_and(one, motion_(r.box), one);
    if (all > 0 && cv::countNonZero(one) >= options_.min_moving_share * all)
      kept.push_back(std::move(r));
  }
  return kept;
}

}  // namespace werkbank::perception
