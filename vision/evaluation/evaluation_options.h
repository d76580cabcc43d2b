#pragma once
// The tolerances of the scorer (docs/evaluation.md). The defaults are the loosest the project
// accepts (issue 3: "no looser than"): Check() rejects a looser value, so any table the tool prints
// was scored at least this strictly. Stricter values are allowed (for studies of the detectors).
#include <string>

#include "vision/geometry/field_model.h"

namespace sv::vision {

struct EvaluationOptions {
  // Field boundary: success when IoU(detected polygon, true field mask) >= this. [0.85, 1].
  double boundary_min_iou = 0.85;
  // Field boundary: a found boundary whose IoU with the true field is below this matches nothing
  // true and is a false positive (IoU is 0 where the field is not visible). [0, boundary_min_iou].
  double boundary_false_positive_iou = 0.1;
  // Ball: a detection matches a true ball when |centre - true centre| <= this * true image radius. (0, 1].
  double ball_radius_fraction = 1.0;
  // Field lines: a detected point lies on a true line when it is within this distance of it, m. (0, 0.15].
  double line_max_distance_m = 0.15;
  // Field lines: ... and the two directions differ by less than this, degrees. (0, 10].
  double line_max_angle_deg = 10.0;
  // Field lines: a true piece is found when detections cover at least this share of its length. [0.5, 1].
  double line_min_coverage = 0.5;
  // Field lines: a detection is a false positive when less than this share of its length lies on a
  // true line, the centre circle or a mark. [0.5, 1].
  double line_min_on_field_share = 0.5;
  // Field lines: points within this distance of a penalty/centre mark cross are on the field, m. [0, 0.15].
  double mark_max_distance_m = 0.15;
  // Centre circle: the detected centre is within this distance of the true centre, m. (0, 0.3].
  double circle_max_distance_m = 0.3;
  // Goal posts: the detected base is within this distance of the true base, m. (0, 0.3].
  double goal_post_max_distance_m = 0.3;
  // Robots: the detected obstacle point is within this distance of the true robot, m. (0, 0.35].
  double robot_max_distance_m = 0.35;
  // The field the recording shows (for the marks, placed through metadata's robot_pose).
  FieldDimensions field;

  // False, with the bad field named in *why, when a value is out of its range.
  bool Check(std::string* why = nullptr) const;
};

}  // namespace sv::vision
