#include "vision/synth/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"
#include "vision/synth/frame_objects.h"
#include "vision/synth/post_effects.h"
#include "vision/synth/rng.h"

namespace sv::vision {

using namespace render_detail;

namespace {

// ---- tables shared by all renderers ---------------------------------------------------------

// Linear [0, 1] in 4096 steps -> 8-bit sRGB.
const std::array<uint8_t, 4096>& ToneCurve() {
  static const std::array<uint8_t, 4096> table = [] {
    std::array<uint8_t, 4096> t{};
    for (int i = 0; i < 4096; ++i) {
      const double l = i / 4095.0;
      const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
      t[static_cast<size_t>(i)] = static_cast<uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
    }
    return t;
  }();
  return table;
}

// The 12 patch centres of the ball (icosahedron vertices), unit vectors.
const std::array<std::array<float, 3>, 12>& BallPatchCentres() {
  static const std::array<std::array<float, 3>, 12> c = [] {
    std::array<std::array<float, 3>, 12> out{};
    const double phi = (1 + std::sqrt(5.0)) / 2, n = std::sqrt(1 + phi * phi);
    int k = 0;
    for (const double a : {-1.0, 1.0})
      for (const double b : {-phi, phi}) {
        out[static_cast<size_t>(k++)] = {0.0f, static_cast<float>(a / n), static_cast<float>(b / n)};
        out[static_cast<size_t>(k++)] = {static_cast<float>(a / n), static_cast<float>(b / n), 0.0f};
        out[static_cast<size_t>(k++)] = {static_cast<float>(b / n), 0.0f, static_cast<float>(a / n)};
      }
    return out;
  }();
  return c;
}

// Fraction of [x - w/2, x + w/2] covered by strands of width s repeating every c (box filter).
inline float StrandCoverage(float x, float w, float c, float s) {
  auto integral = [&](float v) {
    const float k = std::floor(v / c);
    return k * s + std::min(v - k * c, s);
  };
  if (w < 1e-4f) {
    const float f = x - std::floor(x / c) * c;
    return f < s ? 1.0f : 0.0f;
  }
  return (integral(x + 0.5f * w) - integral(x - 0.5f * w)) / w;
}

// Cheap smooth value noise in [-1, 1] (inputs in lattice units).
inline float Noise2(float x, float y, uint64_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  auto lattice = [&](int64_t i, int64_t j) {
    return static_cast<float>(
        2.0 * HashUnit(HashCombine(seed, (static_cast<uint64_t>(i) << 32) ^ static_cast<uint64_t>(j))) - 1.0);
  };
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const float a = lattice(ix, iy) + tx * (lattice(ix + 1, iy) - lattice(ix, iy));
  const float b = lattice(ix, iy + 1) + tx * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return a + ty * (b - a);
}

struct Palette {
  Eigen::Vector3f floor = AlbedoFromSrgb(112, 110, 106);
  Eigen::Vector3f wall = AlbedoFromSrgb(188, 188, 183);
  Eigen::Vector3f wall_high = AlbedoFromSrgb(150, 150, 148);
  Eigen::Vector3f ceiling = AlbedoFromSrgb(70, 70, 75);
  std::array<Eigen::Vector3f, 4> boards{AlbedoFromSrgb(62, 72, 100), AlbedoFromSrgb(175, 175, 170),
                                        AlbedoFromSrgb(48, 48, 52), AlbedoFromSrgb(140, 45, 42)};
  std::array<Eigen::Vector3f, 4> banners{AlbedoFromSrgb(30, 90, 170), AlbedoFromSrgb(200, 60, 40),
                                         AlbedoFromSrgb(235, 200, 40), AlbedoFromSrgb(230, 230, 225)};
};

const Palette& Colours() {
  static const Palette p;
  return p;
}

// Wall albedo at position `along` (m) on wall `wall` (0..3) and height z.
inline void WallAlbedo(int wall, float along, float z, float out[3]) {
  const Palette& c = Colours();
  const Eigen::Vector3f* a = &c.wall;
  if (z < 1.1f) {
    const uint64_t h = HashCombine(0xB0A2D5ULL + static_cast<uint64_t>(wall),
                                   static_cast<uint64_t>(static_cast<int64_t>(std::floor(along / 2.2f))));
    a = &c.boards[h % 4];
  } else if (z > 1.6f && z < 2.4f) {
    const uint64_t h = HashCombine(0xBA22E2ULL + static_cast<uint64_t>(wall),
                                   static_cast<uint64_t>(static_cast<int64_t>(std::floor(along / 3.0f))));
    if (HashUnit(h) < 0.4) a = &c.banners[(h >> 20) % 4];
  } else if (z > 3.2f) {
    a = &c.wall_high;
  }
  out[0] = (*a)[0];
  out[1] = (*a)[1];
  out[2] = (*a)[2];
}


// ---- per-pixel stages ------------------------------------------------------------------------

// What the per-pixel stages read, fixed for one frame.
struct FrameContext {
  const FieldRaster* raster = nullptr;
  const FrameObjects* objects = nullptr;
  const FrameLights* lights = nullptr;
  const ShadowGrid *dir_grid = nullptr, *spot_grid = nullptr;
  bool dir_shadows = false, spot_shadows = false;
  float exposure = 1.0f;
  float R[9];  // field_from_camera rotation
  float C[3];  // camera centre, field frame
  float hall_x, hall_y, hall_z, carpet_x, carpet_y;
  float cx, cy, vig_k, gain[3];
  float default_step;  // ray step of one pixel where no neighbour is valid
};

// The lens table's rows around pixel (u, v): the ray and its neighbours (ground footprint).
struct RayRows {
  const float *xy, *xy_next, *xy_prev;
  const uint8_t *valid, *valid_next, *valid_prev;
};

// The hall's analytic background along ray D: ground, walls or ceiling (the hall encloses the camera).
struct Background {
  float t = kInf;
  int kind = 0;  // 0 ground, 1 x-wall, 2 y-wall, 3 ceiling
  float P[3];
  bool on_carpet = false;
};

Background TraceBackground(const FrameContext& f, const float D[3]) {
  const float* C = f.C;
  Background b;
  float& t_bg = b.t;
  int& bg = b.kind;
  if (D[2] < 0.0f)
    t_bg = -C[2] / D[2];
  else if (D[2] > 0.0f) {
    t_bg = (f.hall_z - C[2]) / D[2];
    bg = 3;
  }
  if (D[0] != 0.0f) {
    const float t = ((D[0] > 0 ? f.hall_x : -f.hall_x) - C[0]) / D[0];
    if (t < t_bg) {
      t_bg = t;
      bg = 1;
    }
  }
  if (D[1] != 0.0f) {
    const float t = ((D[1] > 0 ? f.hall_y : -f.hall_y) - C[1]) / D[1];
    if (t < t_bg) {
      t_bg = t;
      bg = 2;
    }
  }
  for (int c = 0; c < 3; ++c) b.P[c] = C[c] + t_bg * D[c];
  b.on_carpet = bg == 0 && std::abs(b.P[0]) <= f.carpet_x && std::abs(b.P[1]) <= f.carpet_y;
  return b;
}

// The nearest opaque object along the pixel ray (x, y, 1) before t_best, and the net panels in front of it.
struct ObjectHit {
  static constexpr int kMaxNets = 8;  // panels one ray can cross: both goals' back, side and top
  float t_best = kInf;
  int best = -1, face = 0;
  int nets[kMaxNets];
  float net_t[kMaxNets];
  int n_nets = 0;
};

void NearestObject(const FrameContext& f, const std::vector<uint16_t>& list, float x, float y, ObjectHit& hit) {
  const std::vector<Group>& groups = f.objects->groups;
  const std::vector<FramePrim>& prims = f.objects->prims;
  const float inv_dd = 1.0f / (x * x + y * y + 1.0f);
  // Bounding-sphere rejection: the ray t (x, y, 1) passes farther from the centre than the radius.
  auto misses = [&](const float* c, float c2_r2, float r2) {
    const float cd = c[0] * x + c[1] * y + c[2];
    return c2_r2 > 0.0f && (cd <= 0.0f || c2_r2 + r2 - cd * cd * inv_dd > r2);
  };
  for (const uint16_t g : list) {
    const Group& gr = groups[g];
    if (misses(gr.bs_c, gr.bs_c2_r2, gr.bs_r2)) continue;
    for (int k = gr.first; k < gr.first + gr.count; ++k) {
      const FramePrim& p = prims[static_cast<size_t>(k)];
      if (!p.visible || (gr.count > 1 && misses(p.bs_c, p.bs_c2_r2, p.bs_r2))) continue;
      float d[3], t;
      int face;
      Rotate(p.lc, x, y, 1.0f, d);
      if (!Intersect(p, p.org, d, hit.t_best, t, face)) continue;
      if (p.shape == Shape::kNet) {
        if (hit.n_nets < ObjectHit::kMaxNets) {
          hit.nets[hit.n_nets] = k;
          hit.net_t[hit.n_nets] = t;
          ++hit.n_nets;
        }
        continue;
      }
      hit.t_best = t;
      hit.best = k;
      hit.face = face;
    }
  }
}

// Radiance of the object hit (before the camera); returns its id.
uint16_t ShadeObject(const FrameContext& f, const ObjectHit& hit, float x, float y, const float D[3], float rgb[3]) {
  const FramePrim& p = f.objects->prims[static_cast<size_t>(hit.best)];
  const float t_best = hit.t_best;
  float d[3], q[3], nl[3], n[3];
  Rotate(p.lc, x, y, 1.0f, d);
  for (int c = 0; c < 3; ++c) q[c] = p.org[c] + t_best * d[c];
  LocalNormal(p, q, hit.face, nl);
  Rotate(p.fl, nl[0], nl[1], nl[2], n);
  const float P[3] = {f.C[0] + t_best * D[0], f.C[1] + t_best * D[1], f.C[2] + t_best * D[2]};
  const float* a = p.albedo;
  if (p.pattern == Pattern::kBallPatches) {
    float m = -1.0f;
    for (const auto& pc : BallPatchCentres()) m = std::max(m, nl[0] * pc[0] + nl[1] * pc[1] + nl[2] * pc[2]);
    if (m > p.patch_cos) a = p.patch;
  }
  const float e = f.lights->Irradiance(P, n, 1.0f, 1.0f);
  for (int c = 0; c < 3; ++c) rgb[c] = a[c] * e;
  return p.id;
}

// Carpet albedo at the ground point of pixel u, filtered over its footprint from the neighbouring
// rays (dP = t (dD - D dD.z / D.z)).
void CarpetAlbedo(const FrameContext& f, const RayRows& rows, int u, const float D[3], const Background& bg,
                  float albedo[3]) {
  const float x = rows.xy[2 * u], y = rows.xy[2 * u + 1];
  auto step = [&](const float* nb, bool nb_ok, const float* alt, bool alt_ok, float& dx, float& dy) {
    if (nb_ok) {
      dx = nb[0] - x;
      dy = nb[1] - y;
    } else if (alt_ok) {
      dx = x - alt[0];
      dy = y - alt[1];
    } else {
      dx = f.default_step;
      dy = 0.0f;
    }
  };
  float du[2], dv[2];
  step(&rows.xy[2 * (u + 1)], rows.valid[u + 1] != 0, &rows.xy[2 * (u - 1)], u > 0 && rows.valid[u - 1] != 0, du[0],
       du[1]);
  step(&rows.xy_next[2 * u], rows.valid_next[u] != 0, &rows.xy_prev[2 * u], rows.valid_prev[u] != 0, dv[0], dv[1]);
  float len[2];
  for (int s = 0; s < 2; ++s) {
    const float* dn = s == 0 ? du : dv;
    float dD[3];
    Rotate(f.R, dn[0], dn[1], 0.0f, dD);
    const float r = dD[2] / D[2];
    const float px = bg.t * (dD[0] - D[0] * r), py = bg.t * (dD[1] - D[1] * r);
    len[s] = std::sqrt(px * px + py * py);
  }
  const float major = std::max(len[0], len[1]), minor = std::min(len[0], len[1]);
  f.raster->Sample(bg.P[0], bg.P[1], std::max(0.5f * major, minor), albedo);
}

// Radiance of the ground (carpet or hall floor) with contact and cast shadows; returns its id.
uint16_t ShadeGround(const FrameContext& f, const RayRows& rows, int u, const float D[3], const Background& bg,
                     const std::vector<uint16_t>& blobs, float rgb[3]) {
  const float* P_bg = bg.P;
  const FrameLights& lights = *f.lights;
  float albedo[3];
  uint16_t id;
  if (bg.on_carpet) {
    CarpetAlbedo(f, rows, u, D, bg, albedo);
    id = kIdCarpet;
  } else {
    const float n = Noise2(P_bg[0] * 1.6f, P_bg[1] * 1.6f, 0xF100AULL);
    for (int c = 0; c < 3; ++c) albedo[c] = Colours().floor[c] * (1.0f + 0.08f * n);
    id = kIdFloor;
  }
  float ao = 1.0f;
  for (const uint16_t k : blobs) {
    const ContactShadow& cs = f.objects->contact_shadows[k];
    const float dx = P_bg[0] - static_cast<float>(cs.center.x()), dy = P_bg[1] - static_cast<float>(cs.center.y());
    const float r2 = static_cast<float>(cs.radius_m * cs.radius_m), d2 = dx * dx + dy * dy;
    if (d2 >= 16.0f * r2) continue;  // the tile lists cull at 4 radii: exactly nothing beyond
    const float fr = r2 / (r2 + d2), f4 = 1.0f / 17.0f;
    ao *= 1.0f - lights.contact * static_cast<float>(cs.strength) * (fr * std::sqrt(fr) - f4 * std::sqrt(f4)) /
                     (1.0f - f4 * std::sqrt(f4));
  }
  float s_dir = 1.0f, s_spot = 1.0f;
  if (f.dir_shadows) s_dir = ShadowLit(*f.objects, f.dir_grid->At(P_bg[0], P_bg[1]), P_bg, lights.L, kInf);
  if (f.spot_shadows) {
    const float toS[3] = {lights.S[0] - P_bg[0], lights.S[1] - P_bg[1], lights.S[2] - P_bg[2]};
    s_spot = ShadowLit(*f.objects, f.spot_grid->At(P_bg[0], P_bg[1]), P_bg, toS, 1.0f);
  }
  const float up[3] = {0.0f, 0.0f, 1.0f};
  const float e = ao * lights.Irradiance(P_bg, up, s_dir, s_spot);
  for (int c = 0; c < 3; ++c) rgb[c] = albedo[c] * e;
  return id;
}

// Radiance of a wall or the ceiling.
void ShadeWall(const FrameContext& f, const float D[3], const Background& bg, float rgb[3]) {
  float albedo[3], n[3] = {0, 0, 0};
  if (bg.kind == 3) {
    for (int c = 0; c < 3; ++c) albedo[c] = Colours().ceiling[c];
    n[2] = -1.0f;
  } else if (bg.kind == 1) {
    WallAlbedo(D[0] > 0 ? 0 : 1, bg.P[1], bg.P[2], albedo);
    n[0] = D[0] > 0 ? -1.0f : 1.0f;
  } else {
    WallAlbedo(D[1] > 0 ? 2 : 3, bg.P[0], bg.P[2], albedo);
    n[1] = D[1] > 0 ? -1.0f : 1.0f;
  }
  const float e = f.lights->Irradiance(bg.P, n, 1.0f, 1.0f);
  for (int c = 0; c < 3; ++c) rgb[c] = albedo[c] * e;
}

// Net panels in front of the surface, blended far to near (square mesh of strands).
void BlendNets(const FrameContext& f, ObjectHit& hit, float x, float y, const float D[3], float pixel_step,
               float rgb[3]) {
  constexpr float kMeshCell = 0.1f, kStrand = 0.012f;
  const FrameLights& lights = *f.lights;
  for (int a = 0; a < hit.n_nets; ++a)
    for (int b = a + 1; b < hit.n_nets; ++b)
      if (hit.net_t[b] > hit.net_t[a]) {
        std::swap(hit.net_t[a], hit.net_t[b]);
        std::swap(hit.nets[a], hit.nets[b]);
      }
  for (int a = 0; a < hit.n_nets; ++a) {
    const FramePrim& p = f.objects->prims[static_cast<size_t>(hit.nets[a])];
    const float t = hit.net_t[a];
    if (t >= hit.t_best) continue;
    float d[3];
    Rotate(p.lc, x, y, 1.0f, d);
    const float qx = p.org[0] + t * d[0], qy = p.org[1] + t * d[1];
    const float fw = t * pixel_step;
    const float cvx = StrandCoverage(qx, fw, kMeshCell, kStrand), cvy = StrandCoverage(qy, fw, kMeshCell, kStrand);
    const float alpha = 1.0f - (1.0f - cvx) * (1.0f - cvy);
    float n[3];
    Rotate(p.fl, 0.0f, 0.0f, 1.0f, n);
    if (n[0] * lights.L[0] + n[1] * lights.L[1] + n[2] * lights.L[2] < 0) {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
    }
    const float P[3] = {f.C[0] + t * D[0], f.C[1] + t * D[1], f.C[2] + t * D[2]};
    const float e = lights.Irradiance(P, n, 1.0f, 1.0f);
    for (int c = 0; c < 3; ++c) rgb[c] += alpha * (p.albedo[c] * e - rgb[c]);
  }
}

// Camera: exposure, white balance, vignetting, tone curve. Writes BGR.
inline void ToneMap(const FrameContext& f, int u, int v, const float rgb[3], uint8_t* bgr) {
  const std::array<uint8_t, 4096>& tone = ToneCurve();
  const float du = static_cast<float>(u) - f.cx, dv = static_cast<float>(v) - f.cy;
  const float vig = 1.0f - f.vig_k * (du * du + dv * dv);
  for (int c = 0; c < 3; ++c) {
    const float l = rgb[c] * f.gain[c] * vig;
    const int i = l <= 0.0f ? 0 : (l >= 1.0f ? 4095 : static_cast<int>(l * 4095.0f + 0.5f));
    bgr[2 - c] = tone[static_cast<size_t>(i)];
  }
}

// One valid pixel: its colour (BGR), id and field-mask value.
void ShadePixel(const FrameContext& f, const RayRows& rows, int u, int v, const std::vector<uint16_t>& list,
                const std::vector<uint16_t>& blobs, uint8_t* bgr, uint16_t& id, uint8_t& mask) {
  const float x = rows.xy[2 * u], y = rows.xy[2 * u + 1];
  float D[3];
  Rotate(f.R, x, y, 1.0f, D);
  const Background bg = TraceBackground(f, D);
  // The field is visible where enough light falls on it (cast shadows aside): in the dark
  // condition the carpet beyond the spot is there but not seen.
  const float up_normal[3] = {0.0f, 0.0f, 1.0f};
  const bool carpet_lit =
      bg.on_carpet && f.exposure * f.lights->Irradiance(bg.P, up_normal, 1.0f, 1.0f) >= kVisibleIrradiance;
  mask = carpet_lit ? 255 : 0;

  // Objects in this tile: nearest opaque hit; net panels in front of it are blended later.
  ObjectHit hit;
  hit.t_best = bg.t;
  NearestObject(f, list, x, y, hit);
  float rgb[3];
  if (hit.best >= 0) {
    id = ShadeObject(f, hit, x, y, D, rgb);
  } else if (bg.kind == 0) {
    id = ShadeGround(f, rows, u, D, bg, blobs, rgb);
  } else {
    ShadeWall(f, D, bg, rgb);
    id = kIdWall;
  }
  if (hit.n_nets > 0) BlendNets(f, hit, x, y, D, std::abs(rows.xy[2 * (u + 1)] - x) + 1e-6f, rgb);
  ToneMap(f, u, v, rgb, bgr);
}

}  // namespace

bool RendererOptions::Check(std::string* why) const {
  if (!(tile_px >= 4 && tile_px <= 128)) return CheckFail(why, "tile_px: must be in [4, 128]");
  if (!(lens_blur_sigma_px >= 0 && lens_blur_sigma_px <= 3)) return CheckFail(why, "lens_blur_sigma_px: must be in [0, 3]");
  return field_raster.Check(why);
}

Renderer::Renderer(Camera camera, const FieldDimensions& field, const Options& options)
    : camera_(std::move(camera)), field_(field), options_(options), raster_(field, options.field_raster) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const UndistortionLut& lut = camera_.undistortion_lut();
  const int w = lut.width(), h = lut.height(), t = options_.tile_px;
  tiles_x_ = (w + t - 1) / t;
  tiles_y_ = (h + t - 1) / t;
  tiles_.assign(static_cast<size_t>(tiles_x_) * static_cast<size_t>(tiles_y_), {kInf, kInf, -kInf, -kInf, false});
  for (int v = 0; v < h; ++v) {
    const float* xy = lut.RowData(v);
    const uint8_t* valid = lut.RowValid(v);
    for (int u = 0; u < w; ++u) {
      if (!valid[u]) continue;
      TileBounds& b = tiles_[static_cast<size_t>(v / t) * static_cast<size_t>(tiles_x_) + static_cast<size_t>(u / t)];
      b.x0 = std::min(b.x0, xy[2 * u]);
      b.x1 = std::max(b.x1, xy[2 * u]);
      b.y0 = std::min(b.y0, xy[2 * u + 1]);
      b.y1 = std::max(b.y1, xy[2 * u + 1]);
      b.any = true;
      ray_reach_ = std::max(ray_reach_, std::hypot(xy[2 * u], xy[2 * u + 1]));
    }
  }
}

