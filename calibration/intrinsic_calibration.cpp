#include "calibration/intrinsic_calibration.h"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

#include "vision/core/error.h"

namespace sv::calibration {
namespace {

constexpr const char* kParameterNames[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// "a.png (no board), b.png (unreadable), ..." for error messages; at most `max` names.
std::string Summarize(const std::vector<RejectedView>& rejected, size_t max = 5) {
  std::string s;
  for (size_t i = 0; i < rejected.size() && i < max; ++i)
    s += (i ? ", " : "") + rejected[i].name + " (" + ToString(rejected[i].status) + ")";
  if (rejected.size() > max) s += ", and " + std::to_string(rejected.size() - max) + " more";
  return s;
}

double RmsOf(const std::vector<cv::Point2f>& measured, const std::vector<cv::Point2f>& predicted) {
  double sum = 0.0;
  for (size_t i = 0; i < measured.size(); ++i) {
    const cv::Point2f d = measured[i] - predicted[i];
    sum += d.x * d.x + d.y * d.y;
  }
  return std::sqrt(sum / static_cast<double>(measured.size()));
}

struct Fit {
  vision::CameraParameters params;
  std::vector<double> std_devs;  // OpenCV order: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 ...; empty for fisheye
  std::vector<double> per_view;  // RMS per view, px
  std::vector<std::string> notes;
};

// True when the model can undistort every pixel of the image border (and so, the radial map being
// monotone, the whole image).
bool CoversImage(const vision::CameraParameters& p) {
  if (!vision::ValidateCameraParameters(p).empty()) return false;
  const vision::CameraModel camera(p);
  const int w = p.image_size.width, h = p.image_size.height;
  for (int u = 0; u < w; u += 4)
    if (!camera.Undistort(Eigen::Vector2d(u, 0)).ok() || !camera.Undistort(Eigen::Vector2d(u, h - 1)).ok())
      return false;
  for (int v = 0; v < h; v += 4)
    if (!camera.Undistort(Eigen::Vector2d(0, v)).ok() || !camera.Undistort(Eigen::Vector2d(w - 1, v)).ok())
      return false;
  return camera.Undistort(Eigen::Vector2d(w - 1, h - 1)).ok();
}

Fit FitPinhole(const std::vector<std::vector<cv::Point3f>>& object_points,
               const std::vector<std::vector<cv::Point2f>>& image_points, cv::Size size,
               const IntrinsicOptions& options, const cv::TermCriteria& criteria, int extra_flags) {
  int flags = extra_flags;
  if (options.model == IntrinsicModel::kRational) flags |= cv::CALIB_RATIONAL_MODEL;
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  if (options.fix_aspect_ratio) {
    flags |= cv::CALIB_FIX_ASPECT_RATIO;
    k.at<double>(0, 0) = options.aspect_ratio;  // OpenCV keeps fx/fy of the input matrix
  }
  cv::Mat d, sd_intrinsics, sd_extrinsics, errors;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::calibrateCamera(object_points, image_points, size, k, d, rvecs, tvecs, sd_intrinsics, sd_extrinsics, errors,
                      flags, criteria);
  Fit fit;
  vision::CameraParameters& p = fit.params;
  p.image_size = size;
  p.fx = k.at<double>(0, 0);
  p.fy = k.at<double>(1, 1);
  p.cx = k.at<double>(0, 2);
  p.cy = k.at<double>(1, 2);
  p.model = vision::DistortionModel::kRational;
  const int n = options.model == IntrinsicModel::kRational ? 8 : 5;
  d = d.reshape(1, 1);
  for (int i = 0; i < n; ++i) p.distortion.push_back(i < d.cols ? d.at<double>(0, i) : 0.0);
  sd_intrinsics = sd_intrinsics.reshape(1, 1);
  for (int i = 0; i < sd_intrinsics.cols; ++i) fit.std_devs.push_back(sd_intrinsics.at<double>(0, i));
  errors = errors.reshape(1, 1);
  for (int i = 0; i < errors.cols; ++i) fit.per_view.push_back(errors.at<double>(0, i));
  return fit;
}

Fit FitFisheye(const std::vector<cv::Point3f>& board_points, const std::vector<std::vector<cv::Point2f>>& image_points,
               cv::Size size, const cv::TermCriteria& criteria) {
  std::vector<cv::Mat> obj, img;
  const int n = static_cast<int>(board_points.size());
  for (const auto& view : image_points) {
    cv::Mat o(1, n, CV_64FC3), m(1, n, CV_64FC2);
    for (int k = 0; k < n; ++k) {
      const cv::Point3f& b = board_points[static_cast<size_t>(k)];
      o.at<cv::Vec3d>(0, k) = {b.x, b.y, b.z};
      m.at<cv::Vec2d>(0, k) = {view[static_cast<size_t>(k)].x, view[static_cast<size_t>(k)].y};
    }
    obj.push_back(o);
    img.push_back(m);
  }
  cv::Matx33d k = cv::Matx33d::eye();
  cv::Vec4d d;
  std::vector<cv::Vec3d> rvecs, tvecs;
  cv::fisheye::calibrate(obj, img, size, k, d, rvecs, tvecs,
                         cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW, criteria);
  Fit fit;
  vision::CameraParameters& p = fit.params;
  p.image_size = size;
  p.fx = k(0, 0);
  p.fy = k(1, 1);
  p.cx = k(0, 2);
  p.cy = k(1, 2);
  p.model = vision::DistortionModel::kFisheye;
  p.distortion = {d[0], d[1], d[2], d[3]};
  for (size_t i = 0; i < img.size(); ++i) {
    cv::Mat projected;
    cv::fisheye::projectPoints(obj[i], projected, rvecs[i], tvecs[i], k, d);
    std::vector<cv::Point2f> predicted;
    for (int j = 0; j < projected.cols; ++j) {
      const cv::Vec2d q = projected.at<cv::Vec2d>(0, j);
      predicted.emplace_back(static_cast<float>(q[0]), static_cast<float>(q[1]));
    }
    fit.per_view.push_back(RmsOf(image_points[i], predicted));
  }
  return fit;
}

}  // namespace

const char* ToString(IntrinsicModel model) {
  switch (model) {
    case IntrinsicModel::kRational:
      return "rational";
    case IntrinsicModel::kPlumbBob:
      return "plumb_bob";
    case IntrinsicModel::kFisheye:
      return "fisheye";
  }
  return "?";
}

std::optional<IntrinsicModel> ParseIntrinsicModel(const std::string& name) {
  if (name == "rational") return IntrinsicModel::kRational;
  if (name == "plumb_bob") return IntrinsicModel::kPlumbBob;
  if (name == "fisheye") return IntrinsicModel::kFisheye;
  return std::nullopt;
}

bool IntrinsicOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!board.Check(why)) return false;
  if (fix_aspect_ratio && model == IntrinsicModel::kFisheye)
    return fail("fix_aspect_ratio: not supported by the fisheye model (cv::fisheye has no such flag)");
  if (!(aspect_ratio >= 0.2 && aspect_ratio <= 5.0)) return fail("aspect_ratio: must be in [0.2, 5]");
  if (min_views < 1 || min_views > 10000) return fail("min_views: must be in [1, 10000]");
  if (max_iterations < 1 || max_iterations > 10000) return fail("max_iterations: must be in [1, 10000]");
  if (!detection.Check(why)) return false;
  if (!coverage.Check(why)) return false;
  return true;
}

