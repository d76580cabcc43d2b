#include "vision/detectors/connected_components.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

// Random blobs of several sizes, touching the borders too.
cv::Mat RandomMask(unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
  std::uniform_int_distribution<int> x(-5, 165), y(-5, 125), r(1, 9);
  for (int k = 0; k < 40; ++k) cv::circle(mask, {x(rng), y(rng)}, r(rng), cv::Scalar(255), cv::FILLED);
  std::uniform_int_distribution<int> row(0, 119), col(0, 159);
  for (int k = 0; k < 200; ++k) mask.at<uint8_t>(row(rng), col(rng)) = 255;  // single pixels
  return mask;
}

// The whole mask and a part of it (rows not contiguous, a width that is no multiple of 16).
TEST(ConnectedComponentsTest, MatchesOpenCvStatisticsForEveryComponent) {
  for (unsigned seed = 1; seed <= 20; ++seed)
    for (const cv::Mat& mask : {RandomMask(seed), RandomMask(seed)(cv::Rect(3, 2, 150, 113))})
      for (const int connectivity : {4, 8}) {
        cv::Mat labels, stats, ref_labels, ref_stats, centroids;
        const int n = ConnectedComponentsWithBoxes(mask, labels, stats, connectivity);
        const int ref_n = cv::connectedComponentsWithStats(mask, ref_labels, ref_stats, centroids, connectivity, CV_32S);
        ASSERT_EQ(n, ref_n) << "seed " << seed;
        ASSERT_EQ(cv::countNonZero(labels != ref_labels), 0) << "seed " << seed;
        for (int i = 1; i < n; ++i)
          for (int c = 0; c < 5; ++c) ASSERT_EQ(stats.at<int>(i, c), ref_stats.at<int>(i, c)) << "seed " << seed << " label " << i;
        EXPECT_EQ(stats.at<int>(0, cv::CC_STAT_AREA), ref_stats.at<int>(0, cv::CC_STAT_AREA));
      }
}

TEST(ConnectedComponentsTest, EmptyAndFullMasks) {
  cv::Mat labels, stats;
  EXPECT_EQ(ConnectedComponentsWithBoxes(cv::Mat::zeros(10, 12, CV_8U), labels, stats), 1);
  EXPECT_EQ(stats.at<int>(0, cv::CC_STAT_AREA), 120);
  EXPECT_EQ(ConnectedComponentsWithBoxes(cv::Mat(10, 12, CV_8U, cv::Scalar(255)), labels, stats), 2);
  EXPECT_EQ(stats.at<int>(1, cv::CC_STAT_AREA), 120);
  EXPECT_EQ(stats.at<int>(1, cv::CC_STAT_WIDTH), 12);
  EXPECT_EQ(stats.at<int>(1, cv::CC_STAT_HEIGHT), 10);
  EXPECT_EQ(stats.at<int>(0, cv::CC_STAT_AREA), 0);
}

}  // namespace
}  // namespace sv::vision
