#pragma once
// BoardPattern: what a board looks like, point by point on its plane: the one description that the
// renderer (board_renderer.h: synthetic views with known truth) and the printer (board_printer.h:
// the PNG a team prints) both draw from, so a rendered view and a printed board are the same
// board the detectors expect.
//
// Shade(x, y) is the reflectance at a board-frame point (m): 0 black, 1 white. Inside the board's
// Outline() it is the pattern (squares, circles, ChArUco's squares with their markers); outside it,
// white paper.
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "calibration/board.h"

namespace sv::calibration {

class BoardPattern {
 public:
  // The board must pass Check() (contract).
  explicit BoardPattern(const BoardSpec& board);

  const BoardSpec& board() const { return board_; }
  double Shade(double x, double y) const;

  // ChArUco only (null otherwise): OpenCV's board, its dictionary and its markers' corners in the
  // board frame (marker i's corners top-left, top-right, bottom-right, bottom-left).
  const cv::Ptr<cv::aruco::CharucoBoard>& charuco() const { return charuco_; }

 private:
  double ChessShade(double x, double y) const;
  double CircleShade(double x, double y) const;
  double CharucoShade(double x, double y) const;

  BoardSpec board_;
  cv::Rect2d outline_;
  double s_ = 0.0;
  // Circles: centres and radius^2.
  std::vector<cv::Point2d> centres_;
  double radius2_ = 0.0;
  // ChArUco: per square (row-major, grid.width x grid.height) the marker index or -1, and each
  // marker's cells ((bits + 2) x (bits + 2), 1 white, with its black border), row-major.
  cv::Ptr<cv::aruco::CharucoBoard> charuco_;
  std::vector<int> marker_of_square_;
  std::vector<cv::Mat> marker_cells_;  // CV_8U, 0 or 1
  double marker_offset_ = 0.0;         // (square - marker) / 2, m
};

}  // namespace sv::calibration
