#pragma once
// The soccer field of the 2015 RoboCup Humanoid KidSize rules, in field coordinates: origin at the
// centre mark, x towards the opponent goal, y to the left, z up; metres. Lines are described by
// their centre lines (the painted stripe is line_width wide around them).
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace sv::vision {

struct FieldDimensions {
  double length_m = 9.0;                  // between the goal lines (A)
  double width_m = 6.0;                   // between the touch lines (B)
  double line_width_m = 0.05;
  double centre_circle_diameter_m = 1.5;  // (H)
  double goal_area_length_m = 1.0;        // (E)
  double goal_area_width_m = 5.0;         // (F)
  double penalty_mark_distance_m = 1.8;   // from the goal line (G)
  double penalty_mark_size_m = 0.1;       // arm length of the penalty/centre mark cross
  double goal_width_m = 2.6;              // between the goal posts' centres (D; eq. 3's D)
  double goal_height_m = 1.2;             // crossbar centre above the ground
  double goal_depth_m = 0.6;              // (C)
  double goal_post_diameter_m = 0.1;
  double border_strip_m = 0.7;            // carpet beyond the outer lines (I)
  bool Check(std::string* why = nullptr) const;
};

struct FieldSegment {
  Eigen::Vector2d a, b;  // centre-line endpoints, field frame, m
  std::string name;      // "touch line left", "goal area right front", ...
  double length() const { return (b - a).norm(); }
};

// Every straight painted line (outer lines, halfway line, goal areas; marks are short crosses).
std::vector<FieldSegment> FieldLines(const FieldDimensions& d);
// The penalty and centre marks, each as two short crossing segments.
std::vector<FieldSegment> FieldMarks(const FieldDimensions& d);
// The four goal post centres on the ground: own goal (x < 0) left, right; opponent goal left, right.
std::vector<Eigen::Vector2d> GoalPostPositions(const FieldDimensions& d);
double CentreCircleRadius(const FieldDimensions& d);

// A robot's pose on the field: where its ego frame is. field_from_ego maps ego points to field points.
struct FieldPose {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  Eigen::Isometry2d FieldFromEgo() const;
  Eigen::Isometry3d FieldFromEgo3d() const;
};

}  // namespace sv::vision
