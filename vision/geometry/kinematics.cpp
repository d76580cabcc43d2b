#include "vision/geometry/kinematics.h"

#include <cmath>

#include "vision/core/check_fail.h"

namespace sv::vision {

Eigen::Isometry3d KinematicOffset::Transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = RotationFromRollPitchYaw(rotation_rad.x(), rotation_rad.y(), rotation_rad.z());
  t.translation() = translation_m;
  return t;
}

bool RobotDescription::Check(std::string* why) const {
  if (!(torso_height_m > 0.0 && torso_height_m <= 2.0)) return CheckFail(why, "torso_height_m: must be in (0, 2]");
  if (!neck_in_torso_m.allFinite() || !head_pitch_in_neck_m.allFinite() || !camera_in_head_m.allFinite())
    return CheckFail(why, "neck_in_torso_m/head_pitch_in_neck_m/camera_in_head_m: must be finite");
  if (!(std::abs(camera_mount_pitch_rad) <= M_PI / 2)) return CheckFail(why, "camera_mount_pitch_rad: must be in [-pi/2, pi/2]");
  if (!(head_yaw_limit_rad > 0.0 && head_yaw_limit_rad <= M_PI)) return CheckFail(why, "head_yaw_limit_rad: must be in (0, pi]");
  if (!(head_pitch_min_rad < head_pitch_max_rad)) return CheckFail(why, "head_pitch_min_rad: must be below head_pitch_max_rad");
  return true;
}

Eigen::Matrix3d HeadFromOptical() {
  Eigen::Matrix3d r;
  // columns: optical x (right) = -y_head, optical y (down) = -z_head, optical z (forward) = x_head
  r << 0, 0, 1,
      -1, 0, 0,
       0, -1, 0;
  return r;
}

Eigen::Isometry3d EgoFromTorso(double roll_rad, double pitch_rad, double torso_height_m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = RotationFromRollPitchYaw(roll_rad, pitch_rad, 0.0);
  t.translation() = Eigen::Vector3d(0.0, 0.0, torso_height_m);
  return t;
}

Eigen::Isometry3d TorsoFromCamera(const RobotDescription& robot, double head_yaw_rad, double head_pitch_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(robot.neck_in_torso_m);
  t.rotate(Eigen::AngleAxisd(head_yaw_rad, Eigen::Vector3d::UnitZ()));
  t.translate(robot.head_pitch_in_neck_m);
  t.rotate(Eigen::AngleAxisd(head_pitch_rad, Eigen::Vector3d::UnitY()));
  t.translate(robot.camera_in_head_m);
  t.rotate(Eigen::AngleAxisd(robot.camera_mount_pitch_rad, Eigen::Vector3d::UnitY()));
  t.rotate(HeadFromOptical());
  return t;
}

Eigen::Isometry3d EgoFromCamera(const Eigen::Isometry3d& ego_from_torso, const KinematicOffset& offset,
                                const Eigen::Isometry3d& torso_from_camera) {
  return ego_from_torso * offset.Transform() * torso_from_camera;
}

Eigen::Isometry3d EgoFromCamera(const RobotDescription& robot, const KinematicState& s, const KinematicOffset& offset) {
  return EgoFromCamera(EgoFromTorso(s.torso_roll_rad, s.torso_pitch_rad, s.torso_height_m), offset,
                       TorsoFromCamera(robot, s.head_yaw_rad, s.head_pitch_rad));
}

}  // namespace sv::vision
