#pragma once
// The field model drawn into a frame at a camera pose (Qt-free): the painted lines, the centre
// circle, the marks and the goal posts, as the camera at ego_from_camera would see them from the
// robot's pose on the field, bending with the lens. The Kinematics panel draws it with the offsets
// before and after a solve, so the fit can be judged on every frame, also on frames without clicks.
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/types.hpp>

#include "vision/camera/camera_model.h"
#include "vision/geometry/field_model.h"
#include "vision/pipeline/overlay.h"

namespace sv::widgets {

// Ego point -> distorted pixel through the full lens model; nullopt behind the camera or beyond the
// lens model. The pixel may lie outside the image.
std::optional<Eigen::Vector2d> ProjectEgoPoint(const vision::CameraModel& camera, const Eigen::Isometry3d& ego_from_camera,
                                               const Eigen::Vector3d& p_in_ego);

// Polylines (OverlayShape kPolyline, layer kLines) of the field's lines sampled every step_m along
// the ground, cut where a point cannot be imaged or lies more than margin_px outside the image.
std::vector<vision::OverlayShape> ProjectFieldModel(const vision::CameraModel& camera, const Eigen::Isometry3d& ego_from_camera,
                                                    const vision::FieldPose& robot_pose, const vision::FieldDimensions& field,
                                                    const cv::Scalar& bgr, int thickness, double step_m = 0.05,
                                                    double margin_px = 40.0);

}  // namespace sv::widgets
