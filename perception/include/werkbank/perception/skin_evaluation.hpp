#pragma once
// Measuring skin segmentation on labelled data: UCI-format pixel files (B G R label),
// ground-truth masks (Pratheepan), and lighting ramps made from photos.
//
//   auto pixels = load_uci_pixels(shared_data_directory() / "skin/uci/Skin_NonSkin.txt");
//   auto [train, test] = split_pixels(*pixels, 0.5, 7);
//   PixelRates rates = rate(test, [&](const LabelledPixel& p) { return model_says_skin(p); });

#include <cstdint>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "werkbank/core/result.hpp"
#include "werkbank/perception/skin_colour.hpp"

namespace werkbank::perception {

struct LabelledPixel {
  std::uint8_t b = 0, g = 0, r = 0;
  bool skin = false;
  Chromaticity chroma() const { return chromaticity(r, g, b); }
};

// Reads a UCI "Skin Segmentation" file: one `B G R label` row per line (tabs or spaces,
// CRLF allowed), label 1 = skin, 2 = non-skin. A malformed line is an error naming its line.
Result<std::vector<LabelledPixel>> load_uci_pixels(const std::filesystem::path& path);
Result<std::vector<LabelledPixel>> parse_uci_pixels(const std::string& text,
                                                    const std::string& where);

// A fixed random split (seeded): `train_share` of the pixels to the first half.
std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> split_pixels(
    const std::vector<LabelledPixel>& pixels, double train_share, std::uint64_t seed);

struct PixelRates {
  std::size_t skin = 0, non_skin = 0;
  std::size_t true_positives = 0, false_positives = 0;
  double true_positive_rate() const { return skin ? double(true_positives) / skin : 0.0; }
  double false_positive_rate() const { return non_skin ? double(false_positives) / non_skin : 0.0; }
};
PixelRates rate_pixels(const std::vector<LabelledPixel>& pixels,
                       const std::function<bool(const LabelledPixel&)>& says_skin);

// The score threshold that lets at most `fpr` of the non-skin pixels through (scores >= it
// are skin): the operating point "skin found at <= 1 % false positives".
double threshold_at_false_positive_rate(std::vector<double> non_skin_scores, double fpr);

struct MaskScore {
  std::size_t true_positives = 0, false_positives = 0, false_negatives = 0;
  double precision() const;
  double recall() const;
  double f1() const;
};
// Pixel precision / recall / F1 of `predicted` against `truth` (both CV_8U, != 0 is skin;
// truth may be larger than 127 only where marked: values > 127 count as skin).
MaskScore score_mask(const cv::Mat& predicted, const cv::Mat& truth);

// One frame of a lighting ramp (README, "Skin colour segmentation"): the colour temperature
// moves from the photo's own towards warm tungsten light and the brightness falls, linearly
// in s in [0,1]: gains B = 1 - 0.5 s, G = 1 - 0.25 s, R = 1; brightness 1 - 0.45 s.
cv::Mat lighting_ramp_frame(const cv::Mat& bgr, double s);

}  // namespace werkbank::perception
