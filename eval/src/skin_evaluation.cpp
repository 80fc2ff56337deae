// Labelled pixels, rates, operating points and mask scores (skin_evaluation.hpp).
#include "werkbank/eval/skin_evaluation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

namespace werkbank::eval {

Result<std::vector<LabelledPixel>> parse_uci_pixels(const std::string& text,
                                                    const std::string& where) {
  std::vector<LabelledPixel> out;
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line;
    const char* p = text.data() + pos;
    const char* e = text.data() + end;
    pos = end + 1;
    int v[4];
    int n = 0;
    bool bad = false;
    while (p < e && n <= 4) {
      while (p < e && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p == e) break;
      if (n == 4) {
        bad = true;
        break;
      }
      auto [q, ec] = std::from_chars(p, e, v[n]);
      if (ec != std::errc() || (q < e && *q != ' ' && *q != '\t' && *q != '\r')) {
        bad = true;
        break;
      }
      p = q;
      ++n;
    }
    if (n == 0 && !bad) continue;  // blank line
    if (bad || n != 4)
      return Error{where + ":" + std::to_string(line) + ": expected 'B G R label' (4 integers)"};
    for (int k = 0; k < 3; ++k)
      if (v[k] < 0 || v[k] > 255)
        return Error{where + ":" + std::to_string(line) + ": colour values must be in [0,255]"};
    if (v[3] != 1 && v[3] != 2)
      return Error{where + ":" + std::to_string(line) +
                   ": label must be 1 (skin) or 2 (non-skin), got " + std::to_string(v[3])};
    out.push_back({static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
                   static_cast<std::uint8_t>(v[2]), v[3] == 1});
  }
  return out;
}

Result<std::vector<LabelledPixel>> load_uci_pixels(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open pixel file " + path.string()};
  std::ostringstream s;
  s << in.rdbuf();
  return parse_uci_pixels(s.str(), path.string());
}

std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> split_pixels(
    const std::vector<LabelledPixel>& pixels, double train_share, std::uint64_t seed) {
  std::vector<std::size_t> order(pixels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  const auto cut = static_cast<std::size_t>(train_share * static_cast<double>(pixels.size()));
  std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    (i < cut ? out.first : out.second).push_back(pixels[order[i]]);
  return out;
}

std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> split_distinct_pixels(
    const std::vector<LabelledPixel>& pixels, double train_share, std::uint64_t seed) {
  const auto colour = [](const LabelledPixel& p) {
    return (std::uint32_t{p.b} << 16) | (std::uint32_t{p.g} << 8) | std::uint32_t{p.r};
  };
  // Distinct rows in first-seen order, grouped by colour.
  std::map<std::uint32_t, std::vector<LabelledPixel>> by_colour;
  std::vector<std::uint32_t> colours;
  std::size_t distinct = 0;
  for (const auto& p : pixels) {
    auto [it, added] = by_colour.try_emplace(colour(p));
    if (added) colours.push_back(it->first);
    const bool twin = std::any_of(it->second.begin(), it->second.end(),
                                  [&](const LabelledPixel& q) { return q.skin == p.skin; });
    if (twin) continue;
    it->second.push_back(p);
    ++distinct;
  }
  std::mt19937_64 rng(seed);
  std::shuffle(colours.begin(), colours.end(), rng);
  const auto cut = static_cast<std::size_t>(train_share * static_cast<double>(distinct));
  std::pair<std::vector<LabelledPixel>, std::vector<LabelledPixel>> out;
  for (const auto c : colours) {
    auto& half = out.first.size() < cut ? out.first : out.second;
    const auto& rows = by_colour[c];
    half.insert(half.end(), rows.begin(), rows.end());
  }
  return out;
}

PixelRates rate_pixels(const std::vector<LabelledPixel>& pixels,
                       const std::function<bool(const LabelledPixel&)>& says_skin) {
  PixelRates r;
  for (const auto& p : pixels) {
    const bool s = says_skin(p);
    if (p.skin) {
      ++r.skin;
      r.true_positives += s ? 1 : 0;
    } else {
      ++r.non_skin;
      r.false_positives += s ? 1 : 0;
    }
  }
  return r;
}

double threshold_at_false_positive_rate(std::vector<double> scores, double fpr) {
  if (scores.empty()) return 0.0;
  std::sort(scores.begin(), scores.end(), std::greater<>());
  // Allow k = floor(fpr * n) negatives at or above the threshold: take the score just
  // above the (k+1)-th largest.
  const auto k = static_cast<std::size_t>(std::floor(fpr * static_cast<double>(scores.size())));
  if (k >= scores.size()) return scores.back();
  const double next = scores[k];
  return std::nextafter(next, std::numeric_limits<double>::infinity());
}

double MaskScore::precision() const {
  const auto d = true_positives + false_positives;
  return d ? double(true_positives) / d : 0.0;
}
double MaskScore::recall() const {
  const auto d = true_positives + false_negatives;
  return d ? double(true_positives) / d : 0.0;
}
double MaskScore::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

MaskScore score_mask(const cv::Mat& predicted, const cv::Mat& truth) {
  CV_Assert(predicted.type() == CV_8U && truth.type() == CV_8U && predicted.size() == truth.size());
  MaskScore s;
  for (int y = 0; y < truth.rows; ++y) {
    const std::uint8_t* p = predicted.ptr<std::uint8_t>(y);
    const std::uint8_t* t = truth.ptr<std::uint8_t>(y);
    for (int x = 0; x < truth.cols; ++x) {
      const bool ps = p[x] != 0, ts = t[x] > 127;
      s.true_positives += (ps && ts) ? 1 : 0;
      s.false_positives += (ps && !ts) ? 1 : 0;
      s.false_negatives += (!ps && ts) ? 1 : 0;
    }
  }
  return s;
}

}  // namespace werkbank::eval
