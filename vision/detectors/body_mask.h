#pragma once
// The robot's own body in the image (paper, "Obstacle Detection": "an image mask ... dependent on
// the position of the head"): the body is a box in the ego frame; with the head pitched down, the
// camera sees its own feet and legs, which are black and white like another robot's.
#include <string>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vision/geometry/projection.h"

namespace sv::vision {

struct BodyMaskOptions {
  Eigen::Vector3d min_m{-0.12, -0.13, 0.0};  // box corner, ego frame, m (feet, legs and hips)
  Eigen::Vector3d max_m{0.16, 0.13, 0.51};   // the opposite corner; each coordinate > min_m's
  int dilate_px = 6;                          // grow the mask by this much (kinematic error); [0, 50]
  bool Check(std::string* why = nullptr) const;
};

// 255 where the own body may appear, 0 elsewhere (CV_8U, image size). Changes with the head
// angles through the projection's T_ego_camera.
cv::Mat BodyMask(const Projection& projection, const BodyMaskOptions& options);

}  // namespace sv::vision
