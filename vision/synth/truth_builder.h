#pragma once
// The ground truth of one rendered frame (FrameTruth, ground_truth.h) from the scene, the camera
// pose and the renderer's object-id buffer, with the paper's Table I "expected observable" flags.
// Visibility always means: the point projects into the image (Projection::EgoToPixel,
// CameraModel::InImage), the lens covers that pixel, and the id buffer at the nearest pixel shows
// the object itself (so nothing stands in front of it: the camera robot's own legs, OwnBody, hide
// what lies behind them like any object, and are never reported themselves).
//
//  field boundary  area_fraction = share of the image whose rays meet the carpet (objects standing
//                  on it ignored: the renderer's field mask); observable if >= field_min_area_fraction.
//  ball            visible_fraction = share of 64 points spread over the central disc of the ball
//                  (perpendicular to the view, 0.9 of its radius) that are visible; in_field = the
//                  ball lies completely inside the outer edge of the field lines; observable if
//                  visible_fraction >= 1/3, in_field, and the ground point is <= 4 m from the robot.
//  lines           every straight field line is sampled along its centre line every line_step_m;
//                  a sample counts if it is visible (id: carpet) and <= 4.5 m from the robot; each
//                  maximal run of counting samples is one TruthLine (observable if >= 1 m long).
//  centre circle   visible_fraction of circle_samples points on its centre line (no distance limit).
//  goal posts      base_visible: the base pixel is in the image and the post's axis 4 cm above the
//                  ground is visible; margin_ok: every point of the axis (base to top) that is in the
//                  image is >= 30 px from every image edge (and some point is); observable if also
//                  <= 5 m away.
//  robots          the other robots (Scene::robots). feet_visible: both feet's box corners project
//                  into the image, and points halfway between each corner and the foot centre (and
//                  the centre) are visible: each shows the foot or its own robot (the leg standing on
//                  it, the other foot), and at least a third show the foot itself (seen from above
//                  the shank hides up to half of it).
// Lighting: a line or circle sample counts only on lit carpet (RenderOutput::field_mask), and balls,
// posts and robot feet are observable only where the ground around them is lit: in the dark
// condition what the spot leaves black is not "visible" (Table I's criteria all presume sight).
// "From the robot" is from the ego origin (the ground point under the torso), in the ground plane.
#include <string>

#include "vision/geometry/projection.h"
#include "vision/synth/ground_truth.h"
#include "vision/synth/renderer.h"
#include "vision/synth/scene.h"

namespace sv::vision {

struct TruthOptions {
  double field_min_area_fraction = 0.01;         // field "visible" from this share of the image; [0, 1]
  double ball_min_visible_fraction = 1.0 / 3;    // [0, 1]
  double ball_max_distance_m = 4.0;              // > 0
  double line_max_distance_m = 4.5;              // > 0
  double line_min_length_m = 1.0;                // >= 0
  double line_step_m = 0.02;                     // sample spacing along the lines; (0, 0.5]
  double circle_min_visible_fraction = 1.0 / 3;  // [0, 1]
  int circle_samples = 720;                      // [8, 100000]
  double goal_post_max_distance_m = 5.0;         // > 0
  double goal_post_margin_px = 30.0;             // >= 0
  bool Check(std::string* why = nullptr) const;
};

// FrameTruth of a rendered frame. projection: the camera at its pose in ego (ego_from_camera);
// field_from_ego: the robot's pose; render: the output of Renderer::Render for the same scene and
// pose (object_ids and field_mask are read). index, lighting and the mask file are left for the
// caller to fill in.
FrameTruth BuildFrameTruth(const Scene& scene, const Projection& projection, const FieldPose& robot_pose,
                           const RenderOutput& render, const TruthOptions& options = {});

}  // namespace sv::vision
