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
#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

using Clock = std::chrono::steady_clock;
using Parameters = std::array<double, kNumKinematicParameters>;

Parameters ToParameters(const vision::KinematicOffset& o, double focal_scale) {
  return {o.translation_m.x(), o.translation_m.y(), o.translation_m.z(), o.rotation_rad.x(),
          o.rotation_rad.y(),  o.rotation_rad.z(),  focal_scale};
}

vision::KinematicOffset ToOffset(const Parameters& x) {
  vision::KinematicOffset o;
  o.translation_m = {x[0], x[1], x[2]};
  o.rotation_rad = {x[3], x[4], x[5]};
  return o;
}

// Which of the 7 parameters move.
std::array<bool, kNumKinematicParameters> FreeMask(const KinematicOptions& o) {
  std::array<bool, kNumKinematicParameters> m{};
  for (int i = 0; i < kNumOffsetParameters; ++i) m[static_cast<size_t>(i)] = o.free[static_cast<size_t>(i)];
  m[6] = o.estimate_focal_scale;
  return m;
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

struct Evaluation {
  double cost = 0.0;    // 0.5 sum rho(|r_i|^2): the hill-climber's objective, Ceres' cost
  double sum_sq = 0.0;  // sum |r_i|^2, for the plain RMS
};

// Infinite cost where a point fails.
Evaluation Evaluate(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o, const Parameters& x) {
  Evaluation out;
  for (const KinematicResidual& r : residuals) {
    double e[2];
    if (!r(x.data(), e)) return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const double s = e[0] * e[0] + e[1] * e[1];
    out.cost += Rho(o, s);
    out.sum_sq += s;
  }
  out.cost *= 0.5;
  return out;
}

double Rms(const Evaluation& e, size_t n) { return std::sqrt(e.sum_sq / static_cast<double>(std::max<size_t>(1, n))); }

struct SolveOutcome {
  Parameters x{};
  SolverTermination termination = SolverTermination::kConverged;
  std::string message;
  int iterations = 0, evaluations = 0;
};

SolveOutcome HillClimb(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o,
                       const JobCallbacks& callbacks, const KinematicIterationCallback& on_iteration) {
  SolveOutcome out;
  out.x = ToParameters(o.initial, o.initial_focal_scale);
  Evaluation f = Evaluate(residuals, o, out.x);
  out.evaluations = 1;
  if (on_iteration) on_iteration(0, Rms(f, residuals.size()));
  const auto free = FreeMask(o);
  Parameters step = {o.initial_step_m,   o.initial_step_m,   o.initial_step_m,  o.initial_step_rad,
                     o.initial_step_rad, o.initial_step_rad, o.initial_step_scale};
  const Parameters min_step = {o.min_step_m,   o.min_step_m,   o.min_step_m,    o.min_step_rad,
                               o.min_step_rad, o.min_step_rad, o.min_step_scale};
  // Progress: how far the first free parameter's step has come down towards its smallest.
  size_t first = 0;
  while (!free[first]) ++first;
  const double halvings = std::max(1.0, std::log2(step[first] / min_step[first]));
  const double start_step = step[first];
  out.termination = SolverTermination::kIterationLimit;
  while (out.iterations < o.max_iterations) {
    ++out.iterations;
    if (callbacks.Cancelled()) {
      out.termination = SolverTermination::kCancelled;
      break;
    }
    bool improved = false;
    for (size_t i = 0; i < step.size() && !improved; ++i) {
      if (!free[i]) continue;
      for (const double sign : {1.0, -1.0}) {
        Parameters y = out.x;
        y[i] += sign * step[i];
        const Evaluation fy = Evaluate(residuals, o, y);
        ++out.evaluations;
        if (fy.cost < f.cost) {
          out.x = y;
          f = fy;
          improved = true;
          break;
        }
      }
    }
    if (on_iteration) on_iteration(out.iterations, Rms(f, residuals.size()));
    if (improved) continue;
    bool at_min = true;
    for (size_t i = 0; i < step.size(); ++i) {
      if (!free[i]) continue;
      at_min = at_min && step[i] <= min_step[i];
      step[i] = std::max(step[i] / 2.0, min_step[i]);
    }
    if (at_min) {
      out.termination = SolverTermination::kConverged;
      break;
    }
    callbacks.Report(std::min(0.99, std::log2(start_step / step[first]) / halvings), "hill-climbing");
  }
  out.message = "hill-climbing: " + std::to_string(out.iterations) + " rounds, " + std::to_string(out.evaluations) +
                " evaluations, " + ToString(out.termination);
  return out;
}

// The objective as a Ceres problem over the 7 parameters at x (which must outlive it), the held
// ones fixed by a subset manifold. Both the Ceres solve and the covariance use it.
class CeresObjective {
 public:
  CeresObjective(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o, Parameters& x)
      : problem_(ProblemOptions()) {
    if (o.loss == RobustLoss::kHuber) loss_ = std::make_unique<ceres::HuberLoss>(o.huber_px);
    for (const KinematicResidual& r : residuals)
      problem_.AddResidualBlock(
          new ceres::AutoDiffCostFunction<KinematicResidual, 2, kNumKinematicParameters>(new KinematicResidual(r)),
          loss_.get(), x.data());
    std::vector<int> held;
    const auto free = FreeMask(o);
    for (int i = 0; i < kNumKinematicParameters; ++i)
      if (!free[static_cast<size_t>(i)]) held.push_back(i);
    if (!held.empty()) problem_.SetManifold(x.data(), new ceres::SubsetManifold(kNumKinematicParameters, held));
  }
  ceres::Problem& problem() { return problem_; }

 private:
  static ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options p;
    p.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return p;
  }
  std::unique_ptr<ceres::LossFunction> loss_;  // declared first: destroyed after the problem
  ceres::Problem problem_;
};

