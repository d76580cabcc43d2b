#include "calibration/intrinsic_fit.h"

#include <cmath>
#include <limits>
#include <array>
#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <opencv2/calib3d.hpp>

#include "calibration/ceres_job_callback.h"
#include "vision/camera/distortion.h"

#include "vision/core/error.h"

namespace sv::calibration {
namespace {

cv::TermCriteria Criteria(int iterations) {
  return cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, iterations,
                          std::numeric_limits<double>::epsilon());
}

// The fisheye solver takes 1 x N double matrices.
void FisheyeArrays(const FitInput& in, std::vector<cv::Mat>& obj, std::vector<cv::Mat>& img) {
  for (size_t v = 0; v < in.object.size(); ++v) {
    const int n = static_cast<int>(in.object[v].size());
    cv::Mat o(1, n, CV_64FC3), m(1, n, CV_64FC2);
    for (int k = 0; k < n; ++k) {
      const cv::Point3f& b = in.object[v][static_cast<size_t>(k)];
      o.at<cv::Vec3d>(0, k) = {b.x, b.y, b.z};
      m.at<cv::Vec2d>(0, k) = {in.image[v][static_cast<size_t>(k)].x, in.image[v][static_cast<size_t>(k)].y};
    }
    obj.push_back(o);
    img.push_back(m);
  }
}

// Measured minus projected pixel of one board point: the board pose (angle-axis, translation)
// takes it into the camera frame, the paper's equations (distortion.h) distort it.
struct ReprojectionResidual {
  ReprojectionResidual(vision::DistortionModel model, const cv::Point3f& object, const cv::Point2f& observed,
                       bool fix_aspect, double aspect)
      : model_(model), x_(object.x), y_(object.y), z_(object.z), u_(observed.x), v_(observed.y),
        fix_aspect_(fix_aspect), aspect_(aspect) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* pose, T* residual) const {
    const T board[3] = {T(x_), T(y_), T(z_)};
    T p[3];
    ceres::AngleAxisRotatePoint(pose, board, p);
    p[0] += pose[3];
    p[1] += pose[4];
    p[2] += pose[5];
    if (!(p[2] > T(0.0))) return false;  // behind the camera: the step is refused
    const T a = p[0] / p[2], b = p[1] / p[2];
    const std::array<T, 8> c = {intrinsics[4], intrinsics[5], intrinsics[6],  intrinsics[7],
                                intrinsics[8], intrinsics[9], intrinsics[10], intrinsics[11]};
    T x_hat, y_hat;
    vision::DistortNormalized(model_, c, a, b, x_hat, y_hat);
    const T fx = fix_aspect_ ? T(aspect_) * intrinsics[1] : intrinsics[0];
    residual[0] = intrinsics[2] + fx * x_hat - T(u_);
    residual[1] = intrinsics[3] + intrinsics[1] * y_hat - T(v_);
    return true;
  }

 private:
  vision::DistortionModel model_;
  double x_, y_, z_, u_, v_;
  bool fix_aspect_;
  double aspect_;
};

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

std::vector<std::string> ParameterNames(IntrinsicModel model) {
  switch (model) {
    case IntrinsicModel::kRational:
      return {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
    case IntrinsicModel::kPlumbBob:
      return {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
    case IntrinsicModel::kFisheye:
      return {"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"};
  }
  return {};
}

Eigen::MatrixXd FreeParameterMap(const FitSettings& s, double aspect_ratio) {
  const std::vector<std::string> names = ParameterNames(s.model);
  std::vector<int> free;  // full index of each free parameter, fx excluded when it follows fy
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n == "fx" && s.fix_aspect_ratio) continue;
    if ((n == "p1" || n == "p2") && s.zero_tangential) continue;
    if ((n == "k3" || n == "k6") && s.fix_k3_k6 && s.model == IntrinsicModel::kRational) continue;
    free.push_back(static_cast<int>(i));
  }
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), static_cast<Eigen::Index>(free.size()));
  for (size_t k = 0; k < free.size(); ++k) {
    map(free[k], static_cast<Eigen::Index>(k)) = 1.0;
    if (names[static_cast<size_t>(free[k])] == "fy" && s.fix_aspect_ratio) map(0, static_cast<Eigen::Index>(k)) = aspect_ratio;
  }
  return map;
}

