#include "vision/synth/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "vision/core/error.h"
#include "vision/synth/rng.h"

namespace sv::vision {
namespace {

constexpr float kInf = 1e30f;
constexpr float kEps = 1e-5f;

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

// 65536 standard normal variates (fixed seed): the sensor noise is drawn from it per frame.
const std::vector<float>& NormalTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    Rng rng(0x5e4503ULL);
    for (float& v : t) v = static_cast<float>(rng.Normal());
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

void StoreRotation(const Eigen::Matrix3d& r, float out[9]) {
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

inline float SmoothStep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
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
std::array<Eigen::Vector3d, 8> FieldCorners(const Primitive& p) {
  std::array<Eigen::Vector3d, 8> out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c((k & 1) ? p.half_size.x() : -p.half_size.x(), (k & 2) ? p.half_size.y() : -p.half_size.y(),
                            (k & 4) ? p.half_size.z() : -p.half_size.z());
    out[static_cast<size_t>(k)] = p.field_from_local * c;
  }
  return out;
}

// Separable 3-tap blur [w, 1 - 2w, w] on an 8-bit BGR image (fixed point, deterministic).
void SoftenInPlace(cv::Mat& img, double sigma) {
  if (sigma <= 0.0) return;
  const double w = std::exp(-1.0 / (2 * sigma * sigma));
  const int side = static_cast<int>(std::lround(256.0 * w / (1 + 2 * w))), mid = 256 - 2 * side;
  const int rows = img.rows, cols = img.cols;
  cv::Mat tmp(rows, cols, CV_8UC3);
  for (int v = 0; v < rows; ++v) {
    const uint8_t* s = img.ptr<uint8_t>(v);
    uint8_t* d = tmp.ptr<uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      const int l = std::max(u - 1, 0) * 3, r = std::min(u + 1, cols - 1) * 3, c = u * 3;
      for (int k = 0; k < 3; ++k)
        d[c + k] = static_cast<uint8_t>((side * (s[l + k] + s[r + k]) + mid * s[c + k] + 128) >> 8);
    }
  }
  for (int v = 0; v < rows; ++v) {
    const uint8_t* a = tmp.ptr<uint8_t>(std::max(v - 1, 0));
    const uint8_t* b = tmp.ptr<uint8_t>(v);
    const uint8_t* c = tmp.ptr<uint8_t>(std::min(v + 1, rows - 1));
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int i = 0; i < cols * 3; ++i) d[i] = static_cast<uint8_t>((side * (a[i] + c[i]) + mid * b[i] + 128) >> 8);
  }
}

// Linear motion blur: the average of the image shifted along a segment of length_px at angle.
void MotionBlurInPlace(cv::Mat& img, float length_px, float angle) {
  if (length_px < 1.0f) return;
  const int taps = std::max(2, static_cast<int>(std::ceil(length_px)) + 1);
  const float dx = std::cos(angle), dy = std::sin(angle);
  const int rows = img.rows, cols = img.cols;
  cv::Mat acc(rows, cols, CV_32FC3, cv::Scalar::all(0));
  for (int k = 0; k < taps; ++k) {
    const float s = (static_cast<float>(k) / static_cast<float>(taps - 1) - 0.5f) * length_px;
    const float ox = s * dx, oy = s * dy;
    const int ix = static_cast<int>(std::floor(ox)), iy = static_cast<int>(std::floor(oy));
    const float fx = ox - static_cast<float>(ix), fy = oy - static_cast<float>(iy);
    for (int v = 0; v < rows; ++v) {
      const uint8_t* r0 = img.ptr<uint8_t>(std::clamp(v + iy, 0, rows - 1));
      const uint8_t* r1 = img.ptr<uint8_t>(std::clamp(v + iy + 1, 0, rows - 1));
      float* a = acc.ptr<float>(v);
      for (int u = 0; u < cols; ++u) {
        const int u0 = std::clamp(u + ix, 0, cols - 1) * 3, u1 = std::clamp(u + ix + 1, 0, cols - 1) * 3;
        for (int c = 0; c < 3; ++c) {
          const float top = r0[u0 + c] + fx * (r0[u1 + c] - r0[u0 + c]);
          const float bot = r1[u0 + c] + fx * (r1[u1 + c] - r1[u0 + c]);
          a[3 * u + c] += top + fy * (bot - top);
        }
      }
    }
  }
  const float inv = 1.0f / static_cast<float>(taps);
  for (int v = 0; v < rows; ++v) {
    const float* a = acc.ptr<float>(v);
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int i = 0; i < cols * 3; ++i) d[i] = static_cast<uint8_t>(std::min(255.0f, a[i] * inv + 0.5f));
  }
}

