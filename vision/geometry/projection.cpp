#include "vision/geometry/projection.h"

#include <algorithm>
#include <cmath>

namespace sv::vision {

Projection::Projection(Camera camera, const Eigen::Isometry3d& ego_from_camera)
    : camera_(std::move(camera)),
      ego_from_camera_(ego_from_camera),
      camera_from_ego_(ego_from_camera.inverse()),
      up_in_camera_(camera_from_ego_.linear() * Eigen::Vector3d::UnitZ()) {}

std::optional<Eigen::Vector3d> Projection::NormalizedToRay(const Eigen::Vector2d& n) const {
  return (ego_from_camera_.linear() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

std::optional<Eigen::Vector3d> Projection::PixelToRay(const Eigen::Vector2d& pixel) const {
  const auto n = camera_.PixelToNormalized(pixel);
  if (!n) return std::nullopt;
  return NormalizedToRay(*n);
}

std::optional<Eigen::Vector3d> Projection::NormalizedToPlane(const Eigen::Vector2d& n, double height_m,
                                                             double max_range_m) const {
  const Eigen::Vector3d d = ego_from_camera_.linear() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  const Eigen::Vector3d c = ego_from_camera_.translation();
  if (std::abs(d.z()) < 1e-12) return std::nullopt;
  const double t = (height_m - c.z()) / d.z();
  if (!(t > 0.0)) return std::nullopt;
  const Eigen::Vector3d p = c + t * d;
  if ((p - c).norm() > max_range_m) return std::nullopt;
  return p;
}

std::optional<Eigen::Vector3d> Projection::PixelToPlane(const Eigen::Vector2d& pixel, double height_m,
                                                        double max_range_m) const {
  const auto n = camera_.PixelToNormalized(pixel);
  if (!n) return std::nullopt;
  return NormalizedToPlane(*n, height_m, max_range_m);
}

std::optional<Eigen::Vector2d> Projection::PixelToGround(const Eigen::Vector2d& pixel, double max_range_m) const {
  const auto p = PixelToPlane(pixel, 0.0, max_range_m);
  if (!p) return std::nullopt;
  return p->head<2>();
}

std::optional<double> Projection::HeightAbove(const Eigen::Vector2d& ground_m, const Eigen::Vector2d& pixel) const {
  const auto n = camera_.PixelToNormalized(pixel);
  if (!n) return std::nullopt;
  return HeightAboveNormalized(ground_m, *n);
}

std::optional<double> Projection::HeightAboveNormalized(const Eigen::Vector2d& ground_m, const Eigen::Vector2d& normalized) const {
  const auto ray = NormalizedToRay(normalized);
  if (!ray) return std::nullopt;
  // Minimise |c + t d - (g + s z)| over t, s: with w = c - g and b = d.z, the closest point's height
  // is s = (|d|^2 w.z - b d.w) / (|d|^2 - b^2). A vertical ray is parallel to it: 0.
  const Eigen::Vector3d& d = *ray;
  const Eigen::Vector3d w = camera_position_in_ego() - Eigen::Vector3d(ground_m.x(), ground_m.y(), 0.0);
  const double b = d.z(), den = d.squaredNorm() - b * b;
  return den > 1e-12 ? (d.squaredNorm() * w.z() - b * d.dot(w)) / den : 0.0;
}

std::optional<Eigen::Vector2d> Projection::EgoToNormalized(const Eigen::Vector3d& p_in_ego) const {
  const Eigen::Vector3d p = camera_from_ego_ * p_in_ego;
  if (!(p.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  if (!camera_.model().IsInvertible(n)) return std::nullopt;
  return n;
}

std::optional<Eigen::Vector2d> Projection::EgoToPixel(const Eigen::Vector3d& p_in_ego) const {
  const auto n = EgoToNormalized(p_in_ego);
  if (!n) return std::nullopt;
  return camera_.NormalizedToPixel(*n);
}

std::vector<std::vector<Eigen::Vector2d>> Projection::Horizon(double step_px) const {
  std::vector<std::vector<Eigen::Vector2d>> out;
  // Horizontal rays (a, b, 1) satisfy up . (a, b, 1) = 0: a straight line in the normalized plane.
  const Eigen::Vector2d g(up_in_camera_.x(), up_in_camera_.y());
  const double gn = g.norm();
  if (gn < 1e-9) return out;  // looking straight up or down
  const Eigen::Vector2d p0 = -up_in_camera_.z() * g / (gn * gn);
  const Eigen::Vector2d dir(-g.y() / gn, g.x() / gn);
  const double r_max = camera_.model().max_radius();
  const double r0 = p0.norm();
  if (r0 >= r_max) return out;
  const double half = std::sqrt(r_max * r_max - r0 * r0) * 0.999999;
  const double dt = step_px / camera_.model().fx();
  std::vector<Eigen::Vector2d> piece;
  for (double t = -half; t <= half; t += dt) {
    const Eigen::Vector2d px = camera_.model().Distort(p0 + t * dir);
    if (camera_.model().InImage(px)) {
      piece.push_back(px);
    } else if (!piece.empty()) {
      out.push_back(std::move(piece));
      piece.clear();
    }
  }
  if (!piece.empty()) out.push_back(std::move(piece));
  // Left to right in the image, whichever way the line was walked.
  for (auto& poly : out)
    if (poly.size() > 1 && poly.front().x() > poly.back().x()) std::reverse(poly.begin(), poly.end());
  return out;
}

bool Projection::IsAboveHorizon(const Eigen::Vector2d& pixel) const {
  const auto n = camera_.PixelToNormalized(pixel);
  if (!n) return true;
  return up_in_camera_.dot(Eigen::Vector3d(n->x(), n->y(), 1.0)) >= 0.0;
}

cv::Mat Projection::BelowHorizonMask(int step) const {
  SV_REQUIRE(step >= 1, "step must be >= 1");
  const UndistortionLut& lut = camera_.undistortion_lut();
  cv::Mat mask((lut.height() + step - 1) / step, (lut.width() + step - 1) / step, CV_8U);
  const float ux = static_cast<float>(up_in_camera_.x()), uy = static_cast<float>(up_in_camera_.y()),
              uz = static_cast<float>(up_in_camera_.z());
  // Tile by tile: the side of the horizon is linear in the normalized point, so a tile's bounds
  // decide it wherever the horizon does not pass through it (with a margin far above float
  // rounding, so that a decided tile is what the pixel test gives), and only the tiles the horizon
  // crosses read their nodes: a whole-table pass was cache misses more than arithmetic.
  constexpr int kTile = UndistortionLut::kTilePx;
  using Valid = UndistortionLut::Tile::Valid;
  for (int tv = 0; tv < lut.tile_rows(); ++tv) {
    const int r0 = (tv * kTile + step - 1) / step, r1 = std::min(mask.rows, ((tv + 1) * kTile + step - 1) / step);
    for (int tu = 0; tu < lut.tile_columns(); ++tu) {
      const int c0 = (tu * kTile + step - 1) / step, c1 = std::min(mask.cols, ((tu + 1) * kTile + step - 1) / step);
      if (r0 >= r1 || c0 >= c1) continue;
      const UndistortionLut::Tile& t = lut.TileAt(tu, tv);
      const float lo = uz + std::min(ux * t.x_min, ux * t.x_max) + std::min(uy * t.y_min, uy * t.y_max);
      const float hi = uz + std::max(ux * t.x_min, ux * t.x_max) + std::max(uy * t.y_min, uy * t.y_max);
      const float margin = 1e-4f * (std::abs(uz) + std::max(std::abs(ux * t.x_min), std::abs(ux * t.x_max)) +
                                    std::max(std::abs(uy * t.y_min), std::abs(uy * t.y_max)));
      int fill = -1;  // -1: decide per pixel
      if (t.valid == Valid::kNone || lo > margin) fill = 0;
      else if (t.valid == Valid::kAll && hi < -margin) fill = 255;
      for (int r = r0; r < r1; ++r) {
        uint8_t* out = mask.ptr<uint8_t>(r);
        if (fill >= 0) {
          std::fill(out + c0, out + c1, static_cast<uint8_t>(fill));
          continue;
        }
        const int v = r * step;
        const float* xy = lut.RowData(v);
        const uint8_t* valid = lut.RowValid(v);
        for (int c = c0, u = c0 * step; c < c1; ++c, u += step)
          out[c] = valid[u] && (ux * xy[2 * u] + uy * xy[2 * u + 1] + uz) < 0.0f ? 255 : 0;
      }
    }
  }
  return mask;
}

}  // namespace sv::vision
