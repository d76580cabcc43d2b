// Both solvers of kinematic calibration. This is the one translation unit that instantiates
// KinematicResidual with ceres::Jet (autodiff compiles slowly; keep it here).
#include "calibration/kinematic_calibration.h"

#include <ceres/ceres.h>

#include <Eigen/SVD>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "calibration/ceres_job_callback.h"
#include "calibration/kinematic_residual.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

using Clock = std::chrono::steady_clock;
using Parameters = std::array<double, kNumOffsetParameters>;

Parameters ToParameters(const vision::KinematicOffset& o) {
  return {o.translation_m.x(), o.translation_m.y(), o.translation_m.z(),
          o.rotation_rad.x(),  o.rotation_rad.y(),  o.rotation_rad.z()};
}

vision::KinematicOffset ToOffset(const Parameters& x) {
  vision::KinematicOffset o;
  o.translation_m = {x[0], x[1], x[2]};
  o.rotation_rad = {x[3], x[4], x[5]};
  return o;
}

std::string Number(double v, int precision = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

// The loss of both solvers, rho(s) of s = |r|^2, as Ceres defines it (ceres::HuberLoss).
double Rho(const KinematicOptions& o, double s) {
  if (o.loss == RobustLoss::kSquared) return s;
  const double b = o.huber_px * o.huber_px;
  return s <= b ? s : 2.0 * o.huber_px * std::sqrt(s) - b;
}

// 0.5 sum rho(|r_i|^2): the hill-climber's objective, Ceres' cost; infinite where a point fails.
double Cost(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o, const Parameters& x) {
  double sum = 0.0;
  for (const KinematicResidual& r : residuals) {
    double e[2];
    if (!r(x.data(), e)) return std::numeric_limits<double>::infinity();
    sum += Rho(o, e[0] * e[0] + e[1] * e[1]);
  }
  return 0.5 * sum;
}

struct SolveOutcome {
  Parameters x{};
  SolverTermination termination = SolverTermination::kConverged;
  std::string message;
  int iterations = 0, evaluations = 0;
  std::optional<Eigen::Matrix<double, 6, 1>> std_dev;
  double covariance_seconds = 0.0;
};

SolveOutcome HillClimb(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o,
                       const JobCallbacks& callbacks) {
  SolveOutcome out;
  out.x = ToParameters(o.initial);
  double f = Cost(residuals, o, out.x);
  out.evaluations = 1;
  Parameters step = {o.initial_step_m,   o.initial_step_m,   o.initial_step_m,
                     o.initial_step_rad, o.initial_step_rad, o.initial_step_rad};
  const Parameters min_step = {o.min_step_m,   o.min_step_m,   o.min_step_m,
                               o.min_step_rad, o.min_step_rad, o.min_step_rad};
  const double halvings = std::max(1.0, std::log2(o.initial_step_m / o.min_step_m));
  out.termination = SolverTermination::kIterationLimit;
  while (out.iterations < o.max_iterations) {
    ++out.iterations;
    if (callbacks.Cancelled()) {
      out.termination = SolverTermination::kCancelled;
      break;
    }
    bool improved = false;
    for (int i = 0; i < kNumOffsetParameters; ++i)
      for (const double sign : {1.0, -1.0}) {
        Parameters y = out.x;
        y[static_cast<size_t>(i)] += sign * step[static_cast<size_t>(i)];
        const double fy = Cost(residuals, o, y);
        ++out.evaluations;
        if (fy < f) {
          out.x = y;
          f = fy;
          improved = true;
          break;
        }
      }
    if (improved) continue;
    bool at_min = true;
    for (size_t i = 0; i < step.size(); ++i) {
      at_min = at_min && step[i] <= min_step[i];
      step[i] = std::max(step[i] / 2.0, min_step[i]);
    }
    if (at_min) {
      out.termination = SolverTermination::kConverged;
      break;
    }
    callbacks.Report(std::min(0.99, 1.0 - std::log2(step[0] / o.min_step_m) / halvings), "hill-climbing");
  }
  out.message = "hill-climbing: " + std::to_string(out.iterations) + " rounds, " + std::to_string(out.evaluations) +
                " evaluations, " + ToString(out.termination);
  return out;
}

// Whether the (robustified) Jacobian at the solution has full rank with margin. ceres::Covariance
// would find out too, but it reports a rank-deficient problem through glog on stderr, and a library
// does not print: a degenerate sample set (all clicks at one head pose and place) just gets no
// standard deviations.
bool WellConditioned(ceres::Problem& problem) {
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs)) return false;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[static_cast<size_t>(r)]; k < crs.rows[static_cast<size_t>(r) + 1]; ++k)
      j(r, crs.cols[static_cast<size_t>(k)]) = crs.values[static_cast<size_t>(k)];
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues();
  // Ceres' default min_reciprocal_condition_number (1e-14) is on J^T J, i.e. on sv^2; keep 1e-12.
  return sv.size() > 0 && sv(0) > 0.0 && (sv(sv.size() - 1) / sv(0)) * (sv(sv.size() - 1) / sv(0)) > 1e-12;
}

