#pragma once
// Where a robot is put for kinematic calibration: places a team can find on any field without
// measuring, each with the robot's ego frame in field coordinates (field_model.h). Facing a goal
// or the centre, the camera sees lines, marks and posts whose true places are known.
#include <vector>

#include "vision/geometry/field_model.h"

namespace sv::vision {

enum class PosePreset {
  kCentreFacingOpponentGoal,   // on the centre mark, facing the opponent goal (+x)
  kCentreFacingOwnGoal,        // on the centre mark, facing the own goal (-x)
  kPenaltyMarkFacingGoal,      // on the opponent half's penalty mark, facing that goal (a penalty taker)
  kOwnPenaltyMarkFacingGoal,   // on the own penalty mark, facing the own goal
  kRightTouchLineFacingCentre, // on the right touch line at the halfway line, facing the centre mark
  kLeftTouchLineFacingCentre,  // on the left touch line at the halfway line, facing the centre mark
};
inline constexpr int kPosePresetCount = 6;

std::vector<PosePreset> AllPosePresets();
FieldPose PresetPose(PosePreset preset, const FieldDimensions& field);
const char* ToString(PosePreset preset);  // English: "on the centre mark facing the opponent goal", ...

}  // namespace sv::vision
