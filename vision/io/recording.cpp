#include "vision/io/recording.h"

#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include "vision/camera/camera_file.h"
#include "vision/core/atomic_file.h"
#include "vision/core/json_reader.h"
#include "vision/core/whole_number.h"
#include "vision/io/image_file.h"

namespace sv::vision {
namespace {

Json KinematicsToJson(const KinematicState& k) {
  Json j = Json::MakeObject();
  j.Set("torso_roll_rad", k.torso_roll_rad);
  j.Set("torso_pitch_rad", k.torso_pitch_rad);
  j.Set("torso_height_m", k.torso_height_m);
  j.Set("head_yaw_rad", k.head_yaw_rad);
  j.Set("head_pitch_rad", k.head_pitch_rad);
  return j;
}

Result<double> NumberAt(const Json& o, const std::string& key, const std::string& where) {
  const Json* j = o.Find(key);
  if (!j || !j->is_number()) return Error{where + key + ": expected a number"};
  return j->as_number();
}

}  // namespace

std::string FrameStem(int64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(index));
  return buf;
}

Json MatrixToJson(const Eigen::Isometry3d& t) {
  Json a = Json::MakeArray();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.Push(t.matrix()(r, c));
  return a;
}

Result<Eigen::Isometry3d> IsometryFromJson(const Json* j, const std::string& where) {
  if (!j || !j->is_array() || j->as_array().size() != 16) return Error{where + ": expected 16 numbers (a row-major 4x4 matrix)"};
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) {
    const Json& v = j->as_array()[static_cast<size_t>(i)];
    if (!v.is_number()) return Error{where + ": expected 16 numbers (a row-major 4x4 matrix)"};
    m(i / 4, i % 4) = v.as_number();
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || std::abs(r.determinant() - 1.0) > 1e-6 ||
      (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    return Error{where + ": not a rigid transform (rotation part not orthonormal, or last row not 0 0 0 1)"};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.matrix() = m;
  return t;
}

Json ToJson(const RecordedFrame& f) {
  Json j = Json::MakeObject();
  j.Set("index", f.index);
  j.Set("file", f.file);
  j.Set("stamp_s", f.stamp_s);
  j.Set("lighting", f.lighting);
  j.Set("motion_blur", f.motion_blur);
  if (f.robot_pose) {
    Json p = Json::MakeObject();
    p.Set("x_m", f.robot_pose->x_m);
    p.Set("y_m", f.robot_pose->y_m);
    p.Set("theta_rad", f.robot_pose->theta_rad);
    j.Set("robot_pose", p);
  }
  if (f.kinematics) j.Set("kinematics", KinematicsToJson(*f.kinematics));
  j.Set("T_ego_torso", MatrixToJson(f.ego_from_torso));
  j.Set("T_ego_camera", MatrixToJson(f.ego_from_camera));
  return j;
}

Result<RecordedFrame> RecordedFrameFromJson(const Json& j) {
  if (!j.is_object()) return Error{"expected a JSON object"};
  RecordedFrame f;
  auto index = NumberAt(j, "index", "");
  if (!index) return index.failure();
  if (!IsWholeNumberIn(index.value(), 0, kMaxExactInteger)) return Error{"index: expected an integer in [0, 2^53]"};
  f.index = static_cast<int64_t>(index.value());
  const Json* file = j.Find("file");
  if (!file || !file->is_string() || file->as_string().empty()) return Error{"file: expected the frame's file name"};
  f.file = file->as_string();
  if (f.file.find("..") != std::string::npos || (!f.file.empty() && f.file[0] == '/'))
    return Error{"file: must be a path inside the recording folder"};
  auto stamp = NumberAt(j, "stamp_s", "");
  if (!stamp) return stamp.failure();
  f.stamp_s = stamp.value();
  if (const Json* l = j.Find("lighting"); l && l->is_string()) f.lighting = l->as_string();
  if (const Json* b = j.Find("motion_blur"); b && b->is_bool()) f.motion_blur = b->as_bool();
  if (const Json* p = j.Find("robot_pose"); p && !p->is_null()) {
    if (!p->is_object()) return Error{"robot_pose: expected an object"};
    FieldPose pose;
    auto x = NumberAt(*p, "x_m", "robot_pose."), y = NumberAt(*p, "y_m", "robot_pose."), t = NumberAt(*p, "theta_rad", "robot_pose.");
    if (!x) return x.failure();
    if (!y) return y.failure();
    if (!t) return t.failure();
    pose.x_m = x.value();
    pose.y_m = y.value();
    pose.theta_rad = t.value();
    f.robot_pose = pose;
  }
  if (const Json* k = j.Find("kinematics"); k && !k->is_null()) {
    if (!k->is_object()) return Error{"kinematics: expected an object"};
    KinematicState s;
    for (auto [key, dst] : {std::pair<const char*, double*>{"torso_roll_rad", &s.torso_roll_rad},
                            {"torso_pitch_rad", &s.torso_pitch_rad}, {"torso_height_m", &s.torso_height_m},
                            {"head_yaw_rad", &s.head_yaw_rad}, {"head_pitch_rad", &s.head_pitch_rad}}) {
      auto v = NumberAt(*k, key, "kinematics.");
      if (!v) return v.failure();
      *dst = v.value();
    }
    f.kinematics = s;
  }
  auto torso = IsometryFromJson(j.Find("T_ego_torso"), "T_ego_torso");
  if (!torso) return torso.failure();
  f.ego_from_torso = torso.value();
  auto cam = IsometryFromJson(j.Find("T_ego_camera"), "T_ego_camera");
  if (!cam) return cam.failure();
  f.ego_from_camera = cam.value();
  return f;
}

bool IsRecordingFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  return std::filesystem::is_regular_file(folder / "recording.json", ec);
}

