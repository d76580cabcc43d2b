#pragma once
// Obstacles (paper, "Obstacle Detection"): black connected components inside the field boundary,
// large enough and within a distance interval; the lowest point of each, projected to the ground,
// is the obstacle. The own body is masked out (body_mask.h). The two feet of one robot, closer
// than cluster_distance_m on the ground, are reported as one obstacle. Black is judged against the
// field around each component (see ObstacleImageRuleOptions::darkness_ratio).
// Without a camera pose (a foreign image) only the image-space rules apply: no body mask, distance
// interval or width; a component must stand on the field (field mask 4 px under all of its lowest
// row: the own body and its shadow reach the image's or the field's lower edge); feet are one robot
// where their boxes touch; ego_m is 0.
//
// The stages: the black components inside the field less the own body (the candidates, here),
// each judged by the posed or the no-pose rule chain (obstacles/obstacle_rules.h, tables of named
// predicates whose failures are the rejection reasons), and the feet that pass grouped into robots
// (obstacles/feet_to_robots.h). Options nest the same way (obstacle_options.h).
#include <string>
#include <vector>

#include "vision/detectors/obstacle_options.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"

namespace sv::vision {

struct ObstacleResult {
  std::vector<ObstacleDetection> obstacles;
  cv::Mat body_mask;  // the mask used (for overlays)
  // The share of the pixels that are not grass darker than dark_hall_v, and whether that made
  // this frame a dark hall, where the shadow rules apply (ObstacleImageRuleOptions::dark_hall_share);
  // 0 and false when shadow_ratio is 0 (not measured).
  double unlit_share = 0.0;
  bool dark_hall = false;
  // Why each black component large enough to count was rejected (for tuning panels and tests).
  struct Rejection {
    cv::Rect box_px;
    std::string reason;
  };
  std::vector<Rejection> rejected;
};

// Reads ctx.black_mask, ctx.field_mask, ctx.projection, ctx.balls.
ObstacleResult DetectObstacles(const FrameContext& ctx, const ObstacleOptions& options);

}  // namespace sv::vision
