// calibrate-intrinsics: calibration of the camera intrinsics from image files of a board (a
// chessboard, a circle grid or a ChArUco board; calibration/intrinsic_calibration.h), written as
// the camera file (OpenCV FileStorage YAML) and optionally exported as ROS camera_info. Images
// without a board, unreadable files and images of another size are listed by name and left out;
// the run goes on with the others. Parameters the views do not determine are named in a warning.
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/board_args.h"
#include "calibration/intrinsic_calibration.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"

namespace sv::app {
namespace {

std::string Now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%Y-%m-%d %H:%M:%S");
  return s.str();
}

vision::Json CoverageJson(const calibration::Coverage& c) {
  vision::Json j = vision::Json::MakeObject();
  j.Set("grid", vision::Json(vision::Json::Array{c.grid_columns, c.grid_rows}));
  j.Set("corners_per_cell", vision::Json::ArrayOf(c.corners_per_cell));
  j.Set("covered_fraction", c.covered_fraction);
  vision::Json empty = vision::Json::MakeArray();
  for (const cv::Point& p : c.EmptyCells()) empty.Push(vision::Json(vision::Json::Array{p.x, p.y}));
  j.Set("empty_cells", std::move(empty));
  j.Set("x", c.x_progress);
  j.Set("y", c.y_progress);
  j.Set("size", c.size_progress);
  j.Set("skew", c.skew_progress);
  j.Set("sufficient", c.Sufficient());
  return j;
}

}  // namespace

