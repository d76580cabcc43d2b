#pragma once
// Kinematic calibration: the torso-camera offset T_offset (3 translations, 3 rotations; see
// vision/geometry/kinematics.h) that minimises the reprojection error of clicked samples (paper,
// "Camera Calibration"). Two solvers over one objective (kinematic_residual.h) and one loss:
//  - kHillClimbing, the paper's method: a step per parameter; each round tries +step and -step on
//    every parameter in turn and keeps any move that lowers the cost; a round without improvement
//    halves every step; the search stops when a round at the smallest steps brings nothing.
//  - kCeres: Levenberg-Marquardt (Ceres, dense normal Cholesky) with automatic derivatives
//    through the same functor.
// Both then get the parameters' standard deviations from ceres::Covariance at their result (the
// objective's curvature there, whichever solver found it). Any of the six offsets can be held at
// its initial value, and a common scale of the focal lengths can be estimated with them.
// The loss (both solvers): 0.5 sum rho(|r_i|^2) with rho the identity (kSquared) or Huber's
// (kHuber, scale huber_px: quadratic below, linear above, so one mis-click of 100 px weighs like a
// sample of a few px instead of dragging the offsets).
//
// Samples are screened at the initial offset: a pixel outside the image, or a ground point behind
// the camera or beyond the lens model, is skipped and named in the result. Fewer than
// min_samples usable samples is an error.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/job_callbacks.h"
#include "calibration/kinematic_sample.h"
#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/geometry/kinematics.h"

namespace sv::calibration {

enum class KinematicMethod { kHillClimbing, kCeres };
const char* ToString(KinematicMethod method);  // "hill", "ceres"
std::optional<KinematicMethod> ParseKinematicMethod(const std::string& name);

enum class RobustLoss { kSquared, kHuber };

enum class SolverTermination {
  kConverged,       // hill: no improvement at the smallest steps; Ceres: a convergence tolerance met
  kIterationLimit,  // stopped at max_iterations (hill: rounds) with the best offsets so far
  kCancelled,       // JobCallbacks::cancel said so; the best offsets so far
  kFailed,          // Ceres reported a failure (the offsets are the initial ones)
};
const char* ToString(SolverTermination termination);

struct KinematicOptions {
  KinematicMethod method = KinematicMethod::kCeres;  // which solver
  vision::KinematicOffset initial;                   // starting offsets (the robot config's current ones)
  RobustLoss loss = RobustLoss::kHuber;              // of both solvers
  double huber_px = 3.0;                             // Huber scale, px: residuals above it count linearly; (0, 1000]
  int min_samples = 4;         // fewer usable samples is an error; [4, 100000] (6 unknowns, 2 equations each)
  int max_iterations = 10000;  // hill: rounds; Ceres: LM iterations; [1, 1e7]
  // Hill-climbing steps: initial and smallest, per kind of parameter.
  double initial_step_m = 0.01;    // m; (0, 0.5]
  double initial_step_rad = 0.01;  // rad; (0, 0.5]
  double min_step_m = 1e-7;        // m; (0, initial_step_m]
  double min_step_rad = 1e-7;      // rad; (0, initial_step_rad]
  bool compute_covariance = true;  // parameter standard deviations at the result (both solvers)
  // Which offsets the solvers may change, [tx, ty, tz, roll, pitch, yaw]; the others keep their
  // initial value. At least one parameter (these or the focal scale) must be free.
  std::array<bool, 6> free = {true, true, true, true, true, true};
  bool estimate_focal_scale = false;   // also solve for a common scale of fx and fy
  double initial_focal_scale = 1.0;    // its start (and its value when not estimated); [0.5, 2]
  double initial_step_scale = 0.01;    // hill-climbing step of the scale; (0, 0.5]
  double min_step_scale = 1e-7;        // its smallest step; (0, initial_step_scale]
  int free_count() const;              // free parameters (offsets and the scale)
  bool Check(std::string* why = nullptr) const;
};

// After every iteration (hill: every round, Ceres: every LM iteration; 0 is the start): the plain
// RMS of |residual| over the used samples, px. Called on the solver's thread; keep it cheap.
using KinematicIterationCallback = std::function<void(int iteration, double rms_px)>;

struct SampleOutcome {
  std::string name;
  bool used = false;
  std::string why_skipped;  // for skipped samples: "pixel (700, 10) outside the 640x480 image", ...
  double before_px = 0.0;   // |residual| at the initial offset (used samples)
  double after_px = 0.0;    // |residual| at the result
};

struct KinematicCalibration {
  vision::KinematicOffset offset;                                 // the result
  KinematicMethod method = KinematicMethod::kCeres;               // the solver that found it
  SolverTermination termination = SolverTermination::kConverged;  // why the solver stopped
  std::string solver_message;                                     // Ceres' summary message, or the hill-climber's
  double rms_before_px = 0.0, rms_after_px = 0.0;                 // plain RMS of |residual| over the used samples
  std::vector<SampleOutcome> samples;                             // every input sample, in input order
  std::vector<double> residuals_px;                               // |residual| after, of the used samples, in order
  double focal_scale = 1.0;                                       // the focal-length scale (initial unless estimated)
  // Standard deviations [tx, ty, tz (m), roll, pitch, yaw (rad)] from the covariance at the result
  // scaled by the residual variance (2 cost / (2n - free)); 0 for a held parameter. Absent when not
  // asked for, when too few samples or a degenerate set (one head pose, one place) leave it undefined.
  std::optional<Eigen::Matrix<double, 6, 1>> std_dev;
  std::optional<double> focal_scale_std_dev;                      // likewise, when the scale was estimated
  int iterations = 0;               // hill: rounds; Ceres: LM iterations
  int evaluations = 0;              // evaluations of the whole objective (Ceres: residual + Jacobian evaluations)
  double seconds = 0.0;             // wall time of the solve, s (what the two solvers compare by)
  double covariance_seconds = 0.0;  // wall time of the standard deviations after it, s
  int used_count() const;
  // The used sample with the largest residual after the solve (index into samples); -1 for none.
  int worst_sample() const;
};

// Calibrates from samples with a known camera. Options are checked (contract); bad data (too few
// usable samples) is an error naming the samples that were skipped.
vision::Result<KinematicCalibration> CalibrateKinematics(const vision::CameraModel& camera,
                                                         const std::vector<KinematicSample>& samples,
                                                         const KinematicOptions& options,
                                                         const JobCallbacks& callbacks = {},
                                                         const KinematicIterationCallback& on_iteration = {});

}  // namespace sv::calibration
