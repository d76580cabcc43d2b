#pragma once
// Lookup tables that make distortion and undistortion O(1) at run time (paper, "Camera Calibration").
// Both are filled once per camera from the exact model (Newton-Raphson for the inverse) and carry a
// validity mask: a query that touches an invalid node answers false instead of a guess.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "vision/camera/camera_model.h"

namespace sv::vision {

// Pixel -> normalized point, one node per pixel centre of the image plus a ring of nodes one pixel
// outside it, so that sub-pixel queries out to the image edge (-0.5 and w-0.5) interpolate.
class UndistortionLut {
 public:
  UndistortionLut() = default;
  explicit UndistortionLut(const CameraModel& camera);

  int width() const { return width_; }
  int height() const { return height_; }

  // The node at integer pixel (u, v); false outside the image or where the lens is not invertible.
  bool At(int u, int v, Eigen::Vector2d& normalized) const {
    if (u < 0 || v < 0 || u >= width_ || v >= height_) return false;
    const size_t i = Index(u, v);
    if (!valid_[i]) return false;
    normalized = {xy_[2 * i], xy_[2 * i + 1]};
    return true;
  }
  // Sub-pixel query by bilinear interpolation, for u in [-0.5, w-0.5], v in [-0.5, h-0.5];
  // false if any of the four nodes used is invalid. Inline: it is the hot path of projection.
  bool Undistort(const Eigen::Vector2d& pixel, Eigen::Vector2d& normalized) const {
    const double u = pixel.x(), v = pixel.y();
    if (!(u >= -0.5 && v >= -0.5 && u <= width_ - 0.5 && v <= height_ - 0.5)) return false;
    // floor() by truncation: u + 1 > 0 here. The cell's top-left node is (u0, v0), in [-1, w-1].
    const int u0 = static_cast<int>(u + 1.0) - 1, v0 = static_cast<int>(v + 1.0) - 1;
    const size_t i00 = Index(u0, v0);
    const size_t i10 = i00 + static_cast<size_t>(stride_);
    if (!(valid_[i00] & valid_[i00 + 1] & valid_[i10] & valid_[i10 + 1])) return false;
    const double fu = u - u0, fv = v - v0;
    const float* a = &xy_[2 * i00];
    const float* b = &xy_[2 * i10];
    const double top_x = a[0] + fu * (a[2] - a[0]), top_y = a[1] + fu * (a[3] - a[1]);
    const double bot_x = b[0] + fu * (b[2] - b[0]), bot_y = b[1] + fu * (b[3] - b[1]);
    normalized.x() = top_x + fv * (bot_x - top_x);
    normalized.y() = top_y + fv * (bot_y - top_y);
    return true;
  }

  // 255 where the node is valid, 0 elsewhere (CV_8U, image size).
  cv::Mat ValidMask() const;
  // Node storage for whole-image loops: row v of the image starts at RowData(v) (interleaved
  // x/z, y/z floats, one pair per pixel) and RowValid(v).
  const float* RowData(int v) const { return &xy_[2 * Index(0, v)]; }
  const uint8_t* RowValid(int v) const { return &valid_[Index(0, v)]; }

 private:
  // Storage index of node (u, v), u in [-1, w], v in [-1, h].
  size_t Index(int u, int v) const {
    return static_cast<size_t>(v + 1) * static_cast<size_t>(stride_) + static_cast<size_t>(u + 1);
  }
  int width_ = 0, height_ = 0, stride_ = 0;
  std::vector<float> xy_;
  std::vector<uint8_t> valid_;
};

// Normalized point -> pixel, on a uniform grid over the undistorted region of the image.
class DistortionLut {
 public:
  struct Options {
    // Grid spacing in "undistorted pixels" (normalized units times fx); smaller is more accurate
    // and larger in memory. Range (0, 8].
    double cell_px = 2.0;
    // Nodes added around the bounding box of the image's undistorted region. Range [0, 64].
    int margin_cells = 4;
    bool Check(std::string* why = nullptr) const;
  };

  DistortionLut() = default;
  DistortionLut(const CameraModel& camera, const UndistortionLut& undistortion, const Options& options);

  // Bilinear query; false outside the grid or next to a node beyond the invertible radius.
  bool Distort(const Eigen::Vector2d& normalized, Eigen::Vector2d& pixel) const {
    const double gx = (normalized.x() - a0_) * inv_step_, gy = (normalized.y() - b0_) * inv_step_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < nx_ - 1 && gy < ny_ - 1)) return false;
    const int i = static_cast<int>(gx), j = static_cast<int>(gy);
    const size_t k00 = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
    const size_t k10 = k00 + static_cast<size_t>(nx_);
    if (!(valid_[k00] & valid_[k00 + 1] & valid_[k10] & valid_[k10 + 1])) return false;
    const double fx = gx - i, fy = gy - j;
    const float* a = &uv_[2 * k00];
    const float* b = &uv_[2 * k10];
    const double top_u = a[0] + fx * (a[2] - a[0]), top_v = a[1] + fx * (a[3] - a[1]);
    const double bot_u = b[0] + fx * (b[2] - b[0]), bot_v = b[1] + fx * (b[3] - b[1]);
    pixel.x() = top_u + fy * (bot_u - top_u);
    pixel.y() = top_v + fy * (bot_v - top_v);
    return true;
  }

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  size_t bytes() const { return uv_.size() * sizeof(float) + valid_.size(); }

 private:
  int nx_ = 0, ny_ = 0;
  double a0_ = 0, b0_ = 0, step_ = 1, inv_step_ = 1;
  std::vector<float> uv_;
  std::vector<uint8_t> valid_;
};

}  // namespace sv::vision
