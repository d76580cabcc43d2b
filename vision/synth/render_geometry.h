#pragma once
// Internals of the Renderer shared by its stages (renderer.cpp, frame_objects.cpp): a scene
// primitive in the frame of one render, ray-primitive intersection, the frame's lights and the
// shadow grid. Not an interface: only the synth renderer includes it.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "vision/synth/scene.h"

namespace sv::vision::render_detail {

constexpr float kInf = 1e30f;
constexpr float kEps = 1e-5f;

// ---- primitives in the frame of one render --------------------------------------------------

struct FramePrim {
  Shape shape = Shape::kBox;
  Pattern pattern = Pattern::kSolid;
  uint16_t id = 0;
  float lc[9];    // local_from_camera rotation, row-major
  float org[3];   // camera centre in local coordinates
  float lf[9];    // local_from_field rotation (shadow rays)
  float lf_t[3];  // local_from_field translation
  float fl[9];    // field_from_local rotation (normals)
  float half[3];
  float albedo[3], patch[3];
  float patch_cos = 1.0f;
  bool casts_shadow = true;
  bool visible = true;  // tested against camera rays (Primitive::visible)
  float fs_c[3];        // bounding sphere centre, field frame (shadow rays)
  float bs_c[3];        // bounding sphere centre, camera frame
  float bs_c2_r2;       // |bs_c|^2 - radius^2 (< 0: the camera is inside it)
  float bs_r2;          // radius^2
};

inline void StoreRotation(const Eigen::Matrix3d& r, float out[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = static_cast<float>(r(i, j));
}

inline void Rotate(const float r[9], float x, float y, float z, float out[3]) {
  out[0] = r[0] * x + r[1] * y + r[2] * z;
  out[1] = r[3] * x + r[4] * y + r[5] * z;
  out[2] = r[6] * x + r[7] * y + r[8] * z;
}

// Ray o + t d in the primitive's local frame: the nearest entry t in (kEps, t_max); `face` says
// which surface (for the normal). Convex shapes seen from outside.
inline bool Intersect(const FramePrim& p, const float o[3], const float d[3], float t_max, float& t, int& face) {
  const float* h = p.half;
  switch (p.shape) {
    case Shape::kBox: {
      float tn = -kInf, tf = kInf;
      int fn = 0;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-12f) {
          if (o[i] < -h[i] || o[i] > h[i]) return false;
          continue;
        }
        const float inv = 1.0f / d[i];
        float t0 = (-h[i] - o[i]) * inv, t1 = (h[i] - o[i]) * inv;
        int f = 2 * i;  // entering through the -h face
        if (t0 > t1) {
          std::swap(t0, t1);
          f = 2 * i + 1;
        }
        if (t0 > tn) {
          tn = t0;
          fn = f;
        }
        tf = std::min(tf, t1);
        if (tn > tf) return false;
      }
      if (!(tn > kEps && tn < t_max)) return false;
      t = tn;
      face = fn;
      return true;
    }
    case Shape::kCylinder: {
      const float r = h[0], hl = h[2];
      float best = t_max;
      bool found = false;
      const float a = d[0] * d[0] + d[1] * d[1];
      if (a > 1e-12f) {
        const float b = o[0] * d[0] + o[1] * d[1], c = o[0] * o[0] + o[1] * o[1] - r * r;
        const float disc = b * b - a * c;
        if (disc >= 0.0f) {
          const float t0 = (-b - std::sqrt(disc)) / a;
          if (t0 > kEps && t0 < best && std::abs(o[2] + t0 * d[2]) <= hl) {
            best = t0;
            face = 0;
            found = true;
          }
        }
      }
      if (std::abs(d[2]) > 1e-12f) {
        const float tc = ((d[2] < 0 ? hl : -hl) - o[2]) / d[2];  // the cap facing the ray
        if (tc > kEps && tc < best) {
          const float x = o[0] + tc * d[0], y = o[1] + tc * d[1];
          if (x * x + y * y <= r * r) {
            best = tc;
            face = d[2] < 0 ? 1 : 2;
            found = true;
          }
        }
      }
      if (found) t = best;
      return found;
    }
    case Shape::kSphere: {
      const float a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const float b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
      const float c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - h[0] * h[0];
      const float disc = b * b - a * c;
      if (disc < 0.0f) return false;
      const float t0 = (-b - std::sqrt(disc)) / a;
      if (!(t0 > kEps && t0 < t_max)) return false;
      t = t0;
      face = 0;
      return true;
    }
    case Shape::kNet: {
      if (std::abs(d[2]) < 1e-12f) return false;
      const float tn = -o[2] / d[2];
      if (!(tn > kEps && tn < t_max)) return false;
      const float x = o[0] + tn * d[0], y = o[1] + tn * d[1];
      if (std::abs(x) > h[0] || std::abs(y) > h[1]) return false;
      t = tn;
      face = 0;
      return true;
    }
  }
  return false;
}

