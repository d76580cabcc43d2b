#pragma once
// The one objective of kinematic calibration (DESIGN.md, convention 3): the reprojection error, in
// pixels, of one clicked sample through the full lens model. The templated operator() is what Ceres
// differentiates (AutoDiffCostFunction, T = ceres::Jet) and what the hill-climber evaluates
// (T = double), so both solvers minimise exactly the same function.
//
// Parameters (7): x = [tx, ty, tz (m), roll, pitch, yaw (rad), s], the offset of
//   T_ego_camera = T_ego_torso * T_offset * T_torso_camera,   T_offset = (Rz(yaw) Ry(pitch) Rx(roll), t),
// and a common scale s of the focal lengths (1: the camera file's; kinematic calibration keeps it
// fixed unless asked to estimate it, for a lens whose focal length is not quite the calibrated one).
// Residual (2): predicted pixel - clicked pixel, px, where the prediction maps the sample's ground
// point into the camera (camera_from_ego = T_ego_camera^-1), forms (a, b) = (x/z, y/z) and applies
// the paper's distortion equations (DistortNormalized) and u = cx + s fx x_hat, v = cy + s fy y_hat.
#include <Eigen/Core>

#include "calibration/kinematic_sample.h"
#include "vision/camera/camera_model.h"
#include "vision/camera/distortion.h"
#include "vision/geometry/kinematics.h"

namespace sv::calibration {

inline constexpr int kNumOffsetParameters = 6;      // tx, ty, tz, roll, pitch, yaw
inline constexpr int kNumKinematicParameters = 7;   // and the focal-length scale
inline constexpr double kMinDepthM = 1e-3;  // camera-frame z below which a point counts as behind the camera

class KinematicResidual {
 public:
  KinematicResidual(const vision::CameraModel& camera, const KinematicSample& sample)
      : model_(camera.distortion_model()),
        coefficients_(camera.coefficients()),
        fx_(camera.fx()),
        fy_(camera.fy()),
        cx_(camera.cx()),
        cy_(camera.cy()),
        max_radius2_(camera.max_radius() * camera.max_radius()),
        pixel_(sample.pixel) {
    point_in_torso_ =
        sample.ego_from_torso.inverse() * Eigen::Vector3d(sample.ground_in_ego.x(), sample.ground_in_ego.y(), 0.0);
    camera_from_offset_ = sample.torso_from_camera.inverse().matrix().topLeftCorner<3, 4>();
  }

  // False where the ground point is behind the camera or beyond the lens model's invertible radius
  // (no pixel there): Ceres then rejects the step; the hill-climber counts the cost as infinite.
  template <typename T>
  bool operator()(const T* const offset, T* residual) const {  // offset: kNumKinematicParameters values
    const Eigen::Matrix<T, 3, 3> r = vision::RotationFromRollPitchYaw(offset[3], offset[4], offset[5]);
    const Eigen::Matrix<T, 3, 1> t(offset[0], offset[1], offset[2]);
    // Into the frame after the offset: T_offset^-1 p = R^T (p - t).
    const Eigen::Matrix<T, 3, 1> q = r.transpose() * (point_in_torso_.cast<T>() - t);
    const Eigen::Matrix<T, 3, 1> p =
        camera_from_offset_.leftCols<3>().cast<T>() * q + camera_from_offset_.col(3).cast<T>();
    if (!(p.z() > T(kMinDepthM))) return false;
    const T a = p.x() / p.z(), b = p.y() / p.z();
    if (!(a * a + b * b < T(max_radius2_))) return false;
    T x_hat, y_hat;
    vision::DistortNormalized(model_, coefficients_, a, b, x_hat, y_hat);
    residual[0] = cx_ + offset[6] * fx_ * x_hat - pixel_.x();
    residual[1] = cy_ + offset[6] * fy_ * y_hat - pixel_.y();
    return true;
  }

  // The same with an offset value (and a focal-length scale); the residual vector, or false as above.
  bool Evaluate(const vision::KinematicOffset& offset, Eigen::Vector2d& residual, double focal_scale = 1.0) const {
    const double x[kNumKinematicParameters] = {offset.translation_m.x(), offset.translation_m.y(),
                                               offset.translation_m.z(), offset.rotation_rad.x(),
                                               offset.rotation_rad.y(),  offset.rotation_rad.z(),
                                               focal_scale};
    return (*this)(x, residual.data());
  }
  // Camera-frame depth of the ground point at this offset, m (why a sample fails: behind or beyond).
  double Depth(const vision::KinematicOffset& offset) const {
    const Eigen::Vector3d q = offset.Transform().inverse() * point_in_torso_;
    return (camera_from_offset_.leftCols<3>() * q + camera_from_offset_.col(3)).z();
  }

 private:
  vision::DistortionModel model_;
  vision::DistortionCoefficients coefficients_;
  double fx_, fy_, cx_, cy_;
  double max_radius2_;
  Eigen::Vector2d pixel_;
  Eigen::Vector3d point_in_torso_;                  // the ground point in the torso frame (T_ego_torso^-1 p)
  Eigen::Matrix<double, 3, 4> camera_from_offset_;  // T_torso_camera^-1, top 3 rows
};

}  // namespace sv::calibration