vision::Result<IntrinsicFit> FitIntrinsics(const FitInput& in, const FitSettings& s, const JobCallbacks& callbacks,
                                           double from, double to) {
  SV_REQUIRE(in.object.size() == in.image.size() && !in.object.empty(), "one object and image point list per view");
  SV_REQUIRE(s.max_iterations >= 1, "max_iterations must be positive");
  const bool fisheye = s.model == IntrinsicModel::kFisheye;
  if (callbacks.Cancelled()) return vision::Error{kCancelledMessage};
  callbacks.Report(from, "starting");
  IntrinsicFit fit;
  // Intrinsics block: fx fy cx cy, then the 8 distortion slots of distortion.h (OpenCV's order;
  // fisheye k1..k4 in the first four).
  std::array<double, 12> intrinsics{};
  std::vector<std::array<double, 6>> poses(in.object.size());  // angle-axis, translation
  try {
    std::vector<cv::Vec3d> rvecs, tvecs;
    if (fisheye) {
      std::vector<cv::Mat> obj, img;
      FisheyeArrays(in, obj, img);
      cv::Matx33d k = cv::Matx33d::eye();
      cv::Vec4d d;
      cv::fisheye::calibrate(obj, img, in.size, k, d, rvecs, tvecs,
                             cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW, Criteria(2));
      intrinsics = {k(0, 0), k(1, 1), k(0, 2), k(1, 2), d[0], d[1], d[2], d[3], 0, 0, 0, 0};
    } else {
      int flags = 0;
      if (s.model == IntrinsicModel::kRational) flags |= cv::CALIB_RATIONAL_MODEL;
      if (s.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
      if (s.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
      if (s.fix_k3_k6 && s.model == IntrinsicModel::kRational) flags |= cv::CALIB_FIX_K3 | cv::CALIB_FIX_K6;
      cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d;
      if (s.fix_aspect_ratio) k.at<double>(0, 0) = s.aspect_ratio;  // OpenCV keeps fx/fy of the input matrix
      std::vector<cv::Mat> r, t;
      cv::calibrateCamera(in.object, in.image, in.size, k, d, r, t, flags, Criteria(2));
      d = d.reshape(1, 1);
      intrinsics = {k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2), k.at<double>(1, 2)};
      for (int i = 0; i < 8; ++i) intrinsics[static_cast<size_t>(4 + i)] = i < d.cols ? d.at<double>(0, i) : 0.0;
      if (s.model == IntrinsicModel::kPlumbBob)
        for (size_t i = 9; i < 12; ++i) intrinsics[i] = 0.0;
      for (size_t v = 0; v < r.size(); ++v) {
        rvecs.emplace_back(r[v].reshape(1, 3));
        tvecs.emplace_back(t[v].reshape(1, 3));
      }
    }
    for (size_t v = 0; v < poses.size(); ++v)
      poses[v] = {rvecs[v][0], rvecs[v][1], rvecs[v][2], tvecs[v][0], tvecs[v][1], tvecs[v][2]};
  } catch (const cv::Exception& e) {
    return vision::Error{std::string("the calibration failed (OpenCV: ") + e.err + ")"};
  }

  ceres::Problem problem;
  const vision::DistortionModel model = fisheye ? vision::DistortionModel::kFisheye : vision::DistortionModel::kRational;
  size_t points = 0;
  for (size_t v = 0; v < in.object.size(); ++v)
    for (size_t k = 0; k < in.object[v].size(); ++k) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ReprojectionResidual, 2, 12, 6>(new ReprojectionResidual(
                                   model, in.object[v][k], in.image[v][k], s.fix_aspect_ratio, s.aspect_ratio)),
                               nullptr, intrinsics.data(), poses[v].data());
      ++points;
    }
  std::vector<int> constant;  // indices of the intrinsics block held
  if (s.fix_aspect_ratio) constant.push_back(0);  // fx follows fy in the residual
  if (fisheye) {
    for (int i = 8; i < 12; ++i) constant.push_back(i);
  } else {
    if (s.zero_tangential) constant.insert(constant.end(), {6, 7});
    if (s.model == IntrinsicModel::kPlumbBob) constant.insert(constant.end(), {9, 10, 11});
    if (s.fix_k3_k6 && s.model == IntrinsicModel::kRational) constant.insert(constant.end(), {8, 11});
  }
  if (!constant.empty()) problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(12, constant));

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = s.max_iterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  JobCallbacks mapped = callbacks;
  if (callbacks.progress)
    mapped.progress = [&callbacks, from, to](double f, const std::string& stage) {
      callbacks.Report(from + (to - from) * f, stage);
    };
  bool cancelled = false;
  CeresJobCallback watch(mapped, cancelled, "solving", 30);
  options.callbacks.push_back(&watch);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (cancelled) return vision::Error{kCancelledMessage};
  if (!summary.IsSolutionUsable() || !std::isfinite(summary.final_cost))
    return vision::Error{"the calibration's solve failed: " + summary.message};
  if (s.fix_aspect_ratio) intrinsics[0] = s.aspect_ratio * intrinsics[1];
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.solver_rms_px = std::sqrt(2.0 * summary.final_cost / static_cast<double>(points));
  for (const auto& p : poses) {
    fit.rvecs.emplace_back(p[0], p[1], p[2]);
    fit.tvecs.emplace_back(p[3], p[4], p[5]);
  }
  vision::CameraParameters& p = fit.params;
  p.image_size = in.size;
  p.fx = intrinsics[0];
  p.fy = intrinsics[1];
  p.cx = intrinsics[2];
  p.cy = intrinsics[3];
  p.model = model;
  const size_t count = fisheye ? 4 : s.model == IntrinsicModel::kRational ? 8 : 5;
  p.distortion.assign(intrinsics.begin() + 4, intrinsics.begin() + 4 + static_cast<long>(count));
  callbacks.Report(to, "solved");
  return fit;
}

