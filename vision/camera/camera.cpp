#include "vision/camera/camera.h"

#include <chrono>
#include <cmath>

namespace sv::vision {

Camera::Camera(CameraModel model, const DistortionLut::Options& lut_options) {
  using Clock = std::chrono::steady_clock;
  auto tables = std::make_shared<Tables>(Tables{std::move(model), {}, {}, 0, 0});
  const auto t0 = Clock::now();
  tables->undistortion = UndistortionLut(tables->model);
  const auto t1 = Clock::now();
  tables->distortion = DistortionLut(tables->model, tables->undistortion, lut_options);
  const auto t2 = Clock::now();
  tables->undistortion_build_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  tables->distortion_build_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  tables_ = std::move(tables);
}

CameraModel DefaultWideAngleCamera() {
  CameraParameters p;
  p.image_size = {640, 480};
  p.fx = 316.8;
  p.fy = 316.2;
  p.cx = 321.4;
  p.cy = 238.3;
  p.model = DistortionModel::kRational;
  // k1 k2 p1 p2 k3 k4 k5 k6 (OpenCV order); least-squares fit of theta (1 - 0.02 theta^2) over
  // 0..78.7 deg off-axis, plus a little decentring.
  p.distortion = {0.557334509, 0.043037609, 0.00021, -0.00034, 0.000247071964,
                  0.908203834, 0.151834717, 0.00347300114};
  return CameraModel(p);
}

CameraModel ExampleFisheyeCamera() {
  CameraParameters p;
  p.image_size = {960, 600};
  p.fx = 225.0;
  p.fy = 225.5;
  p.cx = 480.3;
  p.cy = 299.1;
  p.model = DistortionModel::kFisheye;
  p.distortion = {0.02, -0.005, 0.001, -0.0002};
  return CameraModel(p);
}

CameraModel PinholeCamera(cv::Size size, double horizontal_fov_rad) {
  SV_REQUIRE(horizontal_fov_rad > 0 && horizontal_fov_rad < M_PI, "horizontal_fov_rad must be in (0, pi)");
  CameraParameters p;
  p.image_size = size;
  p.fx = p.fy = 0.5 * size.width / std::tan(0.5 * horizontal_fov_rad);
  p.cx = 0.5 * (size.width - 1);
  p.cy = 0.5 * (size.height - 1);
  p.distortion = {0.0, 0.0, 0.0, 0.0, 0.0};
  return CameraModel(p);
}

}  // namespace sv::vision
