// The fast stages against the straightforward OpenCV calls: the binary box-count median
// (p. 85) against cv::medianBlur, the run-summed region statistics against
// cv::connectedComponentsWithStats, on random binary masks.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "werkbank/perception/skin/skin_segmenter.hpp"

namespace werkbank::perception {
namespace {

cv::Mat random_binary(cv::Size size, double density, cv::RNG& rng) {
  cv::Mat u(size, CV_32F);
  rng.fill(u, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat mask;
  cv::compare(u, density, mask, cv::CMP_LT);  // 255 where u < density
  return mask;
}

TEST(SkinMedian, EqualsOpenCvMedianBlurOnRandomBinaryMasks) {
  cv::RNG rng(7);
  const cv::Size sizes[] = {{1, 1}, {2, 3}, {5, 5}, {7, 4}, {31, 17}, {64, 48}, {161, 97}};
  const double densities[] = {0.1, 0.5, 0.9};
  int compared = 0;
  for (const int k : {3, 5}) {
    for (const auto& size : sizes) {
      for (const double d : densities) {
        const cv::Mat mask = random_binary(size, d, rng);
        cv::Mat expected, got;
        cv::medianBlur(mask, expected, k);
        binary_median(mask, got, k);
        ASSERT_EQ(got.size(), mask.size());
        EXPECT_EQ(cv::countNonZero(got != expected), 0)
            << "k=" << k << " size=" << size << " density=" << d;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 2 * 7 * 3);
}

TEST(SkinMedian, LargerKernelsAndBlobs) {
  // Blobs with holes and thin lines, k = 7 (cv::medianBlur's other algorithm for 8U).
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
  cv::circle(mask, {50, 60}, 30, 255, -1);
  cv::circle(mask, {50, 60}, 4, 0, -1);
  cv::line(mask, {0, 5}, {159, 100}, 255, 1);
  cv::rectangle(mask, {110, 10}, {158, 40}, 255, -1);
  cv::RNG rng(11);
  mask.setTo(0, random_binary(mask.size(), 0.05, rng));
  for (const int k : {3, 5, 7}) {
    cv::Mat expected, got;
    cv::medianBlur(mask, expected, k);
    binary_median(mask, got, k);
    EXPECT_EQ(cv::countNonZero(got != expected), 0) << "k=" << k;
  }
  cv::Mat same;
  binary_median(mask, same, 1);
  EXPECT_EQ(cv::countNonZero(same != mask), 0);
  // The 5x5 median removes an isolated pixel and fills a one-pixel hole.
  cv::Mat dot = cv::Mat::zeros(9, 9, CV_8U), hole(9, 9, CV_8U, cv::Scalar(255)), out;
  dot.at<std::uint8_t>(4, 4) = 255;
  hole.at<std::uint8_t>(4, 4) = 0;
  binary_median(dot, out, 5);
  EXPECT_EQ(cv::countNonZero(out), 0);
  binary_median(hole, out, 5);
  EXPECT_EQ(cv::countNonZero(out), 81);
}

TEST(SkinMedian, RegionStatisticsEqualConnectedComponentsWithStats) {
  cv::RNG rng(3);
  int regions = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const cv::Size size(20 + 37 * trial, 15 + 23 * trial);
    cv::Mat mask;
    binary_median(random_binary(size, 0.35 + 0.02 * trial, rng), mask, 3);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    const int min_area = 1 + trial % 4;
    const auto got = extract_regions(mask, min_area);
    std::size_t j = 0;
    for (int i = 1; i < n; ++i) {
      if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
      ASSERT_LT(j, got.size());
      const SkinRegion& r = got[j++];
      EXPECT_EQ(r.area, stats.at<int>(i, cv::CC_STAT_AREA));
      EXPECT_EQ(
          r.box,
          cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                   stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)));
      EXPECT_DOUBLE_EQ(r.x, centroids.at<double>(i, 0));
      EXPECT_DOUBLE_EQ(r.y, centroids.at<double>(i, 1));
      ++regions;
    }
    EXPECT_EQ(j, got.size());
  }
  EXPECT_GT(regions, 50);
}

}  // namespace
}  // namespace werkbank::perception
