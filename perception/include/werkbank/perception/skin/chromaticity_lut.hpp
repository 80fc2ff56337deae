#pragma once
// The skin classification as a lookup table (thesis p. 85-86): the label p >= S_class
// (Eq. 4.12) of every quantised r-g chromaticity (Eq. 4.1), so a frame is classified without
// a division or an exp per pixel.
//
//   ChromaticityLut lut;
//   lut.build(model, /*min_intensity=*/30, &locus);
//   lut.classify(bgr, mask);   // CV_8U, 255 = skin

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "werkbank/perception/skin/skin_locus.hpp"
#include "werkbank/perception/skin/skin_model.hpp"

namespace werkbank::perception {

// A 256 x 256 lookup table over quantised chromaticity (r, g in steps of 1/255): the label
// (p >= S_class, Eq. 4.12) of every chromaticity bin, and the index computation from B, G, R
// with a reciprocal table (no division, no exp per pixel); eight pixels at once with AVX2
// when the CPU has it (the same integers, bit for bit). Skin bins lie in a small box of the
// table: eight pixels whose chromaticity is at least one bin outside that box (a test in exact
// integers, R+G+B times the box's bounds) get 0 without a lookup.
class ChromaticityLut {
 public:
  static constexpr int bins = 256;
  // locus: when given, bins outside it (Eq. 4.9) are never skin.
  void build(const SkinModel& model, int min_intensity, const SkinLocus* locus = nullptr);
  // Classifies a CV_8UC3 BGR image (or ROI) into a CV_8U mask (255 = skin).
  void classify(const cv::Mat& bgr, cv::Mat& mask) const;
  std::uint8_t label(int r_bin, int g_bin) const { return labels_[r_bin * bins + g_bin]; }
  int entries_evaluated() const { return evaluated_; }

 private:
  // bins * bins labels and 3 bytes of padding (classify() may read 4 bytes at a label).
  std::vector<std::uint8_t> labels_ = std::vector<std::uint8_t>(bins * bins + 3, 0);
  std::vector<std::uint32_t> reciprocal_ = std::vector<std::uint32_t>(766, 0);
  int evaluated_ = 0;
  // The box of bins that are skin (r_lo > r_hi: none), and the smallest R+G+B with a label.
  struct Box {
    int r_lo = 1, r_hi = 0, g_lo = 1, g_hi = 0;
    bool empty() const { return r_lo > r_hi; }
  };
  Box skin_box_;
  int min_sum_ = 1;
};

}  // namespace werkbank::perception
