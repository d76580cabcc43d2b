#include "calibration/synthetic_samples.h"

#include <cmath>
#include <random>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {

vision::KinematicOffset SyntheticSampleOptions::DefaultTrueOffset() {
  constexpr double kDeg = M_PI / 180.0;
  vision::KinematicOffset o;
  o.translation_m = {0.020, -0.015, 0.030};
  o.rotation_rad = {1.5 * kDeg, -2.0 * kDeg, 2.5 * kDeg};
  return o;
}

bool SyntheticSampleOptions::Check(std::string* why) const {
  if (count < 1 || count > 100000) return vision::CheckFail(why, "count: must be in [1, 100000]");
  if (head_poses < 1 || head_poses > count) return vision::CheckFail(why, "head_poses: must be in [1, count]");
  if (!(pixel_noise_px >= 0 && pixel_noise_px <= 50)) return vision::CheckFail(why, "pixel_noise_px: must be in [0, 50]");
  if (outliers < 0 || outliers > count) return vision::CheckFail(why, "outliers: must be in [0, count]");
  if (!(outlier_px >= 0 && outlier_px <= 1000)) return vision::CheckFail(why, "outlier_px: must be in [0, 1000]");
  if (!(head_yaw_max_rad >= 0 && head_yaw_max_rad <= M_PI)) return vision::CheckFail(why, "head_yaw_max_rad: must be in [0, pi]");
  if (!(head_pitch_min_rad >= -M_PI / 2 && head_pitch_max_rad <= M_PI / 2 && head_pitch_min_rad <= head_pitch_max_rad))
    return vision::CheckFail(why, "head_pitch_min_rad/head_pitch_max_rad: must be ordered within [-pi/2, pi/2]");
  if (!(torso_tilt_max_rad >= 0 && torso_tilt_max_rad <= 0.5)) return vision::CheckFail(why, "torso_tilt_max_rad: must be in [0, 0.5]");
  if (!(min_range_m >= 0 && max_range_m > min_range_m)) return vision::CheckFail(why, "min_range_m/max_range_m: need 0 <= min < max");
  if (!(margin_px >= 0 && margin_px <= 100)) return vision::CheckFail(why, "margin_px: must be in [0, 100]");
  return true;
}

std::vector<CorrespondenceSample> MakeSyntheticSamples(const vision::CameraModel& camera,
                                                       const vision::RobotDescription& robot,
                                                       const SyntheticSampleOptions& o) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<CorrespondenceSample> out;
  for (int k = 0; k < o.count; ++k) {
    const int pose = k % o.head_poses;
    const double f = o.head_poses > 1 ? static_cast<double>(pose) / (o.head_poses - 1) : 0.5;
    // Yaw sweeps left to right; pitch alternates between low and high so both vary together.
    const double yaw = -o.head_yaw_max_rad + 2.0 * o.head_yaw_max_rad * f;
    const double pitch = o.head_pitch_min_rad +
                         (o.head_pitch_max_rad - o.head_pitch_min_rad) * (pose % 2 ? 1.0 - 0.5 * f : 0.5 * f + 0.25);
    CorrespondenceSample s;
    s.head_yaw_rad = yaw;
    s.head_pitch_rad = pitch;
    for (int attempt = 0; attempt < 10000; ++attempt) {
      const double roll = o.torso_tilt_max_rad * (2.0 * unit(rng) - 1.0);
      const double tilt = o.torso_tilt_max_rad * (2.0 * unit(rng) - 1.0);
      s.ego_from_torso = vision::EgoFromTorso(roll, tilt, robot.torso_height_m);
      const Eigen::Isometry3d ego_from_camera =
          vision::EgoFromCamera(s.ego_from_torso, o.true_offset, vision::TorsoFromCamera(robot, yaw, pitch));
      const Eigen::Vector2d pixel(o.margin_px + unit(rng) * (camera.width() - 1 - 2 * o.margin_px),
                                  o.margin_px + unit(rng) * (camera.height() - 1 - 2 * o.margin_px));
      const vision::UndistortResult n = camera.Undistort(pixel);
      if (!n.ok()) continue;
      const Eigen::Vector3d ray = ego_from_camera.linear() * Eigen::Vector3d(n.normalized.x(), n.normalized.y(), 1.0);
      const Eigen::Vector3d origin = ego_from_camera.translation();
      if (ray.z() >= -1e-9) continue;  // at or above the horizon
      const Eigen::Vector3d ground = origin - origin.z() / ray.z() * ray;
      const double range = ground.head<2>().norm();
      if (range < o.min_range_m || range > o.max_range_m) continue;
      s.field_in_ego = ground.head<2>();
      s.pixel = pixel + o.pixel_noise_px * Eigen::Vector2d(noise(rng), noise(rng));
      if (k < o.outliers) {
        const double angle = 2.0 * M_PI * unit(rng);
        s.pixel = pixel + o.outlier_px * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        // keep the mis-click inside the image (a click is always on the image)
        s.pixel =
            s.pixel.cwiseMax(Eigen::Vector2d(0, 0)).cwiseMin(Eigen::Vector2d(camera.width() - 1, camera.height() - 1));
      }
      break;
    }
    s.name = "sample " + std::to_string(k) + (k < o.outliers ? " (mis-click)" : "");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace sv::calibration
