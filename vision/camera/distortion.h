#pragma once
// The lens distortion model, written once for double and for ceres::Jet (DESIGN.md, convention 3).
//
// Input: a normalized camera point (a, b) = (x/z, y/z) of a point (x, y, z) in the camera frame
// (OpenCV convention: x right, y down, z forward). Output: the distorted normalized point
// (x_hat, y_hat); the pixel is then u = cx + fx * x_hat, v = cy + fy * y_hat.
//
// kRational is the paper's model (its equations for a, b, r^2, x_hat, y_hat, u, v) and OpenCV's
// default/rational model; coefficients are in OpenCV's order k1 k2 p1 p2 k3 k4 k5 k6 (4 or 5
// coefficients are the same model with the others zero).
// kFisheye is OpenCV's cv::fisheye equidistant model with k1..k4 (theta = atan r,
// theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8), x_hat = a theta_d / r).
#include <array>
#include <cmath>

namespace sv::vision {

enum class DistortionModel { kRational, kFisheye };

inline constexpr int kNumDistortionCoefficients = 8;
using DistortionCoefficients = std::array<double, kNumDistortionCoefficients>;

// Radial scale s(r^2), so that x_hat = a s + tangential terms. T is double or ceres::Jet; the
// coefficients `c` (c[0] .. c[7], OpenCV's order) are doubles (a DistortionCoefficients), or of
// type T themselves (an intrinsic calibration solving for them).
template <typename T, typename C = DistortionCoefficients>
T RadialScale(DistortionModel model, const C& c, const T& r2) {
  using std::atan;
  using std::sqrt;
  if (model == DistortionModel::kRational) {
    const T r4 = r2 * r2;
    const T r6 = r4 * r2;
    return (1.0 + c[0] * r2 + c[1] * r4 + c[4] * r6) / (1.0 + c[5] * r2 + c[6] * r4 + c[7] * r6);
  }
  if (r2 < T(1e-16)) return 1.0 + (c[0] - 1.0 / 3.0) * r2;  // limit of theta_d / r at the centre
  const T r = sqrt(r2);
  const T theta = atan(r);
  const T t2 = theta * theta;
  const T t4 = t2 * t2;
  const T theta_d = theta * (1.0 + c[0] * t2 + c[1] * t4 + c[2] * t4 * t2 + c[3] * t4 * t4);
  return theta_d / r;
}

// Normalized (a, b) -> distorted normalized (x_hat, y_hat): the paper's equations.
template <typename T, typename C = DistortionCoefficients>
void DistortNormalized(DistortionModel model, const C& c, const T& a, const T& b, T& x_hat, T& y_hat) {
  const T r2 = a * a + b * b;
  const T s = RadialScale(model, c, r2);
  if (model == DistortionModel::kRational) {
    const auto p1 = c[2], p2 = c[3];
    x_hat = a * s + 2.0 * p1 * a * b + p2 * (r2 + 2.0 * a * a);
    y_hat = b * s + 2.0 * p2 * a * b + p1 * (r2 + 2.0 * b * b);
  } else {
    x_hat = a * s;
    y_hat = b * s;
  }
}

// d s / d(r^2), analytic, for the Newton-Raphson Jacobian (double only).
double RadialScaleDerivative(DistortionModel model, const DistortionCoefficients& c, double r2);

// The 2x2 Jacobian d(x_hat, y_hat) / d(a, b), analytic; j = {dxa, dxb, dya, dyb}.
void DistortNormalizedJacobian(DistortionModel model, const DistortionCoefficients& c, double a, double b,
                               double& x_hat, double& y_hat, std::array<double, 4>& j);

}  // namespace sv::vision
