#pragma once
// One camera frame as the pipeline receives it: the image, when it was taken, and where the camera
// was at that time (paper: "Each captured image is labeled with a timestamp, along with the local
// robot position and orientation at that time").
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "vision/geometry/field_model.h"
#include "vision/geometry/kinematics.h"

namespace sv::vision {

struct Frame {
  cv::Mat bgr;                 // CV_8UC3
  double stamp_s = 0.0;        // capture time: recording time for files, steady clock for cameras
  int64_t index = 0;           // position in the source, from 0
  std::string name;            // file name or "camera:<device>#<n>", for messages
  // Where the camera was. Without a pose (a folder of foreign images) detectors that need the
  // ground fall back to image-space rules or stay silent, and ego coordinates are not reported.
  bool has_pose = false;
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  std::optional<KinematicState> kinematics;  // the joint/IMU state behind ego_from_camera, if known
  // T_ego_torso as recorded (IMU attitude, torso height), when the source has it; else it follows
  // from `kinematics` (EgoFromTorso). Kinematic calibration needs it to apply other offsets.
  std::optional<Eigen::Isometry3d> ego_from_torso;
  std::optional<FieldPose> robot_pose;  // the ego frame in field coordinates, when the source knows it
};

}  // namespace sv::vision