Result<Recording> ReadRecording(const std::filesystem::path& folder) {
  const std::string name = folder.string();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return Error{name + ": no such recording folder"};
  if (!IsRecordingFolder(folder)) return Error{name + ": not a recording (no recording.json)"};
  auto header_text = ReadWholeFile(folder / "recording.json");
  if (!header_text) return header_text.failure();
  auto header = Json::Parse(header_text.value());
  if (!header) return Error{(folder / "recording.json").string() + ": " + header.error()};
  const Json* fmt = header->Find("format");
  if (!fmt || !fmt->is_string() || fmt->as_string() != kRecordingFormat)
    return Error{(folder / "recording.json").string() + ": format: expected \"" + kRecordingFormat + "\""};
  const Json* version = header->Find("version");
  if (!version || !version->is_number() || version->as_number() != kRecordingVersion)
    return Error{(folder / "recording.json").string() + ": version: expected " + std::to_string(kRecordingVersion)};

  auto camera = ReadCameraFile(folder / "camera.yaml");
  if (!camera) return camera.failure();
  RobotConfig robot;
  if (std::filesystem::exists(folder / "robot.yaml", ec)) {
    auto r = ReadRobotConfig(folder / "robot.yaml");
    if (!r) return r.failure();
    robot = r.value();
  }
  Recording rec{folder, {}, camera->camera, robot, {}, false};
  const std::string header_name = (folder / "recording.json").string();
  if (const Json* n = header->Find("frames"); n && n->is_number()) {
    if (!IsWholeNumberIn(n->as_number(), 0, kMaxInt)) return Error{header_name + ": frames: expected an integer in [0, 2147483647]"};
    rec.header.frames = static_cast<int>(n->as_number());
  }
  if (const Json* s = header->Find("source"); s && s->is_string()) rec.header.source = s->as_string();
  if (const Json* s = header->Find("seed"); s && s->is_number()) {
    if (!IsWholeNumberIn(s->as_number(), 0, kMaxExactInteger - 1)) return Error{header_name + ": seed: expected an integer in [0, 2^53 - 1]"};
    rec.header.seed = static_cast<uint64_t>(s->as_number());
  }
  if (const Json* l = header->Find("lightings"); l && l->is_array())
    for (const Json& x : l->as_array())
      if (x.is_string()) rec.header.lightings.push_back(x.as_string());
  if (const Json* v = header->Find("variety"); v && v->is_string()) rec.header.variety = v->as_string();
  if (const Json* l = header->Find("lens"); l && l->is_string()) rec.header.lens = l->as_string();

  const Status meta = ReadJsonLines(folder / "metadata.jsonl", [&](const Json& j, int) -> Status {
    auto f = RecordedFrameFromJson(j);
    if (!f) return f.failure();
    rec.frames.push_back(std::move(f).value());
    return Ok();
  });
  if (!meta) return meta.failure();
  if (rec.frames.empty()) return Error{(folder / "metadata.jsonl").string() + ": no frames"};
  rec.has_ground_truth = std::filesystem::is_regular_file(folder / "ground_truth.jsonl", ec);
  return rec;
}

RecordingWriter::RecordingWriter(std::filesystem::path folder, RecordingHeader header)
    : folder_(std::move(folder)), header_(std::move(header)) {}

