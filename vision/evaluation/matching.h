#pragma once
// The geometric tests of the scorer, one function per rule of docs/evaluation.md. All inputs are
// in one frame: image pixels (distorted, [u, v]) for the field boundary and the ball, ego metres on
// the ground for everything else.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "vision/geometry/field_model.h"

namespace sv::vision {

// Intersection over union of a closed polygon (rasterised with cv::fillPoly, vertices kept to
// 1/256 px) and a mask (CV_8UC1, > 127 = inside), in pixels of the mask. A polygon with fewer than
// three vertices is empty. 0 when both are empty.
double PolygonMaskIoU(const std::vector<Eigen::Vector2d>& polygon_px, const cv::Mat& mask);

// Greedy nearest one-to-one matching of detected points to true points: every (detection, truth)
// pair with |d - t| <= tolerance of t is a candidate; candidates are taken in order of increasing
// distance (ties: lower truth index, then lower detection index), each pair only when neither side
// is taken yet.
struct PointMatching {
  std::vector<int> truth_of_detection;  // the true instance each detection was matched to, -1 none
  std::vector<bool> near_any_truth;     // whether the detection was within tolerance of any truth
};
PointMatching MatchNearest(const std::vector<Eigen::Vector2d>& detections, const std::vector<Eigen::Vector2d>& truths,
                           const std::vector<double>& tolerances);

// A stretch [lo, hi] along a segment, metres from its first endpoint.
struct Interval {
  double lo = 0.0, hi = 0.0;
  double length() const { return hi - lo; }
};

// Undirected angle between the directions of two segments, radians in [0, pi/2]; pi/2 when either
// has (near) zero length.
double SegmentAngleRad(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// The part of the true segment a-b that the detected segment c-d covers: when the directions differ
// by less than max_angle_rad, the points of c-d within max_distance_m of the line a-b, projected
// onto a-b and clipped to it. nullopt when nothing (or a zero-length stretch) is covered.
std::optional<Interval> CoveredInterval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                        const Eigen::Vector2d& d, double max_distance_m, double max_angle_rad);

// Length of the union of intervals.
double UnionLength(std::vector<Interval> intervals);

// What a detected line segment may lie on without being a false positive, ego metres.
struct TrueLineMarkings {
  std::vector<FieldSegment> straight_lines;  // every whole straight painted line
  std::optional<Eigen::Vector2d> circle_center_m;
  double circle_radius_m = 0.0;
  std::vector<FieldSegment> marks;  // the arms of the penalty and centre mark crosses
};

// Share (0..1) of the detected segment c-d that lies on true markings: measured at evenly spaced
// points (at most 5 mm apart, at least 20, at most 4000), a point counts when it is within
// line_max_distance_m of a straight line whose direction differs from c-d's by less than
// line_max_angle_rad, or within line_max_distance_m of the circle (| |p - centre| - radius |), or
// within mark_max_distance_m of a mark arm.
double OnMarkingsShare(const Eigen::Vector2d& c, const Eigen::Vector2d& d, const TrueLineMarkings& markings,
                       double line_max_distance_m, double line_max_angle_rad, double mark_max_distance_m);

}  // namespace sv::vision
