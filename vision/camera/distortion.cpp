#include "vision/camera/distortion.h"

namespace sv::vision {

double RadialScaleDerivative(DistortionModel model, const DistortionCoefficients& c, double r2) {
  if (model == DistortionModel::kRational) {
    const double r4 = r2 * r2, r6 = r4 * r2;
    const double num = 1.0 + c[0] * r2 + c[1] * r4 + c[4] * r6;
    const double den = 1.0 + c[5] * r2 + c[6] * r4 + c[7] * r6;
    const double dnum = c[0] + 2.0 * c[1] * r2 + 3.0 * c[4] * r4;
    const double dden = c[5] + 2.0 * c[6] * r2 + 3.0 * c[7] * r4;
    return (dnum * den - num * dden) / (den * den);
  }
  if (r2 < 1e-12) return c[0] - 1.0 / 3.0;
  // s = theta_d(theta(r)) / r;  ds/dr2 = (theta_d'(theta) theta'(r) r - theta_d) / (2 r^3)
  const double r = std::sqrt(r2), theta = std::atan(r), t2 = theta * theta, t4 = t2 * t2;
  const double theta_d = theta * (1.0 + c[0] * t2 + c[1] * t4 + c[2] * t4 * t2 + c[3] * t4 * t4);
  const double dtheta_d = 1.0 + 3.0 * c[0] * t2 + 5.0 * c[1] * t4 + 7.0 * c[2] * t4 * t2 + 9.0 * c[3] * t4 * t4;
  const double dtheta = 1.0 / (1.0 + r2);
  return (dtheta_d * dtheta * r - theta_d) / (2.0 * r2 * r);
}

void DistortNormalizedJacobian(DistortionModel model, const DistortionCoefficients& c, double a, double b,
                               double& x_hat, double& y_hat, std::array<double, 4>& j) {
  const double r2 = a * a + b * b;
  const double s = RadialScale(model, c, r2);
  const double ds = RadialScaleDerivative(model, c, r2);
  // x_hat = a s(r2) [+ tangential]; d s / da = ds * 2a.
  double dxa = s + 2.0 * a * a * ds, dxb = 2.0 * a * b * ds;
  double dya = dxb, dyb = s + 2.0 * b * b * ds;
  x_hat = a * s;
  y_hat = b * s;
  if (model == DistortionModel::kRational) {
    const double p1 = c[2], p2 = c[3];
    x_hat += 2.0 * p1 * a * b + p2 * (r2 + 2.0 * a * a);
    y_hat += 2.0 * p2 * a * b + p1 * (r2 + 2.0 * b * b);
    dxa += 2.0 * p1 * b + 6.0 * p2 * a;
    dxb += 2.0 * p1 * a + 2.0 * p2 * b;
    dya += 2.0 * p2 * b + 2.0 * p1 * a;
    dyb += 2.0 * p2 * a + 6.0 * p1 * b;
  }
  j = {dxa, dxb, dya, dyb};
}

}  // namespace sv::vision
