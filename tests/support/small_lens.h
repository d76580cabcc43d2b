#pragma once
// The small lens the calibration tests render board views through: 320x240 (fast to render),
// rational distortion by default; other models and coefficients for the tests that need them.
#include <vector>

#include "vision/camera/camera_model.h"

namespace sv::test {

inline vision::CameraModel SmallLens(vision::DistortionModel model = vision::DistortionModel::kRational,
                                     std::vector<double> distortion = {-0.28, 0.09, 0.0004, -0.0003, -0.012}) {
  vision::CameraParameters p;
  p.image_size = {320, 240};
  p.fx = 210.0;
  p.fy = 209.3;
  p.cx = 161.2;
  p.cy = 118.9;
  p.model = model;
  p.distortion = std::move(distortion);
  return vision::CameraModel(p);
}

}  // namespace sv::test
