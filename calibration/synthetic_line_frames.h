#pragma once
// Synthetic detected field-line segments with a known answer, for automatic kinematic calibration
// (line_calibration.h): the field's lines (and, as unmodelled clutter, the centre circle) are
// sampled every 2 cm, projected through the true kinematic chain (true_offset) and the camera,
// and cut where they are visible into chunks of about chunk_px of image arc; each chunk becomes a
// segment between its first and last pixel, with Gaussian noise on both endpoints. Random
// segments (false detections) are added on top. Deterministic for a seed.
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/line_calibration.h"
#include "vision/camera/camera_model.h"
#include "vision/geometry/field_model.h"
#include "vision/geometry/kinematics.h"

namespace sv::calibration {

struct SyntheticLineOptions {
  vision::KinematicOffset true_offset = DefaultLineTrueOffset();
  vision::FieldDimensions field;
  // Robot poses on the field, one frame each; default: six poses spread over the field.
  std::vector<vision::FieldPose> robot_poses = DefaultRobotPoses();
  double head_yaw_max_rad = 0.7;     // head yaw sweeps [-max, max] over the frames; [0, pi]
  double head_pitch_min_rad = 0.35;  // head pitch alternates between min and max; within [-pi/2, pi/2]
  double head_pitch_max_rad = 0.75;
  double chunk_px = 40.0;          // image arc per segment, px; [5, 1000]
  double endpoint_noise_px = 0.7;  // sigma per coordinate, px; [0, 20]
  double outlier_fraction = 0.15;  // random segments added, per true segment; [0, 5]
  bool centre_circle = true;       // also cut the centre circle into segments (not in the line model)
  double max_range_m = 6.0;        // points farther from the robot are not seen; (0, 50]
  uint32_t seed = 1;
  bool Check(std::string* why = nullptr) const;

  // (2.0, -1.5, 3.0) cm, roll 1.5, pitch -2.0, yaw 2.5 deg: as SyntheticSampleOptions.
  static vision::KinematicOffset DefaultLineTrueOffset();
  static std::vector<vision::FieldPose> DefaultRobotPoses();
};

// One frame per robot pose, named "frame N"; the frames' torso_from_camera is the nominal chain
// (robot description, head angles), without the offset.
std::vector<LineFrame> MakeSyntheticLineFrames(const vision::CameraModel& camera, const vision::RobotDescription& robot,
                                               const SyntheticLineOptions& options);

}  // namespace sv::calibration
