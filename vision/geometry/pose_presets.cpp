#include "vision/geometry/pose_presets.h"

#include <cmath>

namespace sv::vision {

std::vector<PosePreset> AllPosePresets() {
  std::vector<PosePreset> out;
  for (int i = 0; i < kPosePresetCount; ++i) out.push_back(static_cast<PosePreset>(i));
  return out;
}

FieldPose PresetPose(PosePreset preset, const FieldDimensions& f) {
  const double px = f.length_m / 2 - f.penalty_mark_distance_m, hy = f.width_m / 2;
  switch (preset) {
    case PosePreset::kCentreFacingOpponentGoal: return {0.0, 0.0, 0.0};
    case PosePreset::kCentreFacingOwnGoal: return {0.0, 0.0, M_PI};
    case PosePreset::kPenaltyMarkFacingGoal: return {px, 0.0, 0.0};
    case PosePreset::kOwnPenaltyMarkFacingGoal: return {-px, 0.0, M_PI};
    case PosePreset::kRightTouchLineFacingCentre: return {0.0, -hy, M_PI / 2};
    case PosePreset::kLeftTouchLineFacingCentre: return {0.0, hy, -M_PI / 2};
  }
  return {};
}

const char* ToString(PosePreset preset) {
  switch (preset) {
    case PosePreset::kCentreFacingOpponentGoal: return "on the centre mark facing the opponent goal";
    case PosePreset::kCentreFacingOwnGoal: return "on the centre mark facing the own goal";
    case PosePreset::kPenaltyMarkFacingGoal: return "on the penalty mark facing the opponent goal";
    case PosePreset::kOwnPenaltyMarkFacingGoal: return "on the own penalty mark facing the own goal";
    case PosePreset::kRightTouchLineFacingCentre: return "on the right touch line facing the centre";
    case PosePreset::kLeftTouchLineFacingCentre: return "on the left touch line facing the centre";
  }
  return "?";
}

}  // namespace sv::vision
