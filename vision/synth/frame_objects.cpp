#include "vision/synth/frame_objects.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "vision/core/error.h"

namespace sv::vision::render_detail {

namespace {

// Normalized-plane bounds of a box (its 8 field corners, FieldCorners' order): exactly those of
// its part in front of the plane z = kNear (camera frame), whose corners are the box's corners
// there and the points where its edges cross that plane. What lies between the camera plane and
// z = kNear is out of view unless the box comes within near_reach of the camera centre (then it
// is `everywhere`); `none` when nothing of it is in front.
constexpr double kNear = 1e-3;
CullBounds BoundsOf(const std::array<Eigen::Vector3d, 8>& field_corners, const Eigen::Isometry3d& camera_from_field,
                    double near_reach) {
  CullBounds b;
  std::array<Eigen::Vector3d, 8> c;
  int front = 0;
  for (size_t k = 0; k < 8; ++k) {
    c[k] = camera_from_field * field_corners[k];
    front += c[k].z() >= kNear;
  }
  // Distance from the camera centre (the origin) to the box: clamp it into the box's own axes.
  Eigen::Vector3d nearest = c[0];
  for (const size_t axis : {1u, 2u, 4u}) {
    const Eigen::Vector3d e = c[axis] - c[0];
    const double e2 = e.squaredNorm();
    if (e2 > 1e-18) nearest += e * std::clamp(-c[0].dot(e) / e2, 0.0, 1.0);
  }
  if (nearest.norm() <= near_reach) {
    b.everywhere = true;
    b.none = false;
    return b;
  }
  if (front == 0) return b;
  b.none = false;
  auto add = [&](const Eigen::Vector3d& p) {
    const float x = static_cast<float>(p.x() / p.z()), y = static_cast<float>(p.y() / p.z());
    b.x0 = std::min(b.x0, x);
    b.x1 = std::max(b.x1, x);
    b.y0 = std::min(b.y0, y);
    b.y1 = std::max(b.y1, y);
  };
  for (size_t k = 0; k < 8; ++k) {
    if (c[k].z() >= kNear) add(c[k]);
    if (front == 8) continue;
    for (const size_t bit : {1u, 2u, 4u}) {
      const size_t j = k | bit;
      if (j == k || (c[k].z() >= kNear) == (c[j].z() >= kNear)) continue;
      const double t = (kNear - c[k].z()) / (c[j].z() - c[k].z());
      Eigen::Vector3d q = c[k] + t * (c[j] - c[k]);
      q.z() = kNear;
      add(q);
    }
  }
  return b;
}

// The primitive in the frame of the render; sphere: its bounding sphere (camera-frame centre, radius).
FramePrim MakeFramePrim(const Primitive& src, const Eigen::Isometry3d& field_from_camera,
                        const Eigen::Isometry3d& camera_from_field, Eigen::Vector4d& sphere) {
  FramePrim p{};
  p.shape = src.shape;
  p.pattern = src.material.pattern;
  p.id = src.id;
  p.casts_shadow = src.casts_shadow && src.shape != Shape::kNet;
  p.visible = src.visible;
  const Eigen::Isometry3d local_from_field = src.field_from_local.inverse();
  const Eigen::Isometry3d local_from_camera = local_from_field * field_from_camera;
  StoreRotation(local_from_camera.linear(), p.lc);
  for (int k = 0; k < 3; ++k) p.org[k] = static_cast<float>(local_from_camera.translation()[k]);
  StoreRotation(local_from_field.linear(), p.lf);
  for (int k = 0; k < 3; ++k) p.lf_t[k] = static_cast<float>(local_from_field.translation()[k]);
  StoreRotation(src.field_from_local.linear(), p.fl);
  for (int k = 0; k < 3; ++k) {
    p.half[k] = static_cast<float>(src.half_size[k]);
    p.albedo[k] = src.material.albedo[k];
    p.patch[k] = src.material.patch_albedo[k];
  }
  p.patch_cos = std::cos(src.material.patch_radius_rad);
  {
    const Eigen::Vector3d c = camera_from_field * src.field_from_local.translation();
    double r2 = src.half_size.squaredNorm();
    if (src.shape == Shape::kSphere) r2 = src.half_size.x() * src.half_size.x();
    if (src.shape == Shape::kCylinder)
      r2 = 2 * src.half_size.x() * src.half_size.x() + src.half_size.z() * src.half_size.z();
    r2 = r2 * 1.001 + 1e-4;  // margin for float rounding: the sphere test must never reject a hit
    for (int k = 0; k < 3; ++k) {
      p.bs_c[k] = static_cast<float>(c[k]);
      p.fs_c[k] = static_cast<float>(src.field_from_local.translation()[k]);
    }
    p.bs_r2 = static_cast<float>(r2);
    p.bs_c2_r2 = static_cast<float>(c.squaredNorm() - r2);
    sphere = Eigen::Vector4d(c.x(), c.y(), c.z(), std::sqrt(r2));
  }
  return p;
}

}  // namespace

FrameObjects BuildFrameObjects(const Scene& scene, const OwnBody& own_body, const Eigen::Isometry3d& field_from_camera,
                               const std::vector<TileBounds>& tiles, float ray_reach, bool tile_culling) {
  const Eigen::Isometry3d camera_from_field = field_from_camera.inverse();
  FrameObjects objects;
  std::vector<const Primitive*>& sources = objects.sources;
  sources.reserve(scene.primitives.size() + own_body.primitives.size());
  for (const Primitive& p : scene.primitives) sources.push_back(&p);
  for (const Primitive& p : own_body.primitives) sources.push_back(&p);
  std::vector<ContactShadow>& contact_shadows = objects.contact_shadows;
  contact_shadows = scene.contact_shadows;
  contact_shadows.insert(contact_shadows.end(), own_body.contact_shadows.begin(), own_body.contact_shadows.end());
  SV_REQUIRE(contact_shadows.size() < 65535, "too many contact shadows");
  const size_t np = sources.size();
  SV_REQUIRE(np < 65535, "too many primitives");
  std::vector<FramePrim>& prims = objects.prims;
  prims.resize(np);
  const size_t ntiles = tiles.size();
  std::vector<std::vector<uint16_t>>& tile_prims = objects.tile_prims;  // group / shadow indices
  std::vector<std::vector<uint16_t>>& tile_blobs = objects.tile_blobs;
  tile_prims.resize(ntiles);
  tile_blobs.resize(ntiles);
  const double near_reach = kNear * std::sqrt(1.0 + static_cast<double>(ray_reach) * ray_reach) * 1.01 + 1e-6;
  auto bounds_of = [&](const std::array<Eigen::Vector3d, 8>& field_corners) {
    return BoundsOf(field_corners, camera_from_field, near_reach);
  };
  auto bin = [&](const CullBounds& b, uint16_t index, std::vector<std::vector<uint16_t>>& lists) {
    if (b.none) return;
    for (size_t k = 0; k < ntiles; ++k) {
      const TileBounds& t = tiles[k];
      if (!t.any) continue;
      if (!tile_culling || b.everywhere || (b.x0 <= t.x1 && b.x1 >= t.x0 && b.y0 <= t.y1 && b.y1 >= t.y0))
        lists[k].push_back(index);
    }
  };
  std::vector<Group>& groups = objects.groups;
  std::vector<Eigen::Vector4d> spheres(np);  // camera-frame centre, radius
  for (size_t i = 0; i < np; ++i) {
    const Primitive& src = *sources[i];
    prims[i] = MakeFramePrim(src, field_from_camera, camera_from_field, spheres[i]);
    const CullBounds b = bounds_of(FieldCorners(src));
    if (i == 0 || src.group != sources[i - 1]->group) {
      groups.emplace_back();
      groups.back().first = static_cast<uint16_t>(i);
    }
    ++groups.back().count;
    if (src.visible) groups.back().bounds.Add(b);  // a group of shadow casters only is in no tile
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    Group& gr = groups[g];
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
    for (size_t i = gr.first; i < static_cast<size_t>(gr.first) + gr.count; ++i) {
      lo = lo.cwiseMin(spheres[i].head<3>() - Eigen::Vector3d::Constant(spheres[i].w()));
      hi = hi.cwiseMax(spheres[i].head<3>() + Eigen::Vector3d::Constant(spheres[i].w()));
    }
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    double r = 0;
    for (size_t i = gr.first; i < static_cast<size_t>(gr.first) + gr.count; ++i)
      r = std::max(r, (spheres[i].head<3>() - c).norm() + spheres[i].w());
    const double r2 = r * r * 1.001 + 1e-4;
    const Eigen::Vector3d c_field = field_from_camera * c;
    for (int k = 0; k < 3; ++k) {
      gr.bs_c[k] = static_cast<float>(c[k]);
      gr.fs_c[k] = static_cast<float>(c_field[k]);
    }
    gr.bs_r2 = static_cast<float>(r2);
    gr.bs_c2_r2 = static_cast<float>(c.squaredNorm() - r2);
    bin(gr.bounds, static_cast<uint16_t>(g), tile_prims);
  }
  for (size_t i = 0; i < contact_shadows.size(); ++i) {
    const ContactShadow& cs = contact_shadows[i];
    Primitive disc;
    disc.field_from_local.translation() = Eigen::Vector3d(cs.center.x(), cs.center.y(), 0.0);
    disc.half_size = Eigen::Vector3d(4 * cs.radius_m, 4 * cs.radius_m, 0.0);
    bin(bounds_of(FieldCorners(disc)), static_cast<uint16_t>(i), tile_blobs);
  }
  return objects;
}

FrameLights MakeFrameLights(const Illumination& il) {
  FrameLights lights{};
  lights.amb = il.ambient;
  lights.dir = il.directional;
  for (int k = 0; k < 3; ++k) {
    lights.L[k] = il.to_light[k];
    lights.S[k] = il.spot_position[k];
    lights.axis[k] = il.spot_axis[k];
  }
  lights.grad = il.gradient.squaredNorm() > 0.0f;
  lights.gx = il.gradient.x();
  lights.gy = il.gradient.y();
  lights.gmin = il.gradient_min;
  lights.gmax = il.gradient_max;
  if (lights.grad) lights.TabulateGradient();
  lights.spot = il.spot && il.spot_intensity > 0.0f;
  lights.spot_i = il.spot_intensity;
  lights.cos_in = il.spot_cos_inner;
  lights.cos_out = il.spot_cos_outer;
  lights.contact = il.contact_shadow;
  return lights;
}

ShadowGrid BuildShadowGrid(const Hall& hall, const Illumination& il, const FrameObjects& objects, bool directional) {
  const std::vector<Group>& groups = objects.groups;
  const std::vector<FramePrim>& prims = objects.prims;
  const std::vector<const Primitive*>& sources = objects.sources;
  ShadowGrid g;
  g.x0 = static_cast<float>(-hall.half_x_m);
  g.y0 = static_cast<float>(-hall.half_y_m);
  g.nx = static_cast<int>(std::ceil(2 * hall.half_x_m / g.cell));
  g.ny = static_cast<int>(std::ceil(2 * hall.half_y_m / g.cell));
  g.cells.resize(static_cast<size_t>(g.nx) * static_cast<size_t>(g.ny));
  const Eigen::Vector3d L = il.to_light.cast<double>(), S = il.spot_position.cast<double>();
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& gr = groups[gi];
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    bool any = false;
    for (size_t i = gr.first; i < static_cast<size_t>(gr.first) + gr.count; ++i) {
      if (!prims[i].casts_shadow) continue;
      bool ok = true;
      double px0 = 1e9, py0 = 1e9, px1 = -1e9, py1 = -1e9;
      for (const Eigen::Vector3d& c : FieldCorners(*sources[i])) {
        Eigen::Vector3d q;
        if (directional) {
          q = c - std::max(c.z(), 0.0) / L.z() * L;
        } else {
          if (c.z() >= S.z() - 0.05) {  // at or above the lamp: no shadow on the ground
            ok = false;
            break;
          }
          q = S + (c - S) * (S.z() / (S.z() - c.z()));
        }
        for (const Eigen::Vector3d& pt : {c, q}) {
          px0 = std::min(px0, pt.x());
          px1 = std::max(px1, pt.x());
          py0 = std::min(py0, pt.y());
          py1 = std::max(py1, pt.y());
        }
      }
      if (!ok) continue;
      any = true;
      x0 = std::min(x0, px0);
      x1 = std::max(x1, px1);
      y0 = std::min(y0, py0);
      y1 = std::max(y1, py1);
    }
    if (!any) continue;
    const int i0 = std::max(0, static_cast<int>((x0 - g.x0) / g.cell)),
              i1 = std::min(g.nx - 1, static_cast<int>((x1 - g.x0) / g.cell));
    const int j0 = std::max(0, static_cast<int>((y0 - g.y0) / g.cell)),
              j1 = std::min(g.ny - 1, static_cast<int>((y1 - g.y0) / g.cell));
    for (int j = j0; j <= j1; ++j)
      for (int k = i0; k <= i1; ++k)
        g.cells[static_cast<size_t>(j) * static_cast<size_t>(g.nx) + static_cast<size_t>(k)].push_back(
            static_cast<uint16_t>(gi));
  }
  return g;
}