SolveOutcome SolveWithCeres(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o,
                            const JobCallbacks& callbacks) {
  SolveOutcome out;
  out.x = ToParameters(o.initial);
  std::unique_ptr<ceres::LossFunction> loss;
  if (o.loss == RobustLoss::kHuber) loss = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (const KinematicResidual& r : residuals)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<KinematicResidual, 2, kNumOffsetParameters>(new KinematicResidual(r)),
        loss.get(), out.x.data());

  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 2n x 6: the normal equations are tiny
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  bool cancelled = false;
  CeresJobCallback cancel(callbacks, cancelled, "Levenberg-Marquardt", std::min(o.max_iterations, 50));
  options.callbacks.push_back(&cancel);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  out.iterations = static_cast<int>(summary.iterations.size()) - 1;  // entry 0 is the starting point
  out.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  out.message = "ceres: " + summary.message;
  if (cancelled)
    out.termination = SolverTermination::kCancelled;
  else if (summary.termination_type == ceres::CONVERGENCE)
    out.termination = SolverTermination::kConverged;
  else if (summary.termination_type == ceres::NO_CONVERGENCE)
    out.termination = SolverTermination::kIterationLimit;
  else
    out.termination = SolverTermination::kFailed;
  if (out.termination == SolverTermination::kFailed) {
    out.x = ToParameters(o.initial);
    return out;
  }

  const int dof = 2 * static_cast<int>(residuals.size()) - kNumOffsetParameters;
  const auto covariance_start = Clock::now();
  if (o.compute_covariance && dof > 0 && !cancelled && WellConditioned(problem)) {
    ceres::Covariance::Options cov_options;
    cov_options.algorithm_type = ceres::DENSE_SVD;
    cov_options.num_threads = 1;
    ceres::Covariance covariance(cov_options);
    const std::vector<std::pair<const double*, const double*>> blocks = {{out.x.data(), out.x.data()}};
    if (covariance.Compute(blocks, &problem)) {
      Eigen::Matrix<double, 6, 6, Eigen::RowMajor> c;
      covariance.GetCovarianceBlock(out.x.data(), out.x.data(), c.data());
      // Ceres' covariance assumes unit-variance residuals; scale by the residual variance.
      const double sigma2 = 2.0 * summary.final_cost / dof;
      out.std_dev = (c.diagonal() * sigma2).cwiseMax(0.0).cwiseSqrt();
    }
  }
  out.covariance_seconds = std::chrono::duration<double>(Clock::now() - covariance_start).count();
  return out;
}

}  // namespace

const char* ToString(KinematicMethod method) { return method == KinematicMethod::kHillClimbing ? "hill" : "ceres"; }

std::optional<KinematicMethod> ParseKinematicMethod(const std::string& name) {
  if (name == "hill") return KinematicMethod::kHillClimbing;
  if (name == "ceres") return KinematicMethod::kCeres;
  return std::nullopt;
}

const char* ToString(SolverTermination t) {
  switch (t) {
    case SolverTermination::kConverged:
      return "converged";
    case SolverTermination::kIterationLimit:
      return "iteration limit";
    case SolverTermination::kCancelled:
      return "cancelled";
    case SolverTermination::kFailed:
      return "failed";
  }
  return "?";
}

bool KinematicOptions::Check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!initial.translation_m.allFinite() || !initial.rotation_rad.allFinite()) return fail("initial: must be finite");
  if (!(huber_px > 0.0 && huber_px <= 1000.0)) return fail("huber_px: must be in (0, 1000]");
  if (min_samples < 4 || min_samples > 100000) return fail("min_samples: must be in [4, 100000]");
  if (max_iterations < 1 || max_iterations > 10000000) return fail("max_iterations: must be in [1, 1e7]");
  if (!(initial_step_m > 0.0 && initial_step_m <= 0.5)) return fail("initial_step_m: must be in (0, 0.5]");
  if (!(initial_step_rad > 0.0 && initial_step_rad <= 0.5)) return fail("initial_step_rad: must be in (0, 0.5]");
  if (!(min_step_m > 0.0 && min_step_m <= initial_step_m)) return fail("min_step_m: must be in (0, initial_step_m]");
  if (!(min_step_rad > 0.0 && min_step_rad <= initial_step_rad))
    return fail("min_step_rad: must be in (0, initial_step_rad]");
  return true;
}

