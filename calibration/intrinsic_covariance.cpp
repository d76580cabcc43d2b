#include "calibration/intrinsic_covariance.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

#include "vision/camera/distortion.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// d(pixel)/d(parameters) at a fixed normalized point, every parameter of the model (names order).
Eigen::MatrixXd ProjectionByParameters(const vision::CameraModel& camera, const Eigen::Vector2d& n, size_t count) {
  const vision::DistortionModel model = camera.distortion_model();
  vision::DistortionCoefficients c = camera.coefficients();
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2, static_cast<Eigen::Index>(count));
  double xh, yh;
  vision::DistortNormalized(model, c, n.x(), n.y(), xh, yh);
  j(0, 0) = xh;
  j(1, 1) = yh;
  j(0, 2) = 1.0;
  j(1, 3) = 1.0;
  for (size_t k = 4; k < count; ++k) {
    double& ck = c[k - 4];
    const double saved = ck, h = 1e-7 * std::max(1.0, std::abs(saved));
    double xp, yp, xm, ym;
    ck = saved + h;
    vision::DistortNormalized(model, c, n.x(), n.y(), xp, yp);
    ck = saved - h;
    vision::DistortNormalized(model, c, n.x(), n.y(), xm, ym);
    ck = saved;
    j(0, static_cast<Eigen::Index>(k)) = camera.fx() * (xp - xm) / (2 * h);
    j(1, static_cast<Eigen::Index>(k)) = camera.fy() * (yp - ym) / (2 * h);
  }
  return j;
}

}  // namespace

std::vector<double> IntrinsicCovariance::StdDevs() const {
  std::vector<double> sd;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(names.size()); ++i)
    sd.push_back(ok ? std::sqrt(std::max(0.0, covariance(i, i))) : kNaN);
  return sd;
}

IntrinsicCovariance ComputeCovariance(const IntrinsicFit& fit, const FitSettings& settings, const FitInput& input) {
  IntrinsicCovariance out;
  out.model = settings.model;
  out.names = ParameterNames(settings.model);
  out.free_map = FreeParameterMap(settings, settings.aspect_ratio);
  const Eigen::Index nf = out.free_map.cols(), nfull = out.free_map.rows();
  out.covariance = Eigen::MatrixXd::Zero(nfull, nfull);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nf, nf);
  double sum2 = 0.0;
  const size_t views = input.object.size();
  for (size_t v = 0; v < views; ++v) {
    const ViewJacobian j = JacobianOfView(fit, settings.model, input.object[v], input.image[v], v);
    const Eigen::MatrixXd jf = j.intrinsics * out.free_map;
    a += jf.transpose() * jf;
    out.b.push_back(jf.transpose() * j.extrinsics);
    const Eigen::Matrix<double, 6, 6> d = j.extrinsics.transpose() * j.extrinsics;
    Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(d);
    if (!lu.isInvertible()) return out;  // a view whose pose its points do not fix
    out.d_inverse.push_back(lu.inverse());
    sum2 += j.residuals.squaredNorm();
    out.observations += static_cast<int>(j.residuals.size());
  }
  out.unknowns = static_cast<int>(nf) + 6 * static_cast<int>(views);
  const int dof = out.observations - out.unknowns;
  if (dof <= 0) return out;
  out.sigma_px = std::sqrt(sum2 / dof);
  Eigen::MatrixXd s = a;
  for (size_t v = 0; v < views; ++v) s -= out.b[v] * out.d_inverse[v] * out.b[v].transpose();
  // Scale to unit diagonal before inverting: focal lengths and high-order coefficients differ by
  // many orders of magnitude.
  const Eigen::VectorXd scale = s.diagonal().cwiseAbs().cwiseSqrt().cwiseMax(1e-300).cwiseInverse();
  const Eigen::MatrixXd scaled = scale.asDiagonal() * s * scale.asDiagonal();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(scaled);
  lu.setThreshold(1e-13);
  if (!lu.isInvertible()) return out;
  out.s_inverse = scale.asDiagonal() * lu.inverse() * scale.asDiagonal();
  out.covariance = out.sigma_px * out.sigma_px * out.free_map * out.s_inverse * out.free_map.transpose();
  out.ok = true;
  return out;
}

bool UncertaintyOptions::Check(std::string* why) const {
  if (step_px < 2 || step_px > 256) return vision::CheckFail(why, "step_px: must be in [2, 256]");
  if (!(distance_m >= 0.0 && distance_m <= 1e4)) return vision::CheckFail(why, "distance_m: must be in [0, 1e4] m (0: at infinity)");
  return true;
}

cv::Point2d ProjectionUncertainty::Pixel(int c, int r, cv::Size image) const {
  return {std::min(c * step_px, image.width - 1) * 1.0, std::min(r * step_px, image.height - 1) * 1.0};
}

double ProjectionUncertainty::Max() const {
  double m = 0.0;
  for (const float s : sigma_px)
    if (std::isfinite(s)) m = std::max(m, static_cast<double>(s));
  return m;
}

double ProjectionUncertainty::Mean() const {
  double sum = 0.0;
  int n = 0;
  for (const float s : sigma_px)
    if (std::isfinite(s)) {
      sum += s;
      ++n;
    }
  return n ? sum / n : 0.0;
}

