#pragma once
// The field's named points: where a user can tell exactly, in the image and on a diagram, which
// point of the field a pixel shows (kinematic calibration's clicks, paper "Camera Calibration").
// Every point lies on the ground, in field coordinates (field_model.h: origin at the centre mark,
// x towards the opponent goal, y to the left; m), on the centre lines of the painted lines:
//  - the centre mark and the two penalty marks (the crosses' centres);
//  - the field's four corners, the goal areas' four front corners, the four T junctions where the
//    goal areas' side lines meet the goal lines, and the two where the halfway line meets the
//    touch lines;
//  - the two points where the centre circle crosses the halfway line;
//  - the four goal posts' bases (their centres on the ground).
// Sides are as seen from the own goal looking at the opponent's: left is +y.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/geometry/field_model.h"

namespace sv::vision {

enum class FieldFeatureKind {
  kCentreMark,
  kPenaltyMark,     // end
  kCorner,          // end, side: goal line meets touch line
  kGoalAreaCorner,  // end, side: the goal area's front corners
  kGoalAreaT,       // end, side: the goal area's side line meets the goal line
  kHalfwayT,        // side: the halfway line meets the touch line
  kCircleCrossing,  // side: the centre circle crosses the halfway line
  kGoalPostBase,    // end, side
};
enum class FieldEnd { kNone, kOwn, kOpponent };  // x < 0: own half
enum class FieldSide { kNone, kLeft, kRight };  // y > 0: left

struct FieldFeature {
  FieldFeatureKind kind = FieldFeatureKind::kCentreMark;
  FieldEnd end = FieldEnd::kNone;
  FieldSide side = FieldSide::kNone;
  Eigen::Vector2d position_m{0, 0};  // field frame, on the ground
  // English, for files and messages: "centre mark", "penalty mark own", "corner opponent left", ...
  std::string name() const;
};

// Every feature of the field, in a fixed order (centre first, then own end, then opponent end).
std::vector<FieldFeature> FieldFeatures(const FieldDimensions& d);

// The feature nearest `point_m` (field frame) if it lies within radius_m of it.
std::optional<FieldFeature> SnapToFeature(const std::vector<FieldFeature>& features, const Eigen::Vector2d& point_m,
                                          double radius_m);

}  // namespace sv::vision
