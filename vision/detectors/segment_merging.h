#pragma once
// The paper's Algorithms 2 and 3: merging similar line segments (field lines on the ground, goal
// post candidates in the normalized image plane).
#include <vector>

#include "vision/geometry/segment_geometry.h"

namespace sv::vision {

struct MergeOptions {
  double max_distance = 0.25;   // MinDistance threshold (m for ground segments); > 0
  double max_angle_deg = 15.0;  // AngleDiff threshold, degrees; (0, 90]
  bool Check(std::string* why = nullptr) const;
};

// Algorithm 2, Merge(X, Y): a segment through the length-weighted mean of the midpoints, with the
// slope of the longer segment, spanning the orthogonal projections of all four endpoints.
Segment2 MergeTwo(const Segment2& x, const Segment2& y);

// Algorithm 3: merges pairs closer than max_distance and within max_angle_deg until a pass merges
// nothing (a fixed point: merging the result again changes nothing). `sources` returns, per
// output segment, the input indices merged into it (to carry per-segment data such as the line
// checks' counts).
std::vector<Segment2> MergeAll(const std::vector<Segment2>& segments, const MergeOptions& options,
                               std::vector<std::vector<int>>* sources = nullptr);

}  // namespace sv::vision
