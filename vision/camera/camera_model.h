#pragma once
// CameraModel: intrinsics (fx, fy, cx, cy, image size) plus lens distortion (distortion.h), with the
// exact distortion (the paper's equations) and its exact inverse by Newton-Raphson.
//
// Pixel convention: OpenCV's; integer (u, v) is the centre of pixel column u, row v.
// "Normalized" points are (x/z, y/z) of camera-frame points (undistorted, pinhole).
//
// Invertibility: the radial map rho(r) = r s(r^2) of a fitted lens increases only up to some radius
// r_max (beyond it the polynomial folds back, or a rational denominator vanishes). Points with
// r >= r_max cannot be imaged by the model, and pixels whose distorted radius exceeds rho(r_max)
// have no preimage: Undistort() says so with a status, never with a made-up point.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "vision/camera/distortion.h"
#include "vision/core/result.h"

namespace sv::vision {

enum class UndistortStatus {
  kOk,            // converged to <= kUndistortTolerancePx inside the invertible region
  kBeyondModel,   // the pixel lies beyond the radius the model can produce: no unique preimage
  kNotConverged,  // Newton did not reach the tolerance (should not happen inside the model)
};
const char* ToString(UndistortStatus status);

struct UndistortResult {
  Eigen::Vector2d normalized{0.0, 0.0};  // (x/z, y/z); meaningful only when ok()
  UndistortStatus status = UndistortStatus::kNotConverged;
  int iterations = 0;
  double residual_px = 0.0;  // |distort(normalized) - pixel| at the returned point
  bool ok() const { return status == UndistortStatus::kOk; }
};

// Newton stops when the pixel residual is below this.
inline constexpr double kUndistortTolerancePx = 1e-10;

struct CameraParameters {
  cv::Size image_size;              // px
  double fx = 0, fy = 0;            // focal lengths, px
  double cx = 0, cy = 0;            // principal point, px
  DistortionModel model = DistortionModel::kRational;
  std::vector<double> distortion;   // rational: 4, 5 or 8 (OpenCV order); fisheye: 4
};

class CameraModel {
 public:
  // Validates the parameters: the error names the bad field (for data from files and users).
  static Result<CameraModel> Create(const CameraParameters& params);
  // As Create, but a bad parameter is a contract violation (for parameters written in code).
  explicit CameraModel(const CameraParameters& params);

  const CameraParameters& parameters() const { return params_; }
  cv::Size image_size() const { return params_.image_size; }
  int width() const { return params_.image_size.width; }
  int height() const { return params_.image_size.height; }
  double fx() const { return params_.fx; }
  double fy() const { return params_.fy; }
  double cx() const { return params_.cx; }
  double cy() const { return params_.cy; }
  DistortionModel distortion_model() const { return params_.model; }
  // All 8 coefficients in OpenCV order (zero-padded), as distortion.h takes them.
  const DistortionCoefficients& coefficients() const { return coefficients_; }

  // Normalized point -> distorted pixel (paper's equations). Defined everywhere; meaningful for
  // r < max_radius().
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;
  // As Distort, and d(pixel)/d(normalized).
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized, Eigen::Matrix2d& jacobian) const;

  // Distorted pixel -> normalized point, Newton-Raphson on the 2x2 system with the analytic Jacobian.
  UndistortResult Undistort(const Eigen::Vector2d& pixel) const;

  // Camera-frame point -> pixel; nullopt behind the camera (z <= 0) or at r >= max_radius().
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_in_camera) const;

  // True when the normalized point is inside the region the model maps one-to-one.
  bool IsInvertible(const Eigen::Vector2d& normalized) const {
    return normalized.squaredNorm() < max_radius_ * max_radius_;
  }
  // r_max: normalized radius where the radial map stops increasing (or a large cap, ~88.9 deg).
  double max_radius() const { return max_radius_; }
  // rho(r_max): the largest distorted normalized radius the model produces.
  double max_distorted_radius() const { return max_distorted_radius_; }
  // Angle between the rays through opposite image corners, rad (nullopt if a corner is not invertible).
  std::optional<double> DiagonalFieldOfView() const;

  bool InImage(const Eigen::Vector2d& pixel, double margin_px = 0.0) const {
    return pixel.x() >= -0.5 + margin_px && pixel.y() >= -0.5 + margin_px &&
           pixel.x() <= width() - 0.5 - margin_px && pixel.y() <= height() - 0.5 - margin_px;
  }

 private:
  CameraModel(const CameraParameters& params, bool validated);
  Eigen::Vector2d StartingGuess(double tx, double ty) const;

  CameraParameters params_;
  DistortionCoefficients coefficients_{};
  double max_radius_ = 0.0;
  double max_distorted_radius_ = 0.0;
  bool has_tangential_ = false;
  // r as a function of rho on a uniform rho grid over [0, rho_max]: Newton's starting guess.
  std::vector<double> inverse_radial_;
  double inverse_radial_step_ = 0.0;
};

// Why the parameters are not a usable camera (empty when they are): names the field.
std::string ValidateCameraParameters(const CameraParameters& params);

}  // namespace sv::vision
