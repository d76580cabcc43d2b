#include "calibration/chessboard_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>

#include "vision/core/error.h"

namespace sv::calibration {
namespace {

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// Smallest distance between neighbouring corners of the grid, px.
double MinCornerSpacing(const std::vector<cv::Point2f>& c, cv::Size grid) {
  double best = 1e30;
  for (int r = 0; r < grid.height; ++r)
    for (int k = 0; k < grid.width; ++k) {
      const size_t i = static_cast<size_t>(r) * static_cast<size_t>(grid.width) + static_cast<size_t>(k);
      if (k + 1 < grid.width) best = std::min(best, static_cast<double>(cv::norm(c[i] - c[i + 1])));
      if (r + 1 < grid.height)
        best = std::min(best, static_cast<double>(cv::norm(c[i] - c[i + static_cast<size_t>(grid.width)])));
    }
  return best;
}

}  // namespace

const char* ToString(ViewStatus status) {
  switch (status) {
    case ViewStatus::kFound:
      return "found";
    case ViewStatus::kUnreadable:
      return "unreadable";
    case ViewStatus::kWrongSize:
      return "wrong size";
    case ViewStatus::kNoBoard:
      return "no board";
  }
  return "?";
}

bool DetectionOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!sector_based && !classic_fallback) return fail("sector_based/classic_fallback: enable at least one detector");
  if (max_subpix_half_window_px < 1 || max_subpix_half_window_px > 30)
    return fail("max_subpix_half_window_px: must be in [1, 30]");
  return true;
}

ViewDetection DetectChessboard(const cv::Mat& image, const std::string& name, const ChessboardSpec& board,
                               const DetectionOptions& options, std::optional<cv::Size> expected_size) {
  std::string why;
  SV_REQUIRE(board.Check(&why), why);
  SV_REQUIRE(options.Check(&why), why);
  ViewDetection d;
  d.view.name = name;
  d.view.image_size = image.size();
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    d.status = ViewStatus::kUnreadable;
    d.why = "not an 8-bit grey or colour image";
    return d;
  }
  if (expected_size && image.size() != *expected_size) {
    d.status = ViewStatus::kWrongSize;
    d.why = "image is " + SizeText(image.size()) + ", the other views are " + SizeText(*expected_size);
    return d;
  }
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;

  std::vector<cv::Point2f> corners;
  auto refine = [&] {
    // Half window below half the smallest corner spacing, so the window never spans a whole square.
    const int half = std::clamp(static_cast<int>(0.4 * MinCornerSpacing(corners, board.inner_corners)), 1,
                                options.max_subpix_half_window_px);
    cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-3));
  };
  if (options.sector_based &&
      cv::findChessboardCornersSB(grey, board.inner_corners, corners, cv::CALIB_CB_NORMALIZE_IMAGE) &&
      static_cast<int>(corners.size()) == board.corner_count()) {
    refine();
    d.status = ViewStatus::kFound;
    d.method = "sector-based + cornerSubPix";
    d.view.corners = std::move(corners);
    return d;
  }
  corners.clear();
  if (options.classic_fallback &&
      cv::findChessboardCorners(
          grey, board.inner_corners, corners,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK) &&
      static_cast<int>(corners.size()) == board.corner_count()) {
    refine();
    d.status = ViewStatus::kFound;
    d.method = "classic + cornerSubPix";
    d.view.corners = std::move(corners);
    return d;
  }
  d.status = ViewStatus::kNoBoard;
  d.why = "no " + SizeText(board.inner_corners) + " chessboard (inner corners) found";
  return d;
}

ViewDetection DetectChessboardFile(const std::filesystem::path& path, const ChessboardSpec& board,
                                   const DetectionOptions& options, std::optional<cv::Size> expected_size) {
  ViewDetection d;
  d.view.name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    d.status = ViewStatus::kUnreadable;
    d.why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return d;
  }
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    d.status = ViewStatus::kUnreadable;
    d.why = "cannot be decoded as an image";
    return d;
  }
  return DetectChessboard(image, path.string(), board, options, expected_size);
}

}  // namespace sv::calibration
