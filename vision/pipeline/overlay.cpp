#include "vision/pipeline/overlay.h"

#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

cv::Point P(const Eigen::Vector2d& p) { return {cvRound(p.x()), cvRound(p.y())}; }

void Label(cv::Mat& image, const Eigen::Vector2d& at, double probability, const cv::Scalar& colour) {
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", probability);
  cv::putText(image, text, P(at) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, P(at) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
}

// A ground segment drawn as the curve the lens makes of it.
void GroundPolyline(cv::Mat& image, const Projection& proj, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const cv::Scalar& colour, int thickness) {
  std::vector<cv::Point> pts;
  const int n = std::max(2, static_cast<int>((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d g = a + (b - a) * (static_cast<double>(i) / n);
    if (const auto px = proj.EgoToPixel({g.x(), g.y(), 0.0})) pts.push_back(P(*px));
  }
  if (pts.size() >= 2) cv::polylines(image, pts, false, colour, thickness, cv::LINE_AA);
}

}  // namespace

void DrawDetections(cv::Mat& image, const Detections& d, const Projection& proj, const OverlayOptions& o) {
  const int t = std::clamp(o.thickness, 1, 10);
  if (o.horizon)
    for (const auto& poly : proj.Horizon(4.0)) {
      std::vector<cv::Point> pts;
      for (const auto& p : poly) pts.push_back(P(p));
      cv::polylines(image, pts, false, cv::Scalar(255, 255, 0), 1, cv::LINE_AA);
    }
  if (o.field_boundary && d.field_boundary.found) {
    std::vector<cv::Point> pts;
    for (const auto& p : d.field_boundary.polygon_px) pts.push_back(P(p));
    cv::polylines(image, pts, true, cv::Scalar(0, 230, 255), t, cv::LINE_AA);
  }
  if (o.lines)
    for (const auto& l : d.lines) {
      GroundPolyline(image, proj, l.a_m, l.b_m, cv::Scalar(0, 220, 0), t);
      if (o.labels && l.probability > 0) Label(image, 0.5 * (l.a_px + l.b_px), l.probability, cv::Scalar(0, 220, 0));
    }
  if (d.centre_circle) {
    const CircleDetection& c = *d.centre_circle;
    std::vector<cv::Point> pts;
    for (int i = 0; i <= 72; ++i) {
      const double a = i * 2 * M_PI / 72;
      if (const auto px = proj.EgoToPixel({c.center_m.x() + 0.75 * std::cos(a), c.center_m.y() + 0.75 * std::sin(a), 0.0});
          px && proj.camera().model().InImage(*px, -50))
        pts.push_back(P(*px));
      else if (pts.size() >= 2) {
        cv::polylines(image, pts, false, cv::Scalar(255, 0, 255), t, cv::LINE_AA);
        pts.clear();
      }
    }
    if (pts.size() >= 2) cv::polylines(image, pts, false, cv::Scalar(255, 0, 255), t, cv::LINE_AA);
    if (c.center_in_image) {
      cv::drawMarker(image, P(c.center_px), cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 12, t);
      if (o.labels) Label(image, c.center_px, c.probability, cv::Scalar(255, 0, 255));
    }
  }
  for (const auto& g : d.goal_posts) {
    cv::line(image, P(g.base_px), P(g.top_px), cv::Scalar(255, 80, 0), t + 1, cv::LINE_AA);
    cv::circle(image, P(g.base_px), 4, cv::Scalar(255, 80, 0), cv::FILLED, cv::LINE_AA);
    if (o.labels) Label(image, g.base_px, g.probability, cv::Scalar(255, 80, 0));
  }
  for (const auto& ob : d.obstacles) {
    cv::rectangle(image, cv::Rect(cvRound(ob.box_px[0]), cvRound(ob.box_px[1]), cvRound(ob.box_px[2]), cvRound(ob.box_px[3])),
                  cv::Scalar(0, 0, 255), t, cv::LINE_AA);
    cv::drawMarker(image, P(ob.foot_px), cv::Scalar(0, 0, 255), cv::MARKER_TRIANGLE_UP, 10, t);
    if (o.labels) Label(image, ob.foot_px, ob.probability, cv::Scalar(0, 0, 255));
  }
  for (const auto& b : d.balls) {
    cv::circle(image, P(b.center_px), std::max(2, cvRound(b.radius_px)), cv::Scalar(0, 140, 255), t, cv::LINE_AA);
    if (o.labels) Label(image, b.center_px, b.probability, cv::Scalar(0, 140, 255));
  }
}

}  // namespace sv::vision
