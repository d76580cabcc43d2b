#pragma once
// Planar calibration targets: what a board is (BoardSpec), where its points lie on it, and one view
// of it (BoardView: the points a detector found in an image, by id).
//
// Kinds and their point grids (`grid` is what the user types: `chessboard:9x6`, `circles:4x11`,
// `acircles:4x11`, `charuco:7x5`):
//  - chessboard: grid = inner corners per row x per column; point (c, r) at (c s, r s, 0), origin at
//    the first inner corner; the painted squares span x in [-s, cols s], y in [-s, rows s], the
//    square at the origin's upper left black (OpenCV's detection order: row by row, columns fastest).
//  - circles (symmetric grid): grid = circles per row x rows; centre (c, r) at (c s, r s, 0);
//    s = centre spacing; circle diameter kCircleDiameterRatio s.
//  - acircles (asymmetric grid, OpenCV's layout): grid = circles per row x rows; centre (c, r) at
//    ((2c + r mod 2) s, r s, 0) (OpenCV's calibration sample), so s is half the spacing within a
//    row and the nearest neighbours are sqrt(2) s apart; diameter kAsymmetricDiameterRatio s.
//  - charuco: grid = squares across x down (OpenCV's squaresX x squaresY); the inner corners,
//    (grid.width - 1) x (grid.height - 1), are the points, at OpenCV's chessboardCorners (origin at
//    the board's outer top-left corner, x right, y down: corner id i = r (W-1) + c at
//    ((c + 1) s, (r + 1) s, 0)); ArUco markers of marker_size_m from `dictionary` sit in the
//    white squares (the board's top-left square is black), as cv::aruco::CharucoBoard::create lays
//    them out. A ChArUco view may hold any subset of the corners.
// The board frame: x right, y down, z = x cross y (into the board for a viewer who sees x right).
#include <opencv2/core/types.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vision/core/result.h"

namespace sv::calibration {

enum class BoardKind { kChessboard, kCircles, kAsymmetricCircles, kCharuco };
const char* ToString(BoardKind kind);  // "chessboard", "circles", "acircles", "charuco"

inline constexpr double kCircleDiameterRatio = 0.5;      // symmetric grid: diameter / spacing
inline constexpr double kAsymmetricDiameterRatio = 0.7;  // asymmetric grid: diameter / s

struct BoardSpec {
  BoardKind kind = BoardKind::kChessboard;
  cv::Size grid{9, 6};          // see above: inner corners, circles, or ChArUco squares; each >= 2 (ChArUco >= 3)
  double square_size_m = 0.03;  // square side (chessboard, ChArUco) or circle spacing s, m; (0, 1]
  double marker_size_m = 0.0;   // ChArUco only: marker side, m; in (0, square_size_m); 0 elsewhere
  std::string dictionary = "DICT_4X4_50";  // ChArUco only: OpenCV's predefined dictionary, by name
  bool Check(std::string* why = nullptr) const;

  // The grid of points: inner corners (chessboard), circles, or ChArUco's inner corners.
  cv::Size point_grid() const;
  int point_count() const { return point_grid().area(); }
  // Every point in the board frame, in id order (row by row, columns fastest).
  std::vector<cv::Point3f> ObjectPoints() const;
  // Whether every view shows the whole board (all but ChArUco).
  bool needs_whole_board() const { return kind != BoardKind::kCharuco; }
  // The board's printed area in the board frame (m): x0, y0, x1, y1, the outline of the squares or
  // the circles' grid with one spacing around it.
  cv::Rect2d Outline() const;
  // "chessboard:9x6", "charuco:7x5", ...
  std::string Name() const;
};

// Parses `--board`'s forms: KIND:COLSxROWS with KIND chessboard | circles | acircles | charuco, or a
// plain COLSxROWS (a chessboard). Sizes and dictionary are left at their defaults; the error names
// the text and what is wrong.
vision::Result<BoardSpec> ParseBoardSpec(const std::string& text);
// OpenCV's predefined ArUco dictionaries by name ("DICT_4X4_50", ..., "DICT_APRILTAG_36h11"): the
// value of cv::aruco::PREDEFINED_DICTIONARY_NAME, or nullopt.
std::optional<int> ArucoDictionaryId(const std::string& name);
std::vector<std::string> ArucoDictionaryNames();

// One view with the board points found in it: the input of intrinsic calibration and coverage.
struct BoardView {
  std::string name;                  // file name or "frame N": how the view is reported to the user
  cv::Size image_size;               // px
  std::vector<cv::Point2f> corners;  // the points found, distorted px
  std::vector<int> ids;              // parallel to corners: their index in BoardSpec::ObjectPoints()
  // A view of every point in id order (chessboards and circle grids always are).
  bool complete(const BoardSpec& board) const;
  // The object points of `corners`, in their order.
  std::vector<cv::Point3f> ObjectPoints(const BoardSpec& board) const;
};

// A view of the whole board in id order (ids 0..N-1), as the chessboard and circle detectors give.
BoardView CompleteView(std::string name, cv::Size image_size, std::vector<cv::Point2f> corners);

}  // namespace sv::calibration