float ShadowLit(const FrameObjects& objects, const std::vector<uint16_t>* cell, const float p[3], const float dir[3],
                float t_max) {
  const std::vector<Group>& groups = objects.groups;
  const std::vector<FramePrim>& prims = objects.prims;
  if (!cell) return 1.0f;
  const float inv_dd = 1.0f / (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  auto misses = [&](const float* c, float r2) {
    const float oc[3] = {c[0] - p[0], c[1] - p[1], c[2] - p[2]};
    const float ocd = oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2];
    const float oc2 = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2];
    return oc2 > r2 && (ocd <= 0.0f || oc2 - ocd * ocd * inv_dd > r2);
  };
  for (const uint16_t g : *cell) {
    const Group& gr = groups[g];
    if (misses(gr.fs_c, gr.bs_r2)) continue;
    for (int k = gr.first; k < gr.first + gr.count; ++k) {
      const FramePrim& q = prims[static_cast<size_t>(k)];
      if (!q.casts_shadow || misses(q.fs_c, q.bs_r2)) continue;
      float o[3], d[3], t;
      int face;
      Rotate(q.lf, p[0], p[1], p[2], o);
      for (int c = 0; c < 3; ++c) o[c] += q.lf_t[c];
      Rotate(q.lf, dir[0], dir[1], dir[2], d);
      if (Intersect(q, o, d, t_max, t, face)) return 0.0f;
    }
  }
  return 1.0f;
}

}  // namespace sv::vision::render_detail
