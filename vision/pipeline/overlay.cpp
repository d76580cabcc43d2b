#include "vision/pipeline/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace sv::vision {
namespace {

const cv::Scalar kHorizonColour(255, 255, 0), kBoundaryColour(0, 230, 255), kLineColour(0, 220, 0),
    kCircleColour(255, 0, 255), kPostColour(255, 80, 0), kObstacleColour(0, 0, 255), kBallColour(0, 140, 255);

cv::Point P(const Eigen::Vector2d& p) { return {cvRound(p.x()), cvRound(p.y())}; }

// On whole pixels (OverlayOptions::whole_pixels), or as it is.
Eigen::Vector2d Rounded(const Eigen::Vector2d& p, bool whole_pixels) {
  return whole_pixels ? Eigen::Vector2d(std::round(p.x()), std::round(p.y())) : p;
}

class ShapeList {
 public:
  ShapeList(OverlayLayer layer, int index, std::vector<OverlayShape>& out) : layer_(layer), index_(index), out_(out) {}
  OverlayShape& Add(OverlayShape::Kind kind, const cv::Scalar& bgr, int thickness, std::vector<Eigen::Vector2d> points) {
    OverlayShape& s = out_.emplace_back();
    s.kind = kind;
    s.layer = layer_;
    s.index = index_;
    s.bgr = bgr;
    s.thickness = thickness;
    s.points = std::move(points);
    return s;
  }
  void Label(const Eigen::Vector2d& at, double probability, const cv::Scalar& bgr) {
    char text[16];
    std::snprintf(text, sizeof text, "%.2f", probability);
    Add(OverlayShape::Kind::kLabel, bgr, 1, {at}).text = text;
  }
  // A ground segment as the curve the lens makes of it.
  void GroundPolyline(const Projection& proj, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& bgr, int t,
                      bool whole_pixels) {
    std::vector<Eigen::Vector2d> pts;
    const int n = std::max(2, static_cast<int>((b - a).norm() / 0.05));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d g = a + (b - a) * (static_cast<double>(i) / n);
      if (const auto px = proj.EgoToPixel({g.x(), g.y(), 0.0})) pts.push_back(Rounded(*px, whole_pixels));
    }
    if (pts.size() >= 2) Add(OverlayShape::Kind::kPolyline, bgr, t, std::move(pts));
  }

 private:
  OverlayLayer layer_;
  int index_;
  std::vector<OverlayShape>& out_;
};

}  // namespace

bool OverlayOptions::Shows(OverlayLayer layer) const {
  switch (layer) {
    case OverlayLayer::kHorizon: return horizon;
    case OverlayLayer::kFieldBoundary: return field_boundary;
    case OverlayLayer::kBall: return ball;
    case OverlayLayer::kLines: return lines;
    case OverlayLayer::kCircle: return circle;
    case OverlayLayer::kGoalPosts: return goal_posts;
    case OverlayLayer::kObstacles: return obstacles;
  }
  return false;
}

void OverlayOptions::Set(OverlayLayer layer, bool on) {
  switch (layer) {
    case OverlayLayer::kHorizon: horizon = on; break;
    case OverlayLayer::kFieldBoundary: field_boundary = on; break;
    case OverlayLayer::kBall: ball = on; break;
    case OverlayLayer::kLines: lines = on; break;
    case OverlayLayer::kCircle: circle = on; break;
    case OverlayLayer::kGoalPosts: goal_posts = on; break;
    case OverlayLayer::kObstacles: obstacles = on; break;
  }
}

