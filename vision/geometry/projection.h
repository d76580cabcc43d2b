#pragma once
// Projection between image pixels and the egocentric frame, through the full distortion model, for
// one camera pose (paper: "pixel-to-egocentric coordinate projection"). Frames as in kinematics.h.
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "vision/camera/camera.h"

namespace sv::vision {

class Projection {
 public:
  Projection(Camera camera, const Eigen::Isometry3d& ego_from_camera);

  const Camera& camera() const { return camera_; }
  const Eigen::Isometry3d& ego_from_camera() const { return ego_from_camera_; }
  const Eigen::Isometry3d& camera_from_ego() const { return camera_from_ego_; }
  Eigen::Vector3d camera_position_in_ego() const { return ego_from_camera_.translation(); }

  // Unit direction, in ego, of the ray through a pixel; nullopt where the lens is not invertible.
  std::optional<Eigen::Vector3d> PixelToRay(const Eigen::Vector2d& pixel) const;
  std::optional<Eigen::Vector3d> NormalizedToRay(const Eigen::Vector2d& normalized) const;

  // Where the ray through a pixel meets the horizontal plane z = height_m (ego); nullopt when it
  // meets it behind the camera or not at all, or farther than max_range_m from the camera.
  std::optional<Eigen::Vector3d> PixelToPlane(const Eigen::Vector2d& pixel, double height_m = 0.0,
                                              double max_range_m = 1e3) const;
  std::optional<Eigen::Vector3d> NormalizedToPlane(const Eigen::Vector2d& normalized, double height_m = 0.0,
                                                   double max_range_m = 1e3) const;
  // PixelToPlane on the ground, as (x, y).
  std::optional<Eigen::Vector2d> PixelToGround(const Eigen::Vector2d& pixel, double max_range_m = 1e3) const;
  // How high above ground point (x, y) the ray through a pixel (or a normalized point) passes the
  // vertical through it: the height of the ray's closest approach to that vertical. For the top of
  // something standing there, its height. nullopt where the lens is not invertible.
  std::optional<double> HeightAbove(const Eigen::Vector2d& ground_m, const Eigen::Vector2d& pixel) const;
  std::optional<double> HeightAboveNormalized(const Eigen::Vector2d& ground_m, const Eigen::Vector2d& normalized) const;

  // Ego point -> pixel; nullopt behind the camera or beyond the lens model. The pixel may lie
  // outside the image (check camera().model().InImage()).
  std::optional<Eigen::Vector2d> EgoToPixel(const Eigen::Vector3d& p_in_ego) const;
  std::optional<Eigen::Vector2d> EgoToNormalized(const Eigen::Vector3d& p_in_ego) const;

  // The horizon: pixels whose rays are parallel to the ground, as polylines inside the image
  // (sampled every ~step_px, split where the curve leaves the image). Empty when it is not in view.
  std::vector<std::vector<Eigen::Vector2d>> Horizon(double step_px = 4.0) const;
  // True when the ray through the pixel points above the horizontal (or the pixel is not invertible).
  bool IsAboveHorizon(const Eigen::Vector2d& pixel) const;
  // 255 where the ray through the pixel points below the horizontal, 0 elsewhere (CV_8U). With
  // step > 1, a mask of ceil(w/step) x ceil(h/step) sampling every step-th pixel.
  cv::Mat BelowHorizonMask(int step = 1) const;

 private:
  Camera camera_;
  Eigen::Isometry3d ego_from_camera_;
  Eigen::Isometry3d camera_from_ego_;
  Eigen::Vector3d up_in_camera_;  // ego +z in camera coordinates
};

}  // namespace sv::vision
