#pragma once
// One rendered view for the renderer's and the ground truth's tests: the default camera on the
// default robot standing upright at a field pose with given head angles, a scene, the robot's own
// legs (vision::MakeOwnBody), the render and its ground truth. The renderer (tables, field raster)
// is built once per test binary.
#include <Eigen/Geometry>

#include "vision/geometry/kinematics.h"
#include "vision/geometry/projection.h"
#include "vision/synth/illumination.h"
#include "vision/synth/renderer.h"
#include "vision/synth/scene.h"
#include "vision/synth/truth_builder.h"

namespace sv::test {

// The default camera and field (built on first use).
const vision::Renderer& SharedRenderer();

struct SynthView {
  vision::Scene scene;
  vision::FieldPose pose;  // the camera robot
  vision::KinematicState state;
  vision::OwnBody own_body;  // the camera robot's own legs at pose (rendered, not part of scene)
  Eigen::Isometry3d ego_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d field_from_camera = Eigen::Isometry3d::Identity();
  vision::RenderOutput out;
  vision::FrameTruth truth;
  vision::Projection projection() const { return vision::Projection(SharedRenderer().camera(), ego_from_camera); }
  // A field point in the robot's ego frame.
  Eigen::Vector3d Ego(const Eigen::Vector3d& p_in_field) const { return pose.FieldFromEgo3d().inverse() * p_in_field; }
  Eigen::Vector3d Field(const Eigen::Vector3d& p_in_ego) const { return pose.FieldFromEgo3d() * p_in_ego; }
};

// Even, noise-free normal lighting (for pixel-exact checks).
vision::Illumination CleanLighting();

// Renders `scene` seen from a robot at `pose` with the head at (yaw, pitch), its own legs
// (MakeOwnBody(pose, own_look): own_look.stride_m puts the left foot ahead), and its truth.
SynthView RenderView(vision::Scene scene, const vision::FieldPose& pose, double head_yaw_rad, double head_pitch_rad,
                     const vision::Illumination& illumination = CleanLighting(),
                     const vision::RobotLook& own_look = {});

}  // namespace sv::test