// Whether the (robustified) Jacobian at the solution has full rank with margin. ceres::Covariance
// would find out too, but it reports a rank-deficient problem through glog on stderr, and a library
// does not print: a degenerate sample set (all clicks at one head pose and place) just gets no
// standard deviations. The Jacobian's columns are the free parameters (the manifold's tangent).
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

// Standard deviations at x (the problem's parameter block), scaled by the residual variance.
struct StdDevs {
  std::optional<Eigen::Matrix<double, 6, 1>> offsets;
  std::optional<double> focal_scale;
};
StdDevs StandardDeviations(ceres::Problem& problem, const Parameters& x, size_t samples, const KinematicOptions& o) {
  StdDevs out;
  const int dof = 2 * static_cast<int>(samples) - o.free_count();
  double cost = 0.0;
  if (dof <= 0 || !problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr) ||
      !WellConditioned(problem))
    return out;
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{x.data(), x.data()}};
  if (!covariance.Compute(blocks, &problem)) return out;
  Eigen::Matrix<double, kNumKinematicParameters, kNumKinematicParameters, Eigen::RowMajor> c;
  covariance.GetCovarianceBlock(x.data(), x.data(), c.data());
  // Ceres' covariance assumes unit-variance residuals; scale by the residual variance.
  const double sigma2 = 2.0 * cost / dof;
  const Eigen::Matrix<double, kNumKinematicParameters, 1> sd = (c.diagonal() * sigma2).cwiseMax(0.0).cwiseSqrt();
  out.offsets = sd.head<6>();
  if (o.estimate_focal_scale) out.focal_scale = sd[6];
  return out;
}

// Per-iteration RMS for the chart: the parameter block holds the iteration's state
// (update_state_every_iteration), evaluated with the same functors.
class RmsCallback : public ceres::IterationCallback {
 public:
  RmsCallback(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o, const Parameters& x,
              const KinematicIterationCallback& on_iteration)
      : residuals_(residuals), options_(o), x_(x), on_iteration_(on_iteration) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    on_iteration_(summary.iteration, Rms(Evaluate(residuals_, options_, x_), residuals_.size()));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::vector<KinematicResidual>& residuals_;
  const KinematicOptions& options_;
  const Parameters& x_;
  const KinematicIterationCallback& on_iteration_;
};