std::vector<OverlayShape> BuildOverlay(const Detections& d, const Projection& proj, const OverlayOptions& o) {
  using Kind = OverlayShape::Kind;
  std::vector<OverlayShape> out;
  const int t = std::clamp(o.thickness, 1, 10);
  const bool w = o.whole_pixels;
  if (o.horizon) {
    ShapeList s(OverlayLayer::kHorizon, -1, out);
    for (const auto& poly : proj.Horizon(4.0)) {
      std::vector<Eigen::Vector2d> pts;
      for (const auto& p : poly) pts.push_back(Rounded(p, w));
      s.Add(Kind::kPolyline, kHorizonColour, 1, std::move(pts));
    }
  }
  if (o.field_boundary && d.field_boundary.found) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : d.field_boundary.polygon_px) pts.push_back(Rounded(p, w));
    ShapeList(OverlayLayer::kFieldBoundary, 0, out).Add(Kind::kPolygon, kBoundaryColour, t, std::move(pts));
  }
  if (o.lines)
    for (size_t i = 0; i < d.lines.size(); ++i) {
      const LineDetection& l = d.lines[i];
      ShapeList s(OverlayLayer::kLines, static_cast<int>(i), out);
      if (d.pose_known)
        s.GroundPolyline(proj, l.a_m, l.b_m, kLineColour, t, w);
      else  // image-space lines (no pose): straight in the image
        s.Add(Kind::kPolyline, kLineColour, t, {Rounded(l.a_px, w), Rounded(l.b_px, w)});
      if (o.labels && l.probability > 0) s.Label(0.5 * (l.a_px + l.b_px), l.probability, kLineColour);
    }
  if (o.circle && d.centre_circle) {
    const CircleDetection& c = *d.centre_circle;
    ShapeList s(OverlayLayer::kCircle, 0, out);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i <= 72; ++i) {
      const double a = i * 2 * M_PI / 72;
      if (const auto px = proj.EgoToPixel({c.center_m.x() + 0.75 * std::cos(a), c.center_m.y() + 0.75 * std::sin(a), 0.0});
          px && proj.camera().model().InImage(*px, -50))
        pts.push_back(Rounded(*px, w));
      else if (pts.size() >= 2) {
        s.Add(Kind::kPolyline, kCircleColour, t, std::move(pts));
        pts.clear();
      }
    }
    if (pts.size() >= 2) s.Add(Kind::kPolyline, kCircleColour, t, std::move(pts));
    if (c.center_in_image) {
      s.Add(Kind::kCross, kCircleColour, t, {Rounded(c.center_px, w)}).size_px = 12;
      if (o.labels) s.Label(c.center_px, c.probability, kCircleColour);
    }
  }
  if (o.goal_posts)
    for (size_t i = 0; i < d.goal_posts.size(); ++i) {
      const GoalPostDetection& g = d.goal_posts[i];
      ShapeList s(OverlayLayer::kGoalPosts, static_cast<int>(i), out);
      s.Add(Kind::kSegment, kPostColour, t + 1, {Rounded(g.base_px, w), Rounded(g.top_px, w)});
      s.Add(Kind::kDisc, kPostColour, 1, {Rounded(g.base_px, w)}).radius_px = 4;
      if (o.labels) s.Label(g.base_px, g.probability, kPostColour);
    }
  if (o.obstacles)
    for (size_t i = 0; i < d.obstacles.size(); ++i) {
      const ObstacleDetection& ob = d.obstacles[i];
      ShapeList s(OverlayLayer::kObstacles, static_cast<int>(i), out);
      const Eigen::Vector2d tl(std::round(ob.box_px[0]), std::round(ob.box_px[1]));
      s.Add(Kind::kRectangle, kObstacleColour, t, {tl, tl + Eigen::Vector2d(std::round(ob.box_px[2]), std::round(ob.box_px[3]))});
      s.Add(Kind::kTriangle, kObstacleColour, t, {Rounded(ob.foot_px, w)}).size_px = 10;
      if (o.labels) s.Label(ob.foot_px, ob.probability, kObstacleColour);
    }
  if (o.ball)
    for (size_t i = 0; i < d.balls.size(); ++i) {
      const BallDetection& b = d.balls[i];
      ShapeList s(OverlayLayer::kBall, static_cast<int>(i), out);
      s.Add(Kind::kCircle, kBallColour, t, {Rounded(b.center_px, w)}).radius_px = std::max(2.0, std::round(b.radius_px));
      if (o.labels) s.Label(b.center_px, b.probability, kBallColour);
    }
  return out;
}

void DrawShapes(cv::Mat& image, const std::vector<OverlayShape>& shapes) {
  using Kind = OverlayShape::Kind;
  for (const OverlayShape& s : shapes) {
    if (s.points.empty()) continue;
    const cv::Point p0 = P(s.points[0]);
    switch (s.kind) {
      case Kind::kPolyline:
      case Kind::kPolygon: {
        std::vector<cv::Point> pts;
        for (const auto& p : s.points) pts.push_back(P(p));
        cv::polylines(image, pts, s.kind == Kind::kPolygon, s.bgr, s.thickness, cv::LINE_AA);
        break;
      }
      case Kind::kCircle: cv::circle(image, p0, cvRound(s.radius_px), s.bgr, s.thickness, cv::LINE_AA); break;
      case Kind::kDisc: cv::circle(image, p0, cvRound(s.radius_px), s.bgr, cv::FILLED, cv::LINE_AA); break;
      case Kind::kCross: cv::drawMarker(image, p0, s.bgr, cv::MARKER_CROSS, cvRound(s.size_px), s.thickness); break;
      case Kind::kTriangle: cv::drawMarker(image, p0, s.bgr, cv::MARKER_TRIANGLE_UP, cvRound(s.size_px), s.thickness); break;
      case Kind::kRectangle:
        if (s.points.size() >= 2) cv::rectangle(image, cv::Rect(p0, P(s.points[1])), s.bgr, s.thickness, cv::LINE_AA);
        break;
      case Kind::kSegment:
        if (s.points.size() >= 2) cv::line(image, p0, P(s.points[1]), s.bgr, s.thickness, cv::LINE_AA);
        break;
      case Kind::kLabel: {
        const cv::Point at = p0 + cv::Point(4, -4);
        cv::putText(image, s.text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
        cv::putText(image, s.text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, s.bgr, 1, cv::LINE_AA);
        break;
      }
    }
  }
}

void DrawDetections(cv::Mat& image, const Detections& d, const Projection& proj, const OverlayOptions& o) {
  DrawShapes(image, BuildOverlay(d, proj, o));
}

}  // namespace sv::vision
