#include "calibration/correspondence_file.h"

#include <cmath>
#include <set>

#include "vision/camera/camera_file.h"
#include "vision/core/atomic_file.h"
#include "vision/core/json.h"
#include "vision/core/yaml_io.h"

namespace sv::calibration {
namespace {

using vision::Error;
using vision::Json;

constexpr const char* kFormat = "soccer-vision-correspondences";

// Collects the first problem, "<file>: <where>: <what>".
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void Fail(const std::string& where, const std::string& what) {
    if (!first_) first_ = file_ + ": " + where + ": " + what;
  }
  bool ok() const { return !first_; }
  const std::string& message() const { return *first_; }

 private:
  std::string file_;
  std::optional<std::string> first_;
};

// A key from the file as the error shows it: escaped as JSON writes it, without the quotes (a
// JSON "\n" in a key is a line break; shown escaped, the message stays one line).
std::string Shown(const std::string& key) {
  const std::string quoted = Json(key).Dump();
  return quoted.substr(1, quoted.size() - 2);
}

void CheckKeys(const Json& object, const std::set<std::string>& known, const std::string& where, Problems& p) {
  for (const auto& [key, value] : object.as_object())
    if (!known.count(key)) p.Fail(where.empty() ? Shown(key) : where + "." + Shown(key), "unknown key");
}

std::optional<double> Number(const Json& j, const std::string& where, Problems& p) {
  if (!j.is_number() || !std::isfinite(j.as_number())) {
    p.Fail(where, "expected a number");
    return std::nullopt;
  }
  return j.as_number();
}

std::optional<Eigen::Vector2d> Vector2(const Json* j, const std::string& where, const char* form, Problems& p) {
  if (!j) {
    p.Fail(where, "missing (required)");
    return std::nullopt;
  }
  if (!j->is_array() || j->as_array().size() != 2 || !j->as_array()[0].is_number() || !j->as_array()[1].is_number() ||
      !std::isfinite(j->as_array()[0].as_number()) || !std::isfinite(j->as_array()[1].as_number())) {
    p.Fail(where, std::string("expected ") + form + " (2 numbers)");
    return std::nullopt;
  }
  return Eigen::Vector2d(j->as_array()[0].as_number(), j->as_array()[1].as_number());
}

// 16 numbers row-major, or 4 rows of 4; must be a rigid transform.
std::optional<Eigen::Isometry3d> Transform(const Json& j, const std::string& where, Problems& p) {
  std::vector<double> v;
  bool shape_ok = j.is_array();
  if (shape_ok && j.as_array().size() == 16) {
    for (const Json& x : j.as_array()) {
      if (!x.is_number())
        shape_ok = false;
      else
        v.push_back(x.as_number());
    }
  } else if (shape_ok && j.as_array().size() == 4) {
    for (const Json& row : j.as_array()) {
      if (!row.is_array() || row.as_array().size() != 4) {
        shape_ok = false;
        break;
      }
      for (const Json& x : row.as_array()) {
        if (!x.is_number())
          shape_ok = false;
        else
          v.push_back(x.as_number());
      }
    }
  } else {
    shape_ok = false;
  }
  if (!shape_ok || v.size() != 16) {
    p.Fail(where, "expected a 4x4 transform (16 numbers row-major, or 4 rows of 4)");
    return std::nullopt;
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * static_cast<size_t>(r) + static_cast<size_t>(c)];
  if (!m.allFinite()) {
    p.Fail(where, "contains a value that is not a finite number");
    return std::nullopt;
  }
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    p.Fail(where, "the last row must be [0, 0, 0, 1]");
    return std::nullopt;
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || r.determinant() < 0.0) {
    p.Fail(where, "not a rigid transform (the rotation part is not orthonormal with determinant 1)");
    return std::nullopt;
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.matrix() = m;
  return t;
}

std::optional<std::string> Text(const Json* j, const std::string& where, Problems& p) {
  if (!j) return std::nullopt;
  if (!j->is_string() || j->as_string().empty()) {
    p.Fail(where, "expected a non-empty string");
    return std::nullopt;
  }
  return j->as_string();
}

Json TransformJson(const Eigen::Isometry3d& t) {
  Json a = Json::MakeArray();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.Push(t.matrix()(r, c));
  return a;
}

}  // namespace

