#include "vision/synth/variety.h"

#include <algorithm>
#include <cmath>

#include "vision/camera/camera.h"
#include "vision/core/error.h"
#include "vision/synth/rng.h"

namespace sv::vision {
namespace {

// Stream salts: each kind of look has its own generator, so adding a draw to one never moves another.
constexpr uint64_t kCarpetSalt = 0xCA29E7ULL, kSegmentSalt = 0x5E6E27ULL, kLensSalt = 0x1E25ULL,
                   kSceneSalt = 0x5CE2EULL;

}  // namespace

const char* ToString(Variety v) {
  switch (v) {
    case Variety::kNone:
      return "none";
    case Variety::kSome:
      return "some";
    case Variety::kWide:
      return "wide";
  }
  return "none";
}

std::optional<Variety> VarietyFromString(std::string_view name) {
  if (name == "none") return Variety::kNone;
  if (name == "some") return Variety::kSome;
  if (name == "wide") return Variety::kWide;
  return std::nullopt;
}

void CarpetLook::ApplyTo(FieldRaster::Options& r) const {
  r.paint_mix = paint_mix;
  r.paint_wear = paint_wear;
  r.fine_noise = fine_noise;
  r.stripe_width_m = stripe_width_m;
  r.stripe_contrast = stripe_contrast;
  r.stripes_along_y = stripes_along_y;
  r.grass_hue_shift_deg = grass_hue_shift_deg;
  r.grass_saturation = grass_saturation;
  r.grass_value = grass_value;
  r.seed = grass_seed;
}

void LightLook::ApplyTo(Illumination& il) const {
  il.exposure = static_cast<float>(il.exposure * exposure_scale);
  il.white_balance[0] = static_cast<float>(il.white_balance[0] * (1.0 + 0.15 * temperature));
  il.white_balance[2] = static_cast<float>(il.white_balance[2] * (1.0 - 0.15 * temperature));
  if (il.directional <= 0.0f) return;  // the dark condition: only the spot
  il.directional = static_cast<float>(il.directional * directional_scale);
  if (low_sun) {
    const double ce = std::cos(sun_elevation_rad);
    il.to_light = Eigen::Vector3f(static_cast<float>(ce * std::cos(sun_azimuth_rad)),
                                  static_cast<float>(ce * std::sin(sun_azimuth_rad)),
                                  static_cast<float>(std::sin(sun_elevation_rad)))
                      .normalized();
    il.directional_shadows = true;
  }
}

CarpetLook DrawCarpetLook(Variety v, uint64_t seed, int64_t block, const FieldDimensions& field) {
  CarpetLook c;
  c.line_width_m = field.line_width_m;
  if (v == Variety::kNone) return c;
  const bool wide = v == Variety::kWide;
  Rng rng(HashCombine(seed ^ kCarpetSalt, static_cast<uint64_t>(block)));
  c.line_width_m = wide ? rng.Uniform(0.03, 0.08) : rng.Uniform(0.04, 0.06);
  c.paint_mix = wide ? rng.Uniform(0.12, 0.55) : rng.Uniform(0.3, 0.5);
  c.paint_wear = wide ? rng.Uniform(0.0, 0.7) : rng.Uniform(0.0, 0.3);
  c.fine_noise = wide ? rng.Uniform(0.03, 0.3) : rng.Uniform(0.08, 0.22);
  const double stripes = rng.Uniform();
  c.stripe_width_m = wide ? rng.Uniform(0.3, 1.5) : rng.Uniform(0.5, 1.2);
  c.stripe_contrast = wide ? rng.Uniform(0.0, 0.15) : rng.Uniform(0.0, 0.1);
  c.stripes_along_y = stripes < 0.4;
  if (wide && stripes > 0.8) c.stripe_contrast = 0.0;  // no stripes
  c.grass_hue_shift_deg = wide ? rng.Uniform(-20.0, 20.0) : rng.Uniform(-8.0, 8.0);
  c.grass_saturation = wide ? rng.Uniform(0.55, 1.2) : rng.Uniform(0.85, 1.1);
  c.grass_value = wide ? rng.Uniform(0.65, 1.35) : rng.Uniform(0.85, 1.15);
  c.grass_seed = rng.Next();
  return c;
}

SegmentLook DrawSegmentLook(Variety v, uint64_t seed, int64_t segment) {
  SegmentLook s;
  if (v == Variety::kNone) return s;
  const bool wide = v == Variety::kWide;
  Rng rng(HashCombine(seed ^ kSegmentSalt, static_cast<uint64_t>(segment)));
  LightLook& l = s.light;
  l.exposure_scale = wide ? rng.Uniform(0.3, 1.4) : rng.Uniform(0.75, 1.2);
  l.temperature = wide ? rng.Uniform(-1.0, 1.0) : rng.Uniform(-0.4, 0.4);
  l.directional_scale = wide ? rng.Uniform(0.5, 2.0) : rng.Uniform(0.8, 1.3);
  l.low_sun = rng.Chance(wide ? 0.6 : 0.3);
  l.sun_azimuth_rad = rng.Uniform(0, 2 * M_PI);
  l.sun_elevation_rad = wide ? rng.Uniform(0.45, 1.3) : rng.Uniform(0.7, 1.3);
  s.torso_height_offset_m = wide ? rng.Uniform(-0.10, 0.06) : rng.Uniform(-0.04, 0.03);
  s.pitch_min_rad = wide ? 0.12 : 0.2;
  s.pitch_max_rad = wide ? 1.0 : 0.9;
  SceneVariety& sc = s.scene;
  sc.enabled = true;
  sc.seed = HashCombine(seed ^ kSceneSalt, static_cast<uint64_t>(segment));
  sc.dark_robot_share = wide ? 0.45 : 0.25;
  sc.height_scale_min = wide ? 0.8 : 0.92;
  sc.height_scale_max = wide ? 1.15 : 1.08;
  sc.width_scale_min = wide ? 0.75 : 0.9;
  sc.width_scale_max = wide ? 1.35 : 1.15;
  sc.foot_scale_min = wide ? 0.75 : 0.9;
  sc.foot_scale_max = wide ? 1.3 : 1.1;
  sc.extra_people_min = wide ? 2 : 0;
  sc.extra_people_max = wide ? 8 : 3;
  sc.white_things_min = wide ? 1 : 0;
  sc.white_things_max = wide ? 5 : 2;
  s.blur_min_px = 2.0;
  s.blur_max_px = wide ? 12.0 : 9.0;
  return s;
}

VarietyLens VarietyLensByName(const std::string& name) {
  if (name == "wide150") return {name, DefaultWideAngleCamera()};
  if (name == "rational100") {
    CameraParameters p = DefaultWideAngleCamera().parameters();
    p.fx *= 1.2;
    p.fy *= 1.2;
    return {name, CameraModel(p)};
  }
  if (name == "pinhole80") {
    CameraParameters p = PinholeCamera({640, 480}, 80.0 * M_PI / 180.0).parameters();
    p.distortion[0] = -0.06;
    return {name, CameraModel(p)};
  }
  SV_REQUIRE(false, "unknown variety lens '" + name + "'");
  return {name, DefaultWideAngleCamera()};
}

VarietyLens DrawLens(Variety v, uint64_t seed) {
  if (v == Variety::kNone) return VarietyLensByName("wide150");
  Rng rng(HashCombine(seed ^ kLensSalt, 0));
  const double u = rng.Uniform();
  const double a = v == Variety::kWide ? 1.0 / 3 : 0.5, b = v == Variety::kWide ? 2.0 / 3 : 0.8;
  return VarietyLensByName(u < a ? "wide150" : (u < b ? "rational100" : "pinhole80"));
}

}  // namespace sv::vision
