#pragma once
// Shared by the Kinematics panel's tests: a recording rendered by `soccer-vision-cli synth --robot`
// with a robot whose torso-camera offset is off by about 2 cm and 2 degrees (made once per test
// run), a zero-offset robot config to start from, and where the field's features truly are in a
// frame (the frame's recorded pose is the true one: the renderer used the offset).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/geometry/field_features.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/recording.h"

namespace sv::test {

inline constexpr double kDeg = M_PI / 180.0;

struct KinematicsScene {
  std::filesystem::path folder;   // the recording
  std::filesystem::path nominal;  // robot config with the same description and zero offsets
  vision::RobotConfig truth;      // what it was rendered with
  std::optional<vision::Recording> recording;
  const vision::Recording& rec() const { return *recording; }
};

// Rendered on first use; removed when the test program ends.
inline const KinematicsScene& OffsetRecording() {
  static ScratchDir dir;
  static KinematicsScene scene = [] {
    KinematicsScene s;
    s.truth.offset.translation_m = {0.02, -0.015, 0.01};
    s.truth.offset.rotation_rad = {0.02, -0.035, 0.025};  // 1.15, -2.0, 1.43 deg
    EXPECT_TRUE(vision::WriteRobotConfig(dir / "true_robot.yaml", s.truth).ok());
    s.nominal = dir / "nominal.yaml";
    EXPECT_TRUE(vision::WriteRobotConfig(s.nominal, vision::RobotConfig{}).ok());
    s.folder = dir / "rec";
    const CliRun synth = RunCli({"synth", "--out", s.folder.string(), "--frames", "40", "--seed", "5", "--lighting", "normal",
                                 "--robot", (dir / "true_robot.yaml").string()});
    EXPECT_EQ(synth.exit_code, 0) << synth.err;
    auto rec = vision::ReadRecording(s.folder);
    EXPECT_TRUE(rec.ok()) << rec.error();
    if (rec) s.recording = rec.value();
    else ADD_FAILURE() << "no test recording";
    return s;
  }();
  return scene;
}

struct VisibleFeature {
  vision::FieldFeature feature;
  Eigen::Vector2d pixel{0, 0};  // where it truly is in the frame
  double distance_m = 0;        // from the robot
};

// The features of the default field that frame `i` shows at least margin_px inside the image and
// within max_distance_m, nearest first.
inline std::vector<VisibleFeature> VisibleFeatures(const vision::Recording& rec, size_t i, double margin_px = 25.0,
                                                   double max_distance_m = 5.0) {
  std::vector<VisibleFeature> out;
  const vision::RecordedFrame& f = rec.frames[i];
  if (!f.robot_pose) return out;
  const Eigen::Isometry3d camera_from_ego = f.ego_from_camera.inverse();
  for (const vision::FieldFeature& feature : vision::FieldFeatures(vision::FieldDimensions{})) {
    const Eigen::Vector2d ego = f.robot_pose->FieldFromEgo().inverse() * feature.position_m;
    const auto px = rec.camera.Project(camera_from_ego * Eigen::Vector3d(ego.x(), ego.y(), 0.0));
    if (!px || !rec.camera.InImage(*px, margin_px) || ego.norm() > max_distance_m) continue;
    out.push_back({feature, *px, ego.norm()});
  }
  std::sort(out.begin(), out.end(), [](const VisibleFeature& a, const VisibleFeature& b) { return a.distance_m < b.distance_m; });
  return out;
}

// Three frames with different head poses (pairwise more than min_apart_rad apart in yaw and pitch)
// that show at least min_features features each, those with the most first.
inline std::vector<size_t> ThreeFrames(const vision::Recording& rec, size_t min_features = 4, double min_apart_rad = 0.15) {
  std::vector<size_t> order(rec.frames.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return VisibleFeatures(rec, a).size() > VisibleFeatures(rec, b).size(); });
  std::vector<size_t> picked;
  for (const size_t i : order) {
    if (VisibleFeatures(rec, i).size() < min_features || !rec.frames[i].kinematics) continue;
    bool apart = true;
    for (const size_t j : picked) {
      const auto& a = *rec.frames[i].kinematics;
      const auto& b = *rec.frames[j].kinematics;
      apart = apart && std::hypot(a.head_yaw_rad - b.head_yaw_rad, a.head_pitch_rad - b.head_pitch_rad) > min_apart_rad;
    }
    if (apart) picked.push_back(i);
    if (picked.size() == 3) break;
  }
  return picked;
}

struct OffsetErrors {
  double translation_m = 0;  // |t - t_true|
  double rotation_deg = 0;   // largest of the three angle errors
};
inline OffsetErrors ErrorsOf(const vision::KinematicOffset& o, const vision::KinematicOffset& truth) {
  return {(o.translation_m - truth.translation_m).norm(), (o.rotation_rad - truth.rotation_rad).cwiseAbs().maxCoeff() / kDeg};
}

}  // namespace sv::test
