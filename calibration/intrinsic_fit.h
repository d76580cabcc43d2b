#pragma once
// The solve of intrinsic calibration (intrinsic_calibration.h runs it): OpenCV's own start
// (cv::calibrateCamera or cv::fisheye::calibrate for two iterations: its initial intrinsics from the
// views' homographies, the poses by PnP), then Levenberg-Marquardt over the intrinsics and every
// view's pose in Ceres (ceres_job_callback.h: progress per iteration, and a cancel that stops the
// solve at once; OpenCV's solver can be neither watched nor interrupted). The residual is OpenCV's:
// measured minus projected pixel through the paper's distortion equations (distortion.h, the same
// templated code as the camera model), squared loss; so the minimum is OpenCV's. Also the model's
// parameters by name, which of them are estimated, and the residual Jacobian the covariance
// (intrinsic_covariance.h) is built from.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/job_callbacks.h"
#include "vision/camera/camera_model.h"
#include "vision/core/result.h"

namespace sv::calibration {

enum class IntrinsicModel {
  kRational,  // k1 k2 p1 p2 k3 k4 k5 k6 (cv::CALIB_RATIONAL_MODEL); the paper's model; the default
  kPlumbBob,  // k1 k2 p1 p2 k3 (OpenCV's default model)
  kFisheye,   // cv::fisheye, k1..k4 (equidistant)
};
const char* ToString(IntrinsicModel model);  // "rational", "plumb_bob", "fisheye"
std::optional<IntrinsicModel> ParseIntrinsicModel(const std::string& name);

// The model's parameters in the order they are reported: fx fy cx cy, then OpenCV's distortion
// order (rational k1 k2 p1 p2 k3 k4 k5 k6; plumb_bob k1 k2 p1 p2 k3; fisheye k1 k2 k3 k4).
std::vector<std::string> ParameterNames(IntrinsicModel model);

struct FitSettings {
  IntrinsicModel model = IntrinsicModel::kRational;
  bool fix_aspect_ratio = false;  // fx = aspect_ratio fy
  double aspect_ratio = 1.0;
  bool zero_tangential = false;   // p1 = p2 = 0 (pinhole models)
  bool fix_k3_k6 = false;         // rational: k3 = k6 = 0 (the refit of a model with a pole in the image)
  int max_iterations = 100;       // Levenberg-Marquardt iterations at most
};

struct FitInput {
  std::vector<std::vector<cv::Point3f>> object;  // per view, board frame, m
  std::vector<std::vector<cv::Point2f>> image;   // per view, distorted px
  cv::Size size;                                 // image size, px
};

struct IntrinsicFit {
  vision::CameraParameters params;
  std::vector<cv::Vec3d> rvecs, tvecs;  // camera_from_board per view (Rodrigues, m)
  double solver_rms_px = 0.0;           // RMS over the points at the end, px
  int iterations = 0;                   // Levenberg-Marquardt iterations run
};

// The solve. A cancel gives Error{kCancelledMessage}; OpenCV's exceptions and a failed solve become
// errors naming what went wrong. Progress runs from `from` to `to`.
vision::Result<IntrinsicFit> FitIntrinsics(const FitInput& input, const FitSettings& settings,
                                           const JobCallbacks& callbacks = {}, double from = 0.0, double to = 1.0);

// The residual Jacobian of one view at the fit: d(projected pixel)/d(parameters), rows (u, v)
// per point, columns the model's parameters (ParameterNames order) then the view's rvec (3) and
// tvec (3); and the residuals (measured - projected), (u, v) per point.
struct ViewJacobian {
  Eigen::MatrixXd intrinsics;      // 2n x ParameterNames(model).size()
  Eigen::Matrix<double, Eigen::Dynamic, 6> extrinsics;  // 2n x 6
  Eigen::VectorXd residuals;       // 2n
};
ViewJacobian JacobianOfView(const IntrinsicFit& fit, IntrinsicModel model, const std::vector<cv::Point3f>& object,
                            const std::vector<cv::Point2f>& image, size_t view);

// Which parameters (ParameterNames order) the settings estimate, as a linear map from the free
// parameters to the full set: full = map * free (fixed ones are rows of zeros; a fixed aspect
// ratio makes fx follow fy).
Eigen::MatrixXd FreeParameterMap(const FitSettings& settings, double aspect_ratio);

}  // namespace sv::calibration
