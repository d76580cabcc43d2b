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
// The refinement window stays inside the white margin between the corner and the markers next to
// it ((square - marker) / 2 on the board, measured in the image from the marker), so marker edges
// never pull the corner; a refinement that moves far from the prediction, or ends where another
// refined corner is, drops the corner. OpenCV's own cv::aruco::interpolateCornersCharuco (markers'
// homographies without the lens, a fixed refinement window) can be asked for instead, to compare.
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "calibration/board_pattern.h"
#include "vision/camera/camera_model.h"

namespace sv::calibration {

struct CharucoOptions {
  int min_corners = 8;                // fewer corners found: no board in the view; [4, 10000]
  int max_subpix_half_window_px = 5;  // cornerSubPix half window cap, px; [1, 30]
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
CharucoDetection DetectCharuco(const cv::Mat& grey, const BoardPattern& pattern, const CharucoOptions& options = {},
                               const vision::CameraModel* lens = nullptr);

}  // namespace sv::calibration
