#pragma once
// Field boundary (paper, "Field Detection"): green connected components below the horizon, the
// largest and lowest few of them, their outline vertices undistorted, the convex hull taken in the
// undistorted (pinhole) plane where it is the true convex hull of the field, and the hull with
// intermediate points on each edge distorted back: a polygon that follows the curved image of the
// field's edge instead of cutting across the lens distortion.
#include <string>
#include <vector>

#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct FieldBoundaryOptions {
  int scale = 2;                    // components are found at 1/scale resolution (speed); 1..4
  int min_region_area_px = 400;     // green regions smaller than this (full-resolution px) are ignored; >= 1
  int max_regions = 8;              // at most this many regions, by size and closeness to the image bottom; >= 1
  double contour_epsilon_px = 1.5;  // Ramer-Douglas-Peucker tolerance on the region outlines (px at 1/scale); >= 0
  int edge_points = 12;             // intermediate points per hull edge when distorting back; 0..100
  int open_px = 3;                  // opening kernel (px at 1/scale) removing green speckle off the field; 0 = off; 0..15
  int close_px = 3;                 // closing kernel (px at 1/scale) bridging thin gaps in the green mask; 0 = off; 0..15
  double min_region_fraction = 0.02;  // regions smaller than this fraction of the largest are ignored; [0, 1]
  bool Check(std::string* why = nullptr) const;
};

struct FieldBoundaryResult {
  FieldBoundaryDetection detection;
  cv::Mat field_mask;                    // CV_8U, 255 inside the polygon (empty Mat when not found)
  std::vector<cv::Point> polygon;        // integer polygon for masks
  std::vector<Eigen::Vector2d> hull_normalized;  // the hull in the undistorted plane (for overlays, tests)
};

// Reads ctx.green_mask, ctx.below_horizon (computed here at 1/scale when the context has none;
// without a pose, the whole image) and the camera of ctx.projection.
FieldBoundaryResult DetectFieldBoundary(const FrameContext& ctx, const FieldBoundaryOptions& options);

// The distortion-aware hull: undistorts `points_px`, takes their convex hull in the normalized
// plane, distorts the hull's vertices and `edge_points` intermediate points per edge back, and
// clips to the image. Exposed for tests.
std::vector<Eigen::Vector2d> UndistortedHull(const Camera& camera, const std::vector<Eigen::Vector2d>& points_px,
                                             int edge_points, std::vector<Eigen::Vector2d>* hull_normalized = nullptr);

}  // namespace sv::vision
