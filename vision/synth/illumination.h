#pragma once
// Illumination: every light and camera-response parameter of one rendered frame, in field
// coordinates (field_model.h: origin at the centre mark, z up). Irradiance is in linear units where
// 1 is "a white surface looks white at exposure 1"; albedos are linear RGB in [0, 1].
//
// A surface point p with normal n receives
//   E = g(p) * (ambient + directional * max(0, n . to_light) * shadow_dir)
//       + spot_intensity * cone(p) * max(0, n . l_spot) / |p - spot_position|^2 * shadow_spot
// with g(p) = clamp(exp(gradient . p_xy), gradient_min, gradient_max); the camera records
// exposure * white_balance * albedo * E, then vignetting, its tone curve (sRGB) and sensor noise.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "vision/geometry/field_model.h"
#include "vision/synth/lighting.h"
#include "vision/synth/rng.h"

namespace sv::vision {

struct Illumination {
  Lighting lighting = Lighting::kNormal;
  float exposure = 1.0f;                   // radiance scale before the tone curve
  Eigen::Vector3f white_balance{1, 1, 1};  // per-channel gain, R G B
  float ambient = 0.6f;                    // uniform irradiance (hall, sky)
  Eigen::Vector3f to_light{0, 0, 1};       // directional light: unit vector towards it, field frame
  float directional = 0.5f;                // its irradiance on a surface facing it
  bool directional_shadows = false;        // objects cast shadows of it on the ground
  Eigen::Vector2f gradient{0, 0};          // 1/m: g(p) = exp(gradient . p_xy), clamped below
  float gradient_min = 0.2f, gradient_max = 3.0f;
  bool spot = false;                                   // a spotlight (point light with a cone)
  Eigen::Vector3f spot_position{0, 0, 4};              // field frame, m
  Eigen::Vector3f spot_axis{0, 0, -1};                 // unit, the cone's axis
  float spot_intensity = 0.0f;                         // irradiance at 1 m on the axis, facing the light
  float spot_cos_inner = 0.9f, spot_cos_outer = 0.8f;  // full light inside, none outside, smooth between
  bool spot_shadows = false;
  float contact_shadow = 1.0f;         // scale of the soft shadows under balls, feet, posts (0 = none)
  float noise_sigma = 2.0f;            // sensor read noise, 8-bit levels (std dev)
  float noise_shot = 0.05f;            // shot noise: variance grows by noise_shot per 8-bit level
  float black_level = 0.0f;            // added to every channel, 8-bit levels
  float vignetting = 0.22f;            // brightness lost at the image corners, 0..1
  float motion_blur_px = 0.0f;         // length of the linear motion-blur kernel, px (0 = none)
  float motion_blur_angle_rad = 0.0f;  // its direction in the image (0 = along +u)
  uint64_t noise_seed = 0;             // seeds the per-frame sensor noise
  // Names the first bad field (negative light, gradient_min not in (0, gradient_max), ...).
  bool Check(std::string* why = nullptr) const;
};

// Builds the illumination of one lighting condition. Draws the same number of values from rng for
// every condition, so a segment's scene does not depend on which condition it is rendered under.
// robot_xy: where the camera robot stands; look_at: a ground point it looks towards (field frame;
// the spotlight hangs between the two and is aimed near look_at).
Illumination DrawIllumination(Lighting lighting, Rng& rng, const Eigen::Vector2d& robot_xy,
                              const Eigen::Vector2d& look_at, const FieldDimensions& field);

}  // namespace sv::vision
