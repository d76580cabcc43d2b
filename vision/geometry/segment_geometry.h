#pragma once
// Planar line-segment geometry: the helper functions of the paper's Table III, for segments on the
// ground (metres) or in the normalized image plane. Angles in degrees where the paper uses degrees.
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace sv::vision {

struct Segment2 {
  Eigen::Vector2d a{0, 0}, b{0, 0};
  double Length() const { return (b - a).norm(); }
  Eigen::Vector2d Midpoint() const { return 0.5 * (a + b); }
  Eigen::Vector2d Direction() const;  // unit vector a -> b (x axis for a degenerate segment)
};

// MinDistance(X, Y): the minimum distance between two segments (0 when they cross).
double MinDistance(const Segment2& x, const Segment2& y);
// AngleDiff(X, Y): the angle between the two segments' lines, degrees in [0, 90].
double AngleDiffDeg(const Segment2& x, const Segment2& y);
// Slope(X): direction angle of the segment's line, rad in (-pi/2, pi/2].
double SlopeRad(const Segment2& x);
// DistanceToLine(P, X): Euclidean distance from a point to a segment.
double DistanceToSegment(const Eigen::Vector2d& p, const Segment2& x);
// Distance from a point to the infinite line through a segment.
double DistanceToInfiniteLine(const Eigen::Vector2d& p, const Segment2& x);

// An infinite line through `point` with unit `direction`.
struct Line2 {
  Eigen::Vector2d point{0, 0}, direction{1, 0};
};
// GetBisector(X): the perpendicular bisector of a segment.
Line2 PerpendicularBisector(const Segment2& x);
// HasIntersection / GetIntersection for two lines: nullopt when (nearly) parallel, i.e. when the
// sine of the angle between them is below min_sin.
std::optional<Eigen::Vector2d> Intersect(const Line2& x, const Line2& y, double min_sin = 1e-6);
// MaxPtDistance(S): the largest distance between any two points of the set (0 for < 2 points).
double MaxPointDistance(const std::vector<Eigen::Vector2d>& points);
// Projection parameter of p on the line through x (0 at a, |x| at b).
double ProjectOnto(const Eigen::Vector2d& p, const Segment2& x);

}  // namespace sv::vision