RenderOutput Renderer::Render(const Scene& scene, const Eigen::Isometry3d& field_from_camera, const Illumination& il,
                              const OwnBody& own_body) const {
  std::string why;
  SV_REQUIRE(il.Check(&why), "illumination." + why);
  const UndistortionLut& lut = camera_.undistortion_lut();
  const int w = lut.width(), h = lut.height(), tile = options_.tile_px;

  // Objects and culling, lights, shadow grids.
  const FrameObjects objects =
      BuildFrameObjects(scene, own_body, field_from_camera, tiles_, ray_reach_, options_.tile_culling);
  const FrameLights lights = MakeFrameLights(il);
  FrameContext f;
  f.raster = &raster_;
  f.objects = &objects;
  f.lights = &lights;
  f.dir_shadows = il.directional_shadows && il.directional > 0.0f && il.to_light.z() > 0.05f;
  f.spot_shadows = lights.spot && il.spot_shadows;
  ShadowGrid dir_grid, spot_grid;
  if (f.dir_shadows) dir_grid = BuildShadowGrid(scene.hall, il, objects, true);
  if (f.spot_shadows) spot_grid = BuildShadowGrid(scene.hall, il, objects, false);
  f.dir_grid = &dir_grid;
  f.spot_grid = &spot_grid;
  f.exposure = il.exposure;
  StoreRotation(field_from_camera.linear(), f.R);
  for (int k = 0; k < 3; ++k) f.C[k] = static_cast<float>(field_from_camera.translation()[k]);
  f.hall_x = static_cast<float>(scene.hall.half_x_m);
  f.hall_y = static_cast<float>(scene.hall.half_y_m);
  f.hall_z = static_cast<float>(scene.hall.height_m);
  f.carpet_x = static_cast<float>(raster_.half_x_m());
  f.carpet_y = static_cast<float>(raster_.half_y_m());
  const float cx = static_cast<float>(camera_.model().cx()), cy = static_cast<float>(camera_.model().cy());
  const float corner2 = std::max({cx * cx + cy * cy, (w - cx) * (w - cx) + cy * cy, cx * cx + (h - cy) * (h - cy),
                                  (w - cx) * (w - cx) + (h - cy) * (h - cy)});
  f.cx = cx;
  f.cy = cy;
  f.vig_k = il.vignetting / corner2;
  for (int c = 0; c < 3; ++c) f.gain[c] = il.exposure * il.white_balance[c];
  f.default_step = static_cast<float>(1.0 / camera_.model().fx());

  // Per pixel, tile by tile: ray, background, objects, lighting, camera response.
  RenderOutput out;
  out.bgr.create(h, w, CV_8UC3);
  out.object_ids.create(h, w, CV_16U);
  out.field_mask.create(h, w, CV_8U);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const size_t tk = static_cast<size_t>(ty) * static_cast<size_t>(tiles_x_) + static_cast<size_t>(tx);
      const std::vector<uint16_t>& list = objects.tile_prims[tk];
      const std::vector<uint16_t>& blobs = objects.tile_blobs[tk];
      const int u_end = std::min(w, (tx + 1) * tile), v_end = std::min(h, (ty + 1) * tile);
      for (int v = ty * tile; v < v_end; ++v) {
        const RayRows rows{lut.RowData(v), lut.RowData(v + 1), lut.RowData(v - 1),
                           lut.RowValid(v), lut.RowValid(v + 1), lut.RowValid(v - 1)};
        uint8_t* bgr = out.bgr.ptr<uint8_t>(v);
        uint16_t* ids = out.object_ids.ptr<uint16_t>(v);
        uint8_t* mask = out.field_mask.ptr<uint8_t>(v);
        for (int u = tx * tile; u < u_end; ++u) {
          if (!rows.valid[u]) {
            bgr[3 * u] = bgr[3 * u + 1] = bgr[3 * u + 2] = 0;
            ids[u] = kIdNone;
            mask[u] = 0;
            continue;
          }
          ShadePixel(f, rows, u, v, list, blobs, &bgr[3 * u], ids[u], mask[u]);
        }
      }
    }
  }

  // Post effects: lens softness, motion blur, sensor noise; outside the image circle stays black.
  SoftenInPlace(out.bgr, options_.lens_blur_sigma_px);
  MotionBlurInPlace(out.bgr, il.motion_blur_px, il.motion_blur_angle_rad);
  AddNoiseInPlace(out.bgr, il);
  BlackOutsideImageCircle(out.bgr, lut);
  return out;
}

}  // namespace sv::vision
