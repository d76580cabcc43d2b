#include "vision/synth/field_raster.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"
#include "vision/synth/rng.h"
#include "vision/synth/scene.h"

namespace sv::vision {
namespace {

constexpr int kSub = 4;  // paint coverage: kSub x kSub subsamples per texel (one bit each)

// Smooth value noise on a lattice of spacing 1 (inputs in lattice units), in [-1, 1].
double ValueNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  auto lattice = [&](int64_t i, int64_t j) {
    return 2.0 * HashUnit(HashCombine(seed, static_cast<uint64_t>(i) * 0x9E3779B1ULL ^ static_cast<uint64_t>(j))) - 1.0;
  };
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const double a = lattice(ix, iy) + tx * (lattice(ix + 1, iy) - lattice(ix, iy));
  const double b = lattice(ix, iy + 1) + tx * (lattice(ix + 1, iy + 1) - lattice(ix, iy + 1));
  return a + ty * (b - a);
}

uint16_t ToU16(double v) { return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 1.0) * 65535.0)); }

double LinearFromSrgb(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

// Linear albedo of the 8-bit sRGB colour (r, g, b) with its HSV hue shifted and saturation and
// value scaled; unchanged options give exactly AlbedoFromSrgb(r, g, b).
Eigen::Vector3f GrassAlbedo(int r, int g, int b, const FieldRaster::Options& o) {
  if (o.grass_hue_shift_deg == 0.0 && o.grass_saturation == 1.0 && o.grass_value == 1.0) return AlbedoFromSrgb(r, g, b);
  const double c[3] = {r / 255.0, g / 255.0, b / 255.0};
  const double mx = std::max({c[0], c[1], c[2]}), mn = std::min({c[0], c[1], c[2]}), d = mx - mn;
  double h = 0.0;  // degrees
  if (d > 0) {
    if (mx == c[0])
      h = 60.0 * std::fmod((c[1] - c[2]) / d + 6.0, 6.0);
    else if (mx == c[1])
      h = 60.0 * ((c[2] - c[0]) / d + 2.0);
    else
      h = 60.0 * ((c[0] - c[1]) / d + 4.0);
  }
  const double sat = std::clamp((mx > 0 ? d / mx : 0.0) * o.grass_saturation, 0.0, 1.0);
  const double val = std::clamp(mx * o.grass_value, 0.0, 1.0);
  h = std::fmod(h + o.grass_hue_shift_deg + 360.0, 360.0);
  const double chroma = val * sat, x = chroma * (1.0 - std::abs(std::fmod(h / 60.0, 2.0) - 1.0)), m = val - chroma;
  double rgb[3] = {0, 0, 0};
  const int sector = static_cast<int>(h / 60.0) % 6;
  const double table[6][3] = {{chroma, x, 0}, {x, chroma, 0}, {0, chroma, x}, {0, x, chroma}, {x, 0, chroma}, {chroma, 0, x}};
  for (int k = 0; k < 3; ++k) rgb[k] = table[sector][k] + m;
  return {static_cast<float>(LinearFromSrgb(rgb[0])), static_cast<float>(LinearFromSrgb(rgb[1])),
          static_cast<float>(LinearFromSrgb(rgb[2]))};
}

}  // namespace