// Sensor noise: read noise plus shot noise, and the black level; per-frame stream from the seed.
void AddNoiseInPlace(cv::Mat& img, const Illumination& il) {
  const std::vector<float>& normal = NormalTable();
  std::array<float, 256> sigma{};
  for (int v = 0; v < 256; ++v)
    sigma[static_cast<size_t>(v)] = std::sqrt(il.noise_sigma * il.noise_sigma + il.noise_shot * static_cast<float>(v));
  uint64_t state = Mix64(il.noise_seed) | 1u;
  for (int v = 0; v < img.rows; ++v) {
    uint8_t* d = img.ptr<uint8_t>(v);
    for (int u = 0; u < img.cols; ++u) {
      state ^= state >> 12;  // xorshift64*
      state ^= state << 25;
      state ^= state >> 27;
      const uint64_t r = state * 0x2545F4914F6CDD1DULL;
      for (int c = 0; c < 3; ++c) {
        const uint8_t x = d[3 * u + c];
        const float n = normal[(r >> (16 * c)) & 0xffff];
        const float y = static_cast<float>(x) + il.black_level + sigma[x] * n;
        d[3 * u + c] = static_cast<uint8_t>(std::clamp(y + 0.5f, 0.0f, 255.0f));
      }
    }
  }
}

}  // namespace

