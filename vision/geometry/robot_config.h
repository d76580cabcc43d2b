#pragma once
// The robot's config file (OpenCV FileStorage YAML): its description and the calibrated
// torso-camera offset. Keys (all optional; defaults are RobotDescription's and a zero offset):
//   robot_name, torso_height_m, neck_in_torso_m [3], head_pitch_in_neck_m [3], camera_in_head_m [3],
//   camera_mount_pitch_rad, head_yaw_limit_rad, head_pitch_min_rad, head_pitch_max_rad,
//   offset_translation_m [3], offset_rotation_rad [3] (roll, pitch, yaw).
#include <filesystem>

#include "vision/core/result.h"
#include "vision/geometry/kinematics.h"

namespace sv::vision {

struct RobotConfig {
  RobotDescription description;
  KinematicOffset offset;
};

Result<RobotConfig> ReadRobotConfig(const std::filesystem::path& path);
Result<RobotConfig> ParseRobotConfig(const std::string& text, const std::string& name);
std::string FormatRobotConfig(const RobotConfig& config);
Status WriteRobotConfig(const std::filesystem::path& path, const RobotConfig& config);

}  // namespace sv::vision