bool FieldRaster::Options::Check(std::string* why) const {
  if (!(texel_m > 0.002 && texel_m <= 0.1)) return CheckFail(why, "texel_m: must be in (0.002, 0.1]");
  if (!(paint_mix >= 0 && paint_mix <= 1)) return CheckFail(why, "paint_mix: must be in [0, 1]");
  if (!(stripe_width_m > 0)) return CheckFail(why, "stripe_width_m: must be positive");
  if (!(stripe_contrast >= 0 && stripe_contrast <= 0.5)) return CheckFail(why, "stripe_contrast: must be in [0, 0.5]");
  if (!(fine_noise >= 0 && fine_noise <= 0.5)) return CheckFail(why, "fine_noise: must be in [0, 0.5]");
  if (!(paint_wear >= 0 && paint_wear <= 1)) return CheckFail(why, "paint_wear: must be in [0, 1]");
  if (!(grass_hue_shift_deg >= -60 && grass_hue_shift_deg <= 60)) return CheckFail(why, "grass_hue_shift_deg: must be in [-60, 60]");
  if (!(grass_saturation >= 0 && grass_saturation <= 2)) return CheckFail(why, "grass_saturation: must be in [0, 2]");
  if (!(grass_value >= 0.2 && grass_value <= 2)) return CheckFail(why, "grass_value: must be in [0.2, 2]");
  return true;
}