int RunCalibrateIntrinsics(const Argv& argv, std::ostream& out, std::ostream&) {
  std::vector<CliArgs::Option> declared = BoardOptions();
  declared.insert(declared.end(),
                  {{"--model", "M", "rational (k1..k6, p1, p2; default), plumb_bob (5 coefficients) or fisheye"},
                   {"--fix-aspect", "", "keep fx/fy = 1"},
                   {"--zero-tangential", "", "hold p1 = p2 = 0"},
                   {"--out", "FILE", "camera file to write (OpenCV FileStorage YAML) (required)"},
                   {"--ros", "FILE", "also export ROS camera_info YAML"},
                   {"--json", "", "print one JSON object"}});
  CliArgs args("calibrate-intrinsics", declared, "IMAGE...");
  if (!args.ParseOrHelp(argv, out)) return 0;
  calibration::IntrinsicOptions options;
  options.board = ParseBoardArgs(args, "calibrate-intrinsics");
  const std::string model = args.Value("--model", "rational");
  const auto parsed = calibration::ParseIntrinsicModel(model);
  if (!parsed)
    throw UsageError("calibrate-intrinsics: --model: expected rational, plumb_bob or fisheye, got '" + model + "'");
  options.model = *parsed;
  options.fix_aspect_ratio = args.Flag("--fix-aspect");
  options.zero_tangential = args.Flag("--zero-tangential");
  const std::string out_path = args.Required("--out");
  const auto ros_path = args.Value("--ros");
  if (args.positionals().empty()) throw UsageError("calibrate-intrinsics: no images given (see --help)");
  std::string why;
  if (!options.Check(&why)) throw UsageError("calibrate-intrinsics: " + why);

  std::vector<std::filesystem::path> images(args.positionals().begin(), args.positionals().end());
  auto result = calibration::CalibrateIntrinsicsFromFiles(images, options);
  if (!result) throw UsageError("calibrate-intrinsics: " + result.error());
  const calibration::IntrinsicCalibration& r = result.value();

  if (auto s = vision::WriteCameraFile(out_path, r.camera, r.Record(Now())); !s)
    throw UsageError("calibrate-intrinsics: --out: " + s.error());
  if (ros_path) {
    if (auto s = vision::WriteRosCameraInfo(*ros_path, r.camera); !s)
      throw UsageError("calibrate-intrinsics: --ros: " + s.error());
  }

  const auto& p = r.camera.parameters();
  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("rms", r.rms_px);
    vision::Json used = vision::Json::MakeArray();
    for (size_t i = 0; i < r.view_names.size(); ++i) {
      vision::Json v = vision::Json::MakeObject();
      v.Set("name", r.view_names[i]);
      v.Set("rms_px", r.per_view_rms_px[i]);
      // What the solve used, so another tool can solve the same data: each point as [id, u, v]
      // (id into "object_points"), and the board's pose (camera_from_board, Rodrigues and m).
      vision::Json points = vision::Json::MakeArray();
      const calibration::BoardView& view = r.views[i];
      for (size_t k = 0; k < view.ids.size(); ++k)
        points.Push(vision::Json(vision::Json::Array{view.ids[k], view.corners[k].x, view.corners[k].y}));
      v.Set("points", std::move(points));
      if (i < r.fit.rvecs.size()) {
        const cv::Vec3d &rv = r.fit.rvecs[i], &tv = r.fit.tvecs[i];
        v.Set("rvec", vision::Json(vision::Json::Array{rv[0], rv[1], rv[2]}));
        v.Set("tvec", vision::Json(vision::Json::Array{tv[0], tv[1], tv[2]}));
      }
      used.Push(std::move(v));
    }
    j.Set("views_used", std::move(used));
    vision::Json rejected = vision::Json::MakeArray();
    for (const calibration::RejectedView& v : r.rejected) {
      vision::Json o = vision::Json::MakeObject();
      o.Set("name", v.name);
      o.Set("status", calibration::ToString(v.status));
      o.Set("reason", v.why);
      rejected.Push(std::move(o));
    }
    j.Set("views_rejected", std::move(rejected));
    j.Set("model", calibration::ToString(r.model));
    j.Set("image_size", vision::Json(vision::Json::Array{p.image_size.width, p.image_size.height}));
    j.Set("fx", p.fx);
    j.Set("fy", p.fy);
    j.Set("cx", p.cx);
    j.Set("cy", p.cy);
    j.Set("dist", vision::Json::ArrayOf(p.distortion));
    vision::Json sd = vision::Json::MakeObject();
    for (const calibration::EstimatedParameter& e : r.parameters)
      sd.Set(e.name, std::isfinite(e.std_dev) ? vision::Json(e.std_dev) : vision::Json());
    j.Set("std_dev", std::move(sd));
    vision::Json undetermined = vision::Json::MakeArray();
    for (const calibration::UndeterminedParameter& u : r.undetermined) {
      vision::Json o = vision::Json::MakeObject();
      o.Set("name", u.name);
      o.Set("value", u.value);
      o.Set("std_dev", u.std_dev);
      o.Set("effect_px", u.effect_px);
      undetermined.Push(std::move(o));
    }
    j.Set("undetermined", std::move(undetermined));
    j.Set("simpler_model", r.SimplerModel() ? vision::Json(calibration::ToString(*r.SimplerModel())) : vision::Json());
    j.Set("board", r.board.Name());
    size_t points = 0;
    for (const calibration::BoardView& v : r.views) points += v.ids.size();
    j.Set("points", points);
    j.Set("lens_passes", r.lens_passes);
    // The solve's size: 2 per point used, and the free intrinsics plus 6 per view.
    j.Set("observations", r.covariance.observations);
    j.Set("unknowns", r.covariance.unknowns);
    vision::Json objects = vision::Json::MakeArray();
    for (const cv::Point3f& o : r.board.ObjectPoints()) objects.Push(vision::Json(vision::Json::Array{o.x, o.y, o.z}));
    j.Set("object_points", std::move(objects));
    j.Set("uncertainty_max_px", r.uncertainty.Max());
    j.Set("uncertainty_mean_px", r.uncertainty.Mean());
    // The map itself: node (c, r) at pixel (c step, r step), clamped to the last row and column;
    // null where the lens cannot unproject.
    vision::Json map = vision::Json::MakeObject();
    map.Set("step_px", r.uncertainty.step_px);
    map.Set("columns", r.uncertainty.columns);
    map.Set("rows", r.uncertainty.rows);
    map.Set("distance_m", r.uncertainty.distance_m);
    vision::Json sigma = vision::Json::MakeArray();
    for (const float v : r.uncertainty.sigma_px) sigma.Push(std::isfinite(v) ? vision::Json(static_cast<double>(v)) : vision::Json());
    map.Set("sigma_px", std::move(sigma));
    j.Set("uncertainty", std::move(map));
    j.Set("coverage", CoverageJson(r.coverage));
    j.Set("notes", vision::Json::ArrayOf(r.notes));
    j.Set("out", out_path);
    j.Set("ros", ros_path ? vision::Json(*ros_path) : vision::Json());
    out << j.Dump() << "\n";
    return 0;
  }
  out << std::fixed << std::setprecision(3);
  out << "calibrated " << calibration::ToString(r.model) << " model from " << r.view_names.size() << " of "
      << images.size() << " images of a " << r.board.Name() << " (" << p.image_size.width << "x" << p.image_size.height << "): RMS " << r.rms_px
      << " px\n";
  for (const calibration::EstimatedParameter& e : r.parameters) {
    out << "  " << std::left << std::setw(3) << e.name << std::right << std::setw(14) << std::setprecision(6)
        << e.value;
    if (e.fixed)
      out << "  (held)";
    else if (std::isfinite(e.std_dev))
      out << "  +- " << std::setprecision(6) << e.std_dev;
    out << "\n";
  }
  out << std::setprecision(3);
  if (!r.rejected.empty()) {
    out << "rejected " << r.rejected.size() << " image(s):\n";
    for (const calibration::RejectedView& v : r.rejected)
      out << "  " << v.name << ": " << calibration::ToString(v.status) << " (" << v.why << ")\n";
  }
  out << "per-view RMS (px):\n";
  for (size_t i = 0; i < r.view_names.size(); ++i)
    out << "  " << r.view_names[i] << "  " << r.per_view_rms_px[i] << "\n";
  const calibration::Coverage& c = r.coverage;
  out << "coverage: corners in " << std::setprecision(0) << 100.0 * c.covered_fraction << "% of " << c.grid_columns
      << "x" << c.grid_rows << " cells; X " << std::setprecision(2) << c.x_progress << ", Y " << c.y_progress
      << ", size " << c.size_progress << ", skew " << c.skew_progress
      << (c.Sufficient() ? " (enough)" : " (take more views)") << "\n";
  const auto empty = c.EmptyCells();
  if (!empty.empty()) {
    out << "  no corners yet in cells (column, row):";
    for (const cv::Point& e : empty) out << " (" << e.x << ", " << e.y << ")";
    out << "\n";
  }
  for (const std::string& n : r.notes) out << "note: " << n << "\n";
  if (!r.undetermined.empty()) {
    out << "warning: the views do not determine " << r.UndeterminedText();
    if (const auto simpler = r.SimplerModel())
      out << "; the simpler model fits as well (RMS " << std::setprecision(3) << *r.simpler_model_rms_px
          << " px): --model " << calibration::ToString(*simpler);
    else if (r.model == calibration::IntrinsicModel::kRational)
      out << " (they trade off against each other; the projection's uncertainty below is what counts)";
    out << "\n";
  }
  if (!r.uncertainty.sigma_px.empty())
    out << "projection uncertainty (1 sigma, at infinity): mean " << std::setprecision(3) << r.uncertainty.Mean()
        << " px, largest " << r.uncertainty.Max() << " px\n";
  out << "wrote " << out_path << (ros_path ? " and " + *ros_path : std::string()) << "\n";
  return 0;
}

}  // namespace sv::app
