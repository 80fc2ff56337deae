// The chromaticity lookup table of the skin classification (chromaticity_lut.hpp).
#include "werkbank/perception/skin/chromaticity_lut.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "cpu_features.hpp"

#ifdef WERKBANK_HAVE_AVX2_PATHS
#include <immintrin.h>
#endif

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
  skin_box_ = Box{};
  min_sum_ = std::max(1, min_intensity);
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
        if (!(p >= model.s_class)) continue;  // Eq. 4.12: below S_class is non-skin
        if (k == 0) continue;                 // too dark / black
        labels_[k] = 255;
        if (skin_box_.empty()) skin_box_ = Box{ri, ri, gi, gi};
        skin_box_.r_lo = std::min(skin_box_.r_lo, ri);
        skin_box_.r_hi = std::max(skin_box_.r_hi, ri);
        skin_box_.g_lo = std::min(skin_box_.g_lo, gi);
        skin_box_.g_hi = std::max(skin_box_.g_hi, gi);
      }
    }
  }
}

namespace {

// r_bin = (R * q + 2^15) >> 16, g_bin likewise, q = reciprocal[B + G + R] (see build()).
void classify_row_scalar(const std::uint8_t* s, std::uint8_t* d, int n, const std::uint8_t* lut,
                         const std::uint32_t* rec) {
  for (int x = 0; x < n; ++x, s += 3) {
    const std::uint32_t b = s[0], g = s[1], r = s[2];
    const std::uint32_t q = rec[b + g + r];
    const std::uint32_t rb = (r * q + 32768u) >> 16;  // Eq. 4.1, quantised
    const std::uint32_t gb = (g * q + 32768u) >> 16;
    d[x] = lut[(rb << 8) | gb];
  }
}

#ifdef WERKBANK_HAVE_AVX2_PATHS
// The same arithmetic on eight pixels at once (AVX2: the reciprocal and the label are
// gathered), bit for bit the scalar row's result; chosen at run time when the CPU has AVX2.
// The label gather reads 4 bytes at the label's index: the table has 3 bytes of padding.
//
// Before the lookups, a test in exact integers: with q = 255 * 2^16 / sum + e, |e| <= 1/2,
// r_bin differs from 255 R / sum by at most 1/2 + 255/2^17 < 0.51, so 255 R < (r_lo - 1) sum
// means r_bin < r_lo, and 255 R > (r_hi + 1) sum means r_bin > r_hi (g likewise); such a pixel,
// and one with sum < min_sum, is outside the box of skin bins and gets 0. Eight pixels that
// all do are stored as zeros without a gather.
__attribute__((target("avx2"))) void classify_row_avx2(const std::uint8_t* s, std::uint8_t* d,
                                                       int n, const std::uint8_t* lut,
                                                       const std::uint32_t* rec,
                                                       const int bounds[5]) {
  // Pixels 0-3 from bytes 0-11 of the first load, pixels 4-7 from bytes 4-15 of the second
  // (loaded at byte 8), each B, G, R spread into the low three bytes of a 32-bit lane.
  const __m256i spread = _mm256_setr_epi8(0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1,  //
                                          4, 5, 6, -1, 7, 8, 9, -1, 10, 11, 12, -1, 13, 14, 15, -1);
  const __m256i byte = _mm256_set1_epi32(0xff), half = _mm256_set1_epi32(32768);
  // Byte 0 of each lane to the lane's bytes 0-3 (per 128-bit half).
  const __m256i gather_bytes =
      _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,  //
                       0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
  // r_lo - 1, r_hi + 1, g_lo - 1, g_hi + 1, min_sum.
  const __m256i r_lo = _mm256_set1_epi32(bounds[0]), r_hi = _mm256_set1_epi32(bounds[1]);
  const __m256i g_lo = _mm256_set1_epi32(bounds[2]), g_hi = _mm256_set1_epi32(bounds[3]);
  const __m256i min_sum = _mm256_set1_epi32(bounds[4]);
  int x = 0;
  for (; x + 8 <= n; x += 8, s += 24) {
    const __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
    const __m128i hi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 8));
    const __m256i v = _mm256_shuffle_epi8(_mm256_set_m128i(hi, lo), spread);
    const __m256i b = _mm256_and_si256(v, byte);
    const __m256i g = _mm256_and_si256(_mm256_srli_epi32(v, 8), byte);
    const __m256i r = _mm256_srli_epi32(v, 16);
    const __m256i sum = _mm256_add_epi32(_mm256_add_epi32(b, g), r);
    const __m256i r255 = _mm256_sub_epi32(_mm256_slli_epi32(r, 8), r);
    const __m256i g255 = _mm256_sub_epi32(_mm256_slli_epi32(g, 8), g);
    __m256i outside = _mm256_cmpgt_epi32(_mm256_mullo_epi32(r_lo, sum), r255);
    outside = _mm256_or_si256(outside, _mm256_cmpgt_epi32(r255, _mm256_mullo_epi32(r_hi, sum)));
    outside = _mm256_or_si256(outside, _mm256_cmpgt_epi32(_mm256_mullo_epi32(g_lo, sum), g255));
    outside = _mm256_or_si256(outside, _mm256_cmpgt_epi32(g255, _mm256_mullo_epi32(g_hi, sum)));
    outside = _mm256_or_si256(outside, _mm256_cmpgt_epi32(min_sum, sum));
    if (_mm256_movemask_epi8(outside) == -1) {
      std::memset(d + x, 0, 8);
      continue;
    }
    const __m256i q = _mm256_i32gather_epi32(reinterpret_cast<const int*>(rec), sum, 4);
    const __m256i rb = _mm256_srli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(r, q), half), 16);
    const __m256i gb = _mm256_srli_epi32(_mm256_add_epi32(_mm256_mullo_epi32(g, q), half), 16);
    const __m256i index = _mm256_or_si256(_mm256_slli_epi32(rb, 8), gb);
    const __m256i labels = _mm256_shuffle_epi8(
        _mm256_i32gather_epi32(reinterpret_cast<const int*>(lut), index, 1), gather_bytes);
    const std::uint32_t first = static_cast<std::uint32_t>(_mm256_extract_epi32(labels, 0));
    const std::uint32_t second = static_cast<std::uint32_t>(_mm256_extract_epi32(labels, 4));
    std::memcpy(d + x, &first, 4);
    std::memcpy(d + x + 4, &second, 4);
  }
  classify_row_scalar(s, d + x, n - x, lut, rec);
}

#endif

}  // namespace

void ChromaticityLut::classify(const cv::Mat& bgr, cv::Mat& mask) const {
  CV_Assert(bgr.type() == CV_8UC3);
  mask.create(bgr.size(), CV_8U);
  if (skin_box_.empty()) {
    mask.setTo(0);
    return;
  }
#ifdef WERKBANK_HAVE_AVX2_PATHS
  if (detail::cpu_has_avx2()) {
    const int bounds[5] = {skin_box_.r_lo - 1, skin_box_.r_hi + 1, skin_box_.g_lo - 1,
                           skin_box_.g_hi + 1, min_sum_};
    for (int y = 0; y < bgr.rows; ++y)
      classify_row_avx2(bgr.ptr<std::uint8_t>(y), mask.ptr<std::uint8_t>(y), bgr.cols,
                        labels_.data(), reciprocal_.data(), bounds);
    return;
  }
#endif
  for (int y = 0; y < bgr.rows; ++y)
    classify_row_scalar(bgr.ptr<std::uint8_t>(y), mask.ptr<std::uint8_t>(y), bgr.cols,
                        labels_.data(), reciprocal_.data());
}

}  // namespace werkbank::perception
