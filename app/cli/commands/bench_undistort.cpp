// bench-undistort: over every pixel of the image (corners included), the round trip
// |distort(undistort(p)) - p| and the cost per point of four undistortion methods: our
// Newton-Raphson solver, our lookup tables, cv::undistortPoints (default criteria) and
// cv::undistortPointsIter (100 iterations / 1e-12). The forward map of the round trip is the exact
// model for Newton and OpenCV, and the distortion table for the LUT (so both tables are measured).
// Also what loading the camera costs (reading the file and building both tables, wall time and
// the tables' memory) and the region the tables cover (the distortion table is bounded to the rays
// the image sees, at most DistortionLut::Options::max_off_axis_deg off the axis).
// `--lens fisheye` benchmarks vision::ExampleFisheyeCamera() instead (its image circle inside the
// frame: the case that needs the bound).
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>

#include <opencv2/calib3d.hpp>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/camera/camera.h"
#include "vision/core/json.h"

namespace sv::app {
namespace {

using Clock = std::chrono::steady_clock;

struct MethodResult {
  double max_px = 0.0;
  double ns = 0.0;
  size_t failed = 0;  // invertible pixels the method could not answer
};

template <typename F>
double MedianNsPerPoint(int repeats, size_t n, F&& run) {
  std::vector<double> ns;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    run();
    ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(n));
  }
  return Median(ns);
}

// Times `query(row_in, row_out)` over every row of the image: each row's pixels are written into
// a buffer of one row first, so every method reads and writes a row in cache (as the pipeline
// queries along scan lines) rather than streaming whole-image arrays from memory, which was most
// of what the lookup's time measured.
template <typename Query>
double TimeRows(int repeats, int w, int h, Query&& query) {
  std::vector<Eigen::Vector2d> row(static_cast<size_t>(w));
  return MedianNsPerPoint(repeats, static_cast<size_t>(w) * static_cast<size_t>(h), [&] {
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) row[static_cast<size_t>(u)] = {u, v};
      query(row);
    }
  });
}

MethodResult OpenCvMethod(const vision::CameraModel& model, const cv::Mat& pixels, const std::vector<uint8_t>& valid,
                          int repeats, bool iterative) {
  const auto& p = model.parameters();
  const cv::Matx33d k(p.fx, 0, p.cx, 0, p.fy, p.cy, 0, 0, 1);
  const cv::Mat d(p.distortion, true);
  cv::Mat out;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
  const bool fisheye = model.distortion_model() == vision::DistortionModel::kFisheye;
  auto run = [&] {
    if (fisheye) {
      if (iterative) cv::fisheye::undistortPoints(pixels, out, k, d, cv::noArray(), cv::noArray(), criteria);
      else cv::fisheye::undistortPoints(pixels, out, k, d);
    } else {
      if (iterative) cv::undistortPoints(pixels, out, k, d, cv::noArray(), cv::noArray(), criteria);
      else cv::undistortPoints(pixels, out, k, d);
    }
  };
  MethodResult r;
  run();  // the accuracy pass over the whole image
  const int w = model.width(), h = model.height();
  cv::Mat row_out;
  r.ns = TimeRows(repeats, w, h, [&](const std::vector<Eigen::Vector2d>& row) {
    const cv::Mat in(w, 1, CV_64FC2, const_cast<Eigen::Vector2d*>(row.data()));
    if (fisheye) {
      if (iterative) cv::fisheye::undistortPoints(in, row_out, k, d, cv::noArray(), cv::noArray(), criteria);
      else cv::fisheye::undistortPoints(in, row_out, k, d);
    } else {
      if (iterative) cv::undistortPoints(in, row_out, k, d, cv::noArray(), cv::noArray(), criteria);
      else cv::undistortPoints(in, row_out, k, d);
    }
  });
  for (int i = 0; i < pixels.rows; ++i) {
    if (!valid[static_cast<size_t>(i)]) continue;
    const cv::Vec2d n = out.at<cv::Vec2d>(i), px = pixels.at<cv::Vec2d>(i);
    if (!std::isfinite(n[0]) || !std::isfinite(n[1])) { ++r.failed; continue; }
    const Eigen::Vector2d back = model.Distort({n[0], n[1]});
    r.max_px = std::max(r.max_px, std::hypot(back.x() - px[0], back.y() - px[1]));
  }
  return r;
}

}  // namespace

