#include "vision/synth/illumination.h"

#include <algorithm>
#include <cmath>

#include "vision/core/check_fail.h"

namespace sv::vision {

bool Illumination::Check(std::string* why) const {
  if (!(exposure >= 0)) return CheckFail(why, "exposure: must be >= 0");
  if (!(white_balance.minCoeff() >= 0)) return CheckFail(why, "white_balance: must be >= 0");
  if (!(ambient >= 0)) return CheckFail(why, "ambient: must be >= 0");
  if (!(directional >= 0)) return CheckFail(why, "directional: must be >= 0");
  if (!(std::abs(to_light.norm() - 1.0f) < 1e-3f)) return CheckFail(why, "to_light: must be a unit vector");
  if (!(gradient_min > 0 && gradient_max > gradient_min)) return CheckFail(why, "gradient_min: must be in (0, gradient_max)");
  if (!gradient.allFinite()) return CheckFail(why, "gradient: must be finite");
  if (spot && !(std::abs(spot_axis.norm() - 1.0f) < 1e-3f)) return CheckFail(why, "spot_axis: must be a unit vector");
  if (!(spot_intensity >= 0)) return CheckFail(why, "spot_intensity: must be >= 0");
  if (spot && !(spot_cos_inner > spot_cos_outer)) return CheckFail(why, "spot_cos_inner: must be above spot_cos_outer");
  if (!(contact_shadow >= 0 && contact_shadow <= 1)) return CheckFail(why, "contact_shadow: must be in [0, 1]");
  if (!(noise_sigma >= 0 && noise_shot >= 0)) return CheckFail(why, "noise_sigma/noise_shot: must be >= 0");
  if (!(vignetting >= 0 && vignetting < 1)) return CheckFail(why, "vignetting: must be in [0, 1)");
  if (!(motion_blur_px >= 0 && motion_blur_px <= 64)) return CheckFail(why, "motion_blur_px: must be in [0, 64]");
  return true;
}

Illumination DrawIllumination(Lighting lighting, Rng& rng, const Eigen::Vector2d& robot_xy,
                              const Eigen::Vector2d& look_at, const FieldDimensions& field) {
  // Every draw happens whatever the condition (see the header).
  const double exposure_jitter = rng.Uniform(-0.08, 0.08);
  const double key_azimuth = rng.Uniform(0, 2 * M_PI);
  const double sun_azimuth = rng.Uniform(0, 2 * M_PI);
  const double sun_elevation = rng.Uniform(0.45, 0.85);  // rad above the horizon
  const double gradient_angle = rng.Uniform(0, 2 * M_PI);
  const double gradient_strength = rng.Uniform(0.2, 0.28);  // 1/m: a factor of ~6-12 across the field
  const double spot_dx = rng.Uniform(-0.8, 0.8), spot_dy = rng.Uniform(-0.8, 0.8);
  const double spot_height = rng.Uniform(3.8, 5.0);
  const double spot_tilt_x = rng.Uniform(-1.0, 1.0), spot_tilt_y = rng.Uniform(-1.0, 1.0);
  const double warm = rng.Uniform(0.0, 1.0);

  Illumination il;
  il.lighting = lighting;
  switch (lighting) {
    case Lighting::kNormal:
      il.exposure = static_cast<float>(1.0 + exposure_jitter);
      il.ambient = 0.62f;
      il.to_light = Eigen::Vector3f(static_cast<float>(0.25 * std::cos(key_azimuth)),
                                    static_cast<float>(0.25 * std::sin(key_azimuth)), 1.0f)
                        .normalized();
      il.directional = 0.42f;
      il.noise_sigma = 1.8f;
      il.noise_shot = 0.04f;
      il.vignetting = 0.22f;
      break;
    case Lighting::kPoor:
      // A dim hall: the same lamps at a third of the light, a warm cast, a noisy sensor.
      il.exposure = static_cast<float>(0.22 + 0.4 * exposure_jitter);
      il.white_balance =
          Eigen::Vector3f(static_cast<float>(1.08 + 0.1 * warm), 1.0f, static_cast<float>(0.8 - 0.1 * warm));
      il.ambient = 0.62f;
      il.to_light = Eigen::Vector3f(static_cast<float>(0.25 * std::cos(key_azimuth)),
                                    static_cast<float>(0.25 * std::sin(key_azimuth)), 1.0f)
                        .normalized();
      il.directional = 0.42f;
      il.noise_sigma = 5.0f;
      il.noise_shot = 0.35f;
      il.black_level = 2.0f;
      il.vignetting = 0.3f;
      break;
    case Lighting::kNatural: {
      // Daylight from windows on one side: low sun with hard shadows, light falling off across the hall.
      il.exposure = static_cast<float>(0.95 + exposure_jitter);
      il.white_balance = Eigen::Vector3f(0.96f, 1.0f, 1.06f);
      il.ambient = 0.32f;
      const double ce = std::cos(sun_elevation);
      il.to_light =
          Eigen::Vector3f(static_cast<float>(ce * std::cos(sun_azimuth)),
                          static_cast<float>(ce * std::sin(sun_azimuth)), static_cast<float>(std::sin(sun_elevation)))
              .normalized();
      il.directional = 1.05f;
      il.directional_shadows = true;
      il.gradient = Eigen::Vector2f(static_cast<float>(gradient_strength * std::cos(gradient_angle)),
                                    static_cast<float>(gradient_strength * std::sin(gradient_angle)));
      il.gradient_min = 0.2f;
      il.gradient_max = 2.4f;
      il.noise_sigma = 2.2f;
      il.noise_shot = 0.06f;
      il.vignetting = 0.22f;
      break;
    }
    case Lighting::kDark: {
      // Lights off but one spot, hanging above between the robot and where it looks, aimed near
      // that point (so what the robot sees is mostly lit from the front).
      il.exposure = static_cast<float>(1.0 + exposure_jitter);
      il.ambient = 0.0f;
      il.directional = 0.0f;
      il.contact_shadow = 0.8f;
      const double hx = field.length_m / 2 + field.border_strip_m, hy = field.width_m / 2 + field.border_strip_m;
      const Eigen::Vector2d target(std::clamp(look_at.x() + spot_dx, -hx, hx),
                                   std::clamp(look_at.y() + spot_dy, -hy, hy));
      const Eigen::Vector2d lamp = 0.5 * (target + robot_xy) + 0.6 * Eigen::Vector2d(spot_tilt_x, spot_tilt_y);
      il.spot = true;
      il.spot_position =
          Eigen::Vector3f(static_cast<float>(lamp.x()), static_cast<float>(lamp.y()), static_cast<float>(spot_height));
      il.spot_axis =
          (Eigen::Vector3f(static_cast<float>(target.x()), static_cast<float>(target.y()), 0.0f) - il.spot_position)
              .normalized();
      il.spot_intensity = static_cast<float>(1.35 * spot_height * spot_height);
      il.spot_cos_inner = static_cast<float>(std::cos(0.34));
      il.spot_cos_outer = static_cast<float>(std::cos(0.58));
      il.spot_shadows = true;
      il.noise_sigma = 3.0f;
      il.noise_shot = 0.12f;
      il.black_level = 3.0f;
      il.vignetting = 0.25f;
      break;
    }
  }
  return il;
}

}  // namespace sv::vision
