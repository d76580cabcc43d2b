#include "calibration/coverage.h"

#include <algorithm>
#include <cmath>

#include "vision/core/error.h"

namespace sv::calibration {

bool CoverageOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (grid_columns < 1 || grid_columns > 64) return fail("grid_columns: must be in [1, 64]");
  if (grid_rows < 1 || grid_rows > 64) return fail("grid_rows: must be in [1, 64]");
  return true;
}

std::vector<cv::Point> Coverage::EmptyCells() const {
  std::vector<cv::Point> out;
  for (int r = 0; r < grid_rows; ++r)
    for (int c = 0; c < grid_columns; ++c)
      if (corners_in(c, r) == 0) out.emplace_back(c, r);
  return out;
}

ViewPoseMeasure MeasureViewPose(const ChessboardView& view, const ChessboardSpec& board) {
  SV_REQUIRE(static_cast<int>(view.corners.size()) == board.corner_count(), view.name + ": corner count");
  const int w = board.inner_corners.width;
  const auto& c = view.corners;
  const cv::Point2d up_left = c.front(), up_right = c[static_cast<size_t>(w - 1)], down_right = c.back(),
                    down_left = c[c.size() - static_cast<size_t>(w)];
  // calibrator.py: _calculate_area, _calculate_skew, get_parameters.
  const cv::Point2d a = up_right - up_left, b = down_right - up_right, cc = down_left - down_right;
  const cv::Point2d p = b + cc, q = a + b;
  const double area = std::abs(p.x * q.y - p.y * q.x) / 2.0;
  const cv::Point2d ab = up_left - up_right, cb = down_right - up_right;
  const double cosine = std::clamp(ab.dot(cb) / (std::hypot(ab.x, ab.y) * std::hypot(cb.x, cb.y)), -1.0, 1.0);
  ViewPoseMeasure m;
  m.skew = std::min(1.0, 2.0 * std::abs(M_PI / 2.0 - std::acos(cosine)));
  const double border = std::sqrt(area);
  double mean_x = 0.0, mean_y = 0.0;
  for (const cv::Point2f& k : c) {
    mean_x += k.x;
    mean_y += k.y;
  }
  mean_x /= static_cast<double>(c.size());
  mean_y /= static_cast<double>(c.size());
  const double width = view.image_size.width, height = view.image_size.height;
  m.x = std::clamp((mean_x - border / 2.0) / std::max(width - border, 1.0), 0.0, 1.0);
  m.y = std::clamp((mean_y - border / 2.0) / std::max(height - border, 1.0), 0.0, 1.0);
  m.size = std::sqrt(area / (width * height));
  return m;
}

Coverage ComputeCoverage(const std::vector<ChessboardView>& views, const ChessboardSpec& board,
                         const CoverageOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  Coverage cov;
  cov.grid_columns = options.grid_columns;
  cov.grid_rows = options.grid_rows;
  cov.corners_per_cell.assign(static_cast<size_t>(cov.grid_columns) * static_cast<size_t>(cov.grid_rows), 0);
  if (views.empty()) return cov;
  const cv::Size size = views.front().image_size;
  ViewPoseMeasure lo{1e9, 1e9, 0.0, 0.0}, hi{-1e9, -1e9, -1e9, -1e9};
  for (const ChessboardView& v : views) {
    SV_REQUIRE(v.image_size == size, v.name + ": views of different image sizes");
    const ViewPoseMeasure m = MeasureViewPose(v, board);
    cov.per_view.push_back(m);
    lo.x = std::min(lo.x, m.x);
    lo.y = std::min(lo.y, m.y);
    hi.x = std::max(hi.x, m.x);
    hi.y = std::max(hi.y, m.y);
    hi.size = std::max(hi.size, m.size);
    hi.skew = std::max(hi.skew, m.skew);
    for (const cv::Point2f& k : v.corners) {
      const int c = std::clamp(static_cast<int>((k.x + 0.5) * cov.grid_columns / size.width), 0, cov.grid_columns - 1);
      const int r = std::clamp(static_cast<int>((k.y + 0.5) * cov.grid_rows / size.height), 0, cov.grid_rows - 1);
      ++cov.corners_per_cell[static_cast<size_t>(r) * static_cast<size_t>(cov.grid_columns) + static_cast<size_t>(c)];
    }
  }
  const auto covered =
      std::count_if(cov.corners_per_cell.begin(), cov.corners_per_cell.end(), [](int n) { return n > 0; });
  cov.covered_fraction = static_cast<double>(covered) / static_cast<double>(cov.corners_per_cell.size());
  cov.x_progress = std::min(1.0, (hi.x - lo.x) / 0.7);
  cov.y_progress = std::min(1.0, (hi.y - lo.y) / 0.7);
  cov.size_progress = std::min(1.0, hi.size / 0.4);
  cov.skew_progress = std::min(1.0, hi.skew / 0.5);
  return cov;
}

}  // namespace sv::calibration
