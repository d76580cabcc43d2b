#pragma once
// Automatic kinematic calibration, without clicks (beyond the paper; B-Human and NUbots calibrate
// this way): in a few frames where the robot's pose on the field is known, field-line segments
// detected in the image are matched to the field model (vision/geometry/field_model.h) and the same
// torso-camera offsets as kinematic_calibration.h are optimised.
//
// Each round projects every segment endpoint through the current offsets onto the ground, into the
// field frame (the frame's robot pose), and matches the segment to the field line its points lie
// nearest (all within a gate that shrinks round by round and grows with range; directions within
// max_angle_rad). Then Ceres (Levenberg-Marquardt, autodiff, Huber loss) minimises, over the
// matched endpoints, the pixel distance from the endpoint to the matched line's image: the line
// through the camera centre and the 3-D field line is a plane; its trace in the normalized image
// is a straight line, mapped to pixels by the lens Jacobian at the endpoint (exact to first order,
// so in distorted pixels like the clicked objective). Unmatched segments (the centre circle,
// robots, false detections) are left out; wrong matches are what the Huber loss and the shrinking
// gate are for.
//
// The segments are straight image segments between two points on a line's (curved) image, as a
// line detector in the distorted image gives them; only their endpoints are used, so segments
// should be short enough that a chord is a fair match (tens of px).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "calibration/job_callbacks.h"
#include "calibration/kinematic_calibration.h"
#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/geometry/field_model.h"
#include "vision/geometry/kinematics.h"

namespace sv::calibration {

struct ImageSegment {
  Eigen::Vector2d a_px{0, 0}, b_px{0, 0};  // endpoints, distorted image, px
};

// One frame: the robot's kinematics and pose on the field at that instant, and the line segments
// detected in its image.
struct LineFrame {
  std::string name;
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d torso_from_camera = Eigen::Isometry3d::Identity();  // nominal, without the offset
  vision::FieldPose robot_pose;                                         // the ego frame in field coordinates
  std::vector<ImageSegment> segments;
};

struct LineCalibrationOptions {
  vision::FieldDimensions field;    // the field the lines are matched to
  vision::KinematicOffset initial;  // starting offsets (the robot config's current ones)
  // Association gate per round, m at 2 m range (scaled by range/2 m beyond): a segment matches a
  // line when both its ground endpoints lie within the gate of it. Each > 0, at most 20 rounds.
  std::vector<double> gates_m = {1.0, 0.6, 0.35, 0.2, 0.2};
  double max_angle_rad = 0.35;   // allowed direction difference on the ground; (0, pi/2]
  double max_range_m = 7.0;      // endpoints farther from the robot are not used; (0, 50]
  double min_segment_px = 8.0;   // shorter segments are not used; [0, 1000]
  double huber_px = 2.0;         // Huber scale of the point-to-line distance, px; (0, 1000]
  int max_iterations = 50;       // Levenberg-Marquardt iterations per round; [1, 10000]
  int min_matched_segments = 6;  // fewer matched segments in the last round is an error; [3, 1e6]
  // Match segments to the painted lines' two edges (half field.line_width_m either side of the
  // centre line), as an edge detector finds them, instead of to the centre lines.
  bool model_line_edges = false;
  bool Check(std::string* why = nullptr) const;
};

struct LineCalibration {
  vision::KinematicOffset offset;
  int segments = 0;  // usable segments given (long enough)
  int matched = 0;   // matched to a field line in the last round
  std::vector<int> matched_per_frame;
  double rms_before_px = 0.0;  // point-to-line distance of the last round's matched endpoints at the initial offsets
  double rms_after_px = 0.0;   // the same at the result
  int rounds = 0, iterations = 0;  // association rounds; LM iterations summed over rounds
  double seconds = 0.0;
  SolverTermination termination = SolverTermination::kConverged;
  std::string solver_message;
};

vision::Result<LineCalibration> CalibrateKinematicsFromLines(const vision::CameraModel& camera,
                                                             const std::vector<LineFrame>& frames,
                                                             const LineCalibrationOptions& options,
                                                             const JobCallbacks& callbacks = {});

}  // namespace sv::calibration
