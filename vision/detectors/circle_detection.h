#pragma once
// The paper's Algorithm 1: the centre circle from short field-line segments on the ground.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vision/geometry/segment_geometry.h"

namespace sv::vision {

struct CircleFitOptions {
  double radius_m = 0.75;          // expected circle radius (the "0.75" of Algorithm 1); > 0
  double radius_tolerance_m = 0.12;  // "DistanceToLine(C, X) ~ 0.75": |d - radius| below this; > 0
  int min_points = 5;              // |P| >= this; >= 1
  double max_spread_m = 0.75;      // MaxPtDistance(P) < this; > 0
  // Beyond the paper (all on by default; all off gives Algorithm 1 exactly):
  // - a segment of length L on the circle is a chord, DistanceToLine(C, X) = sqrt(r^2 - L^2/4):
  //   the tolerance grows by that chord's sagitta, so merged arcs of a metre still vote;
  bool chord_tolerance = true;
  // - P is the largest cluster of centre estimates (points within max_spread_m / 2 of one of them),
  //   so a few wrong pairs (a crossing line, a robot's edge) do not veto a circle seen by many.
  bool cluster = true;
  // - fewer than min_points points are enough when they come from every pair of three or more
  //   segments (a circle a third in view often leaves only three or four arcs, and one short
  //   noisy one spoils the pairs it is in).
  bool all_pairs_agree = true;
  // - with a check (DetectCircle), at most this many clusters are tried; [1, 100]
  int max_candidates = 8;
  // - a bound on the work, which grows with the square of the segments: with more, only the
  //   longest max_segments are paired. A rendered field gives at most 130 short segments; a frame
  //   of noise (sensor noise at high gain) gave 3000, and 1.2 s in this stage. [3, 100000]
  int max_segments = 300;
  bool Check(std::string* why = nullptr) const;
};

struct CircleFit {
  Eigen::Vector2d center{0, 0};          // Mean(P)
  std::vector<Eigen::Vector2d> points;   // P: the centre estimates
  std::vector<int> segments;             // indices of the segments that produced a point of P
  double spread_m = 0.0;                 // MaxPtDistance(P)
};

// A test of a candidate centre against the image (circle_evidence.h); true: a circle is there.
using CircleCheck = std::function<bool(const Eigen::Vector2d& center)>;

// Runs Algorithm 1 over every unordered pair of segments (with the options' refinements; of at
// most max_segments segments, the longest); nullopt when no circle is detected. With `check`
// (beyond the paper), the clusters of centre estimates
// (options.cluster) are tried from the largest down, up to max_candidates that meet Algorithm 1's
// conditions (and 4 x max_candidates looked at in all), and the first that also passes the check
// is the circle. With more than 600 estimates, the clusters' sizes are counted among 600 of them
// (the ranking is approximate; the clusters themselves are exact).
std::optional<CircleFit> DetectCircle(const std::vector<Segment2>& segments, const CircleFitOptions& options,
                                      const CircleCheck& check = {});

}  // namespace sv::vision