ViewJacobian JacobianOfView(const IntrinsicFit& fit, IntrinsicModel model, const std::vector<cv::Point3f>& object,
                            const std::vector<cv::Point2f>& image, size_t view) {
  const vision::CameraParameters& p = fit.params;
  const cv::Matx33d k(p.fx, 0, p.cx, 0, p.fy, p.cy, 0, 0, 1);
  const int n = static_cast<int>(object.size());
  const Eigen::Index params = static_cast<Eigen::Index>(ParameterNames(model).size());
  ViewJacobian out;
  out.intrinsics.resize(2 * n, params);
  out.extrinsics.resize(2 * n, 6);
  out.residuals.resize(2 * n);
  std::vector<cv::Point2d> projected;
  cv::Mat jac;
  std::vector<cv::Point3d> obj(object.begin(), object.end());
  if (model == IntrinsicModel::kFisheye) {
    const cv::Vec4d d(p.distortion[0], p.distortion[1], p.distortion[2], p.distortion[3]);
    cv::Mat obj_mat(1, n, CV_64FC3, obj.data());
    cv::Mat proj;
    cv::fisheye::projectPoints(obj_mat, proj, fit.rvecs[view], fit.tvecs[view], k, d, 0.0, jac);
    for (int i = 0; i < n; ++i) projected.emplace_back(proj.at<cv::Vec2d>(0, i)[0], proj.at<cv::Vec2d>(0, i)[1]);
    // Columns: f (2), c (2), k (4), om (3), T (3), alpha (1).
    for (int r = 0; r < 2 * n; ++r) {
      for (int c = 0; c < 8; ++c) out.intrinsics(r, c) = jac.at<double>(r, c);
      for (int c = 0; c < 6; ++c) out.extrinsics(r, c) = jac.at<double>(r, 8 + c);
    }
  } else {
    const std::vector<double> d = p.distortion;  // 5 or 8
    cv::projectPoints(obj, fit.rvecs[view], fit.tvecs[view], k, d, projected, jac);
    // Columns: rvec (3), tvec (3), fx, fy, cx, cy, then the distortion coefficients given.
    for (int r = 0; r < 2 * n; ++r) {
      for (int c = 0; c < 6; ++c) out.extrinsics(r, c) = jac.at<double>(r, c);
      for (Eigen::Index c = 0; c < params; ++c) out.intrinsics(r, c) = jac.at<double>(r, 6 + static_cast<int>(c));
    }
  }
  for (int i = 0; i < n; ++i) {
    out.residuals(2 * i) = image[static_cast<size_t>(i)].x - projected[static_cast<size_t>(i)].x;
    out.residuals(2 * i + 1) = image[static_cast<size_t>(i)].y - projected[static_cast<size_t>(i)].y;
  }
  return out;
}

}  // namespace sv::calibration
