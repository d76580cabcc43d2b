#include "vision/detectors/field_boundary_detector.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "vision/core/check_fail.h"
#include "vision/detectors/connected_components.h"
#include "vision/detectors/polygon_clip.h"

namespace sv::vision {

bool FieldBoundaryOptions::Check(std::string* why) const {
  if (scale < 1 || scale > 4) return CheckFail(why, "scale: must be in [1, 4]");
  if (min_region_area_px < 1) return CheckFail(why, "min_region_area_px: must be >= 1");
  if (max_regions < 1) return CheckFail(why, "max_regions: must be >= 1");
  if (!(contour_epsilon_px >= 0)) return CheckFail(why, "contour_epsilon_px: must be >= 0");
  if (edge_points < 0 || edge_points > 100) return CheckFail(why, "edge_points: must be in [0, 100]");
  if (open_px < 0 || open_px > 15) return CheckFail(why, "open_px: must be in [0, 15]");
  if (close_px < 0 || close_px > 15) return CheckFail(why, "close_px: must be in [0, 15]");
  if (!(min_region_fraction >= 0 && min_region_fraction <= 1)) return CheckFail(why, "min_region_fraction: must be in [0, 1]");
  return true;
}

std::vector<Eigen::Vector2d> UndistortedHull(const Camera& camera, const std::vector<Eigen::Vector2d>& points_px,
                                             int edge_points, std::vector<Eigen::Vector2d>* hull_normalized) {
  std::vector<cv::Point2f> normalized;
  normalized.reserve(points_px.size());
  for (const auto& p : points_px)
    if (const auto n = camera.PixelToNormalized(p)) normalized.emplace_back(static_cast<float>(n->x()), static_cast<float>(n->y()));
  if (normalized.size() < 3) return {};
  std::vector<cv::Point2f> hull;
  cv::convexHull(normalized, hull, /*clockwise=*/false, /*returnPoints=*/true);
  if (hull_normalized) {
    hull_normalized->clear();
    for (const auto& h : hull) hull_normalized->emplace_back(h.x, h.y);
  }
  // Distort the hull back, with intermediate points so its edges follow the lens.
  std::vector<Eigen::Vector2d> poly;
  const double r_max = camera.model().max_radius() * 0.999;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a(hull[i].x, hull[i].y), b(hull[(i + 1) % hull.size()].x, hull[(i + 1) % hull.size()].y);
    for (int k = 0; k <= edge_points; ++k) {
      Eigen::Vector2d n = a + (b - a) * (static_cast<double>(k) / (edge_points + 1));
      if (n.norm() > r_max) n *= r_max / n.norm();  // edge points between valid vertices can leave the lens
      if (const auto p = camera.NormalizedToPixel(n)) poly.push_back(*p);
    }
  }
  return ClipToRect(poly, -0.5, -0.5, camera.width() - 0.5, camera.height() - 0.5);
}

FieldBoundaryResult DetectFieldBoundary(const FrameContext& ctx, const FieldBoundaryOptions& o) {
  FieldBoundaryResult out;
  const int s = o.scale;
  const cv::Size full = ctx.green_mask.size();
  // The green mask at 1/scale (nearest pixel), and below the horizon there: the context's full
  // mask when it has one, else computed at this scale (cheaper by scale^2); without a pose there
  // is no horizon and all of the image counts.
  cv::Mat green;
  cv::resize(ctx.green_mask, green, cv::Size((full.width + s - 1) / s, (full.height + s - 1) / s), 0, 0, cv::INTER_NEAREST);
  cv::Mat below;
  if (!ctx.below_horizon.empty()) {
    cv::resize(ctx.below_horizon, below, green.size(), 0, 0, cv::INTER_NEAREST);
  } else if (ctx.frame.has_pose) {
    below = ctx.projection.BelowHorizonMask(s);
  } else {
    below = cv::Mat(green.size(), CV_8U, cv::Scalar(255));
  }
  cv::bitwise_and(green, below, green);
  if (o.open_px > 0)
    cv::morphologyEx(green, green, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {o.open_px, o.open_px}));
  if (o.close_px > 0)
    cv::morphologyEx(green, green, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {o.close_px, o.close_px}));

  cv::Mat labels, stats;
  const int n = ConnectedComponentsWithBoxes(green, labels, stats);
  struct Region {
    int label;
    double score;
  };
  std::vector<Region> regions;
  const double min_area = static_cast<double>(o.min_region_area_px) / (s * s);
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    const int bottom = stats.at<int>(i, cv::CC_STAT_TOP) + stats.at<int>(i, cv::CC_STAT_HEIGHT);
    // Size first, then closeness to the image bottom (the field is under the robot).
    const double score = area * (0.5 + 0.5 * static_cast<double>(bottom) / green.rows);
    regions.push_back({i, score});
  }
  if (regions.empty()) return out;
  // The field is one large region cut by lines and robots; specks far smaller than it are not field.
  int largest = 0;
  for (const Region& r : regions) largest = std::max(largest, stats.at<int>(r.label, cv::CC_STAT_AREA));
  regions.erase(std::remove_if(regions.begin(), regions.end(),
                               [&](const Region& r) { return stats.at<int>(r.label, cv::CC_STAT_AREA) < o.min_region_fraction * largest; }),
                regions.end());
  std::sort(regions.begin(), regions.end(), [](const Region& a, const Region& b) { return a.score > b.score; });
  if (static_cast<int>(regions.size()) > o.max_regions) regions.resize(static_cast<size_t>(o.max_regions));

  // Outline vertices of the chosen regions (in full-resolution pixel coordinates).
  std::vector<Eigen::Vector2d> vertices;
  for (const Region& r : regions) {
    const cv::Rect box(stats.at<int>(r.label, cv::CC_STAT_LEFT), stats.at<int>(r.label, cv::CC_STAT_TOP),
                       stats.at<int>(r.label, cv::CC_STAT_WIDTH), stats.at<int>(r.label, cv::CC_STAT_HEIGHT));
    cv::Mat region = labels(box) == r.label;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, box.tl());
    for (auto& c : contours) {
      std::vector<cv::Point> simple;
      cv::approxPolyDP(c, simple, o.contour_epsilon_px, true);
      for (const cv::Point& p : simple)
        vertices.emplace_back((p.x + 0.5) * s - 0.5, (p.y + 0.5) * s - 0.5);
    }
  }
  std::vector<Eigen::Vector2d> polygon = UndistortedHull(ctx.projection.camera(), vertices, o.edge_points, &out.hull_normalized);
  if (polygon.size() < 3) return out;

  out.polygon.reserve(polygon.size());
  for (const auto& p : polygon) out.polygon.emplace_back(cvRound(p.x()), cvRound(p.y()));
  out.field_mask = cv::Mat::zeros(full, CV_8U);
  cv::fillPoly(out.field_mask, std::vector<std::vector<cv::Point>>{out.polygon}, cv::Scalar(255));
  const int inside = cv::countNonZero(out.field_mask);
  cv::Mat green_inside;
  cv::bitwise_and(ctx.green_mask, out.field_mask, green_inside);
  out.detection.found = inside > 0;
  out.detection.polygon_px = std::move(polygon);
  out.detection.probability = inside > 0 ? static_cast<double>(cv::countNonZero(green_inside)) / inside : 0.0;
  return out;
}

}  // namespace sv::vision