int KinematicCalibration::used_count() const {
  int n = 0;
  for (const SampleOutcome& s : samples) n += s.used;
  return n;
}

vision::Result<KinematicCalibration> CalibrateKinematics(const vision::CameraModel& camera,
                                                         const std::vector<KinematicSample>& samples,
                                                         const KinematicOptions& options,
                                                         const JobCallbacks& callbacks) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  KinematicCalibration out;
  out.method = options.method;
  std::vector<KinematicResidual> residuals;
  std::vector<size_t> used;  // index into samples
  std::string skipped_names;
  for (size_t i = 0; i < samples.size(); ++i) {
    const KinematicSample& s = samples[i];
    SampleOutcome o;
    o.name = s.name.empty() ? "sample " + std::to_string(i) : s.name;
    const KinematicResidual r(camera, s);
    Eigen::Vector2d e;
    if (!s.pixel.allFinite() || !s.ground_in_ego.allFinite() || !s.ego_from_torso.matrix().allFinite() ||
        !s.torso_from_camera.matrix().allFinite()) {
      o.why_skipped = "not finite numbers";
    } else if (!camera.InImage(s.pixel)) {
      o.why_skipped = "pixel (" + Number(s.pixel.x()) + ", " + Number(s.pixel.y()) + ") outside the " +
                      std::to_string(camera.width()) + "x" + std::to_string(camera.height()) + " image";
    } else if (r.Depth(options.initial) <= kMinDepthM) {
      o.why_skipped = "field point (" + Number(s.ground_in_ego.x(), 2) + ", " + Number(s.ground_in_ego.y(), 2) +
                      ") m is behind the camera";
    } else if (!r.Evaluate(options.initial, e)) {
      o.why_skipped = "field point (" + Number(s.ground_in_ego.x(), 2) + ", " + Number(s.ground_in_ego.y(), 2) +
                      ") m is outside the lens model's field of view";
    } else {
      o.used = true;
      o.before_px = e.norm();
      residuals.push_back(r);
      used.push_back(i);
    }
    if (!o.used) skipped_names += (skipped_names.empty() ? "" : "; ") + o.name + ": " + o.why_skipped;
    out.samples.push_back(std::move(o));
  }
  if (static_cast<int>(residuals.size()) < options.min_samples) {
    std::string m = "kinematic calibration needs at least " + std::to_string(options.min_samples) +
                    " usable samples, got " + std::to_string(residuals.size()) + " of " +
                    std::to_string(samples.size());
    if (!skipped_names.empty()) m += " (skipped: " + skipped_names + ")";
    return vision::Error{m};
  }
  callbacks.Report(0.0, "solving");
  const auto t0 = Clock::now();
  const SolveOutcome solved = options.method == KinematicMethod::kCeres ? SolveWithCeres(residuals, options, callbacks)
                                                                        : HillClimb(residuals, options, callbacks);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count() - solved.covariance_seconds;
  out.covariance_seconds = solved.covariance_seconds;
  out.offset = ToOffset(solved.x);
  out.termination = solved.termination;
  out.solver_message = solved.message;
  out.iterations = solved.iterations;
  out.evaluations = solved.evaluations;
  out.std_dev = solved.std_dev;

  double before2 = 0.0, after2 = 0.0;
  for (size_t k = 0; k < residuals.size(); ++k) {
    SampleOutcome& o = out.samples[used[k]];
    Eigen::Vector2d e;
    o.after_px = residuals[k].Evaluate(out.offset, e) ? e.norm() : std::numeric_limits<double>::infinity();
    before2 += o.before_px * o.before_px;
    after2 += o.after_px * o.after_px;
    out.residuals_px.push_back(o.after_px);
  }
  out.rms_before_px = std::sqrt(before2 / static_cast<double>(residuals.size()));
  out.rms_after_px = std::sqrt(after2 / static_cast<double>(residuals.size()));
  callbacks.Report(1.0, "done");
  return out;
}

}  // namespace sv::calibration
