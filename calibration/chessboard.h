#pragma once
// A planar chessboard calibration target: its inner-corner grid and square size.
//
// Board frame (m): origin at the first inner corner, x along a row of inner corners (increasing
// column), y along a column (increasing row), z = x cross y (pointing into the board for a viewer
// who sees x right and y down). Inner corner (column c, row r) sits at (c s, r s, 0); the painted
// squares span x in [-s, cols s] and y in [-s, rows s], with the square at the origin's upper left
// black. This is the order OpenCV's detectors return corners in (row by row, columns fastest).
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace sv::calibration {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // inner corners per row (width) and per column (height); each >= 2
  double square_size_m = 0.03;   // side of one square, m; (0, 1]
  bool Check(std::string* why = nullptr) const;
  int corner_count() const { return inner_corners.width * inner_corners.height; }
  // The inner corners in the board frame, in detection order.
  std::vector<cv::Point3f> ObjectPoints() const;
};

}  // namespace sv::calibration
