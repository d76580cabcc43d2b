#include "calibration/coverage.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {

bool CoverageOptions::Check(std::string* why) const {
  if (grid_columns < 1 || grid_columns > 64) return vision::CheckFail(why, "grid_columns: must be in [1, 64]");
  if (grid_rows < 1 || grid_rows > 64) return vision::CheckFail(why, "grid_rows: must be in [1, 64]");
  return true;
}

std::vector<cv::Point> Coverage::EmptyCells() const {
  std::vector<cv::Point> out;
  for (int r = 0; r < grid_rows; ++r)
    for (int c = 0; c < grid_columns; ++c)
      if (corners_in(c, r) == 0) out.emplace_back(c, r);
  return out;
}

std::optional<std::array<cv::Point2d, 4>> OutsideCorners(const BoardView& view, const BoardSpec& board) {
  SV_REQUIRE(view.corners.size() == view.ids.size(), view.name + ": corners and ids differ in number");
  const cv::Size g = board.point_grid();
  if (view.complete(board)) {
    const auto& c = view.corners;
    const size_t w = static_cast<size_t>(g.width);
    return std::array<cv::Point2d, 4>{cv::Point2d(c.front()), cv::Point2d(c[w - 1]), cv::Point2d(c.back()),
                                      cv::Point2d(c[c.size() - w])};
  }
  if (view.ids.size() < 4) return std::nullopt;
  int c0 = g.width, c1 = -1, r0 = g.height, r1 = -1;
  for (const int id : view.ids) {
    SV_REQUIRE(id >= 0 && id < g.area(), view.name + ": point id not on the board");
    c0 = std::min(c0, id % g.width);
    c1 = std::max(c1, id % g.width);
    r0 = std::min(r0, id / g.width);
    r1 = std::max(r1, id / g.width);
  }
  if (c1 <= c0 || r1 <= r0) return std::nullopt;
  const std::vector<cv::Point3f> object = view.ObjectPoints(board);
  std::vector<cv::Point2f> on_board;
  for (const cv::Point3f& p : object) on_board.emplace_back(p.x, p.y);
  const cv::Mat h = cv::findHomography(on_board, view.corners, 0);
  if (h.empty()) return std::nullopt;
  const std::vector<cv::Point3f> all = board.ObjectPoints();
  std::vector<cv::Point2f> rect{{all[static_cast<size_t>(r0 * g.width + c0)].x, all[static_cast<size_t>(r0 * g.width + c0)].y},
                                {all[static_cast<size_t>(r0 * g.width + c1)].x, all[static_cast<size_t>(r0 * g.width + c1)].y},
                                {all[static_cast<size_t>(r1 * g.width + c1)].x, all[static_cast<size_t>(r1 * g.width + c1)].y},
                                {all[static_cast<size_t>(r1 * g.width + c0)].x, all[static_cast<size_t>(r1 * g.width + c0)].y}};
  std::vector<cv::Point2f> image;
  cv::perspectiveTransform(rect, image, h);
  return std::array<cv::Point2d, 4>{cv::Point2d(image[0]), cv::Point2d(image[1]), cv::Point2d(image[2]), cv::Point2d(image[3])};
}

ViewPoseMeasure MeasureViewPose(const BoardView& view, const BoardSpec& board) {
  ViewPoseMeasure m;
  const auto outside = OutsideCorners(view, board);
  if (!outside || view.corners.empty()) return m;
  const cv::Point2d up_left = (*outside)[0], up_right = (*outside)[1], down_right = (*outside)[2], down_left = (*outside)[3];
  // calibrator.py: _calculate_area, _calculate_skew, get_parameters.
  const cv::Point2d a = up_right - up_left, b = down_right - up_right, cc = down_left - down_right;
  const cv::Point2d p = b + cc, q = a + b;
  const double area = std::abs(p.x * q.y - p.y * q.x) / 2.0;
  const cv::Point2d ab = up_left - up_right, cb = down_right - up_right;
  const double cosine = std::clamp(ab.dot(cb) / (std::hypot(ab.x, ab.y) * std::hypot(cb.x, cb.y)), -1.0, 1.0);
  m.skew = std::min(1.0, 2.0 * std::abs(M_PI / 2.0 - std::acos(cosine)));
  const double border = std::sqrt(area);
  double mean_x = 0.0, mean_y = 0.0;
  for (const cv::Point2f& k : view.corners) {
    mean_x += k.x;
    mean_y += k.y;
  }
  mean_x /= static_cast<double>(view.corners.size());
  mean_y /= static_cast<double>(view.corners.size());
  const double width = view.image_size.width, height = view.image_size.height;
  m.x = std::clamp((mean_x - border / 2.0) / std::max(width - border, 1.0), 0.0, 1.0);
  m.y = std::clamp((mean_y - border / 2.0) / std::max(height - border, 1.0), 0.0, 1.0);
  m.size = std::sqrt(area / (width * height));
  return m;
}

Coverage ComputeCoverage(const std::vector<BoardView>& views, const BoardSpec& board,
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
  for (const BoardView& v : views) {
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
