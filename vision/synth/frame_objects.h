#pragma once
// The per-frame stages of Renderer::Render before shading: the scene's and the own body's
// primitives in the frame of the render with their culling groups and per-tile lists (objects and
// culling), the lights in plain floats, and the shadow grids with the shadow-ray test.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "vision/synth/illumination.h"
#include "vision/synth/render_geometry.h"
#include "vision/synth/renderer.h"
#include "vision/synth/scene.h"

namespace sv::vision::render_detail {

// Normalized-plane bounds of an object in front of the camera (`everywhere`: it comes so close to
// the camera centre that it may cover any pixel; `none`: nothing of it is in front).
struct CullBounds {
  float x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  bool everywhere = false, none = true;
  void Add(const CullBounds& b) {
    x0 = std::min(x0, b.x0);
    y0 = std::min(y0, b.y0);
    x1 = std::max(x1, b.x1);
    y1 = std::max(y1, b.y1);
    everywhere = everywhere || b.everywhere;
    none = none && b.none;
  }
};

// Consecutive primitives with the same Primitive::group are culled together: one bounding sphere
// and one tile list entry per group, then each member's own sphere.
struct Group {
  uint16_t first = 0, count = 0;
  float bs_c[3], bs_c2_r2, bs_r2;  // bounding sphere, camera frame (as FramePrim)
  float fs_c[3];                   // its centre in the field frame (shadow rays)
  CullBounds bounds;
};

struct FrameObjects {
  std::vector<const Primitive*> sources;  // the scene's primitives, then the own body's
  std::vector<FramePrim> prims;           // sources in the frame of the render
  std::vector<Group> groups;
  std::vector<ContactShadow> contact_shadows;  // the scene's, then the own body's
  std::vector<std::vector<uint16_t>> tile_prims, tile_blobs;  // per tile: group / contact shadow indices
};

// tiles: the renderer's tile bounds; ray_reach: the largest |(x, y)| of a valid pixel ray;
// tile_culling false: every object in every tile (the reference).
FrameObjects BuildFrameObjects(const Scene& scene, const OwnBody& own_body, const Eigen::Isometry3d& field_from_camera,
                               const std::vector<TileBounds>& tiles, float ray_reach, bool tile_culling);

FrameLights MakeFrameLights(const Illumination& il);

// The primitives whose shadow from the directional light (directional) or the spot may fall into
// each cell of the hall floor.
ShadowGrid BuildShadowGrid(const Hall& hall, const Illumination& il, const FrameObjects& objects, bool directional);

// 1 if nothing in `cell` blocks the ray from field point p along dir (t in (0, t_max)), else 0.
float ShadowLit(const FrameObjects& objects, const std::vector<uint16_t>* cell, const float p[3], const float dir[3],
                float t_max);

}  // namespace sv::vision::render_detail
