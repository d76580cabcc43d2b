#pragma once
// Obstacles (paper, "Obstacle Detection"): black connected components inside the field boundary,
// large enough and within a distance interval; the lowest point of each, projected to the ground,
// is the obstacle. The own body is masked out (body_mask.h). The two feet of one robot, closer
// than cluster_distance_m on the ground, are reported as one obstacle.
#include <string>
#include <vector>

#include "vision/detectors/body_mask.h"
#include "vision/pipeline/detections.h"
#include "vision/pipeline/frame_context.h"

namespace sv::vision {

struct ObstacleOptions {
  int min_area_px = 40;              // full-resolution px; >= 1
  double min_distance_m = 0.2;       // the paper's "predefined distance interval"; >= 0
  double max_distance_m = 3.5;       // > min_distance_m
  double cluster_distance_m = 0.3;   // feet closer than this are one robot; >= 0
  int open_px = 3;                   // opening kernel against speckle in the black mask; 0 = off; [0, 15]
  BodyMaskOptions body;
  bool Check(std::string* why = nullptr) const;
};

struct ObstacleResult {
  std::vector<ObstacleDetection> obstacles;
  cv::Mat body_mask;  // the mask used (for overlays)
};

// Reads ctx.black_mask, ctx.field_mask, ctx.projection.
ObstacleResult DetectObstacles(const FrameContext& ctx, const ObstacleOptions& options);

}  // namespace sv::vision
