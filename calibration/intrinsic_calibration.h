#pragma once
// Calibration of the camera intrinsics from views of a board (paper, "Camera Calibration": OpenCV's
// chessboard procedure with the rational model of its distortion equations; here also circle
// grids and ChArUco boards, board.h).
//
// Views (detected points, board_detector.h) go into the solve (intrinsic_fit.h: OpenCV's start,
// then Levenberg-Marquardt in Ceres with progress per iteration and a cancel that stops it). For ChArUco boards with their images, the corners are then
// located again through the calibrated lens (charuco_detector.h: the board's corners near the
// image's edges, where no marker can be read, are found only so) and the solve repeated while
// that finds more corners. The result is a value: the camera, its RMS reprojection error, the error
// of every view, every point's residual, every parameter's standard deviation (from the solve's
// covariance, intrinsic_covariance.h, for every model), the parameters the views do not determine,
// the projection uncertainty over the image, the views that were rejected and why, and the
// coverage of the image by points (coverage.h). Errors (too few views, a degenerate fit, a
// cancel) are Result errors; a bad option is a contract violation (call Check() first).
#include <Eigen/Geometry>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibration/board.h"
#include "calibration/board_detector.h"
#include "calibration/coverage.h"
#include "calibration/intrinsic_covariance.h"
#include "calibration/intrinsic_fit.h"
#include "calibration/job_callbacks.h"
#include "vision/camera/camera_file.h"
#include "vision/camera/camera_model.h"
#include "vision/core/result.h"

namespace sv::calibration {

struct IntrinsicOptions {
  BoardSpec board;                // the board and its size
  IntrinsicModel model = IntrinsicModel::kRational;
  bool fix_aspect_ratio = false;  // keep fx/fy = aspect_ratio (not with fisheye)
  double aspect_ratio = 1.0;      // fx/fy when fixed; [0.2, 5]
  bool zero_tangential = false;   // p1 = p2 = 0 (not with fisheye: it has none)
  int min_views = 3;              // fewer usable views is an error; [1, 10000]
  int max_iterations = 100;       // Levenberg-Marquardt iterations, all rounds; [1, 10000]
  // ChArUco views with images: how often at most to locate the corners again through the
  // calibrated lens and solve again; [0, 10]. 0: the corners as first detected.
  int lens_passes = 3;
  // A parameter counts as undetermined when its standard deviation is at least its size and one
  // standard deviation of it alone moves the projection by more than this somewhere, px; (0, 1000]
  double undetermined_effect_px = 1.0;
  // With undetermined parameters of the rational model, plumb_bob is fitted to the same views too
  // and suggested when its RMS is at most this much (relative) above the rational fit's; [0, 10]
  double simpler_model_tolerance = 0.05;
  DetectionOptions detection;     // point detection
  CoverageOptions coverage;       // the coverage grid
  UncertaintyOptions uncertainty; // the projection uncertainty map
  bool Check(std::string* why = nullptr) const;
};

// A view the calibration could not use, and why.
struct RejectedView {
  std::string name;
  ViewStatus status = ViewStatus::kNoBoard;
  std::string why;
};

// One parameter of the model with its standard deviation (intrinsic_covariance.h).
struct EstimatedParameter {
  std::string name;  // fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 (the model's set, ParameterNames)
  double value = 0.0;
  double std_dev = 0.0;  // NaN when the covariance could not be formed (a singular solve)
  bool fixed = false;    // held at 0 by an option (zero tangential; a refit's k3, k6); a fixed aspect ratio's fx follows fy
};

struct IntrinsicCalibration {
  explicit IntrinsicCalibration(vision::CameraModel c) : camera(std::move(c)) {}
  vision::CameraModel camera;                        // the result
  IntrinsicModel model = IntrinsicModel::kRational;  // the model fitted
  double rms_px = 0.0;                               // over all points of all used views
  std::vector<std::string> view_names;               // the views used, in input order
  std::vector<double> per_view_rms_px;               // parallel to view_names
  std::vector<BoardView> views;                      // parallel: the points the solve used
  std::vector<std::vector<cv::Point2f>> residuals_px;  // parallel: per point, measured - projected, px
  std::vector<Eigen::Isometry3d> camera_from_board;  // parallel: each view's board pose
  std::vector<EstimatedParameter> parameters;        // fx fy cx cy and the model's coefficients, with std devs
  std::vector<UndeterminedParameter> undetermined;   // parameters the views do not determine
  std::vector<RejectedView> rejected;                // in input order
  std::vector<std::string> notes;                    // what the user should know (a refit, the lens passes), one line each
  Coverage coverage;                                 // of the used views
  ProjectionUncertainty uncertainty;                 // over the image
  IntrinsicCovariance covariance;                    // of the solve
  IntrinsicFit fit;                                  // the solver's state (poses as Rodrigues vectors)
  BoardSpec board;                                   // the board it was calibrated with
  bool fix_aspect_ratio = false;                     // whether fx/fy was held at aspect_ratio
  double aspect_ratio = 1.0;
  bool zero_tangential = false;
  int lens_passes = 0;                               // ChArUco: passes through the lens that were run
  std::optional<double> simpler_model_rms_px;        // plumb_bob on the same views, when it was tried
  double simpler_model_tolerance = 0.05;

  // What the camera file records of this calibration (camera_file.h); `time` is free text.
  vision::CalibrationRecord Record(const std::string& time = "") const;
  // "k1 (3.2 +- 16), k2 (...)": the undetermined parameters, or empty.
  std::string UndeterminedText() const;
  // The simpler model to suggest: plumb_bob, when the rational model's parameters are
  // undetermined and plumb_bob fits the same views about as well (simpler_model_tolerance); else
  // nullopt (the rational model's coefficients then trade off against each other while its
  // projection is still determined: see the uncertainty).
  std::optional<IntrinsicModel> SimplerModel() const;
};

// Calibrates from views with detected points (all of one image size; whole boards carry every
// point in id order: contract; a partial view with fewer than 4 points, or with all of them on one
// line of the board, is rejected by name). `images`, when given, are the views' 8-bit grey images
// (parallel to `views`): a ChArUco board's corners are then located again through the calibrated
// lens (options.lens_passes). `rejected` is passed through into the result (views the caller
// already turned down). Progress runs over the iterations of each solve; a cancel stops the solve
// (and a lens pass between views) at once.
vision::Result<IntrinsicCalibration> CalibrateIntrinsics(std::vector<BoardView> views, const IntrinsicOptions& options,
                                                         std::vector<RejectedView> rejected = {},
                                                         const JobCallbacks& callbacks = {},
                                                         const std::vector<cv::Mat>& images = {});

// Reads and detects every image (the first readable one sets the image size; a file of another
// size, an unreadable file or one with no board is rejected by name, never an error), then
// calibrates. `lens`: a camera of that size to locate ChArUco corners through from the start
// (or null). Progress runs over the detections (0 .. 0.5), then the solve; cancel is polled
// between images.
vision::Result<IntrinsicCalibration> CalibrateIntrinsicsFromFiles(const std::vector<std::filesystem::path>& images,
                                                                  const IntrinsicOptions& options,
                                                                  const JobCallbacks& callbacks = {},
                                                                  const vision::CameraModel* lens = nullptr);

}  // namespace sv::calibration
