// Median, connected components, region features, update regions (skin_regions.hpp).
#include "werkbank/perception/skin/skin_regions.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace werkbank::perception {

std::vector<cv::Point> stretch_polygon(const std::vector<cv::Point>& polygon, cv::Point2d centre,
                                       double factor) {
  const double s = std::sqrt(factor);  // area scales with s^2
  std::vector<cv::Point> out;
  out.reserve(polygon.size());
  for (const auto& p : polygon) {
    out.emplace_back(static_cast<int>(std::lround(centre.x + s * (p.x - centre.x))),
                     static_cast<int>(std::lround(centre.y + s * (p.y - centre.y))));
  }
  return out;
}

std::vector<cv::Point> face_ellipse(const cv::Rect& face, double scale) {
  std::vector<cv::Point> out;
  const cv::Point centre(face.x + face.width / 2, face.y + face.height / 2);
  const cv::Size axes(std::max(1, static_cast<int>(std::lround(scale * face.width))),
                      std::max(1, static_cast<int>(std::lround(scale * face.height))));
  cv::ellipse2Poly(centre, axes, 0, 0, 360, 10, out);
  return out;
}

void binary_median(const cv::Mat& mask, cv::Mat& out, int k) {
  CV_Assert(mask.type() == CV_8U && k >= 1 && k % 2 == 1 && k <= 15);
  CV_Assert(out.empty() || out.data != mask.data);
  out.create(mask.size(), CV_8U);
  const int w = mask.cols, h = mask.rows;
  if (w == 0 || h == 0) return;
  if (k == 1) {
    mask.copyTo(out);
    return;
  }
  const int r = k / 2;
  const int need = (k * k + 1) / 2;  // the median of k*k values of 0/255 is 255 iff >= need
  // cs[r + x]: count of 255 in column x over rows y-r..y+r (clamped = replicated border);
  // cs[0..r) and cs[r+w..) replicate the edge columns. Counts <= 15*15 fit in 8 bits.
  thread_local std::vector<std::uint8_t> cs, acc;
  cs.assign(static_cast<std::size_t>(w + 2 * r), 0);
  acc.resize(static_cast<std::size_t>(w));
  std::uint8_t* c = cs.data() + r;
  auto row = [&](int y) { return mask.ptr<std::uint8_t>(std::clamp(y, 0, h - 1)); };
  for (int dy = -r; dy <= r; ++dy) {
    const std::uint8_t* s = row(dy);
    for (int x = 0; x < w; ++x) c[x] = static_cast<std::uint8_t>(c[x] + (s[x] >> 7));
  }
  for (int y = 0; y < h; ++y) {
    if (y > 0) {
      const std::uint8_t* add = row(y + r);
      const std::uint8_t* sub = row(y - r - 1);
      for (int x = 0; x < w; ++x)
        c[x] = static_cast<std::uint8_t>(c[x] + (add[x] >> 7) - (sub[x] >> 7));
    }
    for (int i = 0; i < r; ++i) {
      cs[static_cast<std::size_t>(i)] = c[0];
      c[w + i] = c[w - 1];
    }
    std::uint8_t* a = acc.data();
    const std::uint8_t* b = cs.data();
    for (int x = 0; x < w; ++x) a[x] = b[x];
    for (int j = 1; j < k; ++j) {
      const std::uint8_t* bj = b + j;
      for (int x = 0; x < w; ++x) a[x] = static_cast<std::uint8_t>(a[x] + bj[x]);
    }
    std::uint8_t* d = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) d[x] = a[x] >= need ? 255 : 0;
  }
}

namespace {

// A run of non-zero pixels of one row, x in [a, b), and its union-find parent (a run index).
struct MaskRun {
  int y, a, b;
  int parent;
};

int root_of(std::vector<MaskRun>& runs, int i) {
  while (runs[static_cast<std::size_t>(i)].parent != i) {
    auto& r = runs[static_cast<std::size_t>(i)];
    r.parent = runs[static_cast<std::size_t>(r.parent)].parent;  // path halving
    i = r.parent;
  }
  return i;
}

}  // namespace

