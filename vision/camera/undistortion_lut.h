#pragma once
// Lookup tables that make distortion and undistortion O(1) at run time (paper, "Camera Calibration").
// Both are filled once per camera from the exact model (Newton-Raphson for the inverse) and carry a
// validity mask: a query that touches an invalid node answers false instead of a guess.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
  size_t bytes() const { return xy_.size() * sizeof(float) + valid_.size() + tiles_.size() * sizeof(Tile); }

  // The node at integer pixel (u, v); false outside the image or where the lens is not invertible.
  bool At(int u, int v, Eigen::Vector2d& normalized) const {
    if (u < 0 || v < 0 || u >= width_ || v >= height_) return false;
    const size_t i = Index(u, v);
    if (!valid_[i]) return false;
    normalized = {xy_[2 * i], xy_[2 * i + 1]};
    return true;
  }
  // Sub-pixel query by bilinear interpolation, for u in [-0.5, w-0.5], v in [-0.5, h-0.5];
  // false if any of the four nodes used is invalid. Inline: it is the hot path of projection. An
  // invalid node holds NaN, which the interpolation carries into the answer: one test at the end
  // instead of reading the validity mask (a second array, a second cache line per row). In float,
  // as the nodes are stored, and on x86-64 with both coordinates in one SSE register (half the
  // instructions of the scalar form: 2.8 against 5.9 ns a query in one run here; 3e-4 px from the
  // same in double on the default lens, against the interpolation's own 1.5e-3 px).
  bool Undistort(const Eigen::Vector2d& pixel, Eigen::Vector2d& normalized) const {
#if defined(__SSE2__)
    // Node coordinates: pixel + 1 (the ring of nodes outside the image is node 0).
    const __m128 p = _mm_add_ps(_mm_cvtpd_ps(_mm_loadu_pd(pixel.data())), _mm_set1_ps(1.0f));  // [u, v, 1, 1]
    const __m128 inside = _mm_and_ps(_mm_cmpge_ps(p, _mm_set_ps(0.f, 0.f, 0.5f, 0.5f)),
                                     _mm_cmple_ps(p, _mm_set_ps(2.f, 2.f, max_v_, max_u_)));
    if ((_mm_movemask_ps(inside) & 3) != 3) return false;  // outside (or NaN)
    const __m128i cell = _mm_cvttps_epi32(p);  // the cell's top-left node, >= 0
    const __m128 f = _mm_sub_ps(p, _mm_cvtepi32_ps(cell));
    const int iu = _mm_cvtsi128_si32(cell), iv = _mm_cvtsi128_si32(_mm_srli_si128(cell, 4));
    const float* a = &xy_[2 * (static_cast<size_t>(iv) * static_cast<size_t>(stride_) + static_cast<size_t>(iu))];
    const __m128 top = _mm_loadu_ps(a), bottom = _mm_loadu_ps(a + 2 * static_cast<size_t>(stride_));  // [x y x' y']
    const __m128 fu = _mm_shuffle_ps(f, f, 0), fv = _mm_shuffle_ps(f, f, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 column = _mm_add_ps(top, _mm_mul_ps(fv, _mm_sub_ps(bottom, top)));  // left and right, down the cell
    const __m128 r = _mm_add_ps(column, _mm_mul_ps(fu, _mm_sub_ps(_mm_movehl_ps(column, column), column)));
    _mm_storeu_pd(normalized.data(), _mm_cvtps_pd(r));
    return (_mm_movemask_ps(_mm_cmpunord_ps(r, r)) & 3) == 0;  // false for NaN
#else
    const float u = static_cast<float>(pixel.x()) + 1.0f, v = static_cast<float>(pixel.y()) + 1.0f;
    if (!(u >= 0.5f && v >= 0.5f && u <= max_u_ && v <= max_v_)) return false;
    const int iu = static_cast<int>(u), iv = static_cast<int>(v);
    const float fu = u - static_cast<float>(iu), fv = v - static_cast<float>(iv);
    const float* a = &xy_[2 * (static_cast<size_t>(iv) * static_cast<size_t>(stride_) + static_cast<size_t>(iu))];
    const float* b = a + 2 * static_cast<size_t>(stride_);
    const float left_x = a[0] + fv * (b[0] - a[0]), left_y = a[1] + fv * (b[1] - a[1]);
    const float right_x = a[2] + fv * (b[2] - a[2]), right_y = a[3] + fv * (b[3] - a[3]);
    const float x = left_x + fu * (right_x - left_x), y = left_y + fu * (right_y - left_y);
    normalized.x() = x;
    normalized.y() = y;
    return x == x && y == y;  // false for NaN
#endif
  }

  // 255 where the node is valid, 0 elsewhere (CV_8U, image size).
  cv::Mat ValidMask() const;
  // Node storage for whole-image loops: row v of the image starts at RowData(v) (interleaved
  // x/z, y/z floats, one pair per pixel; NaN where RowValid(v) is 0) and RowValid(v).
  const float* RowData(int v) const { return &xy_[2 * Index(0, v)]; }
  const uint8_t* RowValid(int v) const { return &valid_[Index(0, v)]; }

  // The image's pixel nodes in square tiles of kTilePx (the last row and column of tiles may be
  // smaller): the bounds of the normalized points of each tile's valid nodes, and how many are
  // valid. A whole-image test that is linear in the normalized point (which side of the horizon)
  // can decide a tile from its bounds and read its nodes only where the bounds do not decide it.
  static constexpr int kTilePx = 16;
  struct Tile {
    float x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // over the valid nodes (0 when there are none)
    enum class Valid : uint8_t { kNone, kSome, kAll } valid = Valid::kNone;
  };
  int tile_columns() const { return tile_columns_; }
  int tile_rows() const { return tile_rows_; }
  // The tile of pixels [tu * kTilePx, (tu + 1) * kTilePx) x [tv * kTilePx, ...), within the image.
  const Tile& TileAt(int tu, int tv) const { return tiles_[static_cast<size_t>(tv * tile_columns_ + tu)]; }

 private:
  // Storage index of node (u, v), u in [-1, w], v in [-1, h].
  size_t Index(int u, int v) const {
    return static_cast<size_t>(v + 1) * static_cast<size_t>(stride_) + static_cast<size_t>(u + 1);
  }
  int width_ = 0, height_ = 0, stride_ = 0;
  float max_u_ = -1.0f, max_v_ = -1.0f;  // largest node coordinates a query may have (w + 0.5, h + 0.5)
  std::vector<float> xy_;
  std::vector<uint8_t> valid_;
  int tile_columns_ = 0, tile_rows_ = 0;
  std::vector<Tile> tiles_;
};

