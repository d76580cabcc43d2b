// The colour check (colour_histograms.h): the Bhattacharyya distance is OpenCV's, a disc's
// histograms count its pixels, and a candidate's distance is to the nearest prototype.
#include "vision/learning/colour_histograms.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

TEST(ColourHistogramsTest, BhattacharyyaIsOpenCvsAndSeparatesWhatItShould) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<float> a(32), b(32);
    for (int i = 0; i < 32; ++i) {
      a[static_cast<size_t>(i)] = u(rng);
      b[static_cast<size_t>(i)] = trial % 3 == 0 ? 0.f : u(rng);
    }
    b[3] = 0.5f;
    const double ours = BhattacharyyaDistance(a, b);
    const double opencv = cv::compareHist(cv::Mat(a), cv::Mat(b), cv::HISTCMP_BHATTACHARYYA);
    EXPECT_NEAR(ours, opencv, 1e-6) << trial;
  }
  const std::vector<float> h = {0.2f, 0.3f, 0.5f, 0.f}, g = {0.f, 0.f, 0.f, 1.f};
  EXPECT_NEAR(BhattacharyyaDistance(h, h), 0.0, 1e-6);
  EXPECT_NEAR(BhattacharyyaDistance(h, g), 1.0, 1e-6);  // nothing in common
  EXPECT_DOUBLE_EQ(BhattacharyyaDistance(h, {0.f, 0.f, 0.f, 0.f}), 1.0);
}

TEST(ColourHistogramsTest, ADiscCountsItsPixelsAndTheNearestPrototypeDecides) {
  // A white disc (S 0, V 255) of radius 10 on grass (H 60, S 200, V 100) in HSV planes.
  cv::Mat hsv(60, 60, CV_8UC3, cv::Scalar(60, 200, 100));
  cv::circle(hsv, {30, 30}, 10, cv::Scalar(0, 0, 255), -1);
  std::array<cv::Mat, 3> planes;
  cv::split(hsv, planes);
  const HistogramBins bins;
  const HsvHistograms inside = DiscHistograms(planes, {30, 30}, 8, bins);
  EXPECT_FLOAT_EQ(inside.v.back(), 1.f);  // all of it white
  EXPECT_FLOAT_EQ(inside.s.front(), 1.f);
  const HsvHistograms ring = DiscHistograms(planes, {30, 30}, 20, bins);
  EXPECT_GT(ring.s[static_cast<size_t>(200 * bins.s / 256)], 0.5f);  // mostly grass
  BallColourModel model;
  model.bins = bins;
  EXPECT_DOUBLE_EQ(model.Distance(inside), 1.0);  // no prototypes: nothing is near
  model.prototypes = {ring, inside};
  EXPECT_NEAR(model.Distance(inside), 0.0, 1e-6);
  EXPECT_NEAR(model.Distance(ring), 0.0, 1e-6);
  model.prototypes = {ring};
  EXPECT_GT(model.Distance(inside), 0.5);
}

TEST(ColourHistogramsTest, TheHueOfGreyPixelsIsOneBinSoNoiseDoesNotMoveAWhiteBall) {
  // Two white discs, one clean (H 0, S 0) and one with the camera's noise (any hue, S below 30):
  // with the grey bin their hue histograms agree; without it they differ by the noise.
  cv::Mat clean(40, 40, CV_8UC3, cv::Scalar(0, 0, 240)), noisy(40, 40, CV_8UC3);
  cv::RNG rng(5);
  for (int y = 0; y < noisy.rows; ++y)
    for (int x = 0; x < noisy.cols; ++x)
      noisy.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(rng.uniform(0, 180)), static_cast<uchar>(rng.uniform(0, 30)), 240);
  std::array<cv::Mat, 3> pc, pn;
  cv::split(clean, pc);
  cv::split(noisy, pn);
  HistogramBins bins;
  ASSERT_GT(bins.grey_s, 30);
  const HsvHistograms a = DiscHistograms(pc, {20, 20}, 15, bins), b = DiscHistograms(pn, {20, 20}, 15, bins);
  ASSERT_EQ(a.h.size(), static_cast<size_t>(bins.h + 1));
  EXPECT_FLOAT_EQ(a.h.back(), 1.f);
  EXPECT_NEAR(BhattacharyyaDistance(a.h, b.h), 0.0, 1e-6);
  bins.grey_s = 0;
  const HsvHistograms a0 = DiscHistograms(pc, {20, 20}, 15, bins), b0 = DiscHistograms(pn, {20, 20}, 15, bins);
  ASSERT_EQ(a0.h.size(), static_cast<size_t>(bins.h));
  EXPECT_GT(BhattacharyyaDistance(a0.h, b0.h), 0.8);
  // A saturated pixel keeps its hue bin.
  cv::Mat orange(40, 40, CV_8UC3, cv::Scalar(15, 200, 200));
  std::array<cv::Mat, 3> po;
  cv::split(orange, po);
  const HsvHistograms o = DiscHistograms(po, {20, 20}, 15, HistogramBins{});
  EXPECT_FLOAT_EQ(o.h[static_cast<size_t>(15 * HistogramBins{}.h / 180)], 1.f);
}

}  // namespace
}  // namespace sv::vision