RecordingWriter::~RecordingWriter() {
  if (metadata_) std::fclose(metadata_);
}

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::Create(const std::filesystem::path& folder, const CameraModel& camera,
                                                                 const RobotConfig& robot, RecordingHeader header) {
  std::error_code ec;
  if (std::filesystem::exists(folder / "recording.json", ec))
    return Error{folder.string() + ": already holds a recording (not overwriting it; choose another folder)"};
  std::filesystem::create_directories(folder / "frames", ec);
  if (ec) return Error{folder.string() + ": cannot create the folder: " + ec.message()};
  std::unique_ptr<RecordingWriter> w(new RecordingWriter(folder, std::move(header)));
  if (Status s = WriteCameraFile(folder / "camera.yaml", camera); !s) return s.failure();
  if (Status s = WriteRobotConfig(folder / "robot.yaml", robot); !s) return s.failure();
  w->metadata_ = std::fopen((folder / "metadata.jsonl").c_str(), "wb");
  if (!w->metadata_) return Error{(folder / "metadata.jsonl").string() + ": cannot create"};
  if (Status s = w->WriteHeader(); !s) return s.failure();
  return w;
}

Status RecordingWriter::WriteHeader() {
  Json h = Json::MakeObject();
  h.Set("format", kRecordingFormat);
  h.Set("version", kRecordingVersion);
  h.Set("frames", count_);
  h.Set("source", header_.source);
  if (header_.seed) h.Set("seed", static_cast<double>(*header_.seed));
  h.Set("lightings", Json::ArrayOf(header_.lightings));
  if (header_.variety) h.Set("variety", *header_.variety);
  if (header_.lens) h.Set("lens", *header_.lens);
  return WriteFileAtomically(folder_ / "recording.json", h.Dump(2) + "\n");
}

Status RecordingWriter::Append(const cv::Mat& bgr, RecordedFrame meta, int png_compression) {
  SV_REQUIRE(metadata_ != nullptr, "Append after a failed Create");
  meta.index = count_;
  meta.file = "frames/" + FrameStem(count_) + ".png";
  std::vector<uchar> png;
  if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, png_compression}))
    return Error{(folder_ / meta.file).string() + ": cannot encode the frame as PNG"};
  if (Status s = WriteFileAtomically(folder_ / meta.file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size())); !s)
    return s;
  const std::string line = ToJson(meta).Dump() + "\n";
  if (std::fwrite(line.data(), 1, line.size(), metadata_) != line.size() || std::fflush(metadata_) != 0)
    return Error{(folder_ / "metadata.jsonl").string() + ": cannot write (disk full?)"};
  ++count_;
  return Ok();
}

Status RecordingWriter::Finish() {
  header_.frames = static_cast<int>(count_);
  return WriteHeader();
}

Result<std::unique_ptr<RecordingSource>> RecordingSource::Open(const std::filesystem::path& folder, bool loop) {
  auto rec = ReadRecording(folder);
  if (!rec) return rec.failure();
  return std::unique_ptr<RecordingSource>(new RecordingSource(std::move(rec).value(), loop));
}

ReadResult RecordingSource::Read(Frame& frame) {
  if (next_ >= recording_.frames.size()) {
    if (!loop_) return {ReadStatus::kEnd, "", {}};
    next_ = 0;
  }
  const size_t i = next_++;
  const RecordedFrame& meta = recording_.frames[i];
  const auto path = recording_.FramePath(i);
  auto image = ReadImageFile(path, cv::IMREAD_COLOR);
  if (!image) return {ReadStatus::kBadFrame, image.error(), {}};
  frame.bgr = std::move(image).value();
  frame.index = meta.index;
  frame.stamp_s = meta.stamp_s;
  frame.name = meta.file;
  frame.has_pose = true;
  frame.ego_from_camera = meta.ego_from_camera;
  frame.kinematics = meta.kinematics;
  frame.ego_from_torso = meta.ego_from_torso;
  frame.robot_pose = meta.robot_pose;
  return {ReadStatus::kFrame, "", {}};
}

bool RecordingSource::Seek(int64_t index) {
  if (index < 0 || index >= static_cast<int64_t>(recording_.frames.size())) return false;
  next_ = static_cast<size_t>(index);
  return true;
}

std::string RecordingSource::Describe() const {
  return "recording " + recording_.folder.string() + " (" + std::to_string(recording_.frames.size()) + " frames)";
}

}  // namespace sv::vision
