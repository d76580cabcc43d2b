#pragma once
// Finding a calibration board's points in one image, to sub-pixel accuracy, for every BoardKind:
//  - chessboards: chessboard_detector.h (OpenCV's sector-based detector, then the classic one when
//    it finds nothing, each refined with cornerSubPix);
//  - circle grids: cv::findCirclesGrid (symmetric or asymmetric; blob centres);
//  - ChArUco boards: charuco_detector.h (markers, then corners predicted through the lens when one
//    is given, refined on the image).
// Not finding a board is a data outcome (ViewStatus), never an exception.
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "calibration/board.h"
#include "calibration/board_pattern.h"
#include "calibration/charuco_detector.h"
#include "vision/camera/camera_model.h"

namespace sv::calibration {

enum class ViewStatus {
  kFound,       // the board's points were found (all of them, or for ChArUco at least min_corners)
  kUnreadable,  // the file could not be read or decoded as an image
  kWrongSize,   // the image size differs from the other views'
  kNoBoard,     // no board of the given kind and size was found
};
const char* ToString(ViewStatus status);

struct DetectionOptions {
  bool sector_based = true;           // chessboards: try cv::findChessboardCornersSB first
  bool classic_fallback = true;       // chessboards: then cv::findChessboardCorners + cv::cornerSubPix
  // Chessboards: let the classic detector look hard (no CALIB_CB_FAST_CHECK) when the sector-based
  // one found nothing. It then finds boards the fast check turns down, but can take a second on an
  // image without one: on for files, off for live frames.
  bool thorough = true;
  int max_subpix_half_window_px = 5;  // cornerSubPix half window cap, px; [1, 30]
  CharucoOptions charuco;             // ChArUco boards
  bool Check(std::string* why = nullptr) const;
};

struct ViewDetection {
  ViewStatus status = ViewStatus::kNoBoard;
  std::string why;      // for the user, when not found: "no 9x6 chessboard found", "cannot decode", ...
  BoardView view;       // name and image_size always; corners and ids when found
  std::string method;   // how they were found ("sector-based + cornerSubPix", "circle grid", ...)
  // ChArUco: the markers found (also when too few corners were), for drawing.
  std::vector<std::vector<cv::Point2f>> markers;
  bool found() const { return status == ViewStatus::kFound; }
};

// Detects the board in an 8-bit grey or BGR image. `expected_size`, when given, is the size every
// view of a calibration must have (a different size is kWrongSize). `lens`: a camera of this
// image size to locate ChArUco corners through (or null; ignored for the other boards and when its
// size differs). The options are checked (a bad field is a contract violation).
ViewDetection DetectBoard(const cv::Mat& image, const std::string& name, const BoardPattern& board,
                          const DetectionOptions& options = {}, std::optional<cv::Size> expected_size = std::nullopt,
                          const vision::CameraModel* lens = nullptr);
// The same for an image file; an unreadable or undecodable file is kUnreadable. The view's name is
// the path as given. `grey_out`, when given, receives the decoded image (8-bit grey).
ViewDetection DetectBoardFile(const std::filesystem::path& path, const BoardPattern& board,
                              const DetectionOptions& options = {}, std::optional<cv::Size> expected_size = std::nullopt,
                              const vision::CameraModel* lens = nullptr, cv::Mat* grey_out = nullptr);

}  // namespace sv::calibration
