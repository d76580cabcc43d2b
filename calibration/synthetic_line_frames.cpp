#include "calibration/synthetic_line_frames.h"

#include <cmath>
#include <optional>
#include <random>

#include "calibration/synthetic_samples.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {

vision::KinematicOffset SyntheticLineOptions::DefaultLineTrueOffset() {
  return SyntheticSampleOptions::DefaultTrueOffset();
}

std::vector<vision::FieldPose> SyntheticLineOptions::DefaultRobotPoses() {
  return {{-2.0, 0.5, 0.3}, {1.0, -1.0, 2.5}, {3.0, 1.5, -0.8}, {-3.5, -2.0, 0.1}, {0.5, 0.2, 1.57}, {2.0, 2.2, -2.6}};
}

bool SyntheticLineOptions::Check(std::string* why) const {
  if (!field.Check(why)) return false;
  if (robot_poses.empty()) return vision::CheckFail(why, "robot_poses: at least one");
  if (!(head_yaw_max_rad >= 0 && head_yaw_max_rad <= M_PI)) return vision::CheckFail(why, "head_yaw_max_rad: must be in [0, pi]");
  if (!(head_pitch_min_rad >= -M_PI / 2 && head_pitch_max_rad <= M_PI / 2 && head_pitch_min_rad <= head_pitch_max_rad))
    return vision::CheckFail(why, "head_pitch_min_rad/head_pitch_max_rad: must be ordered within [-pi/2, pi/2]");
  if (!(chunk_px >= 5 && chunk_px <= 1000)) return vision::CheckFail(why, "chunk_px: must be in [5, 1000]");
  if (!(endpoint_noise_px >= 0 && endpoint_noise_px <= 20)) return vision::CheckFail(why, "endpoint_noise_px: must be in [0, 20]");
  if (!(outlier_fraction >= 0 && outlier_fraction <= 5)) return vision::CheckFail(why, "outlier_fraction: must be in [0, 5]");
  if (!(max_range_m > 0 && max_range_m <= 50)) return vision::CheckFail(why, "max_range_m: must be in (0, 50]");
  return true;
}

std::vector<LineFrame> MakeSyntheticLineFrames(const vision::CameraModel& camera, const vision::RobotDescription& robot,
                                               const SyntheticLineOptions& o) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // Polylines in the field frame: the straight lines, then the circle.
  std::vector<std::vector<Eigen::Vector2d>> curves;
  for (const vision::FieldSegment& l : vision::FieldLines(o.field)) {
    std::vector<Eigen::Vector2d> c;
    const int n = std::max(2, static_cast<int>(l.length() / 0.02) + 1);
    for (int i = 0; i < n; ++i) c.push_back(l.a + (l.b - l.a) * (static_cast<double>(i) / (n - 1)));
    curves.push_back(std::move(c));
  }
  if (o.centre_circle) {
    const double radius = vision::CentreCircleRadius(o.field);
    std::vector<Eigen::Vector2d> c;
    const int n = static_cast<int>(2 * M_PI * radius / 0.02);
    for (int i = 0; i <= n; ++i)
      c.emplace_back(radius * std::cos(2 * M_PI * i / n), radius * std::sin(2 * M_PI * i / n));
    curves.push_back(std::move(c));
  }

  std::vector<LineFrame> frames;
  const size_t count = o.robot_poses.size();
  for (size_t k = 0; k < count; ++k) {
    LineFrame frame;
    frame.name = "frame " + std::to_string(k);
    frame.robot_pose = o.robot_poses[k];
    const double f = count > 1 ? static_cast<double>(k) / static_cast<double>(count - 1) : 0.5;
    const double yaw = -o.head_yaw_max_rad + 2.0 * o.head_yaw_max_rad * f;
    const double pitch = k % 2 ? o.head_pitch_max_rad : o.head_pitch_min_rad;
    frame.ego_from_torso =
        vision::EgoFromTorso(0.02 * (2.0 * unit(rng) - 1.0), 0.02 * (2.0 * unit(rng) - 1.0), robot.torso_height_m);
    frame.torso_from_camera = vision::TorsoFromCamera(robot, yaw, pitch);
    const Eigen::Isometry3d camera_from_field =
        (frame.robot_pose.FieldFromEgo3d() *
         vision::EgoFromCamera(frame.ego_from_torso, o.true_offset, frame.torso_from_camera))
            .inverse();
    const Eigen::Isometry2d ego_from_field = frame.robot_pose.FieldFromEgo().inverse();
    int true_segments = 0;
    for (const auto& curve : curves) {
      // The visible run being cut: its chunk's first pixel, and the last pixel seen.
      bool in_run = false;
      Eigen::Vector2d start(0, 0), last(0, 0);
      double arc = 0.0;
      auto emit = [&] {
        if (!in_run || (last - start).norm() <= 0.5 * o.chunk_px) return;
        ImageSegment s;
        s.a_px = start + o.endpoint_noise_px * Eigen::Vector2d(noise(rng), noise(rng));
        s.b_px = last + o.endpoint_noise_px * Eigen::Vector2d(noise(rng), noise(rng));
        frame.segments.push_back(s);
        ++true_segments;
      };
      for (const Eigen::Vector2d& p : curve) {
        std::optional<Eigen::Vector2d> px;
        if ((ego_from_field * p).norm() <= o.max_range_m)
          px = camera.Project(camera_from_field * Eigen::Vector3d(p.x(), p.y(), 0.0));
        if (!px || !camera.InImage(*px, 1.0)) {  // the visible run ends
          emit();
          in_run = false;
          continue;
        }
        if (!in_run) {
          in_run = true;
          start = last = *px;
          arc = 0.0;
          continue;
        }
        arc += (*px - last).norm();
        last = *px;
        if (arc >= o.chunk_px) {
          emit();
          start = last;
          arc = 0.0;
        }
      }
      emit();
    }
    // False detections: short random segments below the image's upper third.
    const int outliers = static_cast<int>(std::round(o.outlier_fraction * true_segments));
    for (int i = 0; i < outliers; ++i) {
      const Eigen::Vector2d a(unit(rng) * (camera.width() - 1), (0.33 + 0.67 * unit(rng)) * (camera.height() - 1));
      const double angle = 2 * M_PI * unit(rng), length = 20.0 + 40.0 * unit(rng);
      Eigen::Vector2d b = a + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      b = b.cwiseMax(Eigen::Vector2d(0, 0)).cwiseMin(Eigen::Vector2d(camera.width() - 1, camera.height() - 1));
      frame.segments.push_back({a, b});
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace sv::calibration
