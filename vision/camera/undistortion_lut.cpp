#include "vision/camera/undistortion_lut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/utility.hpp>

#include "vision/core/check_fail.h"

namespace sv::vision {

UndistortionLut::UndistortionLut(const CameraModel& camera)
    : width_(camera.width()),
      height_(camera.height()),
      stride_(camera.width() + 2),
      max_u_(static_cast<float>(camera.width()) + 0.5f),
      max_v_(static_cast<float>(camera.height()) + 0.5f) {
  const size_t n = static_cast<size_t>(stride_) * static_cast<size_t>(height_ + 2);
  xy_.assign(2 * n, std::numeric_limits<float>::quiet_NaN());
  valid_.assign(n, 0);
  // Newton per node, rows in parallel (each row's nodes are its own).
  cv::parallel_for_(cv::Range(-1, height_ + 1), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v)
      for (int u = -1; u <= width_; ++u) {
        const UndistortResult r = camera.Undistort({u, v});
        if (!r.ok()) continue;
        const size_t i = Index(u, v);
        xy_[2 * i] = static_cast<float>(r.normalized.x());
        xy_[2 * i + 1] = static_cast<float>(r.normalized.y());
        valid_[i] = 1;
      }
  });
  tile_columns_ = (width_ + kTilePx - 1) / kTilePx;
  tile_rows_ = (height_ + kTilePx - 1) / kTilePx;
  tiles_.assign(static_cast<size_t>(tile_columns_) * static_cast<size_t>(tile_rows_), Tile{});
  for (int tv = 0; tv < tile_rows_; ++tv)
    for (int tu = 0; tu < tile_columns_; ++tu) {
      Tile& t = tiles_[static_cast<size_t>(tv * tile_columns_ + tu)];
      int nodes = 0, valid = 0;
      for (int v = tv * kTilePx; v < std::min(height_, (tv + 1) * kTilePx); ++v)
        for (int u = tu * kTilePx; u < std::min(width_, (tu + 1) * kTilePx); ++u) {
          ++nodes;
          const size_t i = Index(u, v);
          if (!valid_[i]) continue;
          const float x = xy_[2 * i], y = xy_[2 * i + 1];
          if (valid++ == 0) {
            t.x_min = t.x_max = x;
            t.y_min = t.y_max = y;
          }
          t.x_min = std::min(t.x_min, x);
          t.x_max = std::max(t.x_max, x);
          t.y_min = std::min(t.y_min, y);
          t.y_max = std::max(t.y_max, y);
        }
      t.valid = valid == 0 ? Tile::Valid::kNone : valid == nodes ? Tile::Valid::kAll : Tile::Valid::kSome;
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
  if (!(cell_px > 0.0 && cell_px <= 8.0)) return CheckFail(why, "cell_px: must be in (0, 8]");
  if (margin_cells < 0 || margin_cells > 64) return CheckFail(why, "margin_cells: must be in [0, 64]");
  if (!(max_off_axis_deg > 0.0 && max_off_axis_deg <= 89.0)) return CheckFail(why, "max_off_axis_deg: must be in (0, 89]");
  if (max_bytes < (size_t{1} << 20) || max_bytes > (size_t{1} << 30)) return CheckFail(why, "max_bytes: must be in [1 MiB, 1 GiB]");
  return true;
}

DistortionLut::DistortionLut(const CameraModel& camera, const UndistortionLut& undistortion, const Options& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  max_off_axis_deg_ = options.max_off_axis_deg;
  // The bound: rays up to max_off_axis_deg, and within the lens' invertible radius.
  const double r_bound = std::min(std::tan(options.max_off_axis_deg * M_PI / 180.0), camera.max_radius());
  const double r_bound2 = r_bound * r_bound;
  // Bounding box of the valid undistorted pixels inside the bound, and the image's widest ray.
  double a_min = 1e300, a_max = -1e300, b_min = 1e300, b_max = -1e300, r2_max = 0.0;
  for (int v = 0; v < undistortion.height(); ++v) {
    const float* xy = undistortion.RowData(v);
    const uint8_t* valid = undistortion.RowValid(v);
    for (int u = 0; u < undistortion.width(); ++u) {
      if (!valid[u]) continue;
      const double a = xy[2 * u], b = xy[2 * u + 1];
      const double r2 = a * a + b * b;
      r2_max = std::max(r2_max, r2);
      if (r2 > r_bound2) continue;
      a_min = std::min(a_min, a);
      a_max = std::max(a_max, a);
      b_min = std::min(b_min, b);
      b_max = std::max(b_max, b);
    }
  }
  image_off_axis_deg_ = std::atan(std::sqrt(r2_max)) * 180.0 / M_PI;
  if (a_min > a_max) return;  // nothing invertible: an empty table answers false everywhere
  // The cell: options.cell_px, grown until the nodes fit max_bytes (9 bytes each).
  const double max_nodes = static_cast<double>(options.max_bytes) / 9.0;
  double cell = options.cell_px;
  auto nodes = [&](double c) {
    const double step = c / camera.fx();
    return ((a_max - a_min) / step + 2.0 * options.margin_cells + 2.0) * ((b_max - b_min) / step + 2.0 * options.margin_cells + 2.0);
  };
  while (nodes(cell) > max_nodes) cell *= 1.1;
  cell_px_ = cell;
  step_ = cell / camera.fx();
  inv_step_ = 1.0 / step_;
  a0_ = a_min - options.margin_cells * step_;
  b0_ = b_min - options.margin_cells * step_;
  nx_ = static_cast<int>(std::ceil((a_max - a0_) * inv_step_)) + options.margin_cells + 1;
  ny_ = static_cast<int>(std::ceil((b_max - b0_) * inv_step_)) + options.margin_cells + 1;
  uv_.assign(2 * static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0.0f);
  valid_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0);
  // A node is kept up to one cell beyond the bound, so queries at the bound still interpolate.
  const double keep = r_bound + 1.5 * step_, keep2 = keep * keep;
  cv::parallel_for_(cv::Range(0, ny_), [&](const cv::Range& rows) {
    for (int j = rows.start; j < rows.end; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector2d node(a0_ + i * step_, b0_ + j * step_);
        if (node.squaredNorm() > keep2 || !camera.IsInvertible(node)) continue;
        const Eigen::Vector2d p = camera.Distort(node);
        const size_t k = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
        uv_[2 * k] = static_cast<float>(p.x());
        uv_[2 * k + 1] = static_cast<float>(p.y());
        valid_[k] = 1;
      }
  });
}

}  // namespace sv::vision
