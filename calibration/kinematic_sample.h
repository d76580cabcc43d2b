#pragma once
// One clicked correspondence for kinematic calibration (paper, "Camera Calibration": the user
// selects points in the captured image and the corresponding true field locations).
#include <Eigen/Geometry>
#include <string>

namespace sv::calibration {

struct KinematicSample {
  std::string name;  // how the sample is reported ("sample 3", "frame 12 / corner")
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();     // IMU attitude + torso height at that frame
  Eigen::Isometry3d torso_from_camera = Eigen::Isometry3d::Identity();  // nominal head kinematics, without the offset
  Eigen::Vector2d pixel{0, 0};                                          // where the user clicked: distorted image, px
  Eigen::Vector2d ground_in_ego{0, 0};  // the true point, ego frame on the ground (z = 0), m
};

}  // namespace sv::calibration
