#pragma once
// Stage 3 of the obstacle detector (obstacle_detector.h): the feet that passed their rules into
// robots.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "vision/detectors/obstacle_detector.h"

namespace sv::vision::obstacles {

struct Foot {
  Eigen::Vector2d px, ground;  // lowest point, image px; on the ground, ego m (0 without a pose)
  cv::Rect box;                // image px
  int area;                    // pixels
  bool post_like;              // tall and as thin as a goal post (ObstacleGroupingOptions::post_min_height_m)
};

// A dark torso seen against the far field projects to the ground behind its own robot: a foot with
// another one just below it (sharing 30 % of the narrower's columns, reaching lower, starting within
// max(6, half its height) under it) that is nearer on the ground (with a pose) is not the robot's
// lowest point: dropped, recorded in `rejected`. `wide_below` are the dark components rejected only
// as wider than feet (ObstacleGroupingOptions::stacked_on_wide_parts): they count as parts below too.
std::vector<Foot> DropStackedFeet(const std::vector<Foot>& feet, const std::vector<Foot>& wide_below, bool posed,
                                  std::vector<ObstacleResult::Rejection>& rejected);

// One robot, two feet: greedy clustering on the ground (cluster_distance_m, with a pose), or feet
// whose boxes touch in the image (touching_feet_px; far away a pixel of row moves a foot's ground
// point by decimetres). A lone post-like foot is a goal post in its own shade (a robot dark up to
// its knees shows two such legs, one group): recorded in `rejected`. Each group is one obstacle at
// its feet's mean (without a pose its lowest foot in the image), boxed around them all, with a
// probability growing with the black area, saturating at four times min_area_px.
std::vector<ObstacleDetection> FeetToRobots(const std::vector<Foot>& feet, bool posed, const ObstacleOptions& options,
                                            std::vector<ObstacleResult::Rejection>& rejected);

}  // namespace sv::vision::obstacles
