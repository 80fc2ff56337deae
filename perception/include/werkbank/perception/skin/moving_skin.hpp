#pragma once
// Moving skin: frame differencing of consecutive person-camera frames, to prefer the skin
// regions that move (a hand) over static skin-coloured background (a wooden table). Thesis
// p. 82-87 uses motion for the waving-hand initialisation and for the update regions; here it
// also chooses which skin pixels reach the tracker.
//
//   MovingSkin motion(options);
//   for (frame : video) {
//     SkinFrame skin = segmenter.process(frame, t);
//     std::vector<SkinRegion> moving = motion.regions(frame, skin.mask);  // empty on frame 0
//   }
//
// mode restrict: the skin mask AND the dilated difference mask, then connected components —
// a hand merged with the table becomes the moving part alone. mode filter: the whole skin
// regions with at least min_moving_share of their pixels moving.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin/skin_regions.hpp"

namespace werkbank::perception {

enum class MotionMode { none, filter, restrict };
std::string to_string(MotionMode mode);
Result<MotionMode> parse_motion_mode(const std::string& word);

struct MotionOptions {
  MotionMode mode = MotionMode::restrict;
  int difference = 25;            // a pixel moves when |I_t - I_{t-1}| summed over B,G,R > this
  int dilate = 9;                 // the difference mask is dilated by a square of this size (odd)
  int min_area = 50;              // moving regions with fewer pixels are dropped
  double min_moving_share = 0.1;  // filter: share of a skin region's pixels that must move
  // When more than this share of the frame moves (the camera moves), motion says nothing
  // about the hand: the frame's skin regions are all kept (as mode none). 1 = never.
  double max_frame_share = 1.0;
  Status validate() const;
};

class MovingSkin {
 public:
  explicit MovingSkin(MotionOptions options = {});
  // The pixels that changed since the previous frame given here (dilated), CV_8U 0/255; all
  // zero on the first frame.
  const cv::Mat& motion(const cv::Mat& bgr);
  // The skin regions of `skin_mask` that move (per the mode; `none` = all of them), after
  // motion(bgr) of this frame; calls motion(bgr) itself.
  std::vector<SkinRegion> regions(const cv::Mat& bgr, const cv::Mat& skin_mask);
  // The moving skin pixels of the last regions() call (mode restrict; else the mask of the
  // kept regions' pixels is not formed and this is the skin mask AND motion).
  const cv::Mat& moving_skin() const { return moving_skin_; }
  const MotionOptions& options() const { return options_; }
  // The share of the last frame's pixels that moved (after dilation).
  double frame_share() const { return frame_share_; }

 private:
  MotionOptions options_;
  cv::Mat previous_, diff_, sum_, motion_, moving_skin_;
  double frame_share_ = 0.0;
};

}  // namespace werkbank::perception