FieldRaster::FieldRaster(const FieldDimensions& field, const Options& o) {
  std::string why;
  SV_REQUIRE(field.Check(&why), why);
  SV_REQUIRE(o.Check(&why), why);
  half_x_ = field.length_m / 2 + field.border_strip_m;
  half_y_ = field.width_m / 2 + field.border_strip_m;
  const double s = o.texel_m;
  Level l0;
  l0.w = static_cast<int>(std::ceil(2 * half_x_ / s));
  l0.h = static_cast<int>(std::ceil(2 * half_y_ / s));
  l0.texel_m = static_cast<float>(s);
  l0.inv_texel = static_cast<float>(1.0 / s);
  const size_t n = static_cast<size_t>(l0.w) * static_cast<size_t>(l0.h);

  // Paint: one bit per subsample, OR-ed over all shapes (an exact union at subsample level).
  std::vector<uint16_t> bits(n, 0);
  const double lw = field.line_width_m;
  auto paint_box = [&](double x0, double y0, double x1, double y1, auto&& inside) {
    const int i0 = std::max(0, static_cast<int>(std::floor((x0 + half_x_) / s)) - 1);
    const int i1 = std::min(l0.w - 1, static_cast<int>(std::floor((x1 + half_x_) / s)) + 1);
    const int j0 = std::max(0, static_cast<int>(std::floor((y0 + half_y_) / s)) - 1);
    const int j1 = std::min(l0.h - 1, static_cast<int>(std::floor((y1 + half_y_) / s)) + 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        uint16_t m = 0;
        for (int sj = 0; sj < kSub; ++sj)
          for (int si = 0; si < kSub; ++si) {
            const double x = -half_x_ + (i + (si + 0.5) / kSub) * s, y = -half_y_ + (j + (sj + 0.5) / kSub) * s;
            if (inside(x, y)) m |= static_cast<uint16_t>(1u << (sj * kSub + si));
          }
        bits[static_cast<size_t>(j) * static_cast<size_t>(l0.w) + static_cast<size_t>(i)] |= m;
      }
  };
  auto paint_segment = [&](const FieldSegment& seg, double end_extension) {
    const Eigen::Vector2d d = (seg.b - seg.a).normalized();
    const Eigen::Vector2d a = seg.a - end_extension * d, b = seg.b + end_extension * d;
    const double len = (b - a).norm();
    paint_box(std::min(a.x(), b.x()) - lw, std::min(a.y(), b.y()) - lw, std::max(a.x(), b.x()) + lw,
              std::max(a.y(), b.y()) + lw, [&](double x, double y) {
                const Eigen::Vector2d p(x - a.x(), y - a.y());
                const double along = p.dot(d), across = std::abs(p.x() * d.y() - p.y() * d.x());
                return along >= 0 && along <= len && across <= lw / 2;
              });
  };
  for (const FieldSegment& seg : FieldLines(field)) paint_segment(seg, lw / 2);
  for (const FieldSegment& seg : FieldMarks(field)) paint_segment(seg, 0.0);
  const double rc = CentreCircleRadius(field);
  paint_box(-rc - lw, -rc - lw, rc + lw, rc + lw,
            [&](double x, double y) { return std::abs(std::hypot(x, y) - rc) <= lw / 2; });

  // Grass: base colour, mowing stripes, patchy wear, fine blade noise; then the paint over it.
  const Eigen::Vector3f grass = GrassAlbedo(48, 124, 40, o), grass_dark = GrassAlbedo(40, 104, 38, o);
  const Eigen::Vector3f paint = AlbedoFromSrgb(232, 236, 228);
  l0.rgba.resize(4 * n);
  for (int j = 0; j < l0.h; ++j) {
    const double y = -half_y_ + (j + 0.5) * s;
    for (int i = 0; i < l0.w; ++i) {
      const double x = -half_x_ + (i + 0.5) * s;
      const size_t k = static_cast<size_t>(j) * static_cast<size_t>(l0.w) + static_cast<size_t>(i);
      const int stripe = static_cast<int>(
          std::floor((o.stripes_along_y ? y + half_y_ : x + half_x_) / o.stripe_width_m));
      const double stripe_gain = 1.0 + (stripe % 2 == 0 ? o.stripe_contrast : -o.stripe_contrast);
      const double patch =
          ValueNoise(x / 1.3, y / 1.3, o.seed ^ 0x1111) * 0.05 + ValueNoise(x / 0.11, y / 0.11, o.seed ^ 0x2222) * 0.06;
      const uint64_t h = HashCombine(o.seed, k);
      const double blade = (HashUnit(h) - 0.5) * 2.0 * o.fine_noise;
      const double tint = ValueNoise(x / 0.4, y / 0.4, o.seed ^ 0x3333) * 0.5 + 0.5;  // 0..1 dark-green share
      const double gain = stripe_gain * (1.0 + patch) * (1.0 + blade);
      double cov = std::popcount(bits[k]) / static_cast<double>(kSub * kSub);
      if (o.paint_wear > 0 && cov > 0) {  // patches where the paint is worn: smooth noise at ~0.3 m
        const double worn = std::clamp(ValueNoise(x / 0.3, y / 0.3, o.seed ^ 0x4444) * 0.5 + 0.5 +
                                           0.25 * ValueNoise(x / 0.07, y / 0.07, o.seed ^ 0x5555),
                                       0.0, 1.0);
        cov *= 1.0 - o.paint_wear * worn;
      }
      const double m = o.paint_mix * cov;
      for (int c = 0; c < 3; ++c) {
        const double g = gain * (grass[c] + tint * 0.6 * (grass_dark[c] - grass[c]));
        const double p = paint[c] * (1.0 + 0.5 * blade);
        l0.rgba[4 * k + static_cast<size_t>(c)] = ToU16(g + m * (p - g));
      }
      l0.rgba[4 * k + 3] = ToU16(cov);
    }
  }
  levels_.push_back(std::move(l0));

  // Mip pyramid by 2x2 box filtering (edges clamp), down to a few texels.
  while (levels_.back().w > 4 && levels_.back().h > 4) {
    const Level& a = levels_.back();
    Level b;
    b.w = (a.w + 1) / 2;
    b.h = (a.h + 1) / 2;
    b.texel_m = a.texel_m * 2;
    b.inv_texel = 1.0f / b.texel_m;
    b.rgba.resize(4 * static_cast<size_t>(b.w) * static_cast<size_t>(b.h));
    for (int j = 0; j < b.h; ++j)
      for (int i = 0; i < b.w; ++i) {
        const int i0 = 2 * i, i1 = std::min(2 * i + 1, a.w - 1), j0 = 2 * j, j1 = std::min(2 * j + 1, a.h - 1);
        for (int c = 0; c < 4; ++c) {
          auto at = [&](int ii, int jj) {
            return static_cast<uint32_t>(
                a.rgba[4 * (static_cast<size_t>(jj) * static_cast<size_t>(a.w) + static_cast<size_t>(ii)) +
                       static_cast<size_t>(c)]);
          };
          const uint32_t sum = at(i0, j0) + at(i1, j0) + at(i0, j1) + at(i1, j1);
          b.rgba[4 * (static_cast<size_t>(j) * static_cast<size_t>(b.w) + static_cast<size_t>(i)) +
                 static_cast<size_t>(c)] = static_cast<uint16_t>((sum + 2) / 4);
        }
      }
    levels_.push_back(std::move(b));
  }
}

