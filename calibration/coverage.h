#pragma once
// Where the board points of a set of views fell in the image: what a user needs to know to
// take the views still missing (a lens is only calibrated where corners were seen; the rational
// model extrapolates badly beyond them, worst in a wide-angle image's corners).
//
// Two measures, after the two tools users know:
//  - a grid of cells over the image with the number of corners seen in each (OpenCV's
//    interactive calibration app shows the same idea as a coverage map);
//  - ROS camera_calibration's four bars (calibrator.py): per view X and Y (board centre, 0..1
//    across the free image width/height), size (sqrt of board area over image area) and skew
//    (how far the board's top-right angle is from 90 deg, 0..1); each bar's progress is the range
//    the views span over the range ROS asks for (X 0.7, Y 0.7, size 0.4, skew 0.5; size and skew
//    count from 0), capped at 1. For a view of part of a board (ChArUco), the four corners ROS
//    takes are those of the grid rectangle its points span, mapped into the image by the
//    homography of its points.
#include <array>
#include <opencv2/core/types.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/board.h"

namespace sv::calibration {

struct CoverageOptions {
  int grid_columns = 8;  // cells across the image; [1, 64]
  int grid_rows = 6;     // cells down the image; [1, 64]
  bool Check(std::string* why = nullptr) const;
};

// ROS camera_calibration's per-view parameters, each in [0, 1].
struct ViewPoseMeasure {
  double x = 0.0, y = 0.0, size = 0.0, skew = 0.0;
};

struct Coverage {
  int grid_columns = 0, grid_rows = 0;
  std::vector<int> corners_per_cell;  // row-major, grid_rows x grid_columns
  double covered_fraction = 0.0;      // cells with at least one corner / all cells
  std::vector<ViewPoseMeasure> per_view;
  // ROS's progress bars in [0, 1] (1: the views span the range ROS asks for).
  double x_progress = 0.0, y_progress = 0.0, size_progress = 0.0, skew_progress = 0.0;

  int corners_in(int column, int row) const {
    return corners_per_cell[static_cast<size_t>(row) * static_cast<size_t>(grid_columns) + static_cast<size_t>(column)];
  }
  // The cells no corner fell in, as (column, row), row-major.
  std::vector<cv::Point> EmptyCells() const;
  // ROS's "good enough": every bar full.
  bool Sufficient() const {
    return x_progress >= 1.0 && y_progress >= 1.0 && size_progress >= 1.0 && skew_progress >= 1.0;
  }
};

// Views must all be of one image size and carry valid ids of `board` (contract).
Coverage ComputeCoverage(const std::vector<BoardView>& views, const BoardSpec& board,
                         const CoverageOptions& options = {});
ViewPoseMeasure MeasureViewPose(const BoardView& view, const BoardSpec& board);
// The four image points ROS measures a view by (top-left, top-right, bottom-right, bottom-left of
// the board's grid of points, or of the part a partial view spans); nullopt for a partial view
// whose points do not span a rectangle of at least 2x2 points.
std::optional<std::array<cv::Point2d, 4>> OutsideCorners(const BoardView& view, const BoardSpec& board);

}  // namespace sv::calibration
