#include "vision/detectors/masked_median.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

// The median bin as OpenCV's histogram gives it, over the pixels where `mask` is non-zero.
int ReferenceMedian(const cv::Mat& values, const cv::Mat& mask) {
  const int channels[] = {0}, sizes[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&values, 1, channels, mask, hist, 1, sizes, ranges);
  const double total = cv::sum(hist)[0];
  double seen = 0;
  int bin = 0;
  for (; bin < 255 && seen + hist.at<float>(bin) < total / 2; ++bin) seen += hist.at<float>(bin);
  return bin;
}

// Blobs of grass-like values (narrow spread around a level, many equal neighbours) and masks of
// rectangles: the shapes the pipeline gives it. Every other seed the masks are 1 and 2, non-zero
// both with no bit in common.
TEST(MaskedMedianTest, MatchesOpenCvHistogramsUnderTwoMasks) {
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> level(20, 235), spread(0, 20), w(13, 97), h(9, 71);
    const cv::Size size(w(rng), h(rng));
    cv::Mat a(size, CV_8U), b(size, CV_8U);
    cv::randu(a, level(rng) - spread(rng), level(rng) + 10);
    cv::randn(b, level(rng), spread(rng) + 1);
    cv::Mat m1 = cv::Mat::zeros(size, CV_8U), m2 = cv::Mat::zeros(size, CV_8U);
    for (int k = 0; k < 4; ++k) {
      cv::rectangle(m1, cv::Rect(rng() % size.width, rng() % size.height, w(rng), h(rng)), cv::Scalar(seed % 2 ? 255 : 1), cv::FILLED);
      cv::rectangle(m2, cv::Rect(rng() % size.width, rng() % size.height, w(rng), h(rng)), cv::Scalar(seed % 2 ? 7 : 2), cv::FILLED);
    }
    cv::Mat both;
    cv::bitwise_and(m1 != 0, m2 != 0, both);
    const int count = cv::countNonZero(both);
    const auto [ma, mb] = MaskedMedians8U(a, b, m1, m2, 1);
    if (count == 0) {
      EXPECT_EQ(ma, -1) << "seed " << seed;
      continue;
    }
    EXPECT_EQ(ma, ReferenceMedian(a, both)) << "seed " << seed;
    EXPECT_EQ(mb, ReferenceMedian(b, both)) << "seed " << seed;
    EXPECT_EQ(MaskedMedians8U(a, b, m1, m2, count + 1), std::make_pair(-1, -1)) << "seed " << seed;
    EXPECT_EQ(MaskedMedians8U(a, b, m1, m2, count).first, ma) << "seed " << seed;
  }
}

TEST(MaskedMedianTest, EvenCountsTakeTheLowerMiddle) {
  // Values 10, 20, 30, 40 under the masks: half the total (2) is reached at 20.
  const cv::Mat a = (cv::Mat_<uint8_t>(1, 6) << 10, 20, 30, 40, 0, 255);
  const cv::Mat b = (cv::Mat_<uint8_t>(1, 6) << 5, 5, 9, 9, 0, 255);
  const cv::Mat m1 = (cv::Mat_<uint8_t>(1, 6) << 1, 1, 1, 1, 1, 0);
  const cv::Mat m2 = (cv::Mat_<uint8_t>(1, 6) << 1, 1, 1, 1, 0, 1);
  EXPECT_EQ(MaskedMedians8U(a, b, m1, m2, 4), std::make_pair(20, 5));
  EXPECT_EQ(MaskedMedians8U(a, b, m1, m2, 5), std::make_pair(-1, -1));
}

}  // namespace
}  // namespace sv::vision
