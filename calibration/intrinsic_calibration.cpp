#include "calibration/intrinsic_calibration.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <set>
#include <sstream>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

// "a.png (no board), b.png (unreadable), ..." for error messages; at most `max` names.
std::string Summarize(const std::vector<RejectedView>& rejected, size_t max = 5) {
  std::string s;
  for (size_t i = 0; i < rejected.size() && i < max; ++i)
    s += (i ? ", " : "") + rejected[i].name + " (" + ToString(rejected[i].status) + ")";
  if (rejected.size() > max) s += ", and " + std::to_string(rejected.size() - max) + " more";
  return s;
}

// A full rational fit that puts a pole inside the image is replaced by the k3 = k6 = 0 refit only
// when that fits about as well: RMS within this share of the full fit's. (A wide lens seen in part:
// before the ChArUco lens passes the full fit can have a pole just inside an image corner no view
// reached, while k3 = k6 = 0 cannot follow the lens: on the 150 deg lens RMS 0.066 -> 0.27 px, and
// the passes through that lens then diverged, 793 px off in a corner.)
constexpr double kRefitTolerance = 0.1;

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

// Why a partial view cannot constrain the solve (empty when it can): too few points, or all on
// one row or column of the board (no homography to start from).
std::string PartialViewProblem(const BoardView& v, const BoardSpec& board) {
  if (v.ids.size() < 4) return "only " + std::to_string(v.ids.size()) + " points (at least 4 needed)";
  const int w = board.point_grid().width;
  std::set<int> rows, cols;
  for (const int id : v.ids) {
    rows.insert(id / w);
    cols.insert(id % w);
  }
  if (rows.size() < 2 || cols.size() < 2) return "all points on one line of the board";
  return {};
}

FitInput InputOf(const std::vector<BoardView>& views, const BoardSpec& board) {
  FitInput in;
  in.size = views.front().image_size;
  for (const BoardView& v : views) {
    in.object.push_back(v.ObjectPoints(board));
    in.image.push_back(v.corners);
  }
  return in;
}

FitSettings SettingsOf(const IntrinsicOptions& o) {
  FitSettings s;
  s.model = o.model;
  s.fix_aspect_ratio = o.fix_aspect_ratio;
  s.aspect_ratio = o.aspect_ratio;
  s.zero_tangential = o.zero_tangential;
  s.max_iterations = o.max_iterations;
  return s;
}

struct Solved {
  IntrinsicFit fit;
  FitSettings settings;
  std::vector<std::string> notes;
};

// The solve, with the rational model's refit: the rational model is degenerate when its numerator
// and denominator share a factor (1 + e r^2): the data cannot fix e, and noise can put the common
// root, a pole, inside the image, where the model then cannot be inverted. Refit without k3 and
// k6 (which removes that freedom) and keep the refit when it covers the image and the first fit
// did not.
vision::Result<Solved> Solve(const FitInput& in, const IntrinsicOptions& options, const JobCallbacks& callbacks,
                             double from, double to) {
  Solved out;
  out.settings = SettingsOf(options);
  const double mid = options.model == IntrinsicModel::kRational ? from + 0.7 * (to - from) : to;
  auto fit = FitIntrinsics(in, out.settings, callbacks, from, mid);
  if (!fit) return fit.failure();
  out.fit = std::move(fit).value();
  if (options.model == IntrinsicModel::kRational && !CoversImage(out.fit.params)) {
    FitSettings refit_settings = out.settings;
    refit_settings.fix_k3_k6 = true;
    auto refit = FitIntrinsics(in, refit_settings, callbacks, mid, to);
    if (!refit && refit.error() == kCancelledMessage) return refit.failure();
    if (refit && CoversImage(refit->params) && refit->solver_rms_px <= (1.0 + kRefitTolerance) * out.fit.solver_rms_px) {
      out.fit = std::move(refit).value();
      out.settings = refit_settings;
      out.notes.push_back(
          "rational model refitted with k3 = k6 = 0: the full fit put a pole of the model inside the image "
          "(more views near the image corners help)");
    } else {
      std::ostringstream m;
      m << std::fixed << std::setprecision(3) << "the rational fit cannot undistort the whole image border (a pole of the model "
        << "near a corner no view reached), and the k3 = k6 = 0 refit did not do as well";
      if (refit) m << " (RMS " << refit->solver_rms_px << " px against " << out.fit.solver_rms_px << ")";
      m << ": more views near the image corners help";
      out.notes.push_back(m.str());
    }
  }
  return out;
}