SolveOutcome SolveWithCeres(const std::vector<KinematicResidual>& residuals, const KinematicOptions& o,
                            const JobCallbacks& callbacks, const KinematicIterationCallback& on_iteration) {
  SolveOutcome out;
  out.x = ToParameters(o.initial, o.initial_focal_scale);
  CeresObjective objective(residuals, o, out.x);

  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 2n x 7: the normal equations are tiny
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
  RmsCallback rms(residuals, o, out.x, on_iteration);
  if (on_iteration) {
    options.update_state_every_iteration = true;
    options.callbacks.push_back(&rms);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &objective.problem(), &summary);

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
  if (out.termination == SolverTermination::kFailed) out.x = ToParameters(o.initial, o.initial_focal_scale);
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
  if (!initial.translation_m.allFinite() || !initial.rotation_rad.allFinite()) return vision::CheckFail(why, "initial: must be finite");
  if (!(huber_px > 0.0 && huber_px <= 1000.0)) return vision::CheckFail(why, "huber_px: must be in (0, 1000]");
  if (min_samples < 4 || min_samples > 100000) return vision::CheckFail(why, "min_samples: must be in [4, 100000]");
  if (max_iterations < 1 || max_iterations > 10000000) return vision::CheckFail(why, "max_iterations: must be in [1, 1e7]");
  if (!(initial_step_m > 0.0 && initial_step_m <= 0.5)) return vision::CheckFail(why, "initial_step_m: must be in (0, 0.5]");
  if (!(initial_step_rad > 0.0 && initial_step_rad <= 0.5)) return vision::CheckFail(why, "initial_step_rad: must be in (0, 0.5]");
  if (!(min_step_m > 0.0 && min_step_m <= initial_step_m)) return vision::CheckFail(why, "min_step_m: must be in (0, initial_step_m]");
  if (!(min_step_rad > 0.0 && min_step_rad <= initial_step_rad))
    return vision::CheckFail(why, "min_step_rad: must be in (0, initial_step_rad]");
  if (!(initial_focal_scale >= 0.5 && initial_focal_scale <= 2.0))
    return vision::CheckFail(why, "initial_focal_scale: must be in [0.5, 2]");
  if (!(initial_step_scale > 0.0 && initial_step_scale <= 0.5)) return vision::CheckFail(why, "initial_step_scale: must be in (0, 0.5]");
  if (!(min_step_scale > 0.0 && min_step_scale <= initial_step_scale))
    return vision::CheckFail(why, "min_step_scale: must be in (0, initial_step_scale]");
  if (free_count() == 0) return vision::CheckFail(why, "free: at least one parameter must be free");
  return true;
}

int KinematicOptions::free_count() const {
  int n = estimate_focal_scale ? 1 : 0;
  for (const bool f : free) n += f;
  return n;
}

int KinematicCalibration::used_count() const {
  int n = 0;
  for (const SampleOutcome& s : samples) n += s.used;
  return n;
}

int KinematicCalibration::worst_sample() const {
  int worst = -1;
  for (size_t i = 0; i < samples.size(); ++i)
    if (samples[i].used && (worst < 0 || samples[i].after_px > samples[static_cast<size_t>(worst)].after_px))
      worst = static_cast<int>(i);
  return worst;
}

vision::Result<KinematicCalibration> CalibrateKinematics(const vision::CameraModel& camera,
                                                         const std::vector<KinematicSample>& samples,
                                                         const KinematicOptions& options,
                                                         const JobCallbacks& callbacks,
                                                         const KinematicIterationCallback& on_iteration) {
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
    } else if (!r.Evaluate(options.initial, e, options.initial_focal_scale)) {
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
  SolveOutcome solved = options.method == KinematicMethod::kCeres
                            ? SolveWithCeres(residuals, options, callbacks, on_iteration)
                            : HillClimb(residuals, options, callbacks, on_iteration);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  out.offset = ToOffset(solved.x);
  out.focal_scale = solved.x[6];
  out.termination = solved.termination;
  out.solver_message = solved.message;
  out.iterations = solved.iterations;
  out.evaluations = solved.evaluations;
  if (options.compute_covariance && solved.termination != SolverTermination::kCancelled &&
      solved.termination != SolverTermination::kFailed) {
    const auto covariance_start = Clock::now();
    CeresObjective objective(residuals, options, solved.x);
    const StdDevs sd = StandardDeviations(objective.problem(), solved.x, residuals.size(), options);
    out.std_dev = sd.offsets;
    out.focal_scale_std_dev = sd.focal_scale;
    out.covariance_seconds = std::chrono::duration<double>(Clock::now() - covariance_start).count();
  }

  double before2 = 0.0, after2 = 0.0;
  for (size_t k = 0; k < residuals.size(); ++k) {
    SampleOutcome& o = out.samples[used[k]];
    Eigen::Vector2d e;
    o.after_px = residuals[k].Evaluate(out.offset, e, out.focal_scale) ? e.norm() : std::numeric_limits<double>::infinity();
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
