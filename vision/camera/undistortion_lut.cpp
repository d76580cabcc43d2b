#include "vision/camera/undistortion_lut.h"

#include <algorithm>
#include <cmath>

namespace sv::vision {

UndistortionLut::UndistortionLut(const CameraModel& camera)
    : width_(camera.width()), height_(camera.height()), stride_(camera.width() + 2) {
  const size_t n = static_cast<size_t>(stride_) * static_cast<size_t>(height_ + 2);
  xy_.assign(2 * n, 0.0f);
  valid_.assign(n, 0);
  for (int v = -1; v <= height_; ++v) {
    for (int u = -1; u <= width_; ++u) {
      const UndistortResult r = camera.Undistort({u, v});
      if (!r.ok()) continue;
      const size_t i = Index(u, v);
      xy_[2 * i] = static_cast<float>(r.normalized.x());
      xy_[2 * i + 1] = static_cast<float>(r.normalized.y());
      valid_[i] = 1;
    }
  }
}

cv::Mat UndistortionLut::ValidMask() const {
  cv::Mat mask(height_, width_, CV_8U);
  for (int v = 0; v < height_; ++v) {
    const uint8_t* valid = RowValid(v);
    uint8_t* out = mask.ptr<uint8_t>(v);
    for (int u = 0; u < width_; ++u) out[u] = valid[u] ? 255 : 0;
  }
  return mask;
}

bool DistortionLut::Options::Check(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (!(cell_px > 0.0 && cell_px <= 8.0)) return fail("cell_px: must be in (0, 8]");
  if (margin_cells < 0 || margin_cells > 64) return fail("margin_cells: must be in [0, 64]");
  return true;
}

DistortionLut::DistortionLut(const CameraModel& camera, const UndistortionLut& undistortion, const Options& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  // Bounding box of the valid undistorted pixels.
  double a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300;
  for (int v = 0; v < undistortion.height(); ++v) {
    const float* xy = undistortion.RowData(v);
    const uint8_t* valid = undistortion.RowValid(v);
    for (int u = 0; u < undistortion.width(); ++u) {
      if (!valid[u]) continue;
      a_min = std::min<double>(a_min, xy[2 * u]);
      a_max = std::max<double>(a_max, xy[2 * u]);
      b_min = std::min<double>(b_min, xy[2 * u + 1]);
      b_max = std::max<double>(b_max, xy[2 * u + 1]);
    }
  }
  if (a_min > a_max) return;  // nothing invertible: an empty table answers false everywhere
  step_ = options.cell_px / camera.fx();
  inv_step_ = 1.0 / step_;
  a0_ = a_min - options.margin_cells * step_;
  b0_ = b_min - options.margin_cells * step_;
  nx_ = static_cast<int>(std::ceil((a_max - a0_) * inv_step_)) + options.margin_cells + 1;
  ny_ = static_cast<int>(std::ceil((b_max - b0_) * inv_step_)) + options.margin_cells + 1;
  uv_.assign(2 * static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0.0f);
  valid_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d node(a0_ + i * step_, b0_ + j * step_);
      if (!camera.IsInvertible(node)) continue;
      const Eigen::Vector2d p = camera.Distort(node);
      const size_t k = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
      uv_[2 * k] = static_cast<float>(p.x());
      uv_[2 * k + 1] = static_cast<float>(p.y());
      valid_[k] = 1;
    }
  }
}

}  // namespace sv::vision
