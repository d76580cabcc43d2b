#pragma once
// Finding a chessboard's inner corners in one grey image, to sub-pixel accuracy (board_detector.h
// dispatches here for chessboards).
//
// cv::findChessboardCornersSB (the sector-based detector of Duda and Frese 2018) is tried first:
// it finds boards under the strong distortion of a wide-angle lens where the classic detector
// fails (and the classic one can take seconds to give up). Its corners are then refined with
// cv::cornerSubPix: on boards rendered through the project's 150 deg lens (4x4 supersampling,
// 0.5 px blur) that halves the corner error (RMS 0.18 -> 0.08 px, worst 0.69 -> 0.27 px), and
// SB's own CALIB_CB_ACCURACY is both less accurate and four times slower; on OpenCV's sample
// views (left*.jpg) SB + cornerSubPix and classic + cornerSubPix give the same corners (RMS 0.1954
// px both), SB alone 0.258 px. Where SB finds nothing, cv::findChessboardCorners + cv::cornerSubPix
// is tried (with CALIB_CB_FAST_CHECK unless `thorough`: the fast check turns down some boards the
// full search finds). The refinement window is sized to the detected corner spacing (a window
// wider than the squares near a wide-angle image's edge would pull corners onto the neighbouring
// squares).
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/board_detector.h"

namespace sv::calibration {

struct ChessboardCorners {
  std::vector<cv::Point2f> corners;  // inner corners in detection order (board.h)
  std::string method;                // "sector-based + cornerSubPix" or "classic + cornerSubPix"
};

// `grey`: 8-bit, one channel. nullopt when no complete board of `inner_corners` is found.
std::optional<ChessboardCorners> FindChessboard(const cv::Mat& grey, cv::Size inner_corners,
                                                const DetectionOptions& options);

}  // namespace sv::calibration
