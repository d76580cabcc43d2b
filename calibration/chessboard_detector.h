#pragma once
// Finding a chessboard's inner corners in one image, to sub-pixel accuracy.
//
// cv::findChessboardCornersSB (the sector-based detector of Duda and Frese 2018) is tried first:
// it finds boards under the strong distortion of a wide-angle lens where the classic detector
// fails (and the classic one can take seconds to give up). Its corners are then refined with
// cv::cornerSubPix: on boards rendered through the project's 150 deg lens (4x4 supersampling,
// 0.5 px blur) that halves the corner error (RMS 0.18 -> 0.08 px, worst 0.69 -> 0.27 px), and
// SB's own CALIB_CB_ACCURACY is both less accurate and four times slower. Where SB finds nothing,
// cv::findChessboardCorners (fast check on) + cv::cornerSubPix is tried. The refinement window is
// sized to the detected corner spacing (a window wider than the squares near a wide-angle image's
// edge would pull corners onto the neighbouring squares). Not finding a board is a data outcome
// (ViewStatus), never an exception.
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/chessboard.h"

namespace sv::calibration {

enum class ViewStatus {
  kFound,       // all inner corners found
  kUnreadable,  // the file could not be read or decoded as an image
  kWrongSize,   // the image size differs from the other views'
  kNoBoard,     // no complete board of the given inner-corner count was found
};
const char* ToString(ViewStatus status);

// One view with its detected corners: the input of intrinsic calibration and of coverage.
struct ChessboardView {
  std::string name;                  // file name or "frame N": how the view is reported to the user
  cv::Size image_size;               // px
  std::vector<cv::Point2f> corners;  // inner corners in detection order (chessboard.h), distorted px
};

struct DetectionOptions {
  bool sector_based = true;           // try cv::findChessboardCornersSB first
  bool classic_fallback = true;       // then cv::findChessboardCorners + cv::cornerSubPix
  int max_subpix_half_window_px = 5;  // cornerSubPix half window cap, px; [1, 30]
  bool Check(std::string* why = nullptr) const;
};

struct ViewDetection {
  ViewStatus status = ViewStatus::kNoBoard;
  std::string why;      // for the user, when not found: "no 9x6 chessboard found", "cannot decode", ...
  ChessboardView view;  // name and image_size always; corners when found
  std::string method;   // "sector-based + cornerSubPix" or "classic + cornerSubPix" when found
  bool found() const { return status == ViewStatus::kFound; }
};

// Detects the board in an 8-bit grey or BGR image. `expected_size`, when given, is the size every
// view of a calibration must have (a different size is kWrongSize). Options are checked (a bad
// field is a contract violation).
ViewDetection DetectChessboard(const cv::Mat& image, const std::string& name, const ChessboardSpec& board,
                               const DetectionOptions& options = {},
                               std::optional<cv::Size> expected_size = std::nullopt);
// The same for an image file; an unreadable or undecodable file is kUnreadable. The view's name is
// the path as given.
ViewDetection DetectChessboardFile(const std::filesystem::path& path, const ChessboardSpec& board,
                                   const DetectionOptions& options = {},
                                   std::optional<cv::Size> expected_size = std::nullopt);

}  // namespace sv::calibration