vision::Result<CorrespondenceSet> ParseCorrespondences(const std::string& text, const std::string& name) {
  auto parsed = Json::Parse(text);
  if (!parsed) return Error{name + ": not valid JSON: " + parsed.error()};
  const Json& root = parsed.value();
  if (!root.is_object()) return Error{name + ": expected a JSON object at the top"};
  Problems p(name);
  CheckKeys(root, {"format", "version", "camera", "robot", "samples"}, "", p);
  if (const Json* f = root.Find("format"); f && !(f->is_string() && f->as_string() == kFormat))
    p.Fail("format", std::string("expected \"") + kFormat + "\"");
  if (const Json* v = root.Find("version"); v && !(v->is_number() && v->as_number() == 1.0))
    p.Fail("version", "only version 1 is known");
  CorrespondenceSet set;
  if (const Json* c = root.Find("camera"); !c)
    p.Fail("camera", "missing (required)");
  else if (auto s = Text(c, "camera", p))
    set.camera = *s;
  if (auto s = Text(root.Find("robot"), "robot", p)) set.robot = std::filesystem::path(*s);
  const Json* samples = root.Find("samples");
  if (!samples)
    p.Fail("samples", "missing (required)");
  else if (!samples->is_array())
    p.Fail("samples", "expected an array of samples");
  if (!p.ok()) return Error{p.message()};

  const Json::Array& list = samples->as_array();
  for (size_t i = 0; i < list.size() && p.ok(); ++i) {
    const std::string where = "samples[" + std::to_string(i) + "]";
    const Json& s = list[i];
    if (!s.is_object()) {
      p.Fail(where, "expected an object");
      break;
    }
    CheckKeys(s, {"name", "T_ego_torso", "head_yaw", "head_pitch", "T_torso_camera", "pixel", "field"}, where, p);
    CorrespondenceSample out;
    if (auto n = Text(s.Find("name"), where + ".name", p)) out.name = *n;
    if (const Json* t = s.Find("T_ego_torso"); !t)
      p.Fail(where + ".T_ego_torso", "missing (required)");
    else if (auto m = Transform(*t, where + ".T_ego_torso", p))
      out.ego_from_torso = *m;
    const Json* yaw = s.Find("head_yaw");
    const Json* pitch = s.Find("head_pitch");
    const Json* tc = s.Find("T_torso_camera");
    if (tc && (yaw || pitch)) {
      p.Fail(where, "give either head_yaw and head_pitch or T_torso_camera, not both");
    } else if (tc) {
      out.torso_from_camera = Transform(*tc, where + ".T_torso_camera", p);
    } else if (yaw && pitch) {
      out.head_yaw_rad = Number(*yaw, where + ".head_yaw", p);
      out.head_pitch_rad = Number(*pitch, where + ".head_pitch", p);
      if (p.ok() && std::abs(*out.head_yaw_rad) > M_PI) p.Fail(where + ".head_yaw", "must be in [-pi, pi] rad");
      if (p.ok() && std::abs(*out.head_pitch_rad) > M_PI) p.Fail(where + ".head_pitch", "must be in [-pi, pi] rad");
    } else {
      if (yaw)
        p.Fail(where + ".head_pitch", "missing (head_yaw needs head_pitch)");
      else if (pitch)
        p.Fail(where + ".head_yaw", "missing (head_pitch needs head_yaw)");
      else
        p.Fail(where, "no camera kinematics: give head_yaw and head_pitch, or T_torso_camera");
    }
    if (auto v = Vector2(s.Find("pixel"), where + ".pixel", "[u, v]", p)) out.pixel = *v;
    if (auto v = Vector2(s.Find("field"), where + ".field", "[x, y]", p)) out.field_in_ego = *v;
    set.samples.push_back(std::move(out));
  }
  if (!p.ok()) return Error{p.message()};
  return set;
}

