#include "vision/detectors/obstacles/feet_to_robots.h"

#include <algorithm>

#include "vision/detectors/obstacles/obstacle_measures.h"

namespace sv::vision::obstacles {

std::vector<Foot> DropStackedFeet(const std::vector<Foot>& feet, const std::vector<Foot>& wide_below, bool posed,
                                  std::vector<ObstacleResult::Rejection>& rejected) {
  std::vector<Foot> lowest;
  for (size_t i = 0; i < feet.size(); ++i) {
    const cv::Rect& a = feet[i].box;
    const auto below = [&](const Foot& b) {
      const int overlap = std::min(a.x + a.width, b.box.x + b.box.width) - std::max(a.x, b.box.x);
      const int gap = b.box.y - (a.y + a.height);
      return &b != &feet[i] && overlap > 0.3 * std::min(a.width, b.box.width) && b.box.y + b.box.height > a.y + a.height &&
             gap <= std::max(6, a.height / 2) && (!posed || b.ground.norm() < feet[i].ground.norm());
    };
    if (std::any_of(feet.begin(), feet.end(), below) || std::any_of(wide_below.begin(), wide_below.end(), below)) {
      rejected.push_back({a, "above another dark part of the same robot"});
    } else {
      lowest.push_back(feet[i]);
    }
  }
  return lowest;
}

std::vector<ObstacleDetection> FeetToRobots(const std::vector<Foot>& feet, bool posed, const ObstacleOptions& o,
                                            std::vector<ObstacleResult::Rejection>& rejected) {
  std::vector<ObstacleDetection> robots;
  std::vector<bool> used(feet.size(), false);
  for (size_t i = 0; i < feet.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    std::vector<size_t> group{i};
    for (size_t j = i + 1; j < feet.size(); ++j) {
      if (used[j]) continue;
      const bool near_on_ground = posed && (feet[j].ground - feet[i].ground).norm() < o.grouping.cluster_distance_m;
      const bool touching = o.grouping.touching_feet_px >= 0 && Touching(feet[i].box, feet[j].box, o.grouping.touching_feet_px);
      if (near_on_ground || touching) {
        used[j] = true;
        group.push_back(j);
      }
    }
    // A lone tall thin dark bar is a goal post in its own shade; a robot dark up to its knees
    // shows two such legs, which make one group.
    if (group.size() == 1 && feet[i].post_like) {
      rejected.push_back({feet[i].box, "alone, tall and as thin as a goal post (a post in its own shade)"});
      continue;
    }
    ObstacleDetection ob;
    cv::Rect box = feet[i].box;
    int area = 0;
    for (size_t k : group) {
      box |= feet[k].box;
      area += feet[k].area;
    }
    // Where it stands: the mean of its feet (with a pose and position_from_nearest_feet, of those
    // near its nearest one).
    double nearest = 0.0;
    const bool from_nearest = posed && o.grouping.position_from_nearest_feet;
    if (from_nearest) {
      nearest = feet[group.front()].ground.norm();
      for (size_t k : group) nearest = std::min(nearest, feet[k].ground.norm());
    }
    Eigen::Vector2d ground = Eigen::Vector2d::Zero(), px = Eigen::Vector2d::Zero();
    int standing = 0;
    for (size_t k : group) {
      if (from_nearest && feet[k].ground.norm() > nearest + o.grouping.cluster_distance_m) continue;
      ground += feet[k].ground;
      px += feet[k].px;
      ++standing;
    }
    ob.ego_m = ground / static_cast<double>(standing);
    ob.foot_px = px / static_cast<double>(standing);
    // Without the ground, feet joined in the image may stand far apart in depth: the lowest one.
    if (!posed)
      for (size_t k : group)
        if (feet[k].px.y() > ob.foot_px.y()) ob.foot_px = feet[k].px;
    ob.box_px = Eigen::Vector4d(box.x, box.y, box.width, box.height);
    // No equation in the paper: the evidence grows with the black area, saturating at four times
    // the minimum (docs/formats.md).
    ob.probability = std::min(1.0, static_cast<double>(area) / (4.0 * o.candidates.min_area_px));
    robots.push_back(ob);
  }
  return robots;
}

}  // namespace sv::vision::obstacles
