#pragma once
// Finding a ChArUco board's inner corners, to sub-pixel accuracy, in an image through a strongly
// distorting lens, in part where the board is seen in part.
//
// The ArUco markers are found with cv::aruco::detectMarkers. Each inner corner touches up to two
// markers (on the white squares diagonally next to it); where one of them is found, the corner is
// predicted and then refined on the image's chessboard saddle with cv::cornerSubPix:
//  - through the lens (when a camera model is given, e.g. the camera loaded or a first
//    calibration): the marker corners are undistorted, one homography maps the board plane onto
//    the normalized image plane (exact for a plane under a pinhole, whatever the lens), and each
//    board corner is mapped through it and distorted by the lens;
//  - without a lens: from the homography of the nearest found marker alone (its four corners are
//    within a square of the corner, where the lens bends little).
// The refinement (RefineSaddle) is cv::cornerSubPix's criterion on a window cut to the cross of the
// four squares' edges: the pixels where a marker could be (further than the white margin, (square -
// marker) / 2, from the corner along both board axes, by the local map) are left out, so marker
// edges never pull the corner while the window can span 0.4 of a square; a refinement that finds
// no saddle or moves far from the prediction drops the corner. OpenCV's own cv::aruco::interpolateCornersCharuco (markers'
// homographies without the lens, a fixed refinement window) can be asked for instead, to compare.
#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/board_pattern.h"
#include "vision/camera/camera_model.h"

namespace sv::calibration {

struct CharucoOptions {
  int min_corners = 8;                // fewer corners found: no board in the view; [4, 10000]
  int max_subpix_half_window_px = 8;  // refinement half window cap, px; [2, 30]
  bool opencv_interpolation = false;  // use cv::aruco::interpolateCornersCharuco (homographies, no lens)
  bool Check(std::string* why = nullptr) const;
};

struct CharucoDetection {
  std::vector<cv::Point2f> corners;  // refined inner corners, distorted px
  std::vector<int> ids;              // their ids (board.h), ascending
  std::vector<std::vector<cv::Point2f>> marker_corners;  // the markers found (for drawing)
  std::vector<int> marker_ids;
  std::string method;                // "markers + lens + cornerSubPix", "markers + cornerSubPix", "OpenCV interpolation"
};

// `grey`: 8-bit, one channel. `lens`: the camera to predict corners through (its size must be the
// image's), or null. The pattern must be a ChArUco board (contract).
// Refines a chessboard corner near `p` in a float image: the point the window's gradients (Gaussian
// weighted) are all orthogonal to, iterated; the window is at most 0.4 of a square (square_m times
// the local scale of `map`, d pixel / d board in px per m) and max_half_window_px, and leaves out the
// pixels further than margin_m from the corner along both board axes. nullopt where the squares are
// too small (under 5 px), near the image edge, without a saddle, or when it runs off.
std::optional<cv::Point2d> RefineSaddle(const cv::Mat& grey_f, cv::Point2d p, const cv::Matx22d& map, double square_m,
                                        double margin_m, int max_half_window_px);
CharucoDetection DetectCharuco(const cv::Mat& grey, const BoardPattern& pattern, const CharucoOptions& options = {},
                               const vision::CameraModel* lens = nullptr);

}  // namespace sv::calibration
