#include "vision/camera/camera_model.h"

#include <algorithm>
#include <cmath>

namespace sv::vision {
namespace {

constexpr double kRadiusCap = 50.0;   // atan(50) = 88.9 deg off-axis: beyond any real lens here
constexpr double kScanStep = 0.002;   // radius scan for r_max; refined by bisection
constexpr int kMaxNewtonIterations = 40;
constexpr int kInverseTableSize = 1024;

double Rho(DistortionModel model, const DistortionCoefficients& c, double r) {
  return r * RadialScale(model, c, r * r);
}

// rho'(r) = s + 2 r^2 s'(r^2); for rational lenses the denominator must also stay positive.
bool RadialIncreasing(DistortionModel model, const DistortionCoefficients& c, double r) {
  const double r2 = r * r;
  if (model == DistortionModel::kRational) {
    const double den = 1.0 + c[5] * r2 + c[6] * r2 * r2 + c[7] * r2 * r2 * r2;
    if (!(den > 0.0)) return false;
  }
  const double d = RadialScale(model, c, r2) + 2.0 * r2 * RadialScaleDerivative(model, c, r2);
  return d > 0.0 && std::isfinite(d);
}

double FindMaxRadius(DistortionModel model, const DistortionCoefficients& c) {
  double prev = 0.0;
  for (double r = kScanStep; r <= kRadiusCap; r += kScanStep) {
    if (!RadialIncreasing(model, c, r)) {
      double lo = prev, hi = r;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (RadialIncreasing(model, c, mid) ? lo : hi) = mid;
      }
      return lo;
    }
    prev = r;
  }
  return kRadiusCap;
}

}  // namespace

const char* ToString(UndistortStatus status) {
  switch (status) {
    case UndistortStatus::kOk: return "ok";
    case UndistortStatus::kBeyondModel: return "beyond the invertible region of the lens model";
    case UndistortStatus::kNotConverged: return "Newton-Raphson did not converge";
  }
  return "?";
}

std::string ValidateCameraParameters(const CameraParameters& p) {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (p.image_size.width <= 0 || p.image_size.height <= 0) return "image_width/image_height: must be positive";
  if (p.image_size.width > 16384 || p.image_size.height > 16384) return "image_width/image_height: larger than 16384 px";
  if (!finite_pos(p.fx)) return "camera_matrix: fx must be a positive number";
  if (!finite_pos(p.fy)) return "camera_matrix: fy must be a positive number";
  if (!std::isfinite(p.cx) || !std::isfinite(p.cy)) return "camera_matrix: cx, cy must be finite numbers";
  const size_t n = p.distortion.size();
  if (p.model == DistortionModel::kRational && n != 4 && n != 5 && n != 8)
    return "distortion_coefficients: expected 4, 5 or 8 numbers (k1 k2 p1 p2 [k3 [k4 k5 k6]]), got " + std::to_string(n);
  if (p.model == DistortionModel::kFisheye && n != 4)
    return "distortion_coefficients: the fisheye model takes 4 numbers (k1 k2 k3 k4), got " + std::to_string(n);
  for (double d : p.distortion)
    if (!std::isfinite(d)) return "distortion_coefficients: contains a value that is not a finite number";
  return {};
}

Result<CameraModel> CameraModel::Create(const CameraParameters& params) {
  if (std::string why = ValidateCameraParameters(params); !why.empty()) return Error{why};
  CameraModel model(params, true);
  // A usable lens maps at least the image centre's neighbourhood one-to-one.
  if (model.max_radius() < 1e-3)
    return Error{"distortion_coefficients: the lens model folds back at the image centre (no invertible region)"};
  return model;
}

CameraModel::CameraModel(const CameraParameters& params) : CameraModel(params, false) {}

