#include "vision/geometry/robot_config.h"

#include <algorithm>
#include <sstream>

#include "vision/core/atomic_file.h"
#include "vision/core/yaml_io.h"

namespace sv::vision {
namespace {

void GetVector3(YamlReader& r, const std::string& key, Eigen::Vector3d& v) {
  std::vector<double> d;
  if (!r.Has(key)) return r.Get(key, d);
  r.Get(key, d, {3});
  if (d.size() == 3) v = Eigen::Vector3d(d[0], d[1], d[2]);
}

std::string Vector3(const Eigen::Vector3d& v) {
  return "[" + FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
}

}  // namespace

Result<RobotConfig> ReadRobotConfig(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return text.failure();
  return ParseRobotConfig(text.value(), path.string());
}

Result<RobotConfig> ParseRobotConfig(const std::string& text, const std::string& name) {
  auto doc = YamlDocument::Parse(text, name);
  if (!doc) return doc.failure();
  YamlReader r(doc->root(), name);
  RobotConfig c;
  RobotDescription& d = c.description;
  r.Get("robot_name", d.name);
  // Written back between double quotes as it is (FormatRobotConfig): a quote or backslash in it
  // would make the saved file unreadable.
  if (std::any_of(d.name.begin(), d.name.end(), [](unsigned char ch) { return ch == '"' || ch == '\\' || ch < 0x20; }))
    r.Fail("robot_name", "must not contain quotes, backslashes or control characters");
  r.Get("torso_height_m", d.torso_height_m, 1e-3, 2.0);
  GetVector3(r, "neck_in_torso_m", d.neck_in_torso_m);
  GetVector3(r, "head_pitch_in_neck_m", d.head_pitch_in_neck_m);
  GetVector3(r, "camera_in_head_m", d.camera_in_head_m);
  r.Get("camera_mount_pitch_rad", d.camera_mount_pitch_rad, -M_PI / 2, M_PI / 2);
  r.Get("head_yaw_limit_rad", d.head_yaw_limit_rad, 1e-3, M_PI);
  r.Get("head_pitch_min_rad", d.head_pitch_min_rad, -M_PI, M_PI);
  r.Get("head_pitch_max_rad", d.head_pitch_max_rad, -M_PI, M_PI);
  GetVector3(r, "offset_translation_m", c.offset.translation_m);
  GetVector3(r, "offset_rotation_rad", c.offset.rotation_rad);
  if (Status s = r.Finish(); !s) return s.failure();
  std::string why;
  if (!d.Check(&why)) return Error{name + ": " + why};
  if (c.offset.translation_m.norm() > 0.5) return Error{name + ": offset_translation_m: larger than 0.5 m, not an offset"};
  if (c.offset.rotation_rad.cwiseAbs().maxCoeff() > M_PI / 4)
    return Error{name + ": offset_rotation_rad: larger than 45 deg, not an offset"};
  return c;
}

std::string FormatRobotConfig(const RobotConfig& c) {
  const RobotDescription& d = c.description;
  std::ostringstream s;
  s << "%YAML:1.0\n---\n";
  s << "robot_name: \"" << d.name << "\"\n";
  s << "torso_height_m: " << FormatDouble(d.torso_height_m) << "\n";
  s << "neck_in_torso_m: " << Vector3(d.neck_in_torso_m) << "\n";
  s << "head_pitch_in_neck_m: " << Vector3(d.head_pitch_in_neck_m) << "\n";
  s << "camera_in_head_m: " << Vector3(d.camera_in_head_m) << "\n";
  s << "camera_mount_pitch_rad: " << FormatDouble(d.camera_mount_pitch_rad) << "\n";
  s << "head_yaw_limit_rad: " << FormatDouble(d.head_yaw_limit_rad) << "\n";
  s << "head_pitch_min_rad: " << FormatDouble(d.head_pitch_min_rad) << "\n";
  s << "head_pitch_max_rad: " << FormatDouble(d.head_pitch_max_rad) << "\n";
  s << "# Torso-camera offset found by kinematic calibration (rotation: roll, pitch, yaw; Rz*Ry*Rx).\n";
  s << "offset_translation_m: " << Vector3(c.offset.translation_m) << "\n";
  s << "offset_rotation_rad: " << Vector3(c.offset.rotation_rad) << "\n";
  return s.str();
}

Status WriteRobotConfig(const std::filesystem::path& path, const RobotConfig& config) {
  return WriteFileAtomically(path, FormatRobotConfig(config));
}

}  // namespace sv::vision
