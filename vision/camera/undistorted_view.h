#pragma once
// The frame as a distortion-free pinhole camera with the same focal lengths and principal point
// would see it (the GUI's "undistorted" view mode), through the distortion lookup table: for each
// output pixel, its normalized ray is distorted into the frame (Camera::NormalizedToPixel), which
// gives cv::remap's maps. Also maps single points (overlays) the other way.
#include <optional>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vision/camera/camera.h"

namespace sv::vision {

class UndistortedView {
 public:
  // Maps for frames of `camera`'s size; the output has the same size. Building costs one table
  // lookup per pixel (a few ms at 640x480); keep the object per camera.
  explicit UndistortedView(const Camera& camera);

  // The undistorted image of `distorted` (the camera's size, any type cv::remap takes); pixels
  // whose ray the lens does not reach are black.
  cv::Mat Apply(const cv::Mat& distorted) const;
  // Where a frame pixel lands in the undistorted image; nullopt where the lens is not invertible.
  std::optional<Eigen::Vector2d> ToUndistorted(const Eigen::Vector2d& distorted_px) const;
  // The frame pixel an undistorted pixel shows; nullopt outside what the lens sees.
  std::optional<Eigen::Vector2d> ToDistorted(const Eigen::Vector2d& undistorted_px) const;
  cv::Size size() const { return size_; }

 private:
  Camera camera_;
  cv::Size size_;
  double fx_, fy_, cx_, cy_;
  cv::Mat map_x_, map_y_;  // CV_32F
};

}  // namespace sv::vision