CameraModel::CameraModel(const CameraParameters& params, bool validated) : params_(params) {
  if (!validated) {
    const std::string why = ValidateCameraParameters(params);
    SV_REQUIRE(why.empty(), why);
  }
  std::copy(params.distortion.begin(), params.distortion.end(), coefficients_.begin());
  has_tangential_ = params.model == DistortionModel::kRational && (coefficients_[2] != 0.0 || coefficients_[3] != 0.0);
  max_radius_ = FindMaxRadius(params.model, coefficients_);
  max_distorted_radius_ = Rho(params.model, coefficients_, max_radius_);

  // Invert the monotone radial map on a uniform rho grid by walking r upwards.
  inverse_radial_.resize(kInverseTableSize + 1);
  inverse_radial_step_ = max_distorted_radius_ / kInverseTableSize;
  double r = 0.0;
  const double dr = max_radius_ / (16.0 * kInverseTableSize);
  for (int i = 0; i <= kInverseTableSize; ++i) {
    const double target = i * inverse_radial_step_;
    while (r + dr < max_radius_ && Rho(params.model, coefficients_, r + dr) < target) r += dr;
    inverse_radial_[static_cast<size_t>(i)] = r;
  }
}

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& n) const {
  double xh, yh;
  DistortNormalized(params_.model, coefficients_, n.x(), n.y(), xh, yh);
  return {params_.cx + params_.fx * xh, params_.cy + params_.fy * yh};
}

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& n, Eigen::Matrix2d& jacobian) const {
  double xh, yh;
  std::array<double, 4> j;
  DistortNormalizedJacobian(params_.model, coefficients_, n.x(), n.y(), xh, yh, j);
  jacobian << params_.fx * j[0], params_.fx * j[1], params_.fy * j[2], params_.fy * j[3];
  return {params_.cx + params_.fx * xh, params_.cy + params_.fy * yh};
}

Eigen::Vector2d CameraModel::StartingGuess(double tx, double ty) const {
  const double rho = std::hypot(tx, ty);
  if (rho < 1e-300) return {0.0, 0.0};
  const double pos = std::min(rho / inverse_radial_step_, static_cast<double>(kInverseTableSize) - 1e-9);
  const int i = static_cast<int>(pos);
  const double f = pos - i;
  const double r = (1.0 - f) * inverse_radial_[static_cast<size_t>(i)] + f * inverse_radial_[static_cast<size_t>(i + 1)];
  return {tx * r / rho, ty * r / rho};
}

UndistortResult CameraModel::Undistort(const Eigen::Vector2d& pixel) const {
  UndistortResult out;
  const double tx = (pixel.x() - params_.cx) / params_.fx;
  const double ty = (pixel.y() - params_.cy) / params_.fy;
  const double rho_t = std::hypot(tx, ty);
  const bool beyond_radially = rho_t > max_distorted_radius_ * (1.0 + 1e-12);
  if (beyond_radially && !has_tangential_) {
    out.status = UndistortStatus::kBeyondModel;
    return out;
  }
  const double r_limit2 = max_radius_ * max_radius_;
  Eigen::Vector2d x = StartingGuess(tx, ty);
  std::array<double, 4> j;
  for (int it = 0; it <= kMaxNewtonIterations; ++it) {
    double xh, yh;
    DistortNormalizedJacobian(params_.model, coefficients_, x.x(), x.y(), xh, yh, j);
    const double ex = xh - tx, ey = yh - ty;
    out.residual_px = std::hypot(params_.fx * ex, params_.fy * ey);
    out.iterations = it;
    const double det = j[0] * j[3] - j[1] * j[2];
    if (out.residual_px <= kUndistortTolerancePx) {
      const bool inside = x.squaredNorm() < r_limit2 && det > 0.0;
      out.normalized = x;
      out.status = inside ? UndistortStatus::kOk : UndistortStatus::kBeyondModel;
      return out;
    }
    if (!(det > 0.0) || !std::isfinite(det)) break;  // folded region: no Newton step
    Eigen::Vector2d step((j[3] * ex - j[1] * ey) / det, (-j[2] * ex + j[0] * ey) / det);
    Eigen::Vector2d next = x - step;
    // Keep the iterate inside the invertible disc: halve towards it rather than jump past r_max.
    for (int k = 0; k < 60 && next.squaredNorm() >= r_limit2; ++k) {
      step *= 0.5;
      next = x - step;
    }
    x = next;
  }
  out.normalized = x;
  out.status = beyond_radially ? UndistortStatus::kBeyondModel : UndistortStatus::kNotConverged;
  return out;
}

std::optional<Eigen::Vector2d> CameraModel::Project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  if (!IsInvertible(n)) return std::nullopt;
  return Distort(n);
}

std::optional<double> CameraModel::DiagonalFieldOfView() const {
  const auto a = Undistort({-0.5, -0.5});
  const auto b = Undistort({width() - 0.5, height() - 0.5});
  if (!a.ok() || !b.ok()) return std::nullopt;
  const Eigen::Vector3d ra(a.normalized.x(), a.normalized.y(), 1.0), rb(b.normalized.x(), b.normalized.y(), 1.0);
  return std::acos(std::clamp(ra.normalized().dot(rb.normalized()), -1.0, 1.0));
}

}  // namespace sv::vision