// A corner located again through the calibrated lens lies this close to where the solution puts it
// (its view's pose through that lens), px; farther, it was refined onto something else. (The
// solution's residuals are a tenth of a pixel; its predictions where no corner was yet are good to
// a fraction of a square.)
constexpr double kMaxRelocatedOffPx = 3.0;

// A lens pass whose solve's RMS rises above the previous one's by more than this share (plus
// 0.02 px) is not taken: a corner located wrongly got past the check above.
constexpr double kMaxPassRmsRise = 0.1;

// Drops the points of `view` farther than max_off_px from their projection through `lens` at the
// pose (camera_from_board, Rodrigues and m); `objects` are the board's points (ObjectPoints()).
void KeepNearTheFit(BoardView& view, const std::vector<cv::Point3f>& objects, const vision::CameraModel& lens,
                    const cv::Vec3d& rvec, const cv::Vec3d& tvec, double max_off_px) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  size_t kept = 0;
  for (size_t k = 0; k < view.ids.size(); ++k) {
    const cv::Point3f& o = objects[static_cast<size_t>(view.ids[k])];
    const cv::Vec3d c = r * cv::Vec3d(o.x, o.y, o.z) + tvec;
    const auto px = lens.Project(Eigen::Vector3d(c[0], c[1], c[2]));
    if (!px || std::hypot(px->x() - view.corners[k].x, px->y() - view.corners[k].y) > max_off_px) continue;
    view.corners[kept] = view.corners[k];
    view.ids[kept] = view.ids[k];
    ++kept;
  }
  view.corners.resize(kept);
  view.ids.resize(kept);
}

size_t PointCount(const std::vector<BoardView>& views) {
  size_t n = 0;
  for (const BoardView& v : views) n += v.ids.size();
  return n;
}

}  // namespace

bool IntrinsicOptions::Check(std::string* why) const {
  if (!board.Check(why)) return false;
  if (fix_aspect_ratio && model == IntrinsicModel::kFisheye)
    return vision::CheckFail(why, "fix_aspect_ratio: not supported by the fisheye model (cv::fisheye has no such flag)");
  if (zero_tangential && model == IntrinsicModel::kFisheye)
    return vision::CheckFail(why, "zero_tangential: the fisheye model has no tangential coefficients");
  if (!(aspect_ratio >= 0.2 && aspect_ratio <= 5.0)) return vision::CheckFail(why, "aspect_ratio: must be in [0.2, 5]");
  if (min_views < 1 || min_views > 10000) return vision::CheckFail(why, "min_views: must be in [1, 10000]");
  if (max_iterations < 1 || max_iterations > 10000) return vision::CheckFail(why, "max_iterations: must be in [1, 10000]");
  if (lens_passes < 0 || lens_passes > 10) return vision::CheckFail(why, "lens_passes: must be in [0, 10]");
  if (!(undetermined_effect_px > 0.0 && undetermined_effect_px <= 1000.0))
    return vision::CheckFail(why, "undetermined_effect_px: must be in (0, 1000]");
  if (!(simpler_model_tolerance >= 0.0 && simpler_model_tolerance <= 10.0))
    return vision::CheckFail(why, "simpler_model_tolerance: must be in [0, 10]");
  if (!detection.Check(why)) return false;
  if (!coverage.Check(why)) return false;
  if (!uncertainty.Check(why)) return false;
  return true;
}

vision::CalibrationRecord IntrinsicCalibration::Record(const std::string& time) const {
  vision::CalibrationRecord r;
  r.calibration_time = time;
  r.board_width = board.grid.width;
  r.board_height = board.grid.height;
  r.square_size = board.square_size_m;
  r.board_kind = ToString(board.kind);
  if (board.kind == BoardKind::kCharuco) {
    r.marker_size = board.marker_size_m;
    r.dictionary = board.dictionary;
  }
  if (fix_aspect_ratio) r.aspect_ratio = aspect_ratio;
  r.avg_reprojection_error = rms_px;
  r.per_view_reprojection_errors = per_view_rms_px;
  r.nr_of_frames = static_cast<int>(view_names.size());
  return r;
}

std::string IntrinsicCalibration::UndeterminedText() const {
  std::ostringstream s;
  s.precision(2);
  for (size_t i = 0; i < undetermined.size(); ++i)
    s << (i ? ", " : "") << undetermined[i].name << " (" << undetermined[i].value << " +- " << undetermined[i].std_dev << ")";
  return s.str();
}

std::optional<IntrinsicModel> IntrinsicCalibration::SimplerModel() const {
  if (undetermined.empty() || model != IntrinsicModel::kRational || !simpler_model_rms_px) return std::nullopt;
  if (*simpler_model_rms_px <= (1.0 + simpler_model_tolerance) * rms_px) return IntrinsicModel::kPlumbBob;
  return std::nullopt;
}

