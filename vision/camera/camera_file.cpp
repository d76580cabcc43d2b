#include "vision/camera/camera_file.h"

#include <cmath>
#include <sstream>

#include "vision/core/atomic_file.h"
#include "vision/core/yaml_io.h"

namespace sv::vision {
namespace {

bool IsOpenCvMatrix(const cv::FileNode& n) { return n.isMap() && !n["dt"].empty(); }

// Reads K, checking it has the pinhole form [fx 0 cx; 0 fy cy; 0 0 1].
void ReadCameraMatrix(YamlReader& r, CameraParameters& p) {
  Eigen::MatrixXd k;
  r.RequireMatrix("camera_matrix", k, 3, 3);
  if (k.size() != 9) return;
  if (std::abs(k(0, 1)) > 1e-9 || k(1, 0) != 0 || k(2, 0) != 0 || k(2, 1) != 0 || std::abs(k(2, 2) - 1) > 1e-12)
    return r.Fail("camera_matrix", "expected the form [fx 0 cx; 0 fy cy; 0 0 1]");
  p.fx = k(0, 0);
  p.fy = k(1, 1);
  p.cx = k(0, 2);
  p.cy = k(1, 2);
}

void ReadDistortion(YamlReader& r, CameraParameters& p) {
  std::vector<double> d;
  if (!r.Has("distortion_coefficients")) return r.Fail("distortion_coefficients", "missing (required)");
  r.Get("distortion_coefficients", d, {4, 5, 8, 12, 14});
  // OpenCV's thin-prism and tilt terms (s1..s4, tx, ty) are outside the paper's model: accept
  // them only when they are zero.
  if (d.size() > 8) {
    for (size_t i = 8; i < d.size(); ++i)
      if (d[i] != 0.0)
        return r.Fail("distortion_coefficients",
                      "thin-prism/tilt coefficients (entries 9 to " + std::to_string(d.size()) +
                          ") are not supported by the rational model; they must be zero");
    d.resize(8);
  }
  p.distortion = d;
}

std::string Matrix(const std::string& key, int rows, int cols, const std::vector<double>& data) {
  std::ostringstream s;
  s << key << ": !!opencv-matrix\n   rows: " << rows << "\n   cols: " << cols << "\n   dt: d\n   data: [ ";
  for (size_t i = 0; i < data.size(); ++i) s << (i ? ", " : "") << FormatDouble(data[i]);
  s << " ]\n";
  return s.str();
}

std::string Sequence(const std::vector<double>& data) {
  std::string s = "[";
  for (size_t i = 0; i < data.size(); ++i) s += (i ? ", " : "") + FormatDouble(data[i]);
  return s + "]";
}

}  // namespace

std::string DistortionModelName(const CameraModel& camera) {
  if (camera.distortion_model() == DistortionModel::kFisheye) return "fisheye";
  return camera.parameters().distortion.size() == 8 ? "rational" : "plumb_bob";
}

Result<CameraFile> ReadCameraFile(const std::filesystem::path& path) {
  auto text = ReadWholeFile(path);
  if (!text) return text.failure();
  return ParseCameraFile(text.value(), path.string());
}

Result<CameraFile> ParseCameraFile(const std::string& text, const std::string& name) {
  auto doc = YamlDocument::Parse(text, name);
  if (!doc) return doc.failure();
  YamlReader r(doc->root(), name);
  const bool ros = r.Has("camera_matrix") && !IsOpenCvMatrix(doc->root()["camera_matrix"]);
  CameraParameters p;
  r.Require("image_width", p.image_size.width, 1, 16384);
  r.Require("image_height", p.image_size.height, 1, 16384);
  ReadCameraMatrix(r, p);
  ReadDistortion(r, p);

  std::string model = ros ? "plumb_bob" : "rational";
  r.Get("distortion_model", model);
  if (model == "rational" || model == "rational_polynomial" || model == "plumb_bob") {
    p.model = DistortionModel::kRational;
    if (model == "plumb_bob" && p.distortion.size() == 8)
      r.Fail("distortion_model", "plumb_bob takes 4 or 5 coefficients, distortion_coefficients has 8");
  } else if (model == "fisheye" || model == "equidistant") {
    p.model = DistortionModel::kFisheye;
  } else {
    r.Fail("distortion_model", "expected rational, plumb_bob or fisheye (ROS: rational_polynomial, plumb_bob, equidistant), got '" + model + "'");
  }
  // OpenCV's 4 pinhole coefficients are k1 k2 p1 p2 with k3 = 0: kept as plumb_bob's 5, so that
  // every export (ROS's plumb_bob always has 5) reads back as the same camera.
  if (p.model == DistortionModel::kRational && p.distortion.size() == 4) p.distortion.push_back(0.0);

  CalibrationRecord rec;
  if (ros) {
    r.Ignore({"camera_name", "rectification_matrix", "projection_matrix", "binning_x", "binning_y", "roi"});
  } else {
    r.Get("calibration_time", rec.calibration_time);
    int i = 0;
    double d = 0;
    if (r.Has("board_width")) { r.Get("board_width", i, 2, 1000); rec.board_width = i; }
    if (r.Has("board_height")) { r.Get("board_height", i, 2, 1000); rec.board_height = i; }
    if (r.Has("square_size")) { r.Get("square_size", d, 1e-6, 100.0); rec.square_size = d; }
    r.Get("board_kind", rec.board_kind);
    if (!rec.board_kind.empty() && rec.board_kind != "chessboard" && rec.board_kind != "circles" &&
        rec.board_kind != "acircles" && rec.board_kind != "charuco")
      r.Fail("board_kind", "expected chessboard, circles, acircles or charuco, got '" + rec.board_kind + "'");
    if (r.Has("marker_size")) { r.Get("marker_size", d, 1e-6, 100.0); rec.marker_size = d; }
    r.Get("dictionary", rec.dictionary);
    if (r.Has("aspectRatio")) { r.Get("aspectRatio", d, 1e-3, 1e3); rec.aspect_ratio = d; }
    if (r.Has("avg_reprojection_error")) { r.Get("avg_reprojection_error", d, 0.0, 1e6); rec.avg_reprojection_error = d; }
    if (r.Has("nr_of_frames")) { r.Get("nr_of_frames", i, 0, 1000000); rec.nr_of_frames = i; }
    r.Get("per_view_reprojection_errors", rec.per_view_reprojection_errors);
    // Written by OpenCV's sample; we keep the file readable but do not use them.
    r.Ignore({"flags", "fix_aspect_ratio", "extrinsic_parameters", "image_points", "grid_points"});
  }
  if (Status s = r.Finish(); !s) return s.failure();
  if (p.model == DistortionModel::kFisheye && p.distortion.size() != 4)
    return Error{name + ": distortion_coefficients: the fisheye model takes 4 numbers (k1 k2 k3 k4), got " + std::to_string(p.distortion.size())};
  auto camera = CameraModel::Create(p);
  if (!camera) return Error{name + ": " + camera.error()};
  return CameraFile{std::move(camera).value(), rec, ros ? CameraFileFormat::kRosCameraInfo : CameraFileFormat::kOpenCv};
}

std::string FormatOpenCvCameraFile(const CameraModel& camera, const CalibrationRecord& rec) {
  const CameraParameters& p = camera.parameters();
  std::ostringstream s;
  s << "%YAML:1.0\n---\n";
  if (!rec.calibration_time.empty()) s << "calibration_time: \"" << rec.calibration_time << "\"\n";
  if (rec.nr_of_frames) s << "nr_of_frames: " << *rec.nr_of_frames << "\n";
  s << "image_width: " << p.image_size.width << "\n";
  s << "image_height: " << p.image_size.height << "\n";
  if (rec.board_width) s << "board_width: " << *rec.board_width << "\n";
  if (rec.board_height) s << "board_height: " << *rec.board_height << "\n";
  if (rec.square_size) s << "square_size: " << FormatDouble(*rec.square_size) << "\n";
  if (!rec.board_kind.empty()) s << "board_kind: " << rec.board_kind << "\n";
  if (rec.marker_size) s << "marker_size: " << FormatDouble(*rec.marker_size) << "\n";
  if (!rec.dictionary.empty()) s << "dictionary: " << rec.dictionary << "\n";
  if (rec.aspect_ratio) s << "aspectRatio: " << FormatDouble(*rec.aspect_ratio) << "\n";
  s << "distortion_model: " << DistortionModelName(camera) << "\n";
  s << Matrix("camera_matrix", 3, 3, {p.fx, 0, p.cx, 0, p.fy, p.cy, 0, 0, 1});
  s << Matrix("distortion_coefficients", static_cast<int>(p.distortion.size()), 1, p.distortion);
  if (rec.avg_reprojection_error) s << "avg_reprojection_error: " << FormatDouble(*rec.avg_reprojection_error) << "\n";
  if (!rec.per_view_reprojection_errors.empty())
    s << Matrix("per_view_reprojection_errors", static_cast<int>(rec.per_view_reprojection_errors.size()), 1,
                rec.per_view_reprojection_errors);
  return s.str();
}

Status WriteCameraFile(const std::filesystem::path& path, const CameraModel& camera, const CalibrationRecord& record) {
  return WriteFileAtomically(path, FormatOpenCvCameraFile(camera, record));
}

std::string FormatRosCameraInfo(const CameraModel& camera, const std::string& camera_name) {
  const CameraParameters& p = camera.parameters();
  std::string model = "plumb_bob";
  std::vector<double> d = p.distortion;
  if (p.model == DistortionModel::kFisheye) {
    model = "equidistant";
  } else if (d.size() == 8) {
    model = "rational_polynomial";
  } else {
    d.resize(5, 0.0);  // ROS plumb_bob always has 5
  }
  std::ostringstream s;
  s << "image_width: " << p.image_size.width << "\n";
  s << "image_height: " << p.image_size.height << "\n";
  s << "camera_name: " << camera_name << "\n";
  s << "camera_matrix:\n  rows: 3\n  cols: 3\n  data: " << Sequence({p.fx, 0, p.cx, 0, p.fy, p.cy, 0, 0, 1}) << "\n";
  s << "distortion_model: " << model << "\n";
  s << "distortion_coefficients:\n  rows: 1\n  cols: " << d.size() << "\n  data: " << Sequence(d) << "\n";
  s << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: " << Sequence({1, 0, 0, 0, 1, 0, 0, 0, 1}) << "\n";
  s << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: " << Sequence({p.fx, 0, p.cx, 0, 0, p.fy, p.cy, 0, 0, 0, 1, 0}) << "\n";
  return s.str();
}

Status WriteRosCameraInfo(const std::filesystem::path& path, const CameraModel& camera, const std::string& camera_name) {
  return WriteFileAtomically(path, FormatRosCameraInfo(camera, camera_name));
}

}  // namespace sv::vision
