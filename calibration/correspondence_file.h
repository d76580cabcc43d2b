#pragma once
// The correspondence file of kinematic calibration (docs/formats.md, "Correspondence file"): the
// camera file it refers to, optionally the robot config, and the clicked samples.
//
// JSON, not OpenCV YAML: a sample set is a list of records with nested matrices, which JSON says
// plainly and FileStorage YAML does not (its sequences of mappings and !!opencv-matrix tags are
// awkward to write by hand or from Python, and PyYAML cannot read them); the GUI, scripts and the
// recording's metadata.jsonl (which stores T_ego_torso as 16 numbers the same way) all speak it.
// Unknown keys are errors; every error names the file and the field ("f.json: samples[3].pixel:
// expected [u, v]").
//
//   {"format": "soccer-vision-correspondences", "version": 1,
//    "camera": "camera.yaml",            relative to the correspondence file's folder, or absolute
//    "robot": "robot.yaml",              optional; default: the built-in robot, zero offset
//    "samples": [
//      {"name": "corner",                optional
//       "T_ego_torso": [16 numbers, row-major] or [[4], [4], [4], [4]],
//       "head_yaw": 0.1, "head_pitch": 0.5,     rad; or instead
//       "T_torso_camera": [...],                the nominal torso->camera transform, no offset
//       "pixel": [u, v],                 distorted image, px
//       "field": [x, y]},                ego frame on the ground, m
//      ...]}
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration/kinematic_sample.h"
#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/geometry/robot_config.h"

namespace sv::calibration {

struct CorrespondenceSample {
  std::string name;  // optional ("" -> "sample N" when reported)
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  std::optional<double> head_yaw_rad, head_pitch_rad;  // both, or else torso_from_camera
  std::optional<Eigen::Isometry3d> torso_from_camera;
  Eigen::Vector2d pixel{0, 0};         // px, distorted
  Eigen::Vector2d field_in_ego{0, 0};  // m, ego frame, on the ground
};

struct CorrespondenceSet {
  std::filesystem::path camera;                // as written: relative to the file's folder, or absolute
  std::optional<std::filesystem::path> robot;  // likewise
  std::vector<CorrespondenceSample> samples;
};

vision::Result<CorrespondenceSet> ParseCorrespondences(const std::string& text, const std::string& name);
vision::Result<CorrespondenceSet> ReadCorrespondenceFile(const std::filesystem::path& path);
std::string FormatCorrespondences(const CorrespondenceSet& set);
vision::Status WriteCorrespondenceFile(const std::filesystem::path& path, const CorrespondenceSet& set);

// Samples for the solver: T_torso_camera from the head angles through the robot's description
// (vision::TorsoFromCamera) where not given directly; names default to "sample N".
std::vector<KinematicSample> ToKinematicSamples(const std::vector<CorrespondenceSample>& samples,
                                                const vision::RobotDescription& robot);

// A correspondence file with what it refers to, loaded: the camera, the robot config (default when
// the file names none), and the solver's samples. Paths are resolved against the file's folder.
struct KinematicProblem {
  vision::CameraModel camera;
  std::filesystem::path camera_path;
  vision::RobotConfig robot;
  std::optional<std::filesystem::path> robot_path;
  std::vector<KinematicSample> samples;
};
vision::Result<KinematicProblem> LoadKinematicProblem(const std::filesystem::path& correspondence_file);

}  // namespace sv::calibration