int RunBenchUndistort(const Argv& argv, std::ostream& out, std::ostream&) {
  CliArgs args("bench-undistort",
               {{"--camera", "FILE", "camera file (OpenCV or ROS YAML); default: the built-in 150 deg lens"},
                {"--lens", "NAME", "a built-in lens instead: wide (the 150 deg default) or fisheye (960x600, image circle inside the frame)"},
                {"--repeats", "N", "timing runs per method, the median is reported (default 5)"},
                {"--json", "", "print one JSON object"}});
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty()) throw UsageError("bench-undistort: unexpected argument " + args.positionals()[0]);
  const int repeats = args.Integer("--repeats", 5, 1, 1000);
  const auto load_start = Clock::now();
  std::optional<vision::CameraModel> chosen;
  if (const auto lens = args.Value("--lens")) {
    if (args.Value("--camera")) throw UsageError("bench-undistort: give --camera or --lens, not both");
    if (*lens == "wide") chosen = vision::DefaultWideAngleCamera();
    else if (*lens == "fisheye") chosen = vision::ExampleFisheyeCamera();
    else throw UsageError("bench-undistort: --lens: expected wide or fisheye, got '" + *lens + "'");
  } else {
    chosen = LoadCameraOrDefault(args);
  }
  const vision::CameraModel model = *chosen;
  const vision::Camera camera(model);  // builds both tables, timed inside
  const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - load_start).count();
  const vision::DistortionLut& dlut = camera.distortion_lut();
  const int w = model.width(), h = model.height();
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  cv::Mat pixels(static_cast<int>(n), 1, CV_64FC2);
  std::vector<Eigen::Vector2d> pts(n);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      pts[i] = {u, v};
      pixels.at<cv::Vec2d>(static_cast<int>(i)) = {static_cast<double>(u), static_cast<double>(v)};
    }

  // Newton-Raphson: the reference for which pixels are invertible at all.
  std::vector<vision::UndistortResult> exact(n);
  for (size_t i = 0; i < n; ++i) exact[i] = model.Undistort(pts[i]);
  MethodResult newton;
  std::vector<vision::UndistortResult> exact_row(static_cast<size_t>(w));
  newton.ns = TimeRows(repeats, w, h, [&](const std::vector<Eigen::Vector2d>& row) {
    for (size_t u = 0; u < row.size(); ++u) exact_row[u] = model.Undistort(row[u]);
  });
  std::vector<uint8_t> valid(n);
  size_t invertible = 0;
  for (size_t i = 0; i < n; ++i) {
    valid[i] = exact[i].ok();
    if (!valid[i]) continue;
    ++invertible;
    newton.max_px = std::max(newton.max_px, (model.Distort(exact[i].normalized) - pts[i]).norm());
  }

  // Lookup tables: sub-pixel (bilinear) undistortion query, then the distortion table back.
  std::vector<Eigen::Vector2d> lut_n(n);
  std::vector<uint8_t> lut_ok(n);
  MethodResult lut;
  const vision::UndistortionLut& ulut = camera.undistortion_lut();
  for (size_t i = 0; i < n; ++i) lut_ok[i] = ulut.Undistort(pts[i], lut_n[i]);
  std::vector<Eigen::Vector2d> lut_row(static_cast<size_t>(w));
  std::vector<uint8_t> lut_row_ok(static_cast<size_t>(w));
  lut.ns = TimeRows(repeats, w, h, [&](const std::vector<Eigen::Vector2d>& row) {
    for (size_t u = 0; u < row.size(); ++u) lut_row_ok[u] = ulut.Undistort(row[u], lut_row[u]);
  });
  for (size_t i = 0; i < n; ++i) {
    if (!valid[i]) continue;
    Eigen::Vector2d back;
    if (!lut_ok[i] || !camera.distortion_lut().Distort(lut_n[i], back)) { ++lut.failed; continue; }
    lut.max_px = std::max(lut.max_px, (back - pts[i]).norm());
  }

  const MethodResult cv_default = OpenCvMethod(model, pixels, valid, repeats, false);
  const MethodResult cv_iter = OpenCvMethod(model, pixels, valid, repeats, true);
  const auto fov = model.DiagonalFieldOfView();

  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("newton_max_px", newton.max_px);
    j.Set("lut_max_px", lut.max_px);
    j.Set("opencv_max_px", cv_default.max_px);
    j.Set("opencv_iter_max_px", cv_iter.max_px);
    j.Set("newton_ns", newton.ns);
    j.Set("lut_ns", lut.ns);
    j.Set("opencv_ns", cv_default.ns);
    j.Set("opencv_iter_ns", cv_iter.ns);
    j.Set("points", n);
    j.Set("invertible_points", invertible);
    j.Set("lut_failed_points", lut.failed);
    j.Set("undistortion_lut_build_ms", camera.undistortion_lut_build_ms());
    j.Set("distortion_lut_build_ms", camera.distortion_lut_build_ms());
    j.Set("distortion_lut_bytes", camera.distortion_lut().bytes());
    j.Set("undistortion_lut_bytes", camera.undistortion_lut().bytes());
    j.Set("table_bytes", camera.table_bytes());
    j.Set("load_ms", load_ms);
    vision::Json region = vision::Json::MakeObject();
    region.Set("a0", dlut.a0());
    region.Set("a1", dlut.a1());
    region.Set("b0", dlut.b0());
    region.Set("b1", dlut.b1());
    region.Set("columns", dlut.columns());
    region.Set("rows", dlut.rows());
    region.Set("cell_px", dlut.cell_px());
    region.Set("max_off_axis_deg", dlut.max_off_axis_deg());
    region.Set("image_off_axis_deg", dlut.image_off_axis_deg());
    region.Set("clipped", dlut.clipped());
    j.Set("distortion_lut_region", std::move(region));
    j.Set("diagonal_fov_deg", fov ? vision::Json(*fov * 180.0 / M_PI) : vision::Json());
    out << j.Dump() << "\n";
    return 0;
  }
  out << "camera " << w << "x" << h << ", diagonal FOV "
      << (fov ? std::to_string(*fov * 180.0 / M_PI) + " deg" : std::string("n/a (corners not invertible)")) << "; "
      << invertible << " of " << n << " pixels invertible\n";
  out << std::fixed << std::setprecision(1) << "loaded in " << load_ms << " ms with " << camera.table_bytes() / 1048576.0
      << " MiB of tables: undistortion " << camera.undistortion_lut_build_ms() << " ms ("
      << camera.undistortion_lut().width() + 2 << "x" << camera.undistortion_lut().height() + 2 << " nodes, every pixel and a ring, "
      << camera.undistortion_lut().bytes() / 1048576.0 << " MiB), distortion " << camera.distortion_lut_build_ms() << " ms ("
      << dlut.columns() << "x" << dlut.rows() << " nodes, " << dlut.bytes() / 1048576.0 << " MiB)\n";
  out << "the distortion table covers x/z in [" << std::setprecision(3) << dlut.a0() << ", " << dlut.a1() << "], y/z in ["
      << dlut.b0() << ", " << dlut.b1() << "] at a cell of " << std::setprecision(2) << dlut.cell_px()
      << " px: the rays the image sees (up to " << std::setprecision(1) << dlut.image_off_axis_deg() << " deg off the axis)"
      << (dlut.clipped() ? ", bounded to " + std::to_string(static_cast<int>(dlut.max_off_axis_deg())) +
                               " deg (wider rays are distorted exactly)"
                         : std::string())
      << "\n\n";
  out << "method                     max round trip (px)   ns/point\n";
  auto row = [&](const char* name, const MethodResult& r) {
    out << std::left << std::setw(27) << name << std::right << std::setw(20) << std::scientific << std::setprecision(3)
        << r.max_px << std::setw(11) << std::fixed << std::setprecision(1) << r.ns << "\n";
  };
  row("newton-raphson", newton);
  row("lookup tables", lut);
  row("cv::undistortPoints", cv_default);
  row("cv::undistortPointsIter", cv_iter);
  return 0;
}

}  // namespace sv::app