// Local-frame normal at local point q for the face code of Intersect.
inline void LocalNormal(const FramePrim& p, const float q[3], int face, float n[3]) {
  n[0] = n[1] = n[2] = 0.0f;
  switch (p.shape) {
    case Shape::kBox:
      n[face / 2] = (face & 1) ? 1.0f : -1.0f;
      break;
    case Shape::kCylinder:
      if (face == 0) {
        const float inv = 1.0f / p.half[0];
        n[0] = q[0] * inv;
        n[1] = q[1] * inv;
      } else {
        n[2] = face == 1 ? 1.0f : -1.0f;
      }
      break;
    case Shape::kSphere: {
      const float inv = 1.0f / p.half[0];
      n[0] = q[0] * inv;
      n[1] = q[1] * inv;
      n[2] = q[2] * inv;
      break;
    }
    case Shape::kNet:
      n[2] = 1.0f;
      break;
  }
}

inline float SmoothStep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Everything Render needs per frame, in plain floats.
struct FrameLights {
  float amb, dir, L[3];
  bool grad;
  float gx, gy, gmin, gmax;
  bool spot;
  float S[3], axis[3], spot_i, cos_in, cos_out;
  float contact;

  // exp() tabulated between log(gmin) and log(gmax) (the clamp), linear between entries.
  std::array<float, 257> exp_table{};
  float log_min = 0, log_scale = 1;
  void TabulateGradient() {
    log_min = std::log(gmin);
    const float log_max = std::log(gmax);
    log_scale = 256.0f / (log_max - log_min);
    for (int i = 0; i <= 256; ++i)
      exp_table[static_cast<size_t>(i)] = std::exp(log_min + static_cast<float>(i) / log_scale);
  }
  float Gradient(float x, float y) const {
    if (!grad) return 1.0f;
    const float f = std::clamp((gx * x + gy * y - log_min) * log_scale, 0.0f, 255.999f);
    const int i = static_cast<int>(f);
    return exp_table[static_cast<size_t>(i)] +
           (f - static_cast<float>(i)) * (exp_table[static_cast<size_t>(i) + 1] - exp_table[static_cast<size_t>(i)]);
  }
  // Irradiance at field point p with normal n; shadow_dir/shadow_spot in {0, 1}.
  float Irradiance(const float p[3], const float n[3], float shadow_dir, float shadow_spot) const {
    float e = amb;
    if (dir > 0.0f) e += dir * std::max(0.0f, n[0] * L[0] + n[1] * L[1] + n[2] * L[2]) * shadow_dir;
    e *= Gradient(p[0], p[1]);
    if (spot && shadow_spot > 0.0f) {
      const float lx = S[0] - p[0], ly = S[1] - p[1], lz = S[2] - p[2];
      const float d2 = lx * lx + ly * ly + lz * lz, inv = 1.0f / std::sqrt(d2);
      const float cosang = -(lx * axis[0] + ly * axis[1] + lz * axis[2]) * inv;
      const float cone = SmoothStep(cos_out, cos_in, cosang);
      if (cone > 0.0f) {
        const float ndl = std::max(0.0f, (n[0] * lx + n[1] * ly + n[2] * lz) * inv);
        e += spot_i * cone * ndl / d2;
      }
    }
    return e;
  }
};

// A grid over the hall floor listing the primitives whose shadow (from the directional light or
// the spot) may fall into each cell.
struct ShadowGrid {
  float x0 = 0, y0 = 0, cell = 0.25f;
  int nx = 0, ny = 0;
  std::vector<std::vector<uint16_t>> cells;
  const std::vector<uint16_t>* At(float x, float y) const {
    const int i = static_cast<int>((x - x0) / cell), j = static_cast<int>((y - y0) / cell);
    if (i < 0 || j < 0 || i >= nx || j >= ny) return nullptr;
    const auto& c = cells[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)];
    return c.empty() ? nullptr : &c;
  }
};

// Corners of a primitive's local bounding box, in field coordinates.
inline std::array<Eigen::Vector3d, 8> FieldCorners(const Primitive& p) {
  std::array<Eigen::Vector3d, 8> out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1) ? p.half_size.x() : -p.half_size.x(), (k & 2) ? p.half_size.y() : -p.half_size.y(),
                            (k & 4) ? p.half_size.z() : -p.half_size.z());
    out[static_cast<size_t>(k)] = p.field_from_local * c;
  }
  return out;
}

}  // namespace sv::vision::render_detail
