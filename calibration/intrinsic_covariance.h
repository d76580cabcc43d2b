#pragma once
// How well a calibration's views determine its parameters, and the projection it gives.
//
// The covariance of the solve: with J the Jacobian of all residuals (2 per point) with respect to
// the free intrinsic parameters and every view's pose (rvec, tvec), Cov = s^2 (J^T J)^-1, s^2 the
// residuals' variance per coordinate (their sum of squares over 2M - P: M points, P parameters
// estimated). J^T J = [A B; B^T D] with D block-diagonal (6x6 per view), so the intrinsics'
// block is s^2 S^-1 with the Schur complement S = A - sum_i B_i D_i^-1 B_i^T, which is what gives
// every parameter's standard deviation, for every model (OpenCV's stdDeviationsIntrinsics is the
// same for its pinhole models; cv::fisheye gives none).
//
// Projection uncertainty (mrcal's, "mrcal-show-projection-uncertainty", its default of the worst
// direction's standard deviation at infinity): a pixel q is unprojected with the solution to a
// ray v in the camera frame, which lies in each view's board frame at R_i^T v; a perturbation of
// the parameters moves the camera frame (the poses) and the lens, and the perturbed ray is the
// mean over the views of R_i' R_i^T v, projected through the perturbed lens. Linearised, with J_q
// d(q)/d(intrinsics) and g_i d(q)/d(pose_i) (the 1/V of the mean included), the covariance of q is
//   s^2 [ (J_q - W) S^-1 (J_q - W)^T + sum_i g_i D_i^-1 g_i^T ],  W = sum_i g_i D_i^-1 B_i^T,
// the full covariance of all parameters folded through the block structure. At a finite distance
// d the point is d v/|v| and the poses' translations count too.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/intrinsic_fit.h"
#include "vision/camera/camera_model.h"

namespace sv::calibration {

struct IntrinsicCovariance {
  IntrinsicModel model = IntrinsicModel::kRational;
  std::vector<std::string> names;  // every parameter of the model (ParameterNames)
  Eigen::MatrixXd covariance;      // of all parameters in `names` order (fixed ones: zero rows), px^2 etc.
  double sigma_px = 0.0;           // s: residual standard deviation per coordinate, px
  int observations = 0;            // 2M
  int unknowns = 0;                // P: free intrinsics + 6 per view
  // The blocks the projection uncertainty folds (free parameters: see FreeParameterMap).
  Eigen::MatrixXd free_map;        // full = free_map * free
  Eigen::MatrixXd s_inverse;       // S^-1 (unscaled)
  std::vector<Eigen::Matrix<double, 6, 6>> d_inverse;  // D_i^-1 per view (unscaled)
  std::vector<Eigen::MatrixXd> b;  // B_i per view, free x 6
  bool ok = false;                 // false when J^T J is singular (a parameter the views cannot fix)
  std::vector<double> StdDevs() const;  // per parameter in `names` order (0 for fixed ones; NaN if !ok)
};

// The covariance of a fit of `input` with `settings`.
IntrinsicCovariance ComputeCovariance(const IntrinsicFit& fit, const FitSettings& settings, const FitInput& input);

struct UncertaintyOptions {
  int step_px = 16;         // grid spacing over the image, px; [2, 256]
  double distance_m = 0.0;  // distance of the points whose projection is judged, m; 0: at infinity; [0, 1e4]
  bool Check(std::string* why = nullptr) const;
};

// The projection uncertainty on a grid over the image: node (c, r) at pixel (c step, r step),
// clamped to the last row and column; the worst direction's standard deviation, px, NaN where the
// lens cannot unproject the pixel.
struct ProjectionUncertainty {
  int step_px = 0;
  int columns = 0, rows = 0;
  double distance_m = 0.0;
  std::vector<float> sigma_px;  // row-major
  float At(int c, int r) const { return sigma_px[static_cast<size_t>(r) * static_cast<size_t>(columns) + static_cast<size_t>(c)]; }
  // The node's pixel.
  cv::Point2d Pixel(int c, int r, cv::Size image) const;
  double Max() const;  // over the defined nodes; 0 when none
  double Mean() const;
};

// The standard deviation of the projection of pixel `q`'s ray (or point at the distance), px:
// the 2x2 covariance's larger eigenvalue's root; nullopt where q cannot be unprojected.
std::optional<Eigen::Matrix2d> ProjectionCovarianceAt(const IntrinsicCovariance& covariance, const IntrinsicFit& fit,
                                                      const vision::CameraModel& camera, const Eigen::Vector2d& q,
                                                      double distance_m = 0.0);
ProjectionUncertainty ComputeProjectionUncertainty(const IntrinsicCovariance& covariance, const IntrinsicFit& fit,
                                                   const vision::CameraModel& camera, const UncertaintyOptions& options = {});

// A parameter whose standard deviation is at least its own size while, alone, it moves the
// projection by more than `pixel_effect_px` somewhere in the image: the views do not determine it.
struct UndeterminedParameter {
  std::string name;
  double value = 0.0, std_dev = 0.0;
  double effect_px = 0.0;  // how far a change of one standard deviation alone moves a pixel, at most, px
};
std::vector<UndeterminedParameter> UndeterminedParameters(const IntrinsicCovariance& covariance,
                                                          const vision::CameraModel& camera,
                                                          double pixel_effect_px = 1.0);

}  // namespace sv::calibration
