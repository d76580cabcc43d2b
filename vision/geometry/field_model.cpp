#include "vision/geometry/field_model.h"

#include "vision/core/check_fail.h"

namespace sv::vision {

bool FieldDimensions::Check(std::string* why) const {
  if (!(length_m > 1 && length_m <= 30)) return CheckFail(why, "length_m: must be in (1, 30]");
  if (!(width_m > 1 && width_m <= 20)) return CheckFail(why, "width_m: must be in (1, 20]");
  if (!(line_width_m > 0 && line_width_m <= 0.2)) return CheckFail(why, "line_width_m: must be in (0, 0.2]");
  if (!(centre_circle_diameter_m > 0 && centre_circle_diameter_m < width_m))
    return CheckFail(why, "centre_circle_diameter_m: must be in (0, width_m)");
  if (!(goal_width_m > 0 && goal_width_m < width_m)) return CheckFail(why, "goal_width_m: must be in (0, width_m)");
  if (!(goal_area_width_m > 0 && goal_area_width_m <= width_m))
    return CheckFail(why, "goal_area_width_m: must be in (0, width_m]");
  if (!(goal_area_length_m > 0 && goal_area_length_m < length_m / 2)) return CheckFail(why, "goal_area_length_m: must be in (0, length_m/2)");
  if (!(goal_height_m > 0 && goal_height_m <= 3)) return CheckFail(why, "goal_height_m: must be in (0, 3]");
  if (!(border_strip_m >= 0 && border_strip_m <= 5)) return CheckFail(why, "border_strip_m: must be in [0, 5]");
  return true;
}

std::vector<FieldSegment> FieldLines(const FieldDimensions& d) {
  const double hx = d.length_m / 2, hy = d.width_m / 2;
  const double gx = hx - d.goal_area_length_m, gy = d.goal_area_width_m / 2;
  return {
      {{-hx, hy}, {hx, hy}, "touch line left"},
      {{-hx, -hy}, {hx, -hy}, "touch line right"},
      {{-hx, -hy}, {-hx, hy}, "goal line own"},
      {{hx, -hy}, {hx, hy}, "goal line opponent"},
      {{0, -hy}, {0, hy}, "halfway line"},
      {{-gx, -gy}, {-gx, gy}, "goal area own front"},
      {{-hx, gy}, {-gx, gy}, "goal area own left"},
      {{-hx, -gy}, {-gx, -gy}, "goal area own right"},
      {{gx, -gy}, {gx, gy}, "goal area opponent front"},
      {{gx, gy}, {hx, gy}, "goal area opponent left"},
      {{gx, -gy}, {hx, -gy}, "goal area opponent right"},
  };
}

std::vector<FieldSegment> FieldMarks(const FieldDimensions& d) {
  const double px = d.length_m / 2 - d.penalty_mark_distance_m, s = d.penalty_mark_size_m / 2;
  std::vector<FieldSegment> out;
  for (const double x : {-px, 0.0, px}) {
    out.push_back({{x - s, 0}, {x + s, 0}, "mark"});
    out.push_back({{x, -s}, {x, s}, "mark"});
  }
  return out;
}

std::vector<Eigen::Vector2d> GoalPostPositions(const FieldDimensions& d) {
  const double hx = d.length_m / 2, gy = d.goal_width_m / 2;
  return {{-hx, gy}, {-hx, -gy}, {hx, gy}, {hx, -gy}};
}

double CentreCircleRadius(const FieldDimensions& d) { return d.centre_circle_diameter_m / 2; }

Eigen::Isometry2d FieldPose::FieldFromEgo() const {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translation() = Eigen::Vector2d(x_m, y_m);
  t.linear() = Eigen::Rotation2Dd(theta_rad).toRotationMatrix();
  return t;
}

Eigen::Isometry3d FieldPose::FieldFromEgo3d() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  t.linear() = Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace sv::vision