bool RendererOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(tile_px >= 4 && tile_px <= 128)) return fail("tile_px: must be in [4, 128]");
  if (!(lens_blur_sigma_px >= 0 && lens_blur_sigma_px <= 3)) return fail("lens_blur_sigma_px: must be in [0, 3]");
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
  const Eigen::Isometry3d camera_from_field = field_from_camera.inverse();

  // Per-frame primitive data and tile lists: the scene's primitives, then the own body's.
  std::vector<const Primitive*> sources;
  sources.reserve(scene.primitives.size() + own_body.primitives.size());
  for (const Primitive& p : scene.primitives) sources.push_back(&p);
  for (const Primitive& p : own_body.primitives) sources.push_back(&p);
  std::vector<ContactShadow> contact_shadows = scene.contact_shadows;
  contact_shadows.insert(contact_shadows.end(), own_body.contact_shadows.begin(), own_body.contact_shadows.end());
  SV_REQUIRE(contact_shadows.size() < 65535, "too many contact shadows");
  const size_t np = sources.size();
  SV_REQUIRE(np < 65535, "too many primitives");
  std::vector<FramePrim> prims(np);
  const size_t ntiles = tiles_.size();
  std::vector<std::vector<uint16_t>> tile_prims(ntiles), tile_blobs(ntiles);  // group / shadow indices
  // Normalized-plane bounds of a box (its 8 field corners, FieldCorners' order): exactly those of
  // its part in front of the plane z = kNear (camera frame), whose corners are the box's corners
  // there and the points where its edges cross that plane. What lies between the camera plane and
  // z = kNear is out of view unless the box comes within near_reach of the camera centre (then it
  // is `everywhere`); `none` when nothing of it is in front.
  constexpr double kNear = 1e-3;
  const double near_reach = kNear * std::sqrt(1.0 + static_cast<double>(ray_reach_) * ray_reach_) * 1.01 + 1e-6;
  struct Bounds {
    float x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    bool everywhere = false, none = true;
    void Add(const Bounds& b) {
      x0 = std::min(x0, b.x0);
      y0 = std::min(y0, b.y0);
      x1 = std::max(x1, b.x1);
      y1 = std::max(y1, b.y1);
      everywhere = everywhere || b.everywhere;
      none = none && b.none;
    }
  };
  auto bounds_of = [&](const std::array<Eigen::Vector3d, 8>& field_corners) {
    Bounds b;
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
  };
  auto bin = [&](const Bounds& b, uint16_t index, std::vector<std::vector<uint16_t>>& lists) {
    if (b.none) return;
    for (size_t k = 0; k < ntiles; ++k) {
      const TileBounds& t = tiles_[k];
      if (!t.any) continue;
      if (!options_.tile_culling || b.everywhere || (b.x0 <= t.x1 && b.x1 >= t.x0 && b.y0 <= t.y1 && b.y1 >= t.y0))
        lists[k].push_back(index);
    }
  };
  // Consecutive primitives with the same Primitive::group are culled together: one bounding sphere
  // and one tile list entry per group, then each member's own sphere.
  struct Group {
    uint16_t first = 0, count = 0;
    float bs_c[3], bs_c2_r2, bs_r2;  // bounding sphere, camera frame (as FramePrim)
    float fs_c[3];                   // its centre in the field frame (shadow rays)
    Bounds bounds;
  };
  std::vector<Group> groups;
  std::vector<Eigen::Vector4d> spheres(np);  // camera-frame centre, radius
  for (size_t i = 0; i < np; ++i) {
    const Primitive& src = *sources[i];
    FramePrim& p = prims[i];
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
      spheres[i] = Eigen::Vector4d(c.x(), c.y(), c.z(), std::sqrt(r2));
    }
    const Bounds b = bounds_of(FieldCorners(src));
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

  // Lights.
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

  // Shadow grids for the directional light and the spot.
  const Hall& hall = scene.hall;
  auto build_grid = [&](bool directional) {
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
  };
  const bool dir_shadows = il.directional_shadows && il.directional > 0.0f && il.to_light.z() > 0.05f;
  const bool spot_shadows = lights.spot && il.spot_shadows;
  ShadowGrid dir_grid, spot_grid;
  if (dir_shadows) dir_grid = build_grid(true);
  if (spot_shadows) spot_grid = build_grid(false);
  // 1 if nothing in `cell` blocks the ray from field point p along dir (t in (0, t_max)).
  auto lit = [&](const std::vector<uint16_t>* cell, const float p[3], const float dir[3], float t_max) {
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
  };

  float R[9];
  StoreRotation(field_from_camera.linear(), R);
  const float C[3] = {static_cast<float>(field_from_camera.translation().x()),
                      static_cast<float>(field_from_camera.translation().y()),
                      static_cast<float>(field_from_camera.translation().z())};
  const float hall_x = static_cast<float>(hall.half_x_m), hall_y = static_cast<float>(hall.half_y_m),
              hall_z = static_cast<float>(hall.height_m);
  const float carpet_x = static_cast<float>(raster_.half_x_m()), carpet_y = static_cast<float>(raster_.half_y_m());
  const std::array<uint8_t, 4096>& tone = ToneCurve();
  const auto& patches = BallPatchCentres();
  const Palette& pal = Colours();
  const float cx = static_cast<float>(camera_.model().cx()), cy = static_cast<float>(camera_.model().cy());
  const float corner2 = std::max({cx * cx + cy * cy, (w - cx) * (w - cx) + cy * cy, cx * cx + (h - cy) * (h - cy),
                                  (w - cx) * (w - cx) + (h - cy) * (h - cy)});
  const float vig_k = il.vignetting / corner2;
  const float gain[3] = {il.exposure * il.white_balance[0], il.exposure * il.white_balance[1],
                         il.exposure * il.white_balance[2]};
  const float default_step = static_cast<float>(1.0 / camera_.model().fx());
  // Nets: square mesh of strands.
  constexpr float kMeshCell = 0.1f, kStrand = 0.012f;

  RenderOutput out;
  out.bgr.create(h, w, CV_8UC3);
  out.object_ids.create(h, w, CV_16U);
  out.field_mask.create(h, w, CV_8U);

  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const size_t tk = static_cast<size_t>(ty) * static_cast<size_t>(tiles_x_) + static_cast<size_t>(tx);
      const std::vector<uint16_t>& list = tile_prims[tk];
      const std::vector<uint16_t>& blobs = tile_blobs[tk];
      const int u_end = std::min(w, (tx + 1) * tile), v_end = std::min(h, (ty + 1) * tile);
      for (int v = ty * tile; v < v_end; ++v) {
        const float* xy = lut.RowData(v);
        const uint8_t* valid = lut.RowValid(v);
        const float* xy_next = lut.RowData(v + 1);
        const uint8_t* valid_next = lut.RowValid(v + 1);
        const float* xy_prev = lut.RowData(v - 1);
        const uint8_t* valid_prev = lut.RowValid(v - 1);
        uint8_t* bgr = out.bgr.ptr<uint8_t>(v);
        uint16_t* ids = out.object_ids.ptr<uint16_t>(v);
        uint8_t* mask = out.field_mask.ptr<uint8_t>(v);
        for (int u = tx * tile; u < u_end; ++u) {
          if (!valid[u]) {
            bgr[3 * u] = bgr[3 * u + 1] = bgr[3 * u + 2] = 0;
            ids[u] = kIdNone;
            mask[u] = 0;
            continue;
          }
          const float x = xy[2 * u], y = xy[2 * u + 1];
          float D[3];
          Rotate(R, x, y, 1.0f, D);

          // Background: ground, walls or ceiling (the hall encloses the camera).
          float t_bg = kInf;
          int bg = 0;  // 0 ground, 1 x-wall, 2 y-wall, 3 ceiling
          if (D[2] < 0.0f)
            t_bg = -C[2] / D[2];
          else if (D[2] > 0.0f) {
            t_bg = (hall_z - C[2]) / D[2];
            bg = 3;
          }
          if (D[0] != 0.0f) {
            const float t = ((D[0] > 0 ? hall_x : -hall_x) - C[0]) / D[0];
            if (t < t_bg) {
              t_bg = t;
              bg = 1;
            }
          }
          if (D[1] != 0.0f) {
            const float t = ((D[1] > 0 ? hall_y : -hall_y) - C[1]) / D[1];
            if (t < t_bg) {
              t_bg = t;
              bg = 2;
            }
          }
          const float P_bg[3] = {C[0] + t_bg * D[0], C[1] + t_bg * D[1], C[2] + t_bg * D[2]};
          const bool on_carpet = bg == 0 && std::abs(P_bg[0]) <= carpet_x && std::abs(P_bg[1]) <= carpet_y;
          // The field is visible where enough light falls on it (cast shadows aside): in the dark
          // condition the carpet beyond the spot is there but not seen.
          const float up_normal[3] = {0.0f, 0.0f, 1.0f};
          const bool carpet_lit = on_carpet && il.exposure * lights.Irradiance(P_bg, up_normal, 1.0f, 1.0f) >= kVisibleIrradiance;
          mask[u] = carpet_lit ? 255 : 0;

          // Objects in this tile: nearest opaque hit; net panels in front of it are blended later.
          float t_best = t_bg;
          int best = -1, best_face = 0;
          constexpr int kMaxNets = 8;  // panels one ray can cross: both goals' back, side and top
          int nets[kMaxNets];
          float net_t[kMaxNets];
          int n_nets = 0;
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
              if (!Intersect(p, p.org, d, t_best, t, face)) continue;
              if (p.shape == Shape::kNet) {
                if (n_nets < kMaxNets) {
                  nets[n_nets] = k;
                  net_t[n_nets] = t;
                  ++n_nets;
                }
                continue;
              }
              t_best = t;
              best = k;
              best_face = face;
            }
          }

          float rgb[3];
          if (best >= 0) {
            const FramePrim& p = prims[static_cast<size_t>(best)];
            float d[3], q[3], nl[3], n[3];
            Rotate(p.lc, x, y, 1.0f, d);
            for (int c = 0; c < 3; ++c) q[c] = p.org[c] + t_best * d[c];
            LocalNormal(p, q, best_face, nl);
            Rotate(p.fl, nl[0], nl[1], nl[2], n);
            const float P[3] = {C[0] + t_best * D[0], C[1] + t_best * D[1], C[2] + t_best * D[2]};
            const float* a = p.albedo;
            if (p.pattern == Pattern::kBallPatches) {
              float m = -1.0f;
              for (const auto& pc : patches) m = std::max(m, nl[0] * pc[0] + nl[1] * pc[1] + nl[2] * pc[2]);
              if (m > p.patch_cos) a = p.patch;
            }
            const float e = lights.Irradiance(P, n, 1.0f, 1.0f);
            for (int c = 0; c < 3; ++c) rgb[c] = a[c] * e;
            ids[u] = p.id;
          } else if (bg == 0) {
            float albedo[3];
            if (on_carpet) {
              // Ground footprint of the pixel from the neighbouring rays (dP = t (dD - D dD.z / D.z)).
              auto step = [&](const float* nb, bool nb_ok, const float* alt, bool alt_ok, float& dx, float& dy) {
                if (nb_ok) {
                  dx = nb[0] - x;
                  dy = nb[1] - y;
                } else if (alt_ok) {
                  dx = x - alt[0];
                  dy = y - alt[1];
                } else {
                  dx = default_step;
                  dy = 0.0f;
                }
              };
              float du[2], dv[2];
              step(&xy[2 * (u + 1)], valid[u + 1] != 0, &xy[2 * (u - 1)], u > 0 && valid[u - 1] != 0, du[0], du[1]);
              step(&xy_next[2 * u], valid_next[u] != 0, &xy_prev[2 * u], valid_prev[u] != 0, dv[0], dv[1]);
              float len[2];
              for (int s = 0; s < 2; ++s) {
                const float* dn = s == 0 ? du : dv;
                float dD[3];
                Rotate(R, dn[0], dn[1], 0.0f, dD);
                const float r = dD[2] / D[2];
                const float px = t_bg * (dD[0] - D[0] * r), py = t_bg * (dD[1] - D[1] * r);
                len[s] = std::sqrt(px * px + py * py);
              }
              const float major = std::max(len[0], len[1]), minor = std::min(len[0], len[1]);
              raster_.Sample(P_bg[0], P_bg[1], std::max(0.5f * major, minor), albedo);
              ids[u] = kIdCarpet;
            } else {
              const float n = Noise2(P_bg[0] * 1.6f, P_bg[1] * 1.6f, 0xF100AULL);
              for (int c = 0; c < 3; ++c) albedo[c] = pal.floor[c] * (1.0f + 0.08f * n);
              ids[u] = kIdFloor;
            }
            float ao = 1.0f;
            for (const uint16_t k : blobs) {
              const ContactShadow& cs = contact_shadows[k];
              const float dx = P_bg[0] - static_cast<float>(cs.center.x()),
                          dy = P_bg[1] - static_cast<float>(cs.center.y());
              const float r2 = static_cast<float>(cs.radius_m * cs.radius_m), d2 = dx * dx + dy * dy;
              if (d2 >= 16.0f * r2) continue;  // the tile lists cull at 4 radii: exactly nothing beyond
              const float f = r2 / (r2 + d2), f4 = 1.0f / 17.0f;
              ao *= 1.0f - lights.contact * static_cast<float>(cs.strength) * (f * std::sqrt(f) - f4 * std::sqrt(f4)) /
                               (1.0f - f4 * std::sqrt(f4));
            }
            float s_dir = 1.0f, s_spot = 1.0f;
            if (dir_shadows) s_dir = lit(dir_grid.At(P_bg[0], P_bg[1]), P_bg, lights.L, kInf);
            if (spot_shadows) {
              const float toS[3] = {lights.S[0] - P_bg[0], lights.S[1] - P_bg[1], lights.S[2] - P_bg[2]};
              s_spot = lit(spot_grid.At(P_bg[0], P_bg[1]), P_bg, toS, 1.0f);
            }
            const float up[3] = {0.0f, 0.0f, 1.0f};
            const float e = ao * lights.Irradiance(P_bg, up, s_dir, s_spot);
            for (int c = 0; c < 3; ++c) rgb[c] = albedo[c] * e;
          } else {
            float albedo[3], n[3] = {0, 0, 0};
            if (bg == 3) {
              for (int c = 0; c < 3; ++c) albedo[c] = pal.ceiling[c];
              n[2] = -1.0f;
            } else if (bg == 1) {
              WallAlbedo(D[0] > 0 ? 0 : 1, P_bg[1], P_bg[2], albedo);
              n[0] = D[0] > 0 ? -1.0f : 1.0f;
            } else {
              WallAlbedo(D[1] > 0 ? 2 : 3, P_bg[0], P_bg[2], albedo);
              n[1] = D[1] > 0 ? -1.0f : 1.0f;
            }
            const float e = lights.Irradiance(P_bg, n, 1.0f, 1.0f);
            for (int c = 0; c < 3; ++c) rgb[c] = albedo[c] * e;
            ids[u] = kIdWall;
          }

          // Net panels in front of the surface, far to near.
          if (n_nets > 0) {
            const float pixel_step = std::abs(xy[2 * (u + 1)] - x) + 1e-6f;
            for (int a = 0; a < n_nets; ++a)
              for (int b = a + 1; b < n_nets; ++b)
                if (net_t[b] > net_t[a]) {
                  std::swap(net_t[a], net_t[b]);
                  std::swap(nets[a], nets[b]);
                }
            for (int a = 0; a < n_nets; ++a) {
              const FramePrim& p = prims[static_cast<size_t>(nets[a])];
              const float t = net_t[a];
              if (t >= t_best) continue;
              float d[3];
              Rotate(p.lc, x, y, 1.0f, d);
              const float qx = p.org[0] + t * d[0], qy = p.org[1] + t * d[1];
              const float fw = t * pixel_step;
              const float cvx = StrandCoverage(qx, fw, kMeshCell, kStrand),
                          cvy = StrandCoverage(qy, fw, kMeshCell, kStrand);
              const float alpha = 1.0f - (1.0f - cvx) * (1.0f - cvy);
              float n[3];
              Rotate(p.fl, 0.0f, 0.0f, 1.0f, n);
              if (n[0] * lights.L[0] + n[1] * lights.L[1] + n[2] * lights.L[2] < 0) {
                n[0] = -n[0];
                n[1] = -n[1];
                n[2] = -n[2];
              }
              const float P[3] = {C[0] + t * D[0], C[1] + t * D[1], C[2] + t * D[2]};
              const float e = lights.Irradiance(P, n, 1.0f, 1.0f);
              for (int c = 0; c < 3; ++c) rgb[c] += alpha * (p.albedo[c] * e - rgb[c]);
            }
          }

          // Camera: exposure, white balance, vignetting, tone curve. Output BGR.
          const float du = static_cast<float>(u) - cx, dv = static_cast<float>(v) - cy;
          const float vig = 1.0f - vig_k * (du * du + dv * dv);
          for (int c = 0; c < 3; ++c) {
            const float l = rgb[c] * gain[c] * vig;
            const int i = l <= 0.0f ? 0 : (l >= 1.0f ? 4095 : static_cast<int>(l * 4095.0f + 0.5f));
            bgr[3 * u + 2 - c] = tone[static_cast<size_t>(i)];
          }
        }
      }
    }
  }

  SoftenInPlace(out.bgr, options_.lens_blur_sigma_px);
  MotionBlurInPlace(out.bgr, il.motion_blur_px, il.motion_blur_angle_rad);
  AddNoiseInPlace(out.bgr, il);
  // Outside the image circle stays black.
  for (int v = 0; v < h; ++v) {
    const uint8_t* valid = lut.RowValid(v);
    uint8_t* bgr = out.bgr.ptr<uint8_t>(v);
    for (int u = 0; u < w; ++u)
      if (!valid[u]) bgr[3 * u] = bgr[3 * u + 1] = bgr[3 * u + 2] = 0;
  }
  return out;
}

}  // namespace sv::vision