vision::Result<IntrinsicCalibration> CalibrateIntrinsics(std::vector<BoardView> views, const IntrinsicOptions& options,
                                                         std::vector<RejectedView> rejected,
                                                         const JobCallbacks& callbacks, const std::vector<cv::Mat>& images) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  SV_REQUIRE(images.empty() || images.size() == views.size(), "one image per view");
  const BoardSpec& board = options.board;
  // Partial views that cannot constrain the solve are rejected by name; whole boards must be whole.
  std::vector<BoardView> used;
  std::vector<cv::Mat> used_images;
  for (size_t i = 0; i < views.size(); ++i) {
    BoardView& v = views[i];
    SV_REQUIRE(v.corners.size() == v.ids.size(), v.name + ": corners and ids differ in number");
    if (board.needs_whole_board()) {
      SV_REQUIRE(v.complete(board), v.name + ": wrong point count or order for a " + board.Name());
    } else if (const std::string problem = PartialViewProblem(v, board); !problem.empty()) {
      rejected.push_back({v.name, ViewStatus::kNoBoard, problem});
      continue;
    }
    used.push_back(std::move(v));
    if (!images.empty()) used_images.push_back(images[i]);
  }
  if (static_cast<int>(used.size()) < options.min_views) {
    std::string m = "calibration needs at least " + std::to_string(options.min_views) + " views with a " + board.Name() +
                    " board, got " + std::to_string(used.size());
    if (!rejected.empty()) m += "; rejected: " + Summarize(rejected);
    return vision::Error{m};
  }
  const cv::Size size = used.front().image_size;
  for (const BoardView& v : used) SV_REQUIRE(v.image_size == size, v.name + ": views of different image sizes");
  if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
  callbacks.Report(0.0, "calibrating");

  const bool relocate = board.kind == BoardKind::kCharuco && !used_images.empty() && options.lens_passes > 0;
  const double solve_share = relocate ? 1.0 / (options.lens_passes + 1) : 0.9;
  auto solved = Solve(InputOf(used, board), options, callbacks, 0.0, solve_share * 0.9);
  if (!solved) return solved.failure();
  std::vector<std::string> notes = solved->notes;
  int passes = 0;
  if (relocate) {
    // Locate the corners through the calibrated lens and solve again while that finds more corners
    // (always once: the corners are refined from better predictions even where none are added).
    const BoardPattern pattern(board);
    for (int pass = 1; pass <= options.lens_passes; ++pass) {
      const size_t before = PointCount(used);
      const vision::CameraModel lens(solved->fit.params);
      const std::vector<cv::Point3f> objects = board.ObjectPoints();
      std::vector<BoardView> next = used;
      for (size_t i = 0; i < used.size(); ++i) {
        if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
        ViewDetection d = DetectBoard(used_images[i], used[i].name, pattern, options.detection, size, &lens);
        if (!d.found()) continue;
        KeepNearTheFit(d.view, objects, lens, solved->fit.rvecs[i], solved->fit.tvecs[i], kMaxRelocatedOffPx);
        if (PartialViewProblem(d.view, board).empty()) {
          d.view.name = used[i].name;
          next[i] = std::move(d.view);
        }
      }
      const size_t after = PointCount(next);
      if (pass > 1 && after <= before) break;
      used = std::move(next);
      const double from = solve_share * pass;
      auto again = Solve(InputOf(used, board), options, callbacks, from * 0.9, (from + solve_share) * 0.9);
      if (!again) return again.failure();
      // A pass that fits worse than the one before is not taken: the previous corners and solution stand.
      if (again->fit.solver_rms_px > (1.0 + kMaxPassRmsRise) * solved->fit.solver_rms_px + 0.02) break;
      solved = std::move(again);
      notes = solved->notes;
      passes = pass;
    }
  }

  const IntrinsicFit& fit = solved->fit;
  auto camera = vision::CameraModel::Create(fit.params);
  if (!camera) return vision::Error{"the calibration gave an unusable camera: " + camera.error()};
  IntrinsicCalibration out(std::move(camera).value());
  out.model = options.model;
  out.board = board;
  out.fix_aspect_ratio = options.fix_aspect_ratio;
  out.aspect_ratio = options.aspect_ratio;
  out.zero_tangential = options.zero_tangential;
  out.lens_passes = passes;
  out.fit = fit;
  const FitInput in = InputOf(used, board);
  double sum2 = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < used.size(); ++i) {
    const ViewJacobian j = JacobianOfView(fit, options.model, in.object[i], in.image[i], i);
    std::vector<cv::Point2f> residuals;
    double view2 = 0.0;
    for (Eigen::Index k = 0; k + 1 < j.residuals.size(); k += 2) {
      residuals.emplace_back(static_cast<float>(j.residuals(k)), static_cast<float>(j.residuals(k + 1)));
      view2 += j.residuals(k) * j.residuals(k) + j.residuals(k + 1) * j.residuals(k + 1);
    }
    sum2 += view2;
    count += residuals.size();
    out.view_names.push_back(used[i].name);
    out.per_view_rms_px.push_back(std::sqrt(view2 / static_cast<double>(residuals.size())));
    out.residuals_px.push_back(std::move(residuals));
    cv::Mat r;
    cv::Rodrigues(fit.rvecs[i], r);
    Eigen::Matrix3d rot;
    cv::cv2eigen(r, rot);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rot;
    pose.translation() = Eigen::Vector3d(fit.tvecs[i][0], fit.tvecs[i][1], fit.tvecs[i][2]);
    out.camera_from_board.push_back(pose);
  }
  out.rms_px = std::sqrt(sum2 / static_cast<double>(count));
  callbacks.Report(0.92, "uncertainty");
  out.covariance = ComputeCovariance(fit, solved->settings, in);
  const std::vector<double> sd = out.covariance.StdDevs();
  const Eigen::MatrixXd free_map = FreeParameterMap(solved->settings, options.aspect_ratio);
  const vision::CameraParameters& p = fit.params;
  const std::vector<double> values = {p.fx, p.fy, p.cx, p.cy};
  const std::vector<std::string> names = ParameterNames(options.model);
  for (size_t i = 0; i < names.size(); ++i) {
    const bool fixed = free_map.row(static_cast<Eigen::Index>(i)).isZero();
    out.parameters.push_back({names[i], i < 4 ? values[i] : p.distortion[i - 4], sd[i], fixed});
  }
  if (out.covariance.ok) {
    out.undetermined = UndeterminedParameters(out.covariance, out.camera, options.undetermined_effect_px);
    out.simpler_model_tolerance = options.simpler_model_tolerance;
    if (!out.undetermined.empty() && options.model == IntrinsicModel::kRational) {
      IntrinsicOptions simpler = options;
      simpler.model = IntrinsicModel::kPlumbBob;
      if (auto s = FitIntrinsics(in, SettingsOf(simpler), callbacks, 0.95, 0.97)) out.simpler_model_rms_px = s->solver_rms_px;
      else if (s.error() == kCancelledMessage) return s.failure();
    }
    out.uncertainty = ComputeProjectionUncertainty(out.covariance, fit, out.camera, options.uncertainty);
  } else {
    notes.push_back("the views do not fix every parameter (a singular solve): no standard deviations");
  }
  if (passes > 0)
    notes.push_back("ChArUco corners located through the calibrated lens (" + std::to_string(passes) + " pass" +
                    (passes > 1 ? "es" : "") + ")");
  out.notes = std::move(notes);
  out.rejected = std::move(rejected);
  out.coverage = ComputeCoverage(used, board, options.coverage);
  out.views = std::move(used);
  callbacks.Report(1.0, "done");
  return out;
}

