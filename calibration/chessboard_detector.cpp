#include "calibration/chessboard_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace sv::calibration {
namespace {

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

std::optional<ChessboardCorners> FindChessboard(const cv::Mat& grey, cv::Size inner_corners,
                                                const DetectionOptions& options) {
  std::vector<cv::Point2f> corners;
  const int count = inner_corners.area();
  auto refined = [&](const char* method) {
    // Half window below half the smallest corner spacing, so the window never spans a whole square.
    const int half = std::clamp(static_cast<int>(0.4 * MinCornerSpacing(corners, inner_corners)), 1,
                                options.max_subpix_half_window_px);
    cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-3));
    return ChessboardCorners{std::move(corners), method};
  };
  if (options.sector_based && cv::findChessboardCornersSB(grey, inner_corners, corners, cv::CALIB_CB_NORMALIZE_IMAGE) &&
      static_cast<int>(corners.size()) == count)
    return refined("sector-based + cornerSubPix");
  corners.clear();
  const int flags =
      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | (options.thorough ? 0 : cv::CALIB_CB_FAST_CHECK);
  if (options.classic_fallback && cv::findChessboardCorners(grey, inner_corners, corners, flags) &&
      static_cast<int>(corners.size()) == count)
    return refined("classic + cornerSubPix");
  return std::nullopt;
}

}  // namespace sv::calibration