// Normalized point -> pixel, on a uniform grid over the undistorted region of the image, bounded
// to what the image can see: the rays its valid pixels take (a fisheye lens's image circle, not
// the frame), at most max_off_axis_deg off the optical axis, in at most max_bytes (the cell grows
// when the region would need more). Without that bound, a lens whose image circle reaches 89 deg
// (tan: 50 normalized units) took an 11181 x 9266 table (930 MB, 6 s to build). Queries outside
// the table answer false; Camera then falls back to the exact model.
class DistortionLut {
 public:
  struct Options {
    // Grid spacing in "undistorted pixels" (normalized units times fx); smaller is more accurate
    // and larger in memory. Range (0, 8].
    double cell_px = 2.0;
    // Nodes added around the bounding box of the image's undistorted region. Range [0, 64].
    int margin_cells = 4;
    // Rays further off the optical axis are left to the exact model, deg. Range (0, 89].
    double max_off_axis_deg = 80.0;
    // The table's size at most, bytes (9 per node); the cell grows to stay within it. Range
    // [1 MiB, 1 GiB].
    size_t max_bytes = size_t{32} << 20;
    bool Check(std::string* why = nullptr) const;
  };

  DistortionLut() = default;
  DistortionLut(const CameraModel& camera, const UndistortionLut& undistortion, const Options& options);

  // Bilinear query; false outside the grid or next to a node beyond the invertible radius or the
  // off-axis bound.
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
  // The region covered: the normalized box [a0, a1] x [b0, b1], its cell (undistorted px), and
  // the largest off-axis angle of a ray that lands in the image, against the bound the table keeps.
  double a0() const { return a0_; }
  double b0() const { return b0_; }
  double a1() const { return a0_ + (nx_ - 1) * step_; }
  double b1() const { return b0_ + (ny_ - 1) * step_; }
  double cell_px() const { return cell_px_; }
  double image_off_axis_deg() const { return image_off_axis_deg_; }  // the image's widest ray
  double max_off_axis_deg() const { return max_off_axis_deg_; }      // the table's bound
  bool clipped() const { return image_off_axis_deg_ > max_off_axis_deg_; }

 private:
  int nx_ = 0, ny_ = 0;
  double a0_ = 0, b0_ = 0, step_ = 1, inv_step_ = 1;
  double cell_px_ = 0.0, image_off_axis_deg_ = 0.0, max_off_axis_deg_ = 0.0;
  std::vector<float> uv_;
  std::vector<uint8_t> valid_;
};

}  // namespace sv::vision
