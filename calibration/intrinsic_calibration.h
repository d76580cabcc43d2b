#pragma once
// Chessboard calibration of the camera intrinsics (paper, "Camera Calibration": OpenCV's
// chessboard procedure with the rational model of its distortion equations).
//
// Views (detected corners, chessboard_detector.h) go into cv::calibrateCamera (extended form, for
// per-view errors and per-parameter standard deviations) or cv::fisheye::calibrate. The result is
// a value: the camera, its RMS reprojection error, the error of every view by name, the standard
// deviation of every parameter, the views that were rejected and why, and the coverage of the
// image by corners (coverage.h). Errors (too few views, a degenerate fit) are Result errors; a
// bad option is a contract violation (call Check() first).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibration/chessboard.h"
#include "calibration/chessboard_detector.h"
#include "calibration/coverage.h"
#include "calibration/job_callbacks.h"
#include "vision/camera/camera_file.h"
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

struct IntrinsicOptions {
  ChessboardSpec board;  // inner corners and square size
  IntrinsicModel model = IntrinsicModel::kRational;
  bool fix_aspect_ratio = false;  // keep fx/fy = aspect_ratio (not with fisheye)
  double aspect_ratio = 1.0;      // fx/fy when fixed; [0.2, 5]
  int min_views = 3;              // fewer usable views is an error; [1, 10000]
  int max_iterations = 100;       // Levenberg-Marquardt iterations of OpenCV; [1, 10000]
  DetectionOptions detection;     // corner detection
  CoverageOptions coverage;       // the coverage grid
  bool Check(std::string* why = nullptr) const;
};

// A view the calibration could not use, and why.
struct RejectedView {
  std::string name;
  ViewStatus status = ViewStatus::kNoBoard;
  std::string why;
};

// One estimated parameter with its standard deviation (OpenCV's stdDeviationsIntrinsics: from the
// Jacobian at the solution, scaled by the residual variance). NaN where unavailable (fisheye).
struct EstimatedParameter {
  std::string name;  // fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 (the model's subset)
  double value = 0.0;
  double std_dev = 0.0;
};

struct IntrinsicCalibration {
  explicit IntrinsicCalibration(vision::CameraModel c) : camera(std::move(c)) {}
  vision::CameraModel camera;                        // the result
  IntrinsicModel model = IntrinsicModel::kRational;  // the model fitted
  double rms_px = 0.0;                               // over all corners of all used views
  std::vector<std::string> view_names;               // the views used, in input order
  std::vector<double> per_view_rms_px;               // parallel to view_names
  std::vector<EstimatedParameter> parameters;        // fx fy cx cy and the model's coefficients, with std devs
  std::vector<RejectedView> rejected;                // in input order
  std::vector<std::string> notes;                    // what the user should know (e.g. a refit), one line each
  Coverage coverage;                                 // of the used views
  ChessboardSpec board;                              // the board it was calibrated with
  bool fix_aspect_ratio = false;                     // whether fx/fy was held at aspect_ratio
  double aspect_ratio = 1.0;

  // What the camera file records of this calibration (camera_file.h); `time` is free text.
  vision::CalibrationRecord Record(const std::string& time = "") const;
};

// Calibrates from views with detected corners (all of one image size, each with
// board.corner_count() corners: contract). `rejected` is passed through into the result (views
// the caller already turned down). Progress: "calibrating" at the start and 1 at the end; cancel is
// polled before the solve (OpenCV's solver itself cannot be interrupted).
vision::Result<IntrinsicCalibration> CalibrateIntrinsics(const std::vector<ChessboardView>& views,
                                                         const IntrinsicOptions& options,
                                                         std::vector<RejectedView> rejected = {},
                                                         const JobCallbacks& callbacks = {});

// Reads and detects every image (the first readable one sets the image size; a file of another
// size, an unreadable file or one with no board is rejected by name, never an error), then
// calibrates. Progress runs over the detections (0 .. 0.9), then the solve; cancel is polled
// between images.
vision::Result<IntrinsicCalibration> CalibrateIntrinsicsFromFiles(const std::vector<std::filesystem::path>& images,
                                                                  const IntrinsicOptions& options,
                                                                  const JobCallbacks& callbacks = {});

}  // namespace sv::calibration
