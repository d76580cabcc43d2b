#include "vision/evaluation/evaluation_options.h"

#include <cmath>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool EvaluationOptions::Check(std::string* why) const {
  auto in = [](double v, double lo, double hi, bool open_lo) {
    return std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
  };
  if (!in(boundary_min_iou, 0.85, 1.0, false)) return CheckFail(why, "boundary_min_iou: must be in [0.85, 1]");
  if (!in(boundary_false_positive_iou, 0.0, boundary_min_iou, false))
    return CheckFail(why, "boundary_false_positive_iou: must be in [0, boundary_min_iou]");
  if (!in(ball_radius_fraction, 0.0, 1.0, true)) return CheckFail(why, "ball_radius_fraction: must be in (0, 1]");
  if (!in(line_max_distance_m, 0.0, 0.15, true)) return CheckFail(why, "line_max_distance_m: must be in (0, 0.15]");
  if (!in(line_max_angle_deg, 0.0, 10.0, true)) return CheckFail(why, "line_max_angle_deg: must be in (0, 10]");
  if (!in(line_min_coverage, 0.5, 1.0, false)) return CheckFail(why, "line_min_coverage: must be in [0.5, 1]");
  if (!in(line_min_on_field_share, 0.5, 1.0, false)) return CheckFail(why, "line_min_on_field_share: must be in [0.5, 1]");
  if (!in(mark_max_distance_m, 0.0, 0.15, false)) return CheckFail(why, "mark_max_distance_m: must be in [0, 0.15]");
  if (!in(circle_max_distance_m, 0.0, 0.3, true)) return CheckFail(why, "circle_max_distance_m: must be in (0, 0.3]");
  if (!in(goal_post_max_distance_m, 0.0, 0.3, true)) return CheckFail(why, "goal_post_max_distance_m: must be in (0, 0.3]");
  if (!in(robot_max_distance_m, 0.0, 0.35, true)) return CheckFail(why, "robot_max_distance_m: must be in (0, 0.35]");
  std::string field_why;
  if (!field.Check(&field_why)) return CheckFail(why, "field." + field_why);
  return true;
}

}  // namespace sv::vision
