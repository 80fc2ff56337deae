// The chromaticity lookup table of the skin classification (chromaticity_lut.hpp).
#include "werkbank/perception/chromaticity_lut.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace werkbank::perception {

void ChromaticityLut::build(const SkinModel& model, int min_intensity, const SkinLocus* locus) {
  // r_bin = round(255 R / (R+G+B)) = (R * reciprocal[sum] + 2^15) >> 16. Sums below
  // min_intensity get 0, which sends the pixel to bin (0,0), never skin.
  for (int s = 0; s < static_cast<int>(reciprocal_.size()); ++s) {
    reciprocal_[s] = (s == 0 || s < min_intensity)
                         ? 0u
                         : static_cast<std::uint32_t>(std::lround((255.0 * 65536.0) / s));
  }
  std::fill(labels_.begin(), labels_.end(), 0);
  evaluated_ = 0;
  if (model.empty()) return;
  // Only bins where some component can reach S_class are evaluated: for the mixture,
  // sum c_i p_i >= S needs c_i p_i >= S/M for some i, i.e. a Mahalanobis distance below
  // 2 ln(M c_i peak_i / S); for the per-region maximum, p_i >= S. Any positive S_class is
  // honoured exactly (a tiny one widens the box up to the whole table); S_class <= 0 makes
  // every bin skin that the locus and min_intensity allow, since p >= 0 everywhere.
  const double m =
      model.kind == ModelKind::mixture ? static_cast<double>(model.components.size()) : 1.0;
  std::vector<std::uint8_t> visited(labels_.size(), 0);
  // Clamp in double before converting: a loaded model may have any finite variance.
  auto bin = [](double v) {
    return static_cast<int>(std::clamp(std::isnan(v) ? 0.0 : v * 255.0, 0.0, 255.0));
  };
  for (const auto& c : model.components) {
    const double w = model.kind == ModelKind::mixture ? c.weight : 1.0;
    int r0 = 0, r1 = bins - 1, g0 = 0, g1 = bins - 1;
    if (model.s_class > 0.0) {
      const double ratio = m * w * c.gaussian.peak() / model.s_class;
      if (!(ratio > 1.0)) continue;
      const double d2 = 2.0 * std::log(ratio);
      const double er = std::sqrt(d2 * c.gaussian.var_rr), eg = std::sqrt(d2 * c.gaussian.var_gg);
      if (std::isfinite(er) && std::isfinite(eg)) {
        r0 = bin(std::floor((c.gaussian.mean_r - er) * 255.0) / 255.0);
        r1 = bin(std::ceil((c.gaussian.mean_r + er) * 255.0) / 255.0);
        g0 = bin(std::floor((c.gaussian.mean_g - eg) * 255.0) / 255.0);
        g1 = bin(std::ceil((c.gaussian.mean_g + eg) * 255.0) / 255.0);
      }
    }
    for (int ri = r0; ri <= r1; ++ri) {
      for (int gi = g0; gi <= g1 && ri + gi <= 255; ++gi) {
        const int k = ri * bins + gi;
        if (visited[k]) continue;
        visited[k] = 1;
        ++evaluated_;
        const double r = ri / 255.0, g = gi / 255.0;
        if (locus != nullptr && !locus->contains(r, g)) continue;
        const double p = model.probability(r, g);
        labels_[k] = p >= model.s_class ? 255 : 0;  // Eq. 4.12: below S_class is non-skin
      }
    }
  }
  labels_[0] = 0;  // too dark / black
}

void ChromaticityLut::classify(const cv::Mat& bgr, cv::Mat& mask) const {
  CV_Assert(bgr.type() == CV_8UC3);
  mask.create(bgr.size(), CV_8U);
  const std::uint8_t* lut = labels_.data();
  const std::uint32_t* rec = reciprocal_.data();
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* s = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* d = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, s += 3) {
      const std::uint32_t b = s[0], g = s[1], r = s[2];
      const std::uint32_t q = rec[b + g + r];
      const std::uint32_t rb = (r * q + 32768u) >> 16;  // Eq. 4.1, quantised
      const std::uint32_t gb = (g * q + 32768u) >> 16;
      d[x] = lut[(rb << 8) | gb];
    }
  }
}

}  // namespace werkbank::perception
