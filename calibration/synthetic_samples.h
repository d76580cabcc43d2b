#pragma once
// Synthetic clicked correspondences for kinematic calibration with a known answer: what a user
// would click on a robot whose true torso-camera offset is `true_offset`, at several head poses.
// Each sample: a random pixel (margin_px inside the image) whose ray, through the true kinematic
// chain, meets the ground within [min_range_m, max_range_m]; the ground point is exact, the
// recorded pixel carries Gaussian click noise. Gross mis-clicks can be added (the recorded pixel
// moved by outlier_px in a random direction). Deterministic for a seed.
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/correspondence_file.h"
#include "vision/camera/camera_model.h"
#include "vision/geometry/kinematics.h"

namespace sv::calibration {

struct SyntheticSampleOptions {
  int count = 20;      // samples; [1, 100000]
  int head_poses = 5;  // the samples cycle through this many head poses; [1, count]
  vision::KinematicOffset true_offset = DefaultTrueOffset();
  double pixel_noise_px = 1.0;       // click noise, sigma per coordinate, px; [0, 50]
  int outliers = 0;                  // gross mis-clicks among the samples (the first ones); [0, count]
  double outlier_px = 80.0;          // how far a mis-click lands from the truth, px; [0, 1000]
  double head_yaw_max_rad = 0.8;     // head yaw spread over [-max, max]; [0, pi]
  double head_pitch_min_rad = 0.25;  // head pitch spread (down positive); within [-pi/2, pi/2]
  double head_pitch_max_rad = 0.9;
  double torso_tilt_max_rad = 0.05;  // IMU roll and pitch, uniform in [-max, max]; [0, 0.5]
  double min_range_m = 0.3;          // ground points this far from the robot at least; >= 0
  double max_range_m = 6.0;          // and at most; > min_range_m
  double margin_px = 10.0;           // clicks this far inside the image; [0, 100]
  uint32_t seed = 1;
  bool Check(std::string* why = nullptr) const;

  // A few cm and a few degrees: (2.0, -1.5, 3.0) cm, roll 1.5, pitch -2.0, yaw 2.5 deg.
  static vision::KinematicOffset DefaultTrueOffset();
};

// Samples with head angles (the robot description turns them into T_torso_camera), names
// "sample N"; the mis-clicks are named "sample N (mis-click)".
std::vector<CorrespondenceSample> MakeSyntheticSamples(const vision::CameraModel& camera,
                                                       const vision::RobotDescription& robot,
                                                       const SyntheticSampleOptions& options);

}  // namespace sv::calibration
