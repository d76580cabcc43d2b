#pragma once
// The kinematic chain from the robot's egocentric frame to its camera (paper, "Camera Calibration"):
//
//   T_ego_camera = T_ego_torso * T_offset * T_torso_camera(head_yaw, head_pitch)
//
// Frames:
//  - ego: robot-centred on the ground; x forward, y left, z up; origin on the floor under the torso.
//  - torso: the trunk link holding the IMU; at rest (roll = pitch = 0) axes parallel to ego.
//  - camera: OpenCV optical convention; x right, y down, z forward (along the optical axis).
// T_ego_torso comes from the IMU (roll, pitch) and the torso height; T_torso_camera from the
// robot description and the head joint angles; T_offset is what kinematic calibration tunes.
// Angles in rad, lengths in m. Positive head pitch looks down; positive head yaw looks left.
#include <string>

#include <Eigen/Geometry>

namespace sv::vision {

// Rz(yaw) * Ry(pitch) * Rx(roll); T is double or ceres::Jet.
template <typename T>
Eigen::Matrix<T, 3, 3> RotationFromRollPitchYaw(const T& roll, const T& pitch, const T& yaw) {
  using std::cos;
  using std::sin;
  const T cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw);
  Eigen::Matrix<T, 3, 3> r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp,     cp * sr,                cp * cr;
  return r;
}

// The calibrated torso-camera offset: 3 translations and 3 rotations (applied as Rz*Ry*Rx).
struct KinematicOffset {
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw
  Eigen::Isometry3d Transform() const;
};

// The fixed geometry of the robot's neck and head (joint origins, camera mount).
// Defaults: the igus Humanoid Open Platform (about 90 cm tall), standing.
struct RobotDescription {
  std::string name = "igus Humanoid Open Platform";
  double torso_height_m = 0.45;                                // torso origin above the floor when standing; (0, 2]
  Eigen::Vector3d neck_in_torso_m{0.0, 0.0, 0.27};             // head yaw joint in the torso frame
  Eigen::Vector3d head_pitch_in_neck_m{0.0, 0.0, 0.04};        // head pitch joint in the yaw-joint frame
  Eigen::Vector3d camera_in_head_m{0.05, 0.0, 0.05};           // camera centre in the pitch-joint frame
  double camera_mount_pitch_rad = 0.0;                         // optical axis tilt at zero pitch (down +); [-pi/2, pi/2]
  double head_yaw_limit_rad = 2.0;                             // |head_yaw| allowed; (0, pi]
  double head_pitch_min_rad = -0.6, head_pitch_max_rad = 1.2;  // head pitch range
  bool Check(std::string* why = nullptr) const;
};

// The robot's state at one instant: what the IMU and the joint encoders say.
struct KinematicState {
  double torso_roll_rad = 0.0;
  double torso_pitch_rad = 0.0;
  double torso_height_m = 0.45;
  double head_yaw_rad = 0.0;
  double head_pitch_rad = 0.0;
};

// Rotation taking camera-optical axes to the head link's (x forward, y left, z up).
Eigen::Matrix3d HeadFromOptical();

Eigen::Isometry3d EgoFromTorso(double roll_rad, double pitch_rad, double torso_height_m);
Eigen::Isometry3d TorsoFromCamera(const RobotDescription& robot, double head_yaw_rad, double head_pitch_rad);
Eigen::Isometry3d EgoFromCamera(const Eigen::Isometry3d& ego_from_torso, const KinematicOffset& offset,
                                const Eigen::Isometry3d& torso_from_camera);
Eigen::Isometry3d EgoFromCamera(const RobotDescription& robot, const KinematicState& state,
                                const KinematicOffset& offset = {});

}  // namespace sv::vision
