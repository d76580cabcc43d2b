// Field lines against a line mask, on small synthetic masks: the skeleton of a painted band is
// one pixel wide and as long as the band; a segment along the band is all precision and covers
// its skeleton; a segment off the band counts against precision only; the tolerance is a
// distance in pixels.
#include "vision/evaluation/line_mask_score.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

LineDetection Segment(double ax, double ay, double bx, double by) {
  LineDetection l;
  l.a_px = {ax, ay};
  l.b_px = {bx, by};
  return l;
}

// A horizontal band 7 px thick from x = 10 to 89 around y = 30, in a 100 x 60 mask.
cv::Mat Band() {
  cv::Mat m = cv::Mat::zeros(60, 100, CV_8U);
  m(cv::Rect(10, 27, 80, 7)).setTo(1);
  return m;
}

TEST(LineMaskScoreTest, SkeletonOfABandIsOnePixelWideAlongItsMiddle) {
  const cv::Mat s = Skeleton(Band());
  const int n = cv::countNonZero(s);
  // Thinning shortens a band by about its half width at each end.
  EXPECT_GE(n, 70);
  EXPECT_LE(n, 80);
  for (int x = 0; x < s.cols; ++x) {
    int in_column = 0;
    for (int y = 0; y < s.rows; ++y)
      if (s.at<uchar>(y, x)) {
        ++in_column;
        EXPECT_NEAR(y, 30, 1) << x;
      }
    EXPECT_LE(in_column, 1) << x;
  }
  // A one-pixel line is its own skeleton; an empty mask has none.
  cv::Mat thin = cv::Mat::zeros(20, 20, CV_8U);
  cv::line(thin, {2, 10}, {17, 10}, cv::Scalar(1));
  EXPECT_EQ(cv::countNonZero(Skeleton(thin)), 16);
  EXPECT_EQ(cv::countNonZero(Skeleton(cv::Mat::zeros(5, 5, CV_8U))), 0);
}

TEST(LineMaskScoreTest, SegmentAlongTheBandIsPreciseAndCoversIt) {
  const LineMaskScore s = ScoreLinesAgainstMask({Segment(10, 28, 89, 28)}, Band(), {});
  EXPECT_EQ(s.segments, 1);
  EXPECT_DOUBLE_EQ(s.length_px, 79.0);
  EXPECT_DOUBLE_EQ(s.Precision(), 1.0);
  EXPECT_GT(s.skeleton_px, 0);
  EXPECT_DOUBLE_EQ(s.Recall(), 1.0);
}

TEST(LineMaskScoreTest, HalfTheBandCoveredGivesHalfTheRecall) {
  const LineMaskScore s = ScoreLinesAgainstMask({Segment(50, 30, 89, 30)}, Band(), {});
  EXPECT_DOUBLE_EQ(s.Precision(), 1.0);
  EXPECT_NEAR(s.Recall(), 0.5, 0.08);
}

TEST(LineMaskScoreTest, SegmentOffTheBandCountsAgainstPrecisionOnly) {
  // One segment on the band, one 20 px below it (y = 53, the band ends at y = 33) of the same length.
  const LineMaskScore s = ScoreLinesAgainstMask({Segment(10, 30, 89, 30), Segment(10, 53, 89, 53)}, Band(), {});
  EXPECT_EQ(s.segments, 2);
  EXPECT_NEAR(s.Precision(), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(s.Recall(), 1.0);
  // A segment crossing the band at right angles: only the part within 3 px of the band is on it.
  const LineMaskScore cross = ScoreLinesAgainstMask({Segment(50, 0, 50, 59)}, Band(), {});
  EXPECT_NEAR(cross.on_mask_length_px, 7 + 2 * 3, 1.5);
  EXPECT_LT(cross.Recall(), 0.15);
}

TEST(LineMaskScoreTest, ToleranceIsAPixelDistance) {
  // 5 px above the band's top row (y = 27): on it at a tolerance of 5, off at 4.
  LineMaskOptions loose, tight;
  loose.tolerance_px = 5.0;
  tight.tolerance_px = 4.0;
  EXPECT_DOUBLE_EQ(ScoreLinesAgainstMask({Segment(20, 22, 80, 22)}, Band(), loose).Precision(), 1.0);
  EXPECT_DOUBLE_EQ(ScoreLinesAgainstMask({Segment(20, 22, 80, 22)}, Band(), tight).Precision(), 0.0);
}

TEST(LineMaskScoreTest, NothingDetectedOrNothingLabelled) {
  const LineMaskScore none = ScoreLinesAgainstMask({}, Band(), {});
  EXPECT_EQ(none.segments, 0);
  EXPECT_EQ(none.Precision(), 0.0);
  EXPECT_EQ(none.Recall(), 0.0);
  EXPECT_GT(none.skeleton_px, 0);
  const LineMaskScore empty = ScoreLinesAgainstMask({Segment(10, 30, 89, 30)}, cv::Mat::zeros(60, 100, CV_8U), {});
  EXPECT_EQ(empty.Precision(), 0.0);
  EXPECT_EQ(empty.skeleton_px, 0);
  // Outside the image counts as off the mask.
  const LineMaskScore outside = ScoreLinesAgainstMask({Segment(-50, 30, -10, 30)}, Band(), {});
  EXPECT_EQ(outside.on_mask_length_px, 0.0);
  // Sums add up.
  LineMaskScore sum = none;
  sum += outside;
  EXPECT_EQ(sum.segments, 1);
  EXPECT_EQ(sum.skeleton_px, 2 * none.skeleton_px);
}

TEST(LineMaskScoreTest, OptionsAreChecked) {
  LineMaskOptions o;
  EXPECT_TRUE(o.Check());
  std::string why;
  o.tolerance_px = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("tolerance_px"), std::string::npos);
}

}  // namespace
}  // namespace sv::vision
