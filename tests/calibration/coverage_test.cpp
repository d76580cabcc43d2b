// Coverage of the image by board points: the grid cells and ROS's X/Y/size/skew bars.
#include "calibration/coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace sv::calibration {
namespace {

BoardSpec Board() {
  BoardSpec b;
  b.grid = {4, 3};
  b.square_size_m = 0.03;
  return b;
}

// An axis-aligned grid of corners with its top-left corner at (x0, y0), spacing s px; `shear`
// moves each row right by shear * row px (a skewed view).
BoardView GridView(double x0, double y0, double s, double shear = 0.0) {
  std::vector<cv::Point2f> corners;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) corners.emplace_back(static_cast<float>(x0 + c * s + shear * r), static_cast<float>(y0 + r * s));
  return CompleteView("grid", cv::Size(640, 480), corners);
}

TEST(CoverageTest, OneViewInTheCornerLeavesTheRestEmpty) {
  const Coverage c = ComputeCoverage({GridView(10, 10, 20)}, Board());
  EXPECT_EQ(c.grid_columns, 8);
  EXPECT_EQ(c.grid_rows, 6);
  EXPECT_EQ(c.corners_in(0, 0), 12);  // cells of 80x80 px: all 12 corners in the first
  EXPECT_NEAR(c.covered_fraction, 1.0 / 48.0, 1e-12);
  EXPECT_EQ(c.EmptyCells().size(), 47u);
  EXPECT_EQ(c.EmptyCells().front(), cv::Point(1, 0));
  EXPECT_FALSE(c.Sufficient());
  EXPECT_DOUBLE_EQ(c.x_progress, 0.0);  // one view spans no range
}

TEST(CoverageTest, RosMeasuresOfAView) {
  // A frontal board in the middle: X = Y = 0.5 by construction of ROS's measure, no skew.
  const BoardView centred = GridView(320 - 60, 240 - 40, 40);
  const ViewPoseMeasure m = MeasureViewPose(centred, Board());
  EXPECT_NEAR(m.x, 0.5, 1e-6);
  EXPECT_NEAR(m.y, 0.5, 1e-6);
  EXPECT_NEAR(m.skew, 0.0, 1e-6);
  EXPECT_NEAR(m.size, std::sqrt(120.0 * 80.0 / (640.0 * 480.0)), 1e-6);
  // A sheared board: the angle at the top-right corner leaves 90 deg.
  EXPECT_GT(MeasureViewPose(GridView(200, 200, 40, 30), Board()).skew, 0.5);
}

TEST(CoverageTest, ViewsAcrossTheImageFillTheBars) {
  std::vector<BoardView> views;
  for (const auto& [x, y] :
       {std::pair{2.0, 2.0}, std::pair{470.0, 2.0}, std::pair{2.0, 360.0}, std::pair{470.0, 360.0}})
    views.push_back(GridView(x, y, 55));
  views.push_back(GridView(100, 100, 120));     // large
  views.push_back(GridView(200, 150, 50, 40));  // skewed
  const Coverage c = ComputeCoverage(views, Board());
  EXPECT_DOUBLE_EQ(c.x_progress, 1.0);
  EXPECT_DOUBLE_EQ(c.y_progress, 1.0);
  EXPECT_DOUBLE_EQ(c.size_progress, 1.0);
  EXPECT_DOUBLE_EQ(c.skew_progress, 1.0);
  EXPECT_TRUE(c.Sufficient());
  EXPECT_EQ(c.per_view.size(), 6u);
}

}  // namespace
}  // namespace sv::calibration

namespace sv::calibration {
namespace {

// A view of part of a board (ChArUco) is measured by the grid rectangle its points span: the same
// as a whole board of that rectangle's size.
TEST(CoverageTest, APartialViewIsMeasuredByTheRectangleItsPointsSpan) {
  BoardSpec charuco;
  charuco.kind = BoardKind::kCharuco;
  charuco.grid = {6, 5};  // 5 x 4 inner corners
  charuco.square_size_m = 0.03;
  charuco.marker_size_m = 0.02;
  // Points of columns 1..3 and rows 1..3 at 40 px spacing, one of them missing.
  BoardView partial;
  partial.name = "part";
  partial.image_size = {640, 480};
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) {
      if (r == 2 && c == 2) continue;
      partial.ids.push_back(r * 5 + c);
      partial.corners.emplace_back(static_cast<float>(100 + 40 * c), static_cast<float>(100 + 40 * r));
    }
  const auto outside = OutsideCorners(partial, charuco);
  ASSERT_TRUE(outside.has_value());
  EXPECT_NEAR((*outside)[0].x, 140, 1e-3);
  EXPECT_NEAR((*outside)[0].y, 140, 1e-3);
  EXPECT_NEAR((*outside)[2].x, 220, 1e-3);
  EXPECT_NEAR((*outside)[2].y, 220, 1e-3);
  const ViewPoseMeasure m = MeasureViewPose(partial, charuco);
  EXPECT_NEAR(m.size, std::sqrt(80.0 * 80.0 / (640.0 * 480.0)), 1e-6);
  EXPECT_NEAR(m.skew, 0.0, 1e-6);
  // Points on one row span no rectangle.
  BoardView row;
  row.image_size = {640, 480};
  for (int c = 0; c < 5; ++c) {
    row.ids.push_back(c);
    row.corners.emplace_back(static_cast<float>(100 + 40 * c), 100.0f);
  }
  EXPECT_FALSE(OutsideCorners(row, charuco).has_value());
  const Coverage c = ComputeCoverage({partial, row}, charuco);
  EXPECT_EQ(std::accumulate(c.corners_per_cell.begin(), c.corners_per_cell.end(), 0), 13);  // every point counted
  EXPECT_EQ(c.per_view.size(), 2u);
}

}  // namespace
}  // namespace sv::calibration