vision::Result<IntrinsicCalibration> CalibrateIntrinsicsFromFiles(const std::vector<std::filesystem::path>& images,
                                                                  const IntrinsicOptions& options,
                                                                  const JobCallbacks& callbacks,
                                                                  const vision::CameraModel* lens) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const BoardPattern pattern(options.board);
  const bool keep_images = options.board.kind == BoardKind::kCharuco && options.lens_passes > 0;
  std::vector<BoardView> views;
  std::vector<cv::Mat> greys;
  std::vector<RejectedView> rejected;
  std::optional<cv::Size> size;
  for (size_t i = 0; i < images.size(); ++i) {
    if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
    callbacks.Report(0.5 * static_cast<double>(i) / static_cast<double>(images.size()), "detecting");
    cv::Mat grey;
    ViewDetection d = DetectBoardFile(images[i], pattern, options.detection, size, lens, keep_images ? &grey : nullptr);
    if (d.status != ViewStatus::kUnreadable && !size) size = d.view.image_size;
    if (d.found()) {
      views.push_back(std::move(d.view));
      if (keep_images) greys.push_back(grey);
    } else {
      rejected.push_back({d.view.name, d.status, d.why});
    }
  }
  JobCallbacks solve = callbacks;
  if (callbacks.progress)
    solve.progress = [&callbacks](double f, const std::string& stage) { callbacks.Report(0.5 + 0.5 * f, stage); };
  return CalibrateIntrinsics(std::move(views), options, std::move(rejected), solve, greys);
}

}  // namespace sv::calibration