void FieldRaster::Bilinear(const Level& l, float x, float y, float out[3]) const {
  // Texel (i, j) is centred at -half + (i + 0.5) * texel.
  float gx = (x + static_cast<float>(half_x_)) * l.inv_texel - 0.5f;
  float gy = (y + static_cast<float>(half_y_)) * l.inv_texel - 0.5f;
  gx = std::clamp(gx, 0.0f, static_cast<float>(l.w - 1) - 1e-3f);
  gy = std::clamp(gy, 0.0f, static_cast<float>(l.h - 1) - 1e-3f);
  const int i = static_cast<int>(gx), j = static_cast<int>(gy);
  const float fx = gx - static_cast<float>(i), fy = gy - static_cast<float>(j);
  const int i1 = std::min(i + 1, l.w - 1), j1 = std::min(j + 1, l.h - 1);
  const uint16_t* p00 = &l.rgba[4 * (static_cast<size_t>(j) * static_cast<size_t>(l.w) + static_cast<size_t>(i))];
  const uint16_t* p10 = &l.rgba[4 * (static_cast<size_t>(j) * static_cast<size_t>(l.w) + static_cast<size_t>(i1))];
  const uint16_t* p01 = &l.rgba[4 * (static_cast<size_t>(j1) * static_cast<size_t>(l.w) + static_cast<size_t>(i))];
  const uint16_t* p11 = &l.rgba[4 * (static_cast<size_t>(j1) * static_cast<size_t>(l.w) + static_cast<size_t>(i1))];
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  constexpr float kScale = 1.0f / 65535.0f;
  for (int c = 0; c < 3; ++c) out[c] = (w00 * p00[c] + w10 * p10[c] + w01 * p01[c] + w11 * p11[c]) * kScale;
}

void FieldRaster::Sample(float x, float y, float footprint_m, float rgb[3]) const {
  const float ratio = footprint_m * levels_.front().inv_texel;
  if (!(ratio > 1.0f)) return Bilinear(levels_.front(), x, y, rgb);
  // log2 from the float's exponent and a linear mantissa (error < 0.09 levels: plenty for a mip choice).
  const uint32_t bits = std::bit_cast<uint32_t>(ratio);
  const float lod = static_cast<float>(static_cast<int>(bits >> 23) - 127) +
                    static_cast<float>(bits & 0x7fffff) * (1.0f / 8388608.0f);
  const int top = levels() - 1;
  int l = static_cast<int>(lod);
  if (l >= top) return Bilinear(levels_[static_cast<size_t>(top)], x, y, rgb);
  const float f = lod - static_cast<float>(l);
  float a[3], b[3];
  Bilinear(levels_[static_cast<size_t>(l)], x, y, a);
  Bilinear(levels_[static_cast<size_t>(l + 1)], x, y, b);
  for (int c = 0; c < 3; ++c) rgb[c] = a[c] + f * (b[c] - a[c]);
}

float FieldRaster::PaintCoverage(double x, double y) const {
  const Level& l = levels_.front();
  const int i = std::clamp(static_cast<int>(std::floor((x + half_x_) / l.texel_m)), 0, l.w - 1);
  const int j = std::clamp(static_cast<int>(std::floor((y + half_y_) / l.texel_m)), 0, l.h - 1);
  return l.rgba[4 * (static_cast<size_t>(j) * static_cast<size_t>(l.w) + static_cast<size_t>(i)) + 3] / 65535.0f;
}

}  // namespace sv::vision