std::vector<SkinRegion> extract_regions(const cv::Mat& mask, int min_area) {
  CV_Assert(mask.type() == CV_8U);
  // 8-connected components of the runs of non-zero pixels (union-find over the runs of
  // adjacent rows) instead of a label image: the mask is mostly zero, skipped eight bytes at a
  // time. The components and their numbering are cv::connectedComponents' (8-connectivity):
  // its block-based scan (2x2 blocks, row pairs top to bottom, each left to right) numbers a
  // component by the first block it touches; tested against connectedComponentsWithStats.
  thread_local std::vector<MaskRun> runs;
  runs.clear();
  const int w = mask.cols;
  int previous_begin = 0, previous_end = 0;  // the runs of the row above
  for (int y = 0; y < mask.rows; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    const int row_begin = static_cast<int>(runs.size());
    int x = 0;
    int above = previous_begin;
    while (x < w) {
      // Skip zeros eight at a time.
      while (x + 8 <= w) {
        std::uint64_t word;
        std::memcpy(&word, m + x, 8);
        if (word != 0) break;
        x += 8;
      }
      while (x < w && m[x] == 0) ++x;
      if (x >= w) break;
      const int a = x;
      while (x < w && m[x] != 0) ++x;
      const int self = static_cast<int>(runs.size());
      runs.push_back({y, a, x, self});
      // Runs of the row above touching [a - 1, x]: c <= x and d >= a.
      while (above < previous_end && runs[static_cast<std::size_t>(above)].b < a) ++above;
      for (int k = above; k < previous_end && runs[static_cast<std::size_t>(k)].a <= x; ++k) {
        const int r1 = root_of(runs, k), r2 = root_of(runs, self);
        if (r1 != r2) runs[static_cast<std::size_t>(std::max(r1, r2))].parent = std::min(r1, r2);
      }
    }
    previous_begin = row_begin;
    previous_end = static_cast<int>(runs.size());
  }
  struct Stats {
    long long area = 0, sx = 0, sy = 0;
    int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1,
        y1 = -1;
    long long first_block = std::numeric_limits<long long>::max();  // (y/2, x/2) in scan order
    int first_run = -1, last_run = -1;                              // its runs, linked through next
  };
  thread_local std::vector<Stats> stats;
  thread_local std::vector<int> component, next;
  stats.clear();
  component.assign(runs.size(), -1);
  next.assign(runs.size(), -1);
  const long long blocks_per_row = w / 2 + 1;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const int root = root_of(runs, static_cast<int>(i));
    if (component[static_cast<std::size_t>(root)] < 0) {
      component[static_cast<std::size_t>(root)] = static_cast<int>(stats.size());
      stats.emplace_back();
    }
    const MaskRun& run = runs[i];
    Stats& st = stats[static_cast<std::size_t>(component[static_cast<std::size_t>(root)])];
    const long long len = run.b - run.a;
    st.area += len;
    st.sx += (static_cast<long long>(run.a) + run.b - 1) * len / 2;
    st.sy += static_cast<long long>(run.y) * len;
    st.x0 = std::min(st.x0, run.a);
    st.x1 = std::max(st.x1, run.b - 1);
    st.y0 = std::min(st.y0, run.y);
    st.y1 = std::max(st.y1, run.y);
    st.first_block = std::min(st.first_block, (run.y / 2) * blocks_per_row + run.a / 2);
    if (st.last_run >= 0)
      next[static_cast<std::size_t>(st.last_run)] = static_cast<int>(i);
    else
      st.first_run = static_cast<int>(i);
    st.last_run = static_cast<int>(i);
  }
  thread_local std::vector<int> order;
  order.resize(stats.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int p, int q) {
    return stats[static_cast<std::size_t>(p)].first_block <
           stats[static_cast<std::size_t>(q)].first_block;
  });
  thread_local cv::Mat sub;
  std::vector<SkinRegion> out;
  for (const int index : order) {
    const Stats& st = stats[static_cast<std::size_t>(index)];
    const int area = static_cast<int>(st.area);
    if (area < min_area || area == 0) continue;
    SkinRegion r;
    r.area = area;
    r.box = cv::Rect(st.x0, st.y0, st.x1 - st.x0 + 1, st.y1 - st.y0 + 1);
    r.x = static_cast<double>(st.sx) / static_cast<double>(area);
    r.y = static_cast<double>(st.sy) / static_cast<double>(area);
    // The component's own pixels in its box (what labels(box) == i gave).
    sub.create(r.box.size(), CV_8U);
    sub.setTo(0);
    for (int k = st.first_run; k >= 0; k = next[static_cast<std::size_t>(k)]) {
      const MaskRun& run = runs[static_cast<std::size_t>(k)];
      std::memset(sub.ptr<std::uint8_t>(run.y - st.y0) + (run.a - st.x0), 255,
                  static_cast<std::size_t>(run.b - run.a));
    }
    const cv::Moments m = cv::moments(sub, true);
    if (m.m00 > 0) {
      const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, c = m.mu02 / m.m00;
      const double common = std::sqrt(std::max(0.0, (a - c) * (a - c) / 4.0 + b * b));
      const double l1 = (a + c) / 2.0 + common, l2 = (a + c) / 2.0 - common;
      r.eccentricity = l1 > 0 ? std::sqrt(std::max(0.0, 1.0 - l2 / l1)) : 0.0;
      r.orientation = 0.5 * std::atan2(2.0 * b, a - c);
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(sub, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, r.box.tl());
    std::size_t best = 0;
    for (std::size_t k = 1; k < contours.size(); ++k)
      if (contours[k].size() > contours[best].size()) best = k;
    if (!contours.empty()) {
      const double perimeter = cv::arcLength(contours[best], true);
      // A one-pixel-wide contour has perimeter ~0; count the pixel boundary at least.
      const double p = std::max(perimeter, 2.0 * std::sqrt(std::numbers::pi * area));
      r.compactness = std::min(1.0, 4.0 * std::numbers::pi * area / (p * p));
      cv::approxPolyDP(contours[best], r.polygon, 1.0, true);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Chromaticity> skin_like_pixels(const cv::Mat& bgr, const cv::Mat& region_mask,
                                           const SkinLocus& locus, int min_intensity,
                                           int max_pixels) {
  CV_Assert(bgr.type() == CV_8UC3 && region_mask.type() == CV_8U &&
            bgr.size() == region_mask.size());
  const int count = cv::countNonZero(region_mask);
  std::vector<Chromaticity> out;
  if (count == 0 || max_pixels <= 0) return out;
  const int stride = std::max(1, (count + max_pixels - 1) / max_pixels);
  out.reserve(static_cast<std::size_t>(std::min(count, max_pixels)));
  int seen = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* m = region_mask.ptr<std::uint8_t>(y);
    const std::uint8_t* s = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      if (!m[x]) continue;
      if (seen++ % stride != 0) continue;
      const int b = s[3 * x], g = s[3 * x + 1], r = s[3 * x + 2];
      if (b + g + r < std::max(1, min_intensity)) continue;
      const Chromaticity c = chromaticity(r, g, b);
      if (locus.contains(c)) out.push_back(c);  // skin-locus filtering (Eq. 4.9)
    }
  }
  return out;
}

}  // namespace werkbank::perception
