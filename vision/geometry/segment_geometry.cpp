#include "vision/geometry/segment_geometry.h"

#include <algorithm>
#include <cmath>

namespace sv::vision {
namespace {

// Do the closed segments p1-p2 and q1-q2 cross or touch?
bool SegmentsIntersect(const Segment2& x, const Segment2& y) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  const double d1 = cross(y.a, y.b, x.a), d2 = cross(y.a, y.b, x.b);
  const double d3 = cross(x.a, x.b, y.a), d4 = cross(x.a, x.b, y.b);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

}  // namespace

Eigen::Vector2d Segment2::Direction() const {
  const Eigen::Vector2d d = b - a;
  const double n = d.norm();
  return n > 0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d(1, 0);
}

double DistanceToSegment(const Eigen::Vector2d& p, const Segment2& x) {
  const Eigen::Vector2d d = x.b - x.a;
  const double l2 = d.squaredNorm();
  if (l2 <= 0) return (p - x.a).norm();
  const double t = std::clamp((p - x.a).dot(d) / l2, 0.0, 1.0);
  return (p - (x.a + t * d)).norm();
}

double DistanceToInfiniteLine(const Eigen::Vector2d& p, const Segment2& x) {
  const Eigen::Vector2d u = x.Direction();
  const Eigen::Vector2d r = p - x.a;
  return std::abs(u.x() * r.y() - u.y() * r.x());
}

double MinDistance(const Segment2& x, const Segment2& y) {
  if (SegmentsIntersect(x, y)) return 0.0;
  return std::min({DistanceToSegment(x.a, y), DistanceToSegment(x.b, y), DistanceToSegment(y.a, x),
                   DistanceToSegment(y.b, x)});
}

double SlopeRad(const Segment2& x) {
  const Eigen::Vector2d d = x.Direction();
  double a = std::atan2(d.y(), d.x());
  if (a <= -M_PI / 2) a += M_PI;
  if (a > M_PI / 2) a -= M_PI;
  return a;
}

double AngleDiffDeg(const Segment2& x, const Segment2& y) {
  const double c = std::abs(x.Direction().dot(y.Direction()));
  return std::acos(std::clamp(c, 0.0, 1.0)) * 180.0 / M_PI;
}

Line2 PerpendicularBisector(const Segment2& x) {
  const Eigen::Vector2d d = x.Direction();
  return {x.Midpoint(), Eigen::Vector2d(-d.y(), d.x())};
}

std::optional<Eigen::Vector2d> Intersect(const Line2& x, const Line2& y, double min_sin) {
  const double den = x.direction.x() * y.direction.y() - x.direction.y() * y.direction.x();
  if (std::abs(den) < min_sin) return std::nullopt;
  const Eigen::Vector2d r = y.point - x.point;
  const double t = (r.x() * y.direction.y() - r.y() * y.direction.x()) / den;
  return Eigen::Vector2d(x.point + t * x.direction);
}

namespace {

double MaxPairDistance(const std::vector<Eigen::Vector2d>& points) {
  double best = 0.0;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j) best = std::max(best, (points[i] - points[j]).norm());
  return best;
}

// The convex hull's vertices (Andrew's monotone chain; collinear points dropped).
std::vector<Eigen::Vector2d> HullVertices(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

double MaxPointDistance(const std::vector<Eigen::Vector2d>& points) {
  // The farthest pair is a pair of hull vertices: for many points only those are compared.
  if (points.size() <= 64) return MaxPairDistance(points);
  return MaxPairDistance(HullVertices(points));
}

double ProjectOnto(const Eigen::Vector2d& p, const Segment2& x) { return (p - x.a).dot(x.Direction()); }

}  // namespace sv::vision
