#pragma once
// Camera: a CameraModel with its lookup tables, built once per camera (the expensive part) and
// shared by copies. This is what the pipeline and the projection code hold.
#include <memory>
#include <optional>

#include "vision/camera/camera_model.h"
#include "vision/camera/undistortion_lut.h"

namespace sv::vision {

class Camera {
 public:
  explicit Camera(CameraModel model, const DistortionLut::Options& lut_options = {});

  const CameraModel& model() const { return tables_->model; }
  const UndistortionLut& undistortion_lut() const { return tables_->undistortion; }
  const DistortionLut& distortion_lut() const { return tables_->distortion; }
  int width() const { return model().width(); }
  int height() const { return model().height(); }

  // Pixel -> normalized by the table, else by Newton (outside the image); nullopt where the lens
  // is not invertible.
  std::optional<Eigen::Vector2d> PixelToNormalized(const Eigen::Vector2d& pixel) const {
    Eigen::Vector2d n;
    if (tables_->undistortion.Undistort(pixel, n)) return n;
    const UndistortResult r = tables_->model.Undistort(pixel);
    if (r.ok()) return r.normalized;
    return std::nullopt;
  }
  // Normalized -> pixel by the table, else exactly; nullopt beyond the invertible radius.
  std::optional<Eigen::Vector2d> NormalizedToPixel(const Eigen::Vector2d& normalized) const {
    Eigen::Vector2d p;
    if (tables_->distortion.Distort(normalized, p)) return p;
    if (!tables_->model.IsInvertible(normalized)) return std::nullopt;
    return tables_->model.Distort(normalized);
  }

  // Wall time the two tables took to build, ms (measured once, in the constructor).
  double undistortion_lut_build_ms() const { return tables_->undistortion_build_ms; }
  double distortion_lut_build_ms() const { return tables_->distortion_build_ms; }
  // Both tables' memory, bytes.
  size_t table_bytes() const { return tables_->undistortion.bytes() + tables_->distortion.bytes(); }

 private:
  struct Tables {
    CameraModel model;
    UndistortionLut undistortion;
    DistortionLut distortion;
    double undistortion_build_ms = 0, distortion_build_ms = 0;
  };
  std::shared_ptr<const Tables> tables_;
};

// The project's reference lens: ~150 deg diagonal field of view at 640x480, rational model, like
// the paper's Logitech C905 with a wide-angle lens. Fitted to a slightly compressed equidistant
// projection; it is the default of the renderer and of every command that takes --camera.
CameraModel DefaultWideAngleCamera();

// A fisheye lens whose image circle lies inside the frame, of the kind a team brought to issue 19
// (960x600, cv::fisheye model, fx 225 px: the image circle's radius is 358 px, 89 deg off the axis,
// so the frame's corners see nothing): the case that made the distortion table unbounded. Not a
// calibration of a real lens; the benchmark and the table tests use it.
CameraModel ExampleFisheyeCamera();

// A distortion-free pinhole camera of the given size and horizontal field of view (rad, in
// (0, pi)), centred: the stand-in for images from a camera nobody calibrated.
CameraModel PinholeCamera(cv::Size size, double horizontal_fov_rad);

}  // namespace sv::vision