std::optional<Eigen::Matrix2d> ProjectionCovarianceAt(const IntrinsicCovariance& cov, const IntrinsicFit& fit,
                                                      const vision::CameraModel& camera, const Eigen::Vector2d& q,
                                                      double distance_m) {
  if (!cov.ok) return std::nullopt;
  const vision::UndistortResult u = camera.Undistort(q);
  if (!u.ok()) return std::nullopt;
  const Eigen::Vector3d ray(u.normalized.x(), u.normalized.y(), 1.0);
  const bool at_infinity = distance_m <= 0.0;
  const Eigen::Vector3d p = at_infinity ? ray : Eigen::Vector3d(distance_m * ray.normalized());
  // d(pixel)/d(camera point): the lens at n times d(n)/d(p).
  Eigen::Matrix2d dq_dn;
  camera.Distort(u.normalized, dq_dn);
  Eigen::Matrix<double, 2, 3> dn_dp;
  dn_dp << 1.0 / p.z(), 0.0, -p.x() / (p.z() * p.z()), 0.0, 1.0 / p.z(), -p.y() / (p.z() * p.z());
  const Eigen::Matrix<double, 2, 3> dq_dp = dq_dn * dn_dp;
  const Eigen::MatrixXd jq = ProjectionByParameters(camera, u.normalized, cov.names.size()) * cov.free_map;
  const size_t views = cov.d_inverse.size();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(2, jq.cols());
  Eigen::Matrix2d poses = Eigen::Matrix2d::Zero();
  for (size_t v = 0; v < views; ++v) {
    cv::Mat r, dr;
    cv::Rodrigues(fit.rvecs[v], r, dr);  // dr: 3x9, row k = d(R, row-major)/d(rvec_k)
    const Eigen::Vector3d t(fit.tvecs[v][0], fit.tvecs[v][1], fit.tvecs[v][2]);
    Eigen::Matrix3d rot;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rot(i, j) = r.at<double>(i, j);
    const Eigen::Vector3d in_board = rot.transpose() * (at_infinity ? p : Eigen::Vector3d(p - t));
    Eigen::Matrix<double, 3, 6> dp = Eigen::Matrix<double, 3, 6>::Zero();
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3d dr_k;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) dr_k(i, j) = dr.at<double>(k, 3 * i + j);
      dp.col(k) = dr_k * in_board;
    }
    if (!at_infinity) dp.rightCols<3>() = Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, 2, 6> g = dq_dp * dp / static_cast<double>(views);
    w += g * cov.d_inverse[v] * cov.b[v].transpose();
    poses += g * cov.d_inverse[v] * g.transpose();
  }
  const Eigen::MatrixXd e = jq - w;
  return Eigen::Matrix2d(cov.sigma_px * cov.sigma_px * (e * cov.s_inverse * e.transpose() + poses));
}

ProjectionUncertainty ComputeProjectionUncertainty(const IntrinsicCovariance& cov, const IntrinsicFit& fit,
                                                   const vision::CameraModel& camera, const UncertaintyOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  ProjectionUncertainty out;
  out.step_px = options.step_px;
  out.distance_m = options.distance_m;
  out.columns = (camera.width() - 1 + options.step_px - 1) / options.step_px + 1;
  out.rows = (camera.height() - 1 + options.step_px - 1) / options.step_px + 1;
  out.sigma_px.assign(static_cast<size_t>(out.columns) * static_cast<size_t>(out.rows), std::numeric_limits<float>::quiet_NaN());
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.columns; ++c) {
      const cv::Point2d px = out.Pixel(c, r, camera.image_size());
      const auto m = ProjectionCovarianceAt(cov, fit, camera, {px.x, px.y}, options.distance_m);
      if (!m) continue;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(*m);
      out.sigma_px[static_cast<size_t>(r) * static_cast<size_t>(out.columns) + static_cast<size_t>(c)] =
          static_cast<float>(std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff())));
    }
  return out;
}

std::vector<UndeterminedParameter> UndeterminedParameters(const IntrinsicCovariance& cov, const vision::CameraModel& camera,
                                                          double pixel_effect_px) {
  std::vector<UndeterminedParameter> out;
  if (!cov.ok) return out;
  const std::vector<double> sd = cov.StdDevs();
  const vision::CameraParameters& p = camera.parameters();
  // A 9 x 7 grid of pixels over the image, its corners included.
  std::vector<Eigen::Vector2d> normalized;
  for (int r = 0; r <= 6; ++r)
    for (int c = 0; c <= 8; ++c) {
      const auto u = camera.Undistort({c * (camera.width() - 1) / 8.0, r * (camera.height() - 1) / 6.0});
      if (u.ok()) normalized.push_back(u.normalized);
    }
  for (size_t k = 4; k < cov.names.size(); ++k) {
    const double value = k - 4 < p.distortion.size() ? p.distortion[k - 4] : 0.0;
    if (!(sd[k] > 0.0) || sd[k] < std::abs(value)) continue;
    double effect = 0.0;
    for (const Eigen::Vector2d& n : normalized) {
      const Eigen::MatrixXd j = ProjectionByParameters(camera, n, cov.names.size());
      effect = std::max(effect, j.col(static_cast<Eigen::Index>(k)).norm() * sd[k]);
    }
    if (effect > pixel_effect_px) out.push_back({cov.names[k], value, sd[k], effect});
  }
  return out;
}

}  // namespace sv::calibration
