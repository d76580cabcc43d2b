#include "vision/detectors/probabilistic_hough.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/synth_view.h"

namespace sv::vision {
namespace {

// Straight lines at random angles and lengths, dashed ones, and scattered single points.
cv::Mat RandomEdges(unsigned seed, cv::Size size, int lines, int points) {
  std::mt19937 rng(seed);
  cv::Mat edges = cv::Mat::zeros(size, CV_8U);
  std::uniform_int_distribution<int> x(-20, size.width + 20), y(-20, size.height + 20);
  for (int k = 0; k < lines; ++k) cv::line(edges, {x(rng), y(rng)}, {x(rng), y(rng)}, cv::Scalar(255), 1);
  for (int k = 0; k < lines / 2; ++k) {  // dashed: gaps of several pixels
    const cv::Point a(x(rng), y(rng)), b(x(rng), y(rng));
    for (double t = 0; t < 1; t += 0.05) cv::line(edges, a + (b - a) * t, a + (b - a) * (t + 0.03), cv::Scalar(255), 1);
  }
  std::uniform_int_distribution<int> col(0, size.width - 1), row(0, size.height - 1);
  for (int k = 0; k < points; ++k) edges.at<uint8_t>(row(rng), col(rng)) = 255;
  return edges;
}

struct Parameters {
  double rho, theta;
  int threshold;
  double min_length, max_gap;
};

void ExpectSameAsOpenCv(const cv::Mat& edges, const Parameters& p, const std::string& what) {
  std::vector<cv::Vec4i> ours{{1, 2, 3, 4}}, theirs;  // a stale entry, to be replaced
  ProbabilisticHough(edges, ours, p.rho, p.theta, p.threshold, p.min_length, p.max_gap);
  cv::HoughLinesP(edges, theirs, p.rho, p.theta, p.threshold, p.min_length, p.max_gap);
  ASSERT_EQ(ours.size(), theirs.size()) << what;
  for (size_t i = 0; i < ours.size(); ++i) ASSERT_EQ(ours[i], theirs[i]) << what << ", segment " << i;
}

const Parameters kSettings[] = {
    {1.0, CV_PI / 180, 18, 16, 4},   // the field lines' defaults
    {1.0, CV_PI / 180, 12, 7, 2},    // the goal posts' (at half resolution)
    {2.0, CV_PI / 90, 10, 10, 0},    // coarse, no gaps allowed
    {0.5, CV_PI / 360, 25, 30, 8},   // fine
    {1.0, 0.013, 5, 3, 1},           // an angle step that does not divide pi
};

TEST(ProbabilisticHoughTest, SameSegmentsAsOpenCvOnRandomEdges) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const cv::Mat edges = RandomEdges(seed, {160 + 13 * static_cast<int>(seed), 120}, 12, 150);
    for (size_t s = 0; s < std::size(kSettings); ++s)
      ExpectSameAsOpenCv(edges, kSettings[s], "seed " + std::to_string(seed) + ", setting " + std::to_string(s));
  }
  // Narrow and tall, as the goal posts' strips: rho runs from -width to the diagonal.
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const cv::Mat edges = RandomEdges(100 + seed, {8 + 5 * static_cast<int>(seed), 240}, 10, 60);
    for (size_t s = 0; s < std::size(kSettings); ++s)
      ExpectSameAsOpenCv(edges, kSettings[s], "narrow, seed " + std::to_string(seed) + ", setting " + std::to_string(s));
  }
}

TEST(ProbabilisticHoughTest, SameSegmentsAsOpenCvOnARenderedFrame) {
  const test::SynthView v = test::RenderView(MakeFieldScene(FieldDimensions{}), {-1.5, 0.5, 0.3}, 0.2, 0.6);
  cv::Mat hsv, edges;
  cv::cvtColor(v.out.bgr, hsv, cv::COLOR_BGR2HSV);
  cv::extractChannel(hsv, hsv, 2);
  cv::Canny(hsv, edges, 25, 75, 3, true);
  ASSERT_GT(cv::countNonZero(edges), 2000);
  ExpectSameAsOpenCv(edges, kSettings[0], "whole frame");
  // A strip of the frame (rows not contiguous in memory), as the goal-post stage passes them.
  ExpectSameAsOpenCv(edges(cv::Rect(200, 40, 90, 300)), kSettings[1], "strip");
}

TEST(ProbabilisticHoughTest, DenseEdgesUseTheWideCounter) {
  // More edge points than a 16-bit count holds.
  cv::Mat edges = RandomEdges(7, {260, 200}, 40, 0);
  cv::Mat noise(edges.size(), CV_8U);
  cv::randu(noise, 0, 256);
  edges |= noise > 90;
  ASSERT_GT(cv::countNonZero(edges), 32767);
  ExpectSameAsOpenCv(edges, {1.0, CV_PI / 180, 60, 20, 2}, "dense");
}

TEST(ProbabilisticHoughTest, EmptyAndDegenerateImages) {
  std::vector<cv::Vec4i> segments{{1, 2, 3, 4}};
  ProbabilisticHough(cv::Mat::zeros(30, 40, CV_8U), segments, 1, CV_PI / 180, 5, 3, 1);
  EXPECT_TRUE(segments.empty());
  ProbabilisticHough(cv::Mat(), segments, 1, CV_PI / 180, 5, 3, 1);
  EXPECT_TRUE(segments.empty());
  cv::Mat one_row = cv::Mat::zeros(1, 50, CV_8U);
  one_row.colRange(5, 45).setTo(255);
  ExpectSameAsOpenCv(one_row, {1.0, CV_PI / 180, 5, 10, 1}, "one row");
  cv::Mat one_col = cv::Mat::zeros(50, 1, CV_8U);
  one_col.rowRange(2, 40).setTo(255);
  ExpectSameAsOpenCv(one_col, {1.0, CV_PI / 180, 5, 10, 1}, "one column");
}

}  // namespace
}  // namespace sv::vision