vision::CalibrationRecord IntrinsicCalibration::Record(const std::string& time) const {
  vision::CalibrationRecord r;
  r.calibration_time = time;
  r.board_width = board.inner_corners.width;
  r.board_height = board.inner_corners.height;
  r.square_size = board.square_size_m;
  if (fix_aspect_ratio) r.aspect_ratio = aspect_ratio;
  r.avg_reprojection_error = rms_px;
  r.per_view_reprojection_errors = per_view_rms_px;
  r.nr_of_frames = static_cast<int>(view_names.size());
  return r;
}

vision::Result<IntrinsicCalibration> CalibrateIntrinsics(const std::vector<ChessboardView>& views,
                                                         const IntrinsicOptions& options,
                                                         std::vector<RejectedView> rejected,
                                                         const JobCallbacks& callbacks) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  if (static_cast<int>(views.size()) < options.min_views) {
    std::string m = "calibration needs at least " + std::to_string(options.min_views) + " views with a " +
                    SizeText(options.board.inner_corners) + " chessboard, got " + std::to_string(views.size());
    if (!rejected.empty()) m += "; rejected: " + Summarize(rejected);
    return vision::Error{m};
  }
  const cv::Size size = views.front().image_size;
  for (const ChessboardView& v : views) {
    SV_REQUIRE(v.image_size == size, v.name + ": views of different image sizes");
    SV_REQUIRE(static_cast<int>(v.corners.size()) == options.board.corner_count(), v.name + ": wrong corner count");
  }
  if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
  callbacks.Report(0.0, "calibrating");

  const std::vector<cv::Point3f> board_points = options.board.ObjectPoints();
  std::vector<std::vector<cv::Point3f>> object_points(views.size(), board_points);
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const ChessboardView& v : views) image_points.push_back(v.corners);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, options.max_iterations,
                                  std::numeric_limits<double>::epsilon());

  Fit fit;
  try {
    if (options.model == IntrinsicModel::kFisheye) {
      fit = FitFisheye(board_points, image_points, size, criteria);
    } else {
      fit = FitPinhole(object_points, image_points, size, options, criteria, 0);
      // The rational model is degenerate when its numerator and denominator share a factor
      // (1 + e r^2): the data cannot fix e, and noise can put the common root, a pole, inside the
      // image, where the model then cannot be inverted. Refit without k3 and k6 (which removes
      // that freedom) and keep the refit when it covers the image and the first fit did not.
      if (options.model == IntrinsicModel::kRational && !CoversImage(fit.params)) {
        Fit refit =
            FitPinhole(object_points, image_points, size, options, criteria, cv::CALIB_FIX_K3 | cv::CALIB_FIX_K6);
        if (CoversImage(refit.params)) {
          fit = std::move(refit);
          fit.notes.push_back(
              "rational model refitted with k3 = k6 = 0: the full fit put a pole of the model inside the image "
              "(more views near the image corners help)");
        }
      }
    }
  } catch (const cv::Exception& e) {
    return vision::Error{std::string("the chessboard calibration failed (OpenCV: ") + e.err + ")"};
  }
  const vision::CameraParameters& p = fit.params;
  const std::vector<double>& std_devs = fit.std_devs;
  const std::vector<double>& per_view = fit.per_view;

  auto camera = vision::CameraModel::Create(p);
  if (!camera) return vision::Error{"the calibration gave an unusable camera: " + camera.error()};
  IntrinsicCalibration out(std::move(camera).value());
  out.model = options.model;
  out.board = options.board;
  out.fix_aspect_ratio = options.fix_aspect_ratio;
  out.aspect_ratio = options.aspect_ratio;
  double sum2 = 0.0, count = 0.0;
  for (size_t i = 0; i < views.size(); ++i) {
    out.view_names.push_back(views[i].name);
    out.per_view_rms_px.push_back(per_view[i]);
    sum2 += per_view[i] * per_view[i] * static_cast<double>(views[i].corners.size());
    count += static_cast<double>(views[i].corners.size());
  }
  out.rms_px = std::sqrt(sum2 / count);
  const std::vector<double> values = {p.fx, p.fy, p.cx, p.cy};
  const size_t n_params = 4 + p.distortion.size();
  for (size_t i = 0; i < n_params; ++i) {
    // OpenCV's distortion order k1 k2 p1 p2 k3 k4 k5 k6 equals the names' order after fx..cy;
    // fisheye's k1..k4 take the names k1 k2 k3 k4.
    std::string name = kParameterNames[i];
    if (options.model == IntrinsicModel::kFisheye && i >= 4) name = "k" + std::to_string(i - 3);
    const double value = i < 4 ? values[i] : p.distortion[i - 4];
    const double sd = i < std_devs.size() ? std_devs[i] : std::numeric_limits<double>::quiet_NaN();
    out.parameters.push_back({name, value, sd});
  }
  out.notes = fit.notes;
  out.rejected = std::move(rejected);
  out.coverage = ComputeCoverage(views, options.board, options.coverage);
  callbacks.Report(1.0, "done");
  return out;
}

vision::Result<IntrinsicCalibration> CalibrateIntrinsicsFromFiles(const std::vector<std::filesystem::path>& images,
                                                                  const IntrinsicOptions& options,
                                                                  const JobCallbacks& callbacks) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  std::vector<ChessboardView> views;
  std::vector<RejectedView> rejected;
  std::optional<cv::Size> size;
  for (size_t i = 0; i < images.size(); ++i) {
    if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
    callbacks.Report(0.9 * static_cast<double>(i) / static_cast<double>(images.size()), "detecting corners");
    ViewDetection d = DetectChessboardFile(images[i], options.board, options.detection, size);
    if (d.status != ViewStatus::kUnreadable && !size) size = d.view.image_size;
    if (d.found())
      views.push_back(std::move(d.view));
    else
      rejected.push_back({d.view.name, d.status, d.why});
  }
  JobCallbacks solve = callbacks;
  if (callbacks.progress)
    solve.progress = [&callbacks](double f, const std::string& stage) { callbacks.Report(0.9 + 0.1 * f, stage); };
  return CalibrateIntrinsics(views, options, std::move(rejected), solve);
}

}  // namespace sv::calibration