vision::Result<CorrespondenceSet> ReadCorrespondenceFile(const std::filesystem::path& path) {
  auto text = vision::ReadWholeFile(path);
  if (!text) return text.failure();
  return ParseCorrespondences(text.value(), path.string());
}

std::string FormatCorrespondences(const CorrespondenceSet& set) {
  // One sample per line: readable, and diffs show which clicks changed.
  std::string text = "{\"format\": " + Json(kFormat).Dump() +
                     ", \"version\": 1,\n \"camera\": " + Json(set.camera.string()).Dump() + ",\n";
  if (set.robot) text += " \"robot\": " + Json(set.robot->string()).Dump() + ",\n";
  text += " \"samples\": [";
  for (size_t i = 0; i < set.samples.size(); ++i) {
    const CorrespondenceSample& s = set.samples[i];
    Json j = Json::MakeObject();
    if (!s.name.empty()) j.Set("name", s.name);
    j.Set("T_ego_torso", TransformJson(s.ego_from_torso));
    if (s.torso_from_camera) {
      j.Set("T_torso_camera", TransformJson(*s.torso_from_camera));
    } else {
      j.Set("head_yaw", s.head_yaw_rad.value_or(0.0));
      j.Set("head_pitch", s.head_pitch_rad.value_or(0.0));
    }
    j.Set("pixel", Json(Json::Array{s.pixel.x(), s.pixel.y()}));
    j.Set("field", Json(Json::Array{s.field_in_ego.x(), s.field_in_ego.y()}));
    text += (i ? ",\n  " : "\n  ") + j.Dump();
  }
  text += set.samples.empty() ? "]}\n" : "\n ]}\n";
  return text;
}

vision::Status WriteCorrespondenceFile(const std::filesystem::path& path, const CorrespondenceSet& set) {
  return vision::WriteFileAtomically(path, FormatCorrespondences(set));
}

std::vector<KinematicSample> ToKinematicSamples(const std::vector<CorrespondenceSample>& samples,
                                                const vision::RobotDescription& robot) {
  std::vector<KinematicSample> out;
  for (size_t i = 0; i < samples.size(); ++i) {
    const CorrespondenceSample& s = samples[i];
    KinematicSample k;
    k.name = s.name.empty() ? "sample " + std::to_string(i) : s.name;
    k.ego_from_torso = s.ego_from_torso;
    k.torso_from_camera = s.torso_from_camera ? *s.torso_from_camera
                                              : vision::TorsoFromCamera(robot, s.head_yaw_rad.value_or(0.0),
                                                                        s.head_pitch_rad.value_or(0.0));
    k.pixel = s.pixel;
    k.ground_in_ego = s.field_in_ego;
    out.push_back(std::move(k));
  }
  return out;
}

vision::Result<KinematicProblem> LoadKinematicProblem(const std::filesystem::path& file) {
  auto set = ReadCorrespondenceFile(file);
  if (!set) return set.failure();
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  auto resolve = [&](const std::filesystem::path& p) { return p.is_absolute() ? p : base / p; };
  const std::filesystem::path camera_path = resolve(set->camera);
  auto camera = vision::ReadCameraFile(camera_path);
  if (!camera) return Error{file.string() + ": camera: " + camera.error()};
  vision::RobotConfig robot;
  std::optional<std::filesystem::path> robot_path;
  if (set->robot) {
    robot_path = resolve(*set->robot);
    auto r = vision::ReadRobotConfig(*robot_path);
    if (!r) return Error{file.string() + ": robot: " + r.error()};
    robot = r.value();
  }
  std::vector<KinematicSample> samples = ToKinematicSamples(set->samples, robot.description);
  return KinematicProblem{camera->camera, camera_path, robot, robot_path, std::move(samples)};
}

}  // namespace sv::calibration
